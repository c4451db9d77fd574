# The CoM stabiliser on (KickEngineConfig::balance.com_error_gain): while standing or holding a
# pose on both feet the commanded CoM moves against the measured CoM error. Measured in kick_sim
# (20 ms pushes, CoM over one foot, both feet down): survives up to 95 N towards the other foot
# (50 N with the default gain 0). Not for plants with large delays: with 30 ms actuator delay
# and sensor noise the standing robot falls (test/sim_faults.cmake's balance_stand case).
balance:
  com_error_gain: 2.0

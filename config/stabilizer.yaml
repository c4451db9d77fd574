# The CoM stabiliser on (KickEngineConfig::balance.com_error_gain): while standing or holding a
# pose on both feet the commanded CoM moves against the measured CoM error. Measured in kick_sim
# (20 ms pushes, CoM over one foot, both feet down): survives 120 N towards the other foot, 130 N
# falls (with the default gain 0: 100 N, 110 N falls), and the balance scenarios still hold with 30 ms
# actuator delay, sensor noise, +10 % masses and a 5 cm CoM shift. Gain 2 over-corrects: it
# topples the standing robot with 30 ms delay and noise.
balance:
  com_error_gain: 0.5

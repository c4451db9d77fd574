# The earlier 2.2 s timing (2.24 s precise, 2.26 s strong), for comparison with the default 1.58 s:
#   kick_sim --config config/slow_kick.yaml ...
# A long lean (0.5 s) and centre phase (0.5 s) and a 0.25 s lift, and the arms' ShoulderPitch
# return at return_hz (1 Hz) like the roll axis, and the output limiter clamping each joint on its
# own (with the coordinated leg limit the full-speed strong kick rocks on its heel after the
# put-down in 6 of 250 ticks, 5 per joint). Why the default is faster and what it costs:
# docs/method.md, "Phase timing".
phases:
  durations: {lean_s: 0.5, lift_s: 0.25, center_s: 0.5}
arms:
  reaction: {pitch_return_hz: 0}
coordinated_leg_limit: false

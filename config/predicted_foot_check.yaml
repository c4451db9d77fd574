# The planner also refuses a kick whose kicking foot, as the servos are predicted to move it (the
# tracking section of config/default.yaml: the engine's commands from the swing back to the lifted
# pose after the return, each joint a torque-limited servo), would come within tracking.min_gap_m
# (4 mm: the largest amount the prediction came out wider than kick_sim, over the 380 accepted
# kicks of the kick map shifted by 1 cm) of the support foot. Off by default: README, "Results".
tracking: {check: true}

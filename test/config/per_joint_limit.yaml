# ablation: the output limiter clamps each joint to its velocity limit on its own (the leg's step
# bends where one joint saturates), as before the coordinated leg limit
coordinated_leg_limit: false

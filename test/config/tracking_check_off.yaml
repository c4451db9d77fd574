# the planner does not predict the real kicking foot (tracking.check off): the kicks it refuses for
# that are flown as the commanded outlines allow (ctest experiment_tracking_unchecked_heel_kick_feet_touch)
tracking: {check: false}

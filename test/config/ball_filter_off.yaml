# the engine as before the ball filter (issue 13): the planned ball is the latest position of the
# requests and follows it until the kick phase (tools/perceived_ball_suite.py --config this, for
# the comparison in the README)
ball_filter: {enabled: false, freeze_swing_back: 1.0}

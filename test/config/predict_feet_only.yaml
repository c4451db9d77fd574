# the planner predicts the real kicking foot (tracking) but refuses nothing for it: tools/feet_gaps.py
# compares the prediction with kick_sim over a sweep
tracking: {check: true, min_gap_m: -0.01}

# the engine without the direction-bias trim (aim.correct_bias; the face still turned by the region
# table's aim offsets): the ablation of tools/direction_suite.py --ablation this (ctest
# experiment_directions_full_circle_distance_control) and the README's comparisons
aim: {correct_bias: false}

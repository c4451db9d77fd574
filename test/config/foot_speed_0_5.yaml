# distance control at a fixed foot speed (issue 13): the slow straight toe kick of the experiments
distance: {foot_speed_mps: 0.5}

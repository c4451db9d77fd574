dt_s: 0.005
phases: {precise_points: 3, strong_points: 100}

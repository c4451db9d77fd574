# A distance model for tests of the pipeline only (not a calibration: no kick_sim runs behind it).
provenance: {tool: hand-written for test/sim_experiments.cmake}
ball: {rolling_deceleration_m_s2: 0.13}
precise:
  outside: {foot_speed_mps: [0.2, 0.9], launch_speed_mps: [0.35, 1.0], roll_fraction: 0.85}
  toe: {foot_speed_mps: [0.3, 0.9], launch_speed_mps: [0.3, 1.2], roll_fraction: 1.0}
strong:
  toe: {foot_speed_mps: [0.3, 0.9], launch_speed_mps: [0.4, 1.3], roll_fraction: 1.0}

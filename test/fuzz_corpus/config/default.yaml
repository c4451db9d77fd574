# naokick engine configuration: every key and its default (KickEngineConfig,
# include/naokick/kick_engine_config.h). A file passed to kick_sim --config or
# LoadKickEngineConfig() only needs the keys it changes; unknown keys are refused.
dt_s: 0.01
max_foot_yaw_rad: 0.8
kick_speed_fraction: 0.9
strong_toe_follow_through_m: 0.07
stance: {torso_height_m: 0.305, foot_y_m: 0.05, torso_pitch_rad: 0.0, lift_height_m: 0.035}
balance:
  preview_enabled: true
  arms_enabled: true
  com_feedback_gain: 0.0
  com_velocity_feedback_gain: 0.0
  com_error_gain: 0.0
  com_rate_gain_s: 0.0
  fall_tilt_rad: 0.7
  fall_capture_margin_m: 0.05
  fall_capture_s: 0.04
  com_height_from_model: true
preview:
  com_height_m: 0.26   # used only with balance.com_height_from_model: false
  q: 1.0
  r: 1.0e-6
  horizon_s: 1.6
  gravity_m_s2: 9.81
  integral: false
  max_iterations: 100000
  tolerance: 1.0e-12
phases:
  durations: {lean_s: 0.5, lift_s: 0.25, swing_back_s: 0.25, return_s: 0.25, put_down_s: 0.25, center_s: 0.5, kick_precise_s: 0.2, kick_strong_s: 0.14}
  precise_control_points: 4
  strong_control_points: 3
  strong_distance_m: 2.5
  central_band_m: 0.03
  cross_kick_bearing_rad: 1.0471975511965976
  cross_kick_max_abs_y_m: 0.1
arms:
  kp_pitch_rad_per_m: 25.0
  kp_roll_rad_per_m: 25.0
  max_offset_rad: 0.6
  # left arm: ShoulderPitch, ShoulderRoll, ElbowYaw, ElbowRoll, WristYaw [rad], Hand [0..1];
  # the right arm mirrors it
  neutral_left: [1.45, 0.15, -1.2, -0.5, 0.0, 0.0]
bezier:
  ball_radius_m: 0.05
  swing_back_radius_m: 0.07
  support_margin_m: 0.01
  strike_height_m: 0.05
  follow_through_m: 0.03
  four_point_ratio: 0.35
  strike_face_height_m: 0.02
  swing_back_along_kick_line: true
  # foot outline in the sole frame: centre of the LEFT foot (y mirrored), length and width [m]
  foot_center_m: [0.0225, 0.0075]
  foot_size_m: [0.16, 0.09]
joint_follow: {enabled: true, leg_error_limit_rad: 0.1, error_limit_rad: 0.3, report_after_s: 0.05, history_s: 0.05, min_speed_rad_s: 0.5}

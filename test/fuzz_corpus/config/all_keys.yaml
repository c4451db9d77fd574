dt_s: 0.01
kick_speed_fraction: 0.9
strong_toe_follow_through_m: 0.07
stance: {torso_height_m: 0.305, foot_y_m: 0.05, torso_pitch_rad: 0.0, lift_height_m: 0.035}
balance:
  preview_enabled: true
  arms_enabled: true
  com_feedback_gain: 0.0
  com_velocity_feedback_gain: 0.0
  fall_tilt_rad: 0.7
  fall_capture_margin_m: 0.05
  fall_capture_s: 0.04
  com_height_from_model: true
preview: {com_height_m: 0.26, q: 1.0, r: 1.0e-6, horizon_s: 1.6, gravity_m_s2: 9.81, integral: false, max_iterations: 100000, tolerance: 1.0e-12}
phases:
  durations: {lean_s: 0.5, lift_s: 0.25, swing_back_s: 0.25, return_s: 0.25, put_down_s: 0.25, center_s: 0.5, kick_precise_s: 0.2, kick_strong_s: 0.14}
  precise_control_points: 4
  strong_control_points: 3
  strong_distance_m: 2.5
  central_band_m: 0.03
  cross_kick_bearing_rad: 1.0471975511965976
arms: {kp_pitch_rad_per_m: 25.0, kp_roll_rad_per_m: 25.0, max_offset_rad: 0.6}
bezier: {swing_back_radius_m: 0.07, support_margin_m: 0.01, strike_height_m: 0.05, follow_through_m: 0.03, four_point_ratio: 0.35}
joint_follow: {enabled: true, leg_error_limit_rad: 0.1, error_limit_rad: 0.3, report_after_s: 0.05, history_s: 0.05, min_speed_rad_s: 0.5}
max_kick_ticks: 100
body: {max_torso_yaw_rad: 0.6, max_torso_step_m: 0.05}
faces: {outer_penalty_rad: 0.05, inner_penalty_rad: 0.1, heel_penalty_rad: 0.05, over_yaw_weight: 10.0}
aim: {fixed: false, fixed_offset_rad: 0.0}
falling: {arm_pitch_rad: 0.3, arm_roll_rad: 0.1, stiffness: 0.2}
request: {max_abs_m: 20.0, min_target_distance_m: 0.05}
stiffness_rise_per_s: 2.0
distance: {foot_speed_mps: 0.0, foot_lag_s: 0.035, cruise_before_contact_m: 0.01, lift_slope: 1.2}
gate: {enabled: true, calm_gyro_rad_s: 0.15, calm_s: 0.1, ball_window_s: 0.3, ball_still_m_s: 0.05, max_wait_s: 2.5}
stable: {settle_s: 0.3, com_speed_m_s: 0.02, gyro_rad_s: 0.1}
ball_filter: {enabled: true, window_s: 0.2, replan_sigmas: 3.0, move_sigmas: 5.0, freeze_swing_back: 0.5}

# naokick engine configuration: every key and its default (KickEngineConfig,
# include/naokick/kick_engine_config.h). A file passed to kick_sim --config or
# LoadKickEngineConfig() only needs the keys it changes; unknown keys are refused.
dt_s: 0.01
max_foot_yaw_rad: 0.8
kick_speed_fraction: 0.9
strong_toe_follow_through_m: 0.07
max_kick_ticks: 100          # the kick phase lasts at most this many ticks
stiffness_rise_per_s: 2.0    # a joint's stiffness rises at most this fast [1/s] (after a fall: 0.2 -> 1 in 0.4 s)
coordinated_leg_limit: true  # the lifted leg's step is scaled as a whole where a joint would pass its velocity limit (false: each joint clamped alone)
stance: {torso_height_m: 0.305, foot_y_m: 0.05, torso_pitch_rad: 0.0, lift_height_m: 0.035}
balance:
  preview_enabled: true
  arms_enabled: true
  feedback_enabled: true
  com_feedback_gain: 0.0
  com_velocity_feedback_gain: 0.0
  com_error_gain: 0.0
  com_rate_gain_s: 0.0
  stabiliser_max_m: 0.03     # largest CoM correction of the stabiliser per axis [m]
  # capture-point (DCM) feedback on both feet: the commanded CoM moves by -gain (xi_measured - xi_plan),
  # xi = c + c'/omega, within +-max_m per axis; on one foot the offset decays with fade_s [s]
  capture_point_gain: 0.3
  capture_point_max_m: 0.03
  capture_point_fade_s: 0.1
  capture_point_deadband_m: 0.005  # no feedback on errors within it (no rocking with a servo delay)
  # the lifted leg as a counterweight in the lift hold (LegCounterweight): its HipRoll moves the
  # whole-body CoM against zmp_gain of the ZMP error (FSR CoP - cart-table ZMP) and com_gain of the
  # CoM error (estimate - plan), low-passed with filter_s [s], within max_offset_rad [rad] and max_speed_rad_s
  counterweight: {zmp_gain: 0.08, com_gain: 0.2, filter_s: 0.015, max_offset_rad: 0.3, max_speed_rad_s: 5.0}
  fall_tilt_rad: 0.7
  fall_capture_margin_m: 0.05
  fall_capture_s: 0.04
  com_height_from_model: true
estimator:
  tilt_filter_s: 0.1          # complementary filter of the IMU's roll/pitch with the gyro [s]
  com_noise_m: 0.002          # sigma of the FK CoM [m] ...
  com_accel_noise_m_s2: 2.0   # ... and of the LIPM acceleration error: the CoM Kalman gains
  fall_release_s: 0.5         # a fall is released after this long upright [s] ...
  fall_release_tilt_rad: 0.2  # ... with the tilt below this [rad]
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
  # 1.58 s precise / 1.60 s strong in all (docs/method.md, "Phase timing"); config/slow_kick.yaml: 2.24 s
  durations: {lean_s: 0.3, lift_s: 0.2, swing_back_s: 0.25, return_s: 0.25, put_down_s: 0.25, center_s: 0.09,
              kick_precise_s: 0.2, kick_strong_s: 0.14}
  precise_control_points: 4
  strong_control_points: 3
  strong_distance_m: 2.5
  central_band_m: 0.03
  cross_kick_bearing_rad: 1.0471975511965976
  cross_kick_max_abs_y_m: 0.1
arms:
  # the thesis' P law, here on the capture-point error (xi = c + c'/omega, measured - planned) and
  # added after the whole-body IK (which would cancel the arms' static shift); roll only: pitch off
  kp_pitch_rad_per_m: 0.0
  kp_roll_rad_per_m: 10.0
  max_offset_rad: 0.6
  # the arms as a reaction mass on one foot (ArmReaction): they cancel zmp_gain of the ZMP error
  # (FSR CoP - cart-table ZMP) and return to neutral (return_hz, damping_ratio); the IK compensates
  # their offset low-passed with ik_lag_s [s] on the axes with ik_compensation_pitch/_roll true (the
  # roll offset goes on after the IK whole, so its lateral CoM shift stays); pitch_return_hz > 0:
  # the ShoulderPitch return's own frequency (0: return_hz)
  reaction: {zmp_gain: 0.6, return_hz: 1.0, pitch_return_hz: 1.5, damping_ratio: 1.0, max_speed_rad_s: 5.0, max_offset_rad: 0.6, ik_compensation_pitch: true, ik_compensation_roll: false, ik_lag_s: 0.2}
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
body: {max_torso_yaw_rad: 0.6, max_torso_step_m: 0.05}  # whole-body IK: torso yaw [rad], torso shift per iteration [m]
# the kicking foot's faces: cost = |foot yaw| + penalty + over_yaw_weight * (|yaw| - max_foot_yaw_rad)+ [rad]
faces: {outer_penalty_rad: 0.05, inner_penalty_rad: 0.1, heel_penalty_rad: 0.05, over_yaw_weight: 10.0}
# the face's turn from the target direction: the region table's per bearing (aim_offset_deg), or
# with fixed: true fixed_offset_rad [rad, counter-clockwise] for every kick (a calibration probe);
# correct_bias: on top of either, turned against the distance model's measured direction bias
aim: {fixed: false, fixed_offset_rad: 0.0, correct_bias: true}
falling: {arm_pitch_rad: 0.3, arm_roll_rad: 0.1, stiffness: 0.2}  # the protective pose once falling
request: {max_abs_m: 20.0, min_target_distance_m: 0.05}  # accepted ball/target coordinates [m]
# the start gate of a kick (StartGate): it starts once |gyro| stayed below calm_gyro_rad_s for
# calm_s [s] and the ball's speed (least-squares slope over ball_window_s [s]) is below
# ball_still_m_s; after max_wait_s [s] of waiting the request is given up (status gave_up)
gate: {enabled: true, calm_gyro_rad_s: 0.15, calm_s: 0.1, ball_window_s: 0.3, ball_still_m_s: 0.05, max_wait_s: 2.5}
# motion_stable: standing, with the estimated CoM speed below com_speed_m_s [m/s] and |gyro| below
# gyro_rad_s [rad/s] for settle_s [s]
stable: {settle_s: 0.3, com_speed_m_s: 0.02, gyro_rad_s: 0.1}
# the ball the kick is planned for (BallFilter): from a line fitted to the last window_s [s] of
# positions (its mean for a still ball); it moves when that moved more than replan_sigmas standard
# errors (or 0.1 mm); a position move_sigmas sigma away (confirmed by the next one when noisy) is
# a moved ball; frozen from freeze_swing_back (a fraction of the swing back) until the kick ended
ball_filter: {enabled: true, window_s: 0.2, replan_sigmas: 3.0, move_sigmas: 5.0, freeze_swing_back: 0.5}
# distance control (models/kick_distance.yaml holds the calibration): foot_speed_mps 0 = the
# speed the model gives for the requested distance; > 0 fixes it (calibration sweeps)
distance: {foot_speed_mps: 0.0, foot_lag_s: 0.035, cruise_before_contact_m: 0.01, lift_slope: 1.2,
           strong_lift_slope: 0.0}
# how the kicking leg's servos move it (M q'' = sat(k (q_c(t - delay) - q), +-tau_max) - b q' + gravity,
# M the leg's joint-space inertia plus the armature; kick_sim's plant and the V6 stall torques): the
# planner refuses a kick whose predicted foot comes within min_gap_m [m] of the support foot
# (check), following it from the swing back to settle_s [s] after the return. 2 mm: of the 773
# accepted kicks of the two kick maps none kept at 2 mm came within 1.7 mm of the support foot (at
# 0 mm two +-30 deg toe kicks from between the feet, predicted 0.2 mm, overlapped by 2.2 mm), and
# the heel kicks whose feet touch are predicted -5 mm (README, "Results"). The engine predicts a
# new kick slice_ticks predicted ticks per tick while the kick waits to start (status waiting,
# reason planning: 5-6 ticks; 0: all in the accepting tick, ~2 ms)
tracking: {check: true, stiffness_nm_per_rad: 150.0, damping_nm_s_per_rad: 1.084, armature_kg_m2: 0.045,
           pitch_torque_nm: 8.505, roll_torque_nm: 13.085, delay_s: 0.01, settle_s: 0.1, min_gap_m: 0.002,
           slice_ticks: 25}

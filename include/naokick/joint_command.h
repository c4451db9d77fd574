#pragma once
/// @file joint_command.h
/// What the engine outputs each tick: joint targets plus what it planned (for logs and plots).

#include <cstdint>
#include <limits>

#include <Eigen/Core>

#include "naokick/joints.h"
#include "naokick/kick_distance.h"
#include "naokick/kick_phase.h"

namespace naokick {

/// Internal quantities of one tick, in the kick's ground frame [m], for logging and tests.
struct KickDiagnostics {
  Eigen::Vector2d zmp_ref_m = Eigen::Vector2d::Zero();       ///< ZMP reference p_ref(k)
  Eigen::Vector2d zmp_model_m = Eigen::Vector2d::Zero();     ///< ZMP of the cart-table model
  Eigen::Vector2d zmp_measured_m = Eigen::Vector2d::Zero();  ///< ZMP from the FSRs
  Eigen::Vector2d com_ref_m = Eigen::Vector2d::Zero();       ///< CoM target of this tick
  Eigen::Vector3d com_measured_m = Eigen::Vector3d::Zero();  ///< CoM from FK of measured joints + IMU
  Eigen::Vector3d kick_foot_m = Eigen::Vector3d::Zero();     ///< kicking sole target
  Eigen::Vector3d support_foot_m = Eigen::Vector3d::Zero();  ///< support sole (ground frame)
  Eigen::Vector3d swing_back_m = Eigen::Vector3d::Zero();    ///< swing-back point (P0)
  Eigen::Vector3d contact_m = Eigen::Vector3d::Zero();       ///< contact point on the ball
  int num_control_points = 0;                                ///< Bézier control points in use
  Eigen::Vector3d control_points_m[4] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                         Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  bool ik_clamped = false;  ///< a leg target was unreachable this tick and was clamped
  /// re-plans of this kick: the plans made again because the ball or target moved (more than
  /// 0.1 mm) since the plan before (KickPlan::replans); the first plan is not one, 0 for a still
  /// ball and after the plan is frozen (ball_filter.freeze_swing_back)
  int replans = 0;
  double contact_speed_mps = 0.0;  ///< planned strike-point speed along the kick direction at the ball [m/s]
  int kick_ticks = 0;              ///< planned length of the kick phase [ticks]
  double face_normal_rad = 0.0;    ///< striking face's outward normal in the sole frame (0 toe, π heel)
  double ball_along_kick_m = 0.0;  ///< the ball's offset along the kick from the geometric placement (KickPlan) [m]
  double aim_offset_rad = 0.0;     ///< the face's turn from the target direction (KickPlan::aim_offset_rad) [rad]
  /// the plan's predicted smallest gap of the real kicking foot to the support foot
  /// (KickPlan::predicted_gap_m) [m]; +∞ when not predicted
  double predicted_feet_gap_m = std::numeric_limits<double>::infinity();
  double joint_error_rad = 0.0;  ///< largest joint tracking error this tick (JointFollowMonitor)
};

/// The command of one tick: all 26 joint targets (within position limits; changed per tick no
/// more than velocity limit × Δt), stiffness per joint (0..1), and what the engine is doing.
struct JointCommand {
  std::uint64_t tick = 0;  ///< echo of RobotState::tick
  JointArray angles_rad{};
  JointArray stiffness{};
  Phase phase = Phase::kStand;
  KickStatus status = KickStatus::kIdle;
  bool kick_left = false;   ///< kicking leg of the current/last kick (true: left)
  bool strong = false;      ///< strength of the current/last kick (true: strong)
  double phase_progress = 0.0;  ///< 0..1 within the current phase
  AbortReason abort_reason = AbortReason::kNone;  ///< why the current/last kick was aborted
  KickRefusal refusal = KickRefusal::kNone;       ///< why the last kick request was refused (status kUnreachable), or why a kick
                                                  ///< aborted for abort_reason kBallMoved can no longer be done
  /// Distance control of the current/last kick: the rest distance the model expects for the
  /// planned foot speed [m] (0 without a model) and whether the requested distance was out of
  /// the kick's range (then the longest or shortest kick is made).
  double expected_distance_m = 0.0;
  DistanceLimit distance_limit = DistanceLimit::kUncontrolled;
  int fault_joint = -1;  ///< JointId of a joint that stopped following (latched until Reset), or −1
  /// What holds a kick request at the start gate (status kWaiting), or what still held it when
  /// it was given up (outcome kGaveUp); kNone otherwise.
  WaitReason wait_reason = WaitReason::kNone;
  // ---- the done signal (KickOutcomeRecord) ----
  std::uint32_t kick_id = 0;  ///< request id of the current/last action (kick, lean, lift); 0 before the first
  KickOutcome outcome = KickOutcome::kNone;  ///< how that action stands or ended
  /// RobotState::tick at which it ended (back in the stand phase; for kRefused and kGaveUp the
  /// tick of that verdict), −1 while it waits, runs or returns to the stand [1]
  std::int64_t end_tick = -1;
  double end_time_s = 0.0;  ///< RobotState::time_s of end_tick [s] (0 while end_tick is −1)
  /// The body is still (MotionStability): stand phase, and the estimated CoM speed and the gyro
  /// small for stable.settle_s. False while a kick or balance action swings the body and while
  /// it settles after one, so perception knows when to trust the camera.
  bool motion_stable = false;
  KickDiagnostics diag;
};

}  // namespace naokick

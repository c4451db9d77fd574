#pragma once
/// @file kick_phase.h
/// The phases of a kick (docs/method.md) and the engine's per-tick status.

#include <string_view>

namespace naokick {

/// Kick phases, executed in series. kStand before a kick and after it (and while balancing).
enum class Phase : int {
  kStand = 0,   ///< both feet down, CoM centred (idle)
  kLean,        ///< shift the CoM onto the support foot
  kLift,        ///< raise the kicking foot
  kSwingBack,   ///< move the kicking foot away from the ball (to the swing-back point)
  kKick,        ///< drive the foot through the ball along the Bézier curve
  kReturn,      ///< back to the lifted neutral position
  kPutDown,     ///< foot back on the ground
  kCenter,      ///< CoM back to the middle
  kHold,        ///< holding a balance pose (lean/lift scenarios) or a safe stance after an abort
};

inline constexpr int kNumPhases = 9;

constexpr std::string_view PhaseName(Phase p) noexcept {
  switch (p) {
    case Phase::kStand: return "stand";
    case Phase::kLean: return "lean";
    case Phase::kLift: return "lift";
    case Phase::kSwingBack: return "swing_back";
    case Phase::kKick: return "kick";
    case Phase::kReturn: return "return";
    case Phase::kPutDown: return "put_down";
    case Phase::kCenter: return "center";
    case Phase::kHold: return "hold";
  }
  return "unknown";
}

/// Result of one Tick(). Every status comes with a safe, finite, in-limit command.
enum class KickStatus : int {
  kIdle = 0,       ///< standing, nothing requested
  kRunning,        ///< a kick or balance action is in progress
  kDone,           ///< the requested kick finished (standing again)
  kUnreachable,    ///< the ball is out of the kicking leg's reach; request refused, standing
  kInvalidInput,   ///< the state or the request holds NaN/Inf or out-of-range values; holding
  kAborted,        ///< the kick was aborted into a safe stance
  kFalling,        ///< a fall was detected; protective pose, low stiffness
  /// a kick request waits at the start gate (StartGate): the robot sways or the ball rolls
  /// (JointCommand::wait_reason); standing
  kWaiting,
  kGaveUp,         ///< the kick request waited gate.max_wait_s and was given up; standing
};

/// What holds a kick request at the start gate (JointCommand::wait_reason), kNone otherwise. The
/// values are bits: kRobotSwaying | kBallRolling = kSwayingAndRolling.
enum class WaitReason : int {
  kNone = 0,
  kRobotSwaying = 1,        ///< the gyro magnitude was above gate.calm_gyro_rad_s within gate.calm_s
  kBallRolling = 2,         ///< the ball's speed over gate.ball_window_s is above gate.ball_still_m_s
  kSwayingAndRolling = 3,   ///< both
  /// the gate passed; the engine is predicting the kick's foot, a slice per tick
  /// (tracking.slice_ticks), before it starts or refuses the kick
  kPlanning = 4,
};

constexpr std::string_view WaitReasonName(WaitReason r) noexcept {
  switch (r) {
    case WaitReason::kNone: return "none";
    case WaitReason::kRobotSwaying: return "robot_swaying";
    case WaitReason::kBallRolling: return "ball_rolling";
    case WaitReason::kSwayingAndRolling: return "robot_swaying_and_ball_rolling";
    case WaitReason::kPlanning: return "planning";
  }
  return "unknown";
}

/// How the current/last action (kick, lean or lift request) stands (JointCommand::outcome): the
/// done signal a behaviour waits for.
enum class KickOutcome : int {
  kNone = 0,   ///< no action requested since construction or Reset()
  kWaiting,    ///< the kick request waits at the start gate
  kRunning,    ///< its phases run (a lean or lift also while it holds its pose)
  kFinished,   ///< it ran to its end: standing again
  kAborted,    ///< it was aborted (JointCommand::abort_reason), or a fall ended it
  kRefused,    ///< the planner refused the kick (JointCommand::refusal)
  kGaveUp,     ///< it waited gate.max_wait_s at the start gate and was given up
};

constexpr std::string_view KickOutcomeName(KickOutcome o) noexcept {
  switch (o) {
    case KickOutcome::kNone: return "none";
    case KickOutcome::kWaiting: return "waiting";
    case KickOutcome::kRunning: return "running";
    case KickOutcome::kFinished: return "finished";
    case KickOutcome::kAborted: return "aborted";
    case KickOutcome::kRefused: return "refused";
    case KickOutcome::kGaveUp: return "gave_up";
  }
  return "unknown";
}

/// Why a kick was aborted (JointCommand::abort_reason), kNone otherwise.
enum class AbortReason : int {
  kNone = 0,
  kRequestInvalid,     ///< the ball or target became non-finite or out of range before the kick
  kJointNotFollowing,  ///< a joint stopped following its commands (JointCommand::fault_joint)
  kBallMoved,          ///< before the kick the ball (or target) moved where the kick cannot be done
                       ///< (JointCommand::refusal says why)
};

/// Why a kick request was refused (KickPlan::refusal, JointCommand::refusal), kNone otherwise.
enum class KickRefusal : int {
  kNone = 0,
  kInvalidRequest,  ///< ball or target not finite, or too close together
  kBallOnFoot,      ///< the ball touches a standing foot
  kOutOfReach,      ///< the kicking leg cannot reach the curve's points (IK and FK within 5 mm)
  kFeetTooClose,    ///< every kick curve would pass the kicking foot closer to the support foot
                    ///< than bezier.support_margin_m
  kBallInSwingPath, ///< the swing back (the planned point, or the re-planned one where that one
                    ///< is blocked) would push the ball with the kicking foot before the kick
};

/// A phrase for messages: "the ball touches a foot", ...
constexpr std::string_view KickRefusalText(KickRefusal r) noexcept {
  switch (r) {
    case KickRefusal::kNone: return "accepted";
    case KickRefusal::kInvalidRequest: return "the ball or target is invalid";
    case KickRefusal::kBallOnFoot: return "the ball touches a foot";
    case KickRefusal::kOutOfReach: return "it is out of the kicking leg's reach";
    case KickRefusal::kFeetTooClose: return "the kicking foot would pass too close to the support foot";
    case KickRefusal::kBallInSwingPath: return "the kicking foot would push the ball while swinging back";
  }
  return "refused";
}

constexpr std::string_view AbortReasonName(AbortReason r) noexcept {
  switch (r) {
    case AbortReason::kNone: return "none";
    case AbortReason::kRequestInvalid: return "request_invalid";
    case AbortReason::kJointNotFollowing: return "joint_not_following";
    case AbortReason::kBallMoved: return "ball_moved";
  }
  return "unknown";
}

constexpr std::string_view StatusName(KickStatus s) noexcept {
  switch (s) {
    case KickStatus::kIdle: return "idle";
    case KickStatus::kRunning: return "running";
    case KickStatus::kDone: return "done";
    case KickStatus::kUnreachable: return "unreachable";
    case KickStatus::kInvalidInput: return "invalid_input";
    case KickStatus::kAborted: return "aborted";
    case KickStatus::kFalling: return "falling";
    case KickStatus::kWaiting: return "waiting";
    case KickStatus::kGaveUp: return "gave_up";
  }
  return "unknown";
}

}  // namespace naokick

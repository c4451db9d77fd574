#pragma once
/// @file kick_request.h
/// What the framework asks the engine to do (kick a ball to a target, or hold a balance pose).

#include <cstdint>

#include <Eigen/Core>

namespace naokick {

/// Kick strength. kAuto picks by target distance (far → strong, near → precise), and kicks precise
/// where the strong kick it picked is refused from the ball (docs/method.md, "Which leg, how strong").
enum class KickMode : int { kAuto = 0, kPrecise, kStrong };

/// Kicking leg. kAuto picks by ball side, and for a central ball by target side (cross kick).
enum class KickLeg : int { kAuto = 0, kLeft, kRight };

/// What the engine should do.
enum class KickAction : int {
  kStand = 0,  ///< balance on both feet, CoM between the feet
  kKick,       ///< the full 7-phase kick
  kLean,       ///< CoM over the support foot, both feet down, hold
  kLift,       ///< on the support foot, the other foot lifted, hold
};

/// A request. Positions are on the ground in the robot frame at the start of the kick
/// (origin between the feet, x forward, y left) [m].
struct KickRequest {
  KickAction action = KickAction::kStand;
  Eigen::Vector2d ball_m = Eigen::Vector2d(0.17, -0.05);  ///< ball centre on the ground [m]
  Eigen::Vector2d target_m = Eigen::Vector2d(2.0, 0.0);   ///< where the ball should go [m]
  KickMode mode = KickMode::kAuto;
  KickLeg leg = KickLeg::kAuto;
  /// For kLean/kLift: the support foot (true: left). Ignored for kKick (the kicking leg decides).
  bool support_left = true;
  std::uint32_t id = 0;  ///< request id; a new id restarts a finished action
};

}  // namespace naokick

#pragma once
/// @file arm_p_controller.h
/// The proportional arm controller (docs/method.md, "Balance: arm P controller"):
/// with a leg in the air, the arms move the CoM back toward its reference.

#include <array>

#include <Eigen/Core>

#include "naokick/arm_reaction.h"
#include "naokick/joints.h"
#include "naokick/robot_model.h"

namespace naokick {

/// Gains and pose of the arm controller.
///
/// Default gains, by a lever-arm estimate from models/nao_facts.yaml (links.list): one arm
/// (LShoulder … l_wrist) is 0.579 kg with its CoM ≈ 0.09 m from the shoulder joint with the
/// elbow slightly bent, so near the hanging pose (ShoulderPitch ≈ π/2) turning both arms by
/// Δq moves the whole-body CoM (5.31 kg) by ≈ 2·0.579·0.09/5.31·Δq ≈ 0.02 m/rad·Δq, in x for
/// pitch and in y for roll. Cancelling an error e completely would take ≈ 50 rad/m; 25 rad/m
/// (a 1 cm error → 0.25 rad, half the error corrected statically) keeps the loop gain at ½, so
/// the delayed CoM measurement does not make the arms oscillate. Tuned in kick_sim since (on the
/// capture-point error, see kp_roll_rad_per_m): pitch 0, roll 10 rad/m.
struct ArmPControllerConfig {
  /// K_p of CoM error x → ShoulderPitch (both arms) [rad/m], [0, 200].
  double kp_pitch_rad_per_m = 0.0;
  /// K_p of CoM error y → ShoulderRoll (both arms) [rad/m], [0, 200]. In the kick engine the error
  /// is the capture point's, ξ̂ − ξ* (BalanceController::Arms), and the offset goes on after the
  /// whole-body IK. 10 (kick_sim): the CoM's largest deviation from the kick's start below
  /// --no-arms in 80 of 80 perturbed kicks and holds; 20 raised the strong kick's CoM tracking
  /// error above --no-arms, at 40 the precise kick's deviation was back at 58.7 mm (--no-arms 58.9).
  double kp_roll_rad_per_m = 10.0;
  /// Largest correction per joint [rad], [0, 1.5].
  double max_offset_rad = 0.6;
  /// Neutral left-arm angles [rad] (Hand: open fraction, [0, 1]): ShoulderPitch, ShoulderRoll,
  /// ElbowYaw, ElbowRoll, WristYaw, Hand. The right arm mirrors it (ShoulderRoll, ElbowYaw,
  /// ElbowRoll and WristYaw negated; NAO joint conventions, models/nao_facts.yaml joints.list). Each
  /// angle finite and |angle| <= π.
  std::array<double, kNumArmJoints> neutral_left{1.45, 0.15, -1.2, -0.5, 0.0, 0.0};
  /// The arms as a reaction mass on one foot (ArmReaction; keys arms.reaction.*).
  ArmReactionConfig reaction;

  /// Throws std::invalid_argument naming the first bad field, its value and the accepted range.
  void Validate() const;
};

/// Two decoupled P controllers on the CoM error e = measured CoM − reference CoM (ground frame,
/// x forward, y left) [m] (the kick engine's BalanceController passes the capture point's error):
///   ShoulderPitch_{L,R} = neutral + clamp(K_pitch·e_x, ±max_offset)   (+x error → arms back)
///   ShoulderRoll_{L,R}  = neutral − clamp(K_roll·e_y, ±max_offset)     (+y error → arms right)
/// then clamped to the joint limits. NAO conventions: ShoulderPitch 0 = arm forward, π/2 =
/// down, > π/2 = backwards; LShoulderRoll > 0 moves the left arm out (left), RShoulderRoll < 0
/// moves the right arm out (right), so a decreasing roll moves either arm to the right.
class ArmPController {
 public:
  /// Validates `config` and checks that both neutral arm poses lie within `limits` (indexed by
  /// JointId); throws std::invalid_argument otherwise.
  ArmPController(const ArmPControllerConfig& config,
                 const std::array<JointLimits, kNumJoints>& limits);

  /// Writes the 12 arm entries of `q` (both arms), leaving the other joints alone.
  /// Returns false (and writes the neutral pose) if `com_error_m` is not finite; false without
  /// writing if q is null. Real-time safe.
  bool Update(const Eigen::Vector2d& com_error_m, JointArray* q) const noexcept;

  /// Writes the neutral pose into the 12 arm entries of `q` (no-op if q is null).
  void Neutral(JointArray* q) const noexcept;

  /// Neutral angle of arm joint k (0..5, clamped) of side s [rad].
  double neutral(Side s, int k) const noexcept;

  const ArmPControllerConfig& config() const noexcept { return config_; }

 private:
  ArmPControllerConfig config_;
  JointArray neutral_{};                  // neutral arm angles at their JointId index
  std::array<JointLimits, kNumJoints> limits_{};
};

}  // namespace naokick

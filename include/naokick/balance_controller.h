#pragma once
/// @file balance_controller.h
/// The one place that decides what balances the robot in each phase: the ZMP preview
/// controller (Kajita's cart-table model) driven by the phase's ZMP reference, the measured
/// state fed back into it, the CoM stabiliser while a pose is held on both feet, and the arm
/// P controller. Allocation-free after construction.

#include <cstdint>

#include <Eigen/Core>

#include "naokick/arm_p_controller.h"
#include "naokick/arm_reaction.h"
#include "naokick/estimator.h"
#include "naokick/joints.h"
#include "naokick/leg_counterweight.h"
#include "naokick/preview_controller.h"
#include "naokick/zmp_schedule.h"

namespace naokick {

struct BalanceConfig;

/// What the phase asks of the balance (KickStateMachine's phase records decide it).
struct BalancePolicy {
  bool stabilise = false;  ///< CoM stabiliser on top of the preview plan
  bool arms = false;       ///< arm P controller on the CoM error (else arms neutral)
  bool one_foot = false;   ///< the robot stands on one foot (the arms' reaction acts only then)
  /// the lifted leg holds its pose (the lift hold), free to act as the counterweight
  bool leg_free = false;
  Side lifted = Side::kRight;   ///< the lifted (or kicking) leg
  double torso_yaw_rad = 0.0;   ///< the planned torso yaw (the counterweight acts along the torso's lateral axis)
  /// the capture-point feedback may act: both feet down and every joint following (it acts through
  /// the legs' servos and reads their encoders; a leg that does not follow only makes it push)
  bool capture = false;
};

/// The balance's result for one tick, in the ground frame [m].
struct BalanceOutput {
  Eigen::Vector2d com_target = Eigen::Vector2d::Zero();  ///< the CoM the whole-body IK places
  Eigen::Vector2d com_plan = Eigen::Vector2d::Zero();    ///< the preview plan's CoM (before the stabiliser)
  /// the plan's capture point ξ* = c* + ċ*/ω, ω = √(g/z_c), with c* = com_plan (what the
  /// capture-point feedback and the arms' P law measure the estimate ξ̂ against)
  Eigen::Vector2d capture_plan = Eigen::Vector2d::Zero();
  Eigen::Vector2d zmp_ref = Eigen::Vector2d::Zero();     ///< p_ref(k)
  Eigen::Vector2d zmp_model = Eigen::Vector2d::Zero();   ///< ZMP of the cart-table model
};

class BalanceController {
 public:
  /// `reaction`: the arms' reaction controller, `counterweight` the lifted leg's, both built
  /// for the stand pose (ArmReaction, LegCounterweight).
  BalanceController(const BalanceConfig& config, const PreviewControllerConfig& preview,
                    const ArmPController& arms, const ArmReaction& reaction, const LegCounterweight& counterweight);

  /// Starts over at rest with p_ref ≡ c = `center`.
  void Reset(const Eigen::Vector2d& center) noexcept;
  /// The ZMP reference plan; after changing it call Refill().
  ZmpSchedule& zmp() noexcept { return zmp_; }
  const ZmpSchedule& zmp() const noexcept { return zmp_; }
  /// Loads p_ref(tick .. tick + N) into the preview window.
  void Refill(std::int64_t tick) noexcept;

  /// One tick at `tick` with the estimate `est` under `policy`:
  /// - preview (balance.preview_enabled): x ← x + diag(k_c, k_v, 0)(x̂ − x) for the measured CoM
  ///   and velocity (com_feedback_gain, com_velocity_feedback_gain), then x_{k+1} = A x_k + B u_k
  ///   with u_k = −K x_k + Σ f_i p_ref(k+i) (docs/method.md); the CoM target is c_{k+1};
  ///   without preview the CoM target is p_ref(k) (the ablation);
  /// - stabiliser (policy.stabilise): c* ← c* − clamp(k_p (c − c*) + k_d (ċ − ċ*), ±3 cm).
  BalanceOutput Step(std::int64_t tick, const EstimatedState& est, const BalancePolicy& policy) noexcept;

  /// Before the whole-body IK: the arm joints of `q` at neutral plus the slow part of one tick of
  /// the arms' reaction (ArmReaction) on the ZMP error e_p = CoP − cart-table ZMP [m] — driven with
  /// the arms on, on one foot and the FSRs loaded, else it only returns to neutral — which the IK
  /// compensates. With the arms on under `policy` it also runs ArmPController on the capture-point
  /// error e = ξ̂ − ξ* [m] (ξ = c + ċ/ω, measured against the preview plan's, as the capture-point
  /// feedback), whose offset ReactArms adds after the IK.
  void Arms(const BalancePolicy& policy, const EstimatedState& est, const BalanceOutput& out,
            JointArray* q) noexcept;
  /// After the whole-body IK: adds the ArmPController offset and the reaction's fast part
  /// (offset − slow part) to the shoulders, within the joint limits, so the IK does not cancel
  /// them by moving the torso.
  void ReactArms(JointArray* q) const noexcept;
  /// After the whole-body IK: one tick of the lifted leg's counterweight (LegCounterweight) on
  /// e_p and the CoM error ĉ − c_plan — driven with feedback on, on one foot with the leg free
  /// (policy.leg_free) and the FSRs loaded, else it returns to zero — and its HipRoll offset added
  /// to the lifted leg, so the IK does not cancel its CoM shift.
  void ReactLeg(const BalancePolicy& policy, const EstimatedState& est, const BalanceOutput& out,
                JointArray* q) noexcept;
  const LegCounterweight& counterweight() const noexcept { return counterweight_; }
  const ArmReaction& reaction() const noexcept { return reaction_; }

  const PreviewController& preview() const noexcept { return preview_; }
  /// The capture-point feedback's current CoM offset (subtracted from the CoM target) [m].
  const Eigen::Vector2d& capture_offset() const noexcept { return capture_offset_; }

 private:
  void CaptureFeedback(const EstimatedState& est, const BalancePolicy& policy, BalanceOutput* out) noexcept;

  const BalanceConfig& config_;
  PreviewController preview_;
  const ArmPController& arms_;
  ArmReaction reaction_;
  LegCounterweight counterweight_;
  ZmpSchedule zmp_;
  Eigen::Vector2d capture_offset_ = Eigen::Vector2d::Zero();
  JointArray arm_p_delta_{};  // ArmPController's offset from neutral [rad], added after the IK
  double omega_ = 0.0;        // √(g / z_c) of the preview model [1/s]
  double capture_fade_ = 1.0; // the offset's decay per tick where the feedback may not act
};

}  // namespace naokick

#include "naokick/balance_controller.h"

#include <algorithm>
#include <cmath>

#include "naokick/kick_engine_config.h"

namespace naokick {

BalanceController::BalanceController(const BalanceConfig& config, const PreviewControllerConfig& preview,
                                     const ArmPController& arms, const ArmReaction& reaction,
                                     const LegCounterweight& counterweight)
    : config_(config), preview_(preview), arms_(arms), reaction_(reaction), counterweight_(counterweight) {
  const PreviewControllerConfig& pc = preview_.config();
  omega_ = std::sqrt(pc.gravity_m_s2 / pc.com_height_m);
  capture_fade_ = std::exp(-pc.dt_s / std::max(config_.capture_point_fade_s, pc.dt_s));
}

void BalanceController::Reset(const Eigen::Vector2d& center) noexcept {
  zmp_.Constant(center);
  (void)preview_.Reset(center, center);
  reaction_.Reset();
  counterweight_.Reset();
  capture_offset_.setZero();
  arm_p_delta_.fill(0.0);
}

void BalanceController::Refill(std::int64_t tick) noexcept {
  for (int i = 0; i <= preview_.preview_steps(); ++i) (void)preview_.PushReference(zmp_.At(tick + i));
}

BalanceOutput BalanceController::Step(std::int64_t tick, const EstimatedState& est,
                                      const BalancePolicy& policy) noexcept {
  BalanceOutput out;
  if (config_.preview_enabled) {
    const double kc = config_.com_feedback_gain, kv = config_.com_velocity_feedback_gain;
    if (config_.feedback_enabled && (kc > 0.0 || kv > 0.0)) {
      for (Axis a : {Axis::kX, Axis::kY}) {
        const int i = static_cast<int>(a);
        Eigen::Vector3d x = preview_.state(a);
        x(0) += kc * (est.com(i) - x(0));
        x(1) += kv * (est.com_velocity(i) - x(1));
        (void)preview_.SetState(a, x);
      }
    }
    (void)preview_.Step();
    (void)preview_.PushReference(zmp_.At(tick + 1 + preview_.preview_steps()));  // window k+1..k+1+N
    out.com_target = preview_.com();
    out.zmp_model = preview_.zmp();
  } else {
    out.com_target = zmp_.At(tick);
    out.zmp_model = out.com_target;
  }
  out.zmp_ref = zmp_.At(tick);
  out.com_plan = out.com_target;
  out.capture_plan = out.com_plan + preview_.com_velocity() / omega_;
  if (config_.preview_enabled && config_.feedback_enabled && policy.stabilise) {
    const Eigen::Vector2d error = est.com.head<2>() - out.com_target;
    const Eigen::Vector2d rate = est.com_velocity.head<2>() - preview_.com_velocity();
    const Eigen::Vector2d correction = config_.com_error_gain * error + config_.com_rate_gain_s * rate;
    if (correction.allFinite()) out.com_target -= correction.cwiseMax(-config_.stabiliser_max_m).cwiseMin(config_.stabiliser_max_m);
  }
  CaptureFeedback(est, policy, &out);
  return out;
}

void BalanceController::CaptureFeedback(const EstimatedState& est, const BalancePolicy& policy,
                                        BalanceOutput* out) noexcept {
  // On both feet the measured divergent component of motion ξ̂ = c + ċ/ω is compared with the
  // plan's ξ* = c* + ċ*/ω; the commanded CoM moves against the difference, so the position-
  // controlled legs push the ZMP towards the side ξ̂ runs off to (and the body's counter-motion
  // brakes a rotation about a sole edge). Where it may not act (on one foot, a joint not
  // following: policy.capture) the offset fades out, so c* does not step.
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  const bool on = config_.preview_enabled && config_.feedback_enabled && policy.capture &&
                  config_.capture_point_gain > 0.0;
  if (on) {
    // a dead band: errors within it are the feet's own (the ankles' stiffness holds them); the
    // feedback, which acts one servo delay late, adds nothing there but a rocking limit cycle
    const Eigen::Vector2d raw = est.capture_point - out->capture_plan;
    const double db = config_.capture_point_deadband_m;
    const Eigen::Vector2d dead = raw.unaryExpr([db](double x) { return x > db ? x - db : x < -db ? x + db : 0.0; });
    const Eigen::Vector2d e = config_.capture_point_gain * dead;
    if (e.allFinite()) target = e.cwiseMax(-config_.capture_point_max_m).cwiseMin(config_.capture_point_max_m);
    capture_offset_ = target;
  } else {
    capture_offset_ *= capture_fade_;
  }
  out->com_target -= capture_offset_;
}

void BalanceController::Arms(const BalancePolicy& policy, const EstimatedState& est, const BalanceOutput& out,
                             JointArray* q) noexcept {
  const bool on = config_.arms_enabled && config_.feedback_enabled && policy.arms;
  arms_.Neutral(q);
  arm_p_delta_.fill(0.0);
  if (on) {
    // the P law on the capture-point error, not the CoM error: ξ leads c by ċ/ω, so the arms
    // move while the CoM is still running out (kick_sim, K_roll 10 rad/m: on ξ the CoM's largest
    // deviation was below --no-arms in 40 of 40 perturbed runs, on c in 37). Its offset goes on
    // after the IK (ReactArms), so the IK does not cancel its CoM shift.
    JointArray p = *q;
    (void)arms_.Update(est.capture_point - out.capture_plan, &p);
    for (std::size_t j = 0; j < p.size(); ++j) arm_p_delta_[j] = p[j] - (*q)[j];
  }
  (void)reaction_.Step(est.cop - out.zmp_model, on && policy.one_foot && est.cop_valid);
  reaction_.Apply(reaction_.slow_offset(), q);
}

void BalanceController::ReactArms(JointArray* q) const noexcept {
  for (std::size_t j = 0; j < q->size(); ++j) (*q)[j] += arm_p_delta_[j];
  reaction_.Apply(reaction_.offset() - reaction_.slow_offset(), q);  // clamps the shoulders to their limits
}

void BalanceController::ReactLeg(const BalancePolicy& policy, const EstimatedState& est, const BalanceOutput& out,
                                 JointArray* q) noexcept {
  const bool leg = config_.feedback_enabled && policy.one_foot && policy.leg_free && est.cop_valid;
  (void)counterweight_.Step(policy.lifted, est.cop - out.zmp_model, est.com.head<2>() - out.com_plan,
                            policy.torso_yaw_rad, leg);
  counterweight_.Apply(policy.lifted, q);
}

}  // namespace naokick


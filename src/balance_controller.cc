#include "naokick/balance_controller.h"

#include "naokick/kick_engine_config.h"

namespace naokick {

BalanceController::BalanceController(const BalanceConfig& config, const PreviewControllerConfig& preview,
                                     const ArmPController& arms, const ArmReaction& reaction,
                                     const LegCounterweight& counterweight)
    : config_(config), preview_(preview), arms_(arms), reaction_(reaction), counterweight_(counterweight) {}

void BalanceController::Reset(const Eigen::Vector2d& center) noexcept {
  zmp_.Constant(center);
  (void)preview_.Reset(center, center);
  reaction_.Reset();
  counterweight_.Reset();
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
  if (config_.preview_enabled && config_.feedback_enabled && policy.stabilise) {
    const Eigen::Vector2d error = est.com.head<2>() - out.com_target;
    const Eigen::Vector2d rate = est.com_velocity.head<2>() - preview_.com_velocity();
    const Eigen::Vector2d correction = config_.com_error_gain * error + config_.com_rate_gain_s * rate;
    if (correction.allFinite()) out.com_target -= correction.cwiseMax(-config_.stabiliser_max_m).cwiseMin(config_.stabiliser_max_m);
  }
  return out;
}

void BalanceController::Arms(const BalancePolicy& policy, const EstimatedState& est, const BalanceOutput& out,
                             JointArray* q) noexcept {
  const bool on = config_.arms_enabled && config_.feedback_enabled && policy.arms;
  if (on) {
    // the CoM of this tick's sensors: the arms' loop is the one most sensitive to the filter's lag
    (void)arms_.Update(est.com_tilt_filtered.head<2>() - out.com_target, q);
  } else {
    arms_.Neutral(q);
  }
  (void)reaction_.Step(est.cop - out.zmp_model, on && policy.one_foot && est.cop_valid);
  reaction_.Apply(reaction_.slow_offset(), q);
  const bool leg = config_.feedback_enabled && policy.one_foot && policy.leg_free && est.cop_valid;
  (void)counterweight_.Step(policy.lifted, est.cop - out.zmp_model, est.com.head<2>() - out.com_plan,
                            policy.torso_yaw_rad, leg);
}

void BalanceController::ReactArms(JointArray* q) const noexcept {
  reaction_.Apply(reaction_.offset() - reaction_.slow_offset(), q);
}

void BalanceController::ReactLeg(const BalancePolicy& policy, JointArray* q) const noexcept {
  counterweight_.Apply(policy.lifted, q);
}

}  // namespace naokick


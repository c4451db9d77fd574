#include "naokick/leg_counterweight.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "config_check.h"

namespace naokick {
namespace {

constexpr int kHipRoll = 1;  // index of HipRoll in a leg chain

std::size_t HipRoll(Side s) noexcept { return static_cast<std::size_t>(LegJoint(s, kHipRoll)); }

}  // namespace

void LegCounterweightConfig::Validate() const {
  using detail::In;
  using detail::Require;
  Require(In(zmp_gain, 0.0, 1.0), "balance.counterweight.zmp_gain", zmp_gain, "[0, 1]");
  Require(In(com_gain, 0.0, 0.9), "balance.counterweight.com_gain", com_gain, "[0, 0.9]");
  Require(In(filter_s, 0.0, 1.0), "balance.counterweight.filter_s", filter_s, "[0, 1] s");
  Require(In(max_offset_rad, 0.0, 0.5), "balance.counterweight.max_offset_rad", max_offset_rad, "[0, 0.5] rad");
  Require(In(max_speed_rad_s, 1e-3, 10.0), "balance.counterweight.max_speed_rad_s", max_speed_rad_s, "(0, 10] rad/s");
}

LegCounterweight::LegCounterweight(const LegCounterweightConfig& config, const RobotModel& model,
                                   const JointArray& stand_pose, const Eigen::Isometry3d& stand_torso, double dt_s)
    : config_(config), dt_s_(dt_s) {
  config_.Validate();
  constexpr double kStep = 1e-4;  // [rad], central differences
  for (Side s : {Side::kLeft, Side::kRight}) {
    JointArray plus = stand_pose, minus = stand_pose;
    plus[HipRoll(s)] += kStep;
    minus[HipRoll(s)] -= kStep;
    const Eigen::Vector3d d = stand_torso.linear() * (model.CenterOfMass(plus) - model.CenterOfMass(minus));
    lever_[static_cast<std::size_t>(s)] = d.y() / (2.0 * kStep);
    limits_[static_cast<std::size_t>(s)] = model.limits(static_cast<int>(HipRoll(s)));
  }
}

void LegCounterweight::Reset() noexcept {
  target_ = 0.0;
  offset_ = 0.0;
}

double LegCounterweight::Step(Side lifted, const Eigen::Vector2d& zmp_error_m, const Eigen::Vector2d& com_error_m,
                              double torso_yaw_rad, bool drive) noexcept {
  const double s = lever(lifted);
  const double qmax = config_.max_offset_rad;
  double goal = 0.0;
  if (drive && std::abs(s) > 1e-6 && std::isfinite(torso_yaw_rad)) {
    // the torso's lateral axis in the ground frame
    const Eigen::Vector2d lateral(-std::sin(torso_yaw_rad), std::cos(torso_yaw_rad));
    const double e = config_.zmp_gain * lateral.dot(zmp_error_m) + config_.com_gain * lateral.dot(com_error_m);
    if (std::isfinite(e)) goal = std::clamp(-e / s, -qmax, qmax);
  }
  target_ += (goal - target_) * (dt_s_ / (config_.filter_s + dt_s_));
  const double step = config_.max_speed_rad_s * dt_s_;
  offset_ = std::clamp(std::clamp(target_, offset_ - step, offset_ + step), -qmax, qmax);
  return offset_;
}

void LegCounterweight::Apply(Side lifted, JointArray* q) const noexcept {
  if (q == nullptr || offset_ == 0.0) return;
  const std::size_t j = HipRoll(lifted);
  const JointLimits& lim = limits_[static_cast<std::size_t>(lifted)];
  (*q)[j] = std::clamp((*q)[j] + offset_, lim.lower_rad, lim.upper_rad);
}

}  // namespace naokick

#include "naokick/joint_follow_monitor.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace naokick {
namespace {

std::string FormatDouble(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

}  // namespace

void JointFollowConfig::Validate() const {
  if (!(std::isfinite(leg_error_limit_rad) && leg_error_limit_rad >= 0.02 && leg_error_limit_rad <= 1.5)) {
    throw std::invalid_argument("JointFollowConfig.leg_error_limit_rad = " + FormatDouble(leg_error_limit_rad) +
                                " is out of range [0.02, 1.5]");
  }
  if (!(std::isfinite(error_limit_rad) && error_limit_rad >= 0.05 && error_limit_rad <= 1.5)) {
    throw std::invalid_argument("JointFollowConfig.error_limit_rad = " + FormatDouble(error_limit_rad) +
                                " is out of range [0.05, 1.5]");
  }
  if (ticks < 1 || ticks > 100) {
    throw std::invalid_argument("JointFollowConfig.ticks = " + std::to_string(ticks) +
                                " is out of range [1, 100]");
  }
  if (history_ticks < 1 || history_ticks > 16) {
    throw std::invalid_argument("JointFollowConfig.history_ticks = " + std::to_string(history_ticks) +
                                " is out of range [1, 16]");
  }
  if (!(std::isfinite(min_speed_rad_s) && min_speed_rad_s >= 0.0 && min_speed_rad_s <= 10.0)) {
    throw std::invalid_argument("JointFollowConfig.min_speed_rad_s = " + FormatDouble(min_speed_rad_s) +
                                " is out of range [0, 10] rad/s");
  }
  if (!(std::isfinite(dt_s) && dt_s > 0.0 && dt_s <= 0.1)) {
    throw std::invalid_argument("JointFollowConfig.dt_s = " + FormatDouble(dt_s) + " is out of range (0, 0.1] s");
  }
}

JointFollowMonitor::JointFollowMonitor(const JointFollowConfig& config) : config_(config) {
  config_.Validate();
  for (Side s : {Side::kLeft, Side::kRight}) {
    for (int k = 0; k < kNumLegJoints; ++k) is_leg_[static_cast<std::size_t>(LegJoint(s, k))] = true;
  }
}

void JointFollowMonitor::Reset() noexcept {
  stored_ = 0;
  next_ = 0;
  count_.fill(0);
  max_error_ = 0.0;
  max_leg_error_ = 0.0;
  failed_ = -1;
  have_previous_ = false;
}

void JointFollowMonitor::Commanded(const JointArray& command_rad) noexcept {
  history_[static_cast<std::size_t>(next_)] = command_rad;
  next_ = (next_ + 1) % config_.history_ticks;
  stored_ = std::min(stored_ + 1, config_.history_ticks);
}

int JointFollowMonitor::Check(const JointArray& measured_rad) noexcept {
  max_error_ = 0.0;
  max_leg_error_ = 0.0;
  if (!config_.enabled || stored_ == 0) return failed_;
  const JointArray& latest = history_[static_cast<std::size_t>((next_ + config_.history_ticks - 1) % config_.history_ticks)];
  for (int j = 0; j < kNumJoints; ++j) {
    const std::size_t k = static_cast<std::size_t>(j);
    const double q = measured_rad[k];
    if (!std::isfinite(q)) continue;
    double e = HUGE_VAL;
    for (int i = 0; i < stored_; ++i) e = std::min(e, std::abs(q - history_[static_cast<std::size_t>(i)][k]));
    max_error_ = std::max(max_error_, e);
    if (is_leg_[k]) max_leg_error_ = std::max(max_leg_error_, e);
    const double limit = is_leg_[k] ? config_.leg_error_limit_rad : config_.error_limit_rad;
    double speed = 0.0;  // towards the latest command
    if (have_previous_ && std::isfinite(previous_[k])) {
      speed = (q - previous_[k]) / config_.dt_s * (latest[k] >= q ? 1.0 : -1.0);
    }
    int& n = count_[k];
    n = (e > limit && speed < config_.min_speed_rad_s) ? n + 1 : 0;
    if (n >= config_.ticks && failed_ < 0) failed_ = j;
  }
  previous_ = measured_rad;
  have_previous_ = true;
  return failed_;
}

}  // namespace naokick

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
  if (!(std::isfinite(dt_s) && dt_s > 0.0 && dt_s <= 0.1)) {
    throw std::invalid_argument("JointFollowConfig.dt_s = " + FormatDouble(dt_s) + " is out of range (0, 0.1] s");
  }
  if (!(std::isfinite(report_after_s) && report_after_s >= dt_s * (1.0 - 1e-9) && report_after_s <= 100.0 * dt_s * (1.0 + 1e-9))) {
    throw std::invalid_argument("JointFollowConfig.report_after_s = " + FormatDouble(report_after_s) +
                                " is out of range [dt_s, 100 dt_s] = [" + FormatDouble(dt_s) + ", " +
                                FormatDouble(100.0 * dt_s) + "] s");
  }
  if (!(std::isfinite(history_s) && history_s >= dt_s * (1.0 - 1e-9) && history_s <= 16.0 * dt_s * (1.0 + 1e-9))) {
    throw std::invalid_argument("JointFollowConfig.history_s = " + FormatDouble(history_s) +
                                " is out of range [dt_s, 16 dt_s] = [" + FormatDouble(dt_s) + ", " +
                                FormatDouble(16.0 * dt_s) + "] s");
  }
  if (!(std::isfinite(min_speed_rad_s) && min_speed_rad_s >= 0.0 && min_speed_rad_s <= 10.0)) {
    throw std::invalid_argument("JointFollowConfig.min_speed_rad_s = " + FormatDouble(min_speed_rad_s) +
                                " is out of range [0, 10] rad/s");
  }
}

JointFollowMonitor::JointFollowMonitor(const JointFollowConfig& config) : config_(config) {
  config_.Validate();
  report_ticks_ = std::clamp(static_cast<int>(std::lround(config_.report_after_s / config_.dt_s)), 1, 100);
  history_ticks_ = std::clamp(static_cast<int>(std::lround(config_.history_s / config_.dt_s)), 1, kMaxHistory);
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
  next_ = (next_ + 1) % history_ticks_;
  stored_ = std::min(stored_ + 1, history_ticks_);
}

int JointFollowMonitor::Check(const JointArray& measured_rad) noexcept {
  max_error_ = 0.0;
  max_leg_error_ = 0.0;
  if (!config_.enabled || stored_ == 0) return failed_;
  const JointArray& latest = history_[static_cast<std::size_t>((next_ + history_ticks_ - 1) % history_ticks_)];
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
    if (n >= report_ticks_ && failed_ < 0) failed_ = j;
  }
  previous_ = measured_rad;
  have_previous_ = true;
  return failed_;
}

}  // namespace naokick

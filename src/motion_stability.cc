#include "naokick/motion_stability.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "config_check.h"

namespace naokick {

using detail::In;
using detail::Require;

void MotionStabilityConfig::Validate() const {
  Require(In(dt_s, 0.0, 0.1) && dt_s > 0.0, "stable.dt_s", dt_s, "(0, 0.1] s");
  Require(In(settle_s, 0.0, 5.0), "stable.settle_s", settle_s, "[0, 5] s");
  Require(In(com_speed_m_s, 0.0, 1.0) && com_speed_m_s > 0.0, "stable.com_speed_m_s", com_speed_m_s, "(0, 1] m/s");
  Require(In(gyro_rad_s, 0.0, 10.0) && gyro_rad_s > 0.0, "stable.gyro_rad_s", gyro_rad_s, "(0, 10] rad/s");
}

MotionStability::MotionStability(const MotionStabilityConfig& config) : config_(config) {
  config_.Validate();
  needed_ticks_ = std::lround(config_.settle_s / config_.dt_s);
}

bool MotionStability::Update(bool standing, double com_speed_m_s, double gyro_rad_s) noexcept {
  const bool still = standing && com_speed_m_s < config_.com_speed_m_s && gyro_rad_s < config_.gyro_rad_s;
  still_ticks_ = still ? still_ticks_ + 1 : 0;
  return stable();
}

}  // namespace naokick

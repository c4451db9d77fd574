#include "naokick/output_limiter.h"

#include <algorithm>
#include <cmath>

namespace naokick {

void OutputLimiter::Limit(JointArray q, JointArray* out, std::optional<Side> free_leg) noexcept {
  q[Index(JointId::kRHipYawPitch)] = q[Index(JointId::kLHipYawPitch)];
  for (int j = 0; j < kNumJoints; ++j) {
    const std::size_t i = static_cast<std::size_t>(j);
    const JointLimits& lim = limits_[i];
    const double v = std::isfinite(q[i]) ? q[i] : last_[i];
    q[i] = std::clamp(v, lim.lower_rad, lim.upper_rad);
    const double step = lim.velocity_rad_s * dt_s_;
    (*out)[i] = std::clamp(q[i], last_[i] - step, last_[i] + step);
  }
  if (coordinate_legs_ && free_leg) {
    double share = 1.0;
    for (int k = 0; k < 6; ++k) {
      const std::size_t i = static_cast<std::size_t>(LegJoint(*free_leg, k));
      const double want = std::abs(q[i] - last_[i]), step = limits_[i].velocity_rad_s * dt_s_;
      if (want > step) share = std::min(share, step / want);
    }
    // the shared hip yaw-pitch (k = 0) keeps its per-joint clamp where that moves it less: the
    // support leg turns with it
    for (int k = 0; k < 6; ++k) {
      const std::size_t i = static_cast<std::size_t>(LegJoint(*free_leg, k));
      const double scaled = last_[i] + share * (q[i] - last_[i]);
      (*out)[i] = k == 0 && std::abs((*out)[i] - last_[i]) < std::abs(scaled - last_[i]) ? (*out)[i] : scaled;
    }
    (*out)[Index(JointId::kLHipYawPitch)] = (*out)[static_cast<std::size_t>(LegJoint(*free_leg, 0))];
  }
  const JointLimits& coupled = limits_[Index(JointId::kRHipYawPitch)];
  (*out)[Index(JointId::kRHipYawPitch)] =
      std::clamp((*out)[Index(JointId::kLHipYawPitch)], coupled.lower_rad, coupled.upper_rad);
  last_ = *out;
}

void OutputLimiter::LimitStiffness(JointArray* stiffness) noexcept {
  const double rise = stiffness_rise_per_s_ * dt_s_;
  for (std::size_t i = 0; i < stiffness->size(); ++i) {
    double s = std::isfinite((*stiffness)[i]) ? std::clamp((*stiffness)[i], 0.0, 1.0) : last_stiffness_[i];
    s = std::min(s, last_stiffness_[i] + rise);
    (*stiffness)[i] = s;
    last_stiffness_[i] = s;
  }
}

}  // namespace naokick

#include "naokick/arm_p_controller.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace naokick {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kShoulderPitch = 0;
constexpr int kShoulderRoll = 1;
constexpr int kHand = 5;
// joints whose sign flips from the left to the right arm: ShoulderRoll, ElbowYaw, ElbowRoll,
// WristYaw (models/nao_facts.yaml: mirrored ranges)
constexpr std::array<double, kNumArmJoints> kRightSign = {1.0, -1.0, -1.0, -1.0, -1.0, 1.0};

std::string FormatDouble(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

void CheckRange(const std::string& field, double value, double lo, double hi) {
  if (!(std::isfinite(value) && value >= lo && value <= hi)) {
    throw std::invalid_argument("ArmPControllerConfig." + field + " = " + FormatDouble(value) +
                                " is out of range [" + FormatDouble(lo) + ", " +
                                FormatDouble(hi) + "]");
  }
}

std::size_t At(Side s, int k) noexcept { return static_cast<std::size_t>(ArmJoint(s, k)); }

}  // namespace

void ArmPControllerConfig::Validate() const {
  CheckRange("kp_pitch_rad_per_m", kp_pitch_rad_per_m, 0.0, 200.0);
  CheckRange("kp_roll_rad_per_m", kp_roll_rad_per_m, 0.0, 200.0);
  CheckRange("max_offset_rad", max_offset_rad, 0.0, 1.5);
  reaction.Validate();
  for (int k = 0; k < kNumArmJoints; ++k) {
    const double lo = k == kHand ? 0.0 : -kPi;
    const double hi = k == kHand ? 1.0 : kPi;
    CheckRange("neutral_left[" + std::to_string(k) + "]",
               neutral_left[static_cast<std::size_t>(k)], lo, hi);
  }
}

ArmPController::ArmPController(const ArmPControllerConfig& config,
                               const std::array<JointLimits, kNumJoints>& limits)
    : config_(config), limits_(limits) {
  config_.Validate();
  for (Side s : {Side::kLeft, Side::kRight}) {
    for (int k = 0; k < kNumArmJoints; ++k) {
      const std::size_t j = At(s, k);
      const double value = s == Side::kLeft
                               ? config_.neutral_left[static_cast<std::size_t>(k)]
                               : kRightSign[static_cast<std::size_t>(k)] *
                                     config_.neutral_left[static_cast<std::size_t>(k)];
      const JointLimits& lim = limits_[j];
      if (!(std::isfinite(lim.lower_rad) && std::isfinite(lim.upper_rad) &&
            lim.lower_rad <= lim.upper_rad)) {
        throw std::invalid_argument("ArmPController: limits of " + std::string(kJointNames[j]) +
                                    " are invalid [" + FormatDouble(lim.lower_rad) + ", " +
                                    FormatDouble(lim.upper_rad) + "]");
      }
      if (value < lim.lower_rad || value > lim.upper_rad) {
        throw std::invalid_argument(
            "ArmPControllerConfig.neutral_left[" + std::to_string(k) + "] gives " +
            std::string(kJointNames[j]) + " = " + FormatDouble(value) +
            ", outside its limits [" + FormatDouble(lim.lower_rad) + ", " +
            FormatDouble(lim.upper_rad) + "]");
      }
      neutral_[j] = value;
    }
  }
}

void ArmPController::Neutral(JointArray* q) const noexcept {
  if (q == nullptr) return;
  for (Side s : {Side::kLeft, Side::kRight}) {
    for (int k = 0; k < kNumArmJoints; ++k) (*q)[At(s, k)] = neutral_[At(s, k)];
  }
}

double ArmPController::neutral(Side s, int k) const noexcept {
  return neutral_[At(s, std::clamp(k, 0, kNumArmJoints - 1))];
}

bool ArmPController::Update(const Eigen::Vector2d& com_error_m, JointArray* q) const noexcept {
  if (q == nullptr) return false;
  Neutral(q);
  if (!com_error_m.allFinite()) return false;
  const double m = config_.max_offset_rad;
  // +x error (CoM ahead) → pitch up (arms back); +y error (CoM left) → roll down (arms right)
  const double pitch = std::clamp(config_.kp_pitch_rad_per_m * com_error_m.x(), -m, m);
  const double roll = -std::clamp(config_.kp_roll_rad_per_m * com_error_m.y(), -m, m);
  for (Side s : {Side::kLeft, Side::kRight}) {
    const std::size_t jp = At(s, kShoulderPitch);
    const std::size_t jr = At(s, kShoulderRoll);
    (*q)[jp] = std::clamp(neutral_[jp] + pitch, limits_[jp].lower_rad, limits_[jp].upper_rad);
    (*q)[jr] = std::clamp(neutral_[jr] + roll, limits_[jr].lower_rad, limits_[jr].upper_rad);
  }
  return true;
}

}  // namespace naokick

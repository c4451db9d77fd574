#include "naokick/arm_reaction.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "config_check.h"

namespace naokick {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kShoulderPitch = 0;
constexpr int kShoulderRoll = 1;

std::size_t At(Side s, int k) noexcept { return static_cast<std::size_t>(ArmJoint(s, k)); }

// Adds `pitch` to both ShoulderPitch joints and `roll` to both ShoulderRoll joints (+ roll: both
// arms to the left: the left arm out, the right arm in).
void Turn(double pitch, double roll, JointArray* q) noexcept {
  for (Side s : {Side::kLeft, Side::kRight}) {
    (*q)[At(s, kShoulderPitch)] += pitch;
    (*q)[At(s, kShoulderRoll)] += roll;
  }
}

// Σ m_i z_i r_i (ground frame) over all links at pose q [kg m²]: its change with a shoulder
// angle is Σ m_i z_i ∂r_i/∂θ (links the shoulder does not move contribute nothing).
Eigen::Vector2d MomentSum(const RobotModel& model, const JointArray& q, const Eigen::Isometry3d& torso) {
  RobotModel::LinkPoses poses;
  model.ForwardKinematics(q, &poses);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int i = 0; i < model.num_links(); ++i) {
    const Eigen::Vector3d c = torso * (poses[static_cast<std::size_t>(i)] * model.link_com_m(i));
    sum += model.link_mass_kg(i) * c.z() * c.head<2>();
  }
  return sum;
}

}  // namespace

void ArmReactionConfig::Validate() const {
  using detail::In;
  using detail::Require;
  Require(In(zmp_gain, 0.0, 5.0), "arms.reaction.zmp_gain", zmp_gain, "[0, 5]");
  Require(In(return_hz, 0.1, 10.0), "arms.reaction.return_hz", return_hz, "[0.1, 10]");
  Require(pitch_return_hz == 0.0 || In(pitch_return_hz, 0.1, 10.0), "arms.reaction.pitch_return_hz", pitch_return_hz,
          "0 or [0.1, 10]");
  Require(In(damping_ratio, 0.1, 5.0), "arms.reaction.damping_ratio", damping_ratio, "[0.1, 5]");
  Require(In(max_speed_rad_s, 1e-3, 10.0) , "arms.reaction.max_speed_rad_s", max_speed_rad_s, "(0, 10]");
  Require(In(max_offset_rad, 0.0, 1.5), "arms.reaction.max_offset_rad", max_offset_rad, "[0, 1.5]");
  Require(In(ik_lag_s, 0.0, 5.0), "arms.reaction.ik_lag_s", ik_lag_s, "[0, 5] s");
}

ArmReaction::ArmReaction(const ArmReactionConfig& config, const RobotModel& model, const JointArray& stand_pose,
                         const Eigen::Isometry3d& stand_torso, double gravity_m_s2, double dt_s)
    : config_(config), dt_s_(dt_s) {
  config_.Validate();
  for (int j = 0; j < kNumJoints; ++j) limits_[static_cast<std::size_t>(j)] = model.limits(j);
  constexpr double kStep = 1e-4;  // [rad], central differences
  const double mg = model.total_mass_kg() * gravity_m_s2;
  JointArray plus = stand_pose, minus = stand_pose;
  Turn(kStep, 0.0, &plus);
  Turn(-kStep, 0.0, &minus);
  lever_.x() = -(MomentSum(model, plus, stand_torso) - MomentSum(model, minus, stand_torso)).x() / (2.0 * kStep * mg);
  plus = stand_pose;
  minus = stand_pose;
  Turn(0.0, kStep, &plus);
  Turn(0.0, -kStep, &minus);
  lever_.y() = -(MomentSum(model, plus, stand_torso) - MomentSum(model, minus, stand_torso)).y() / (2.0 * kStep * mg);
}

void ArmReaction::Reset() noexcept {
  offset_.setZero();
  rate_.setZero();
  slow_.setZero();
}

const Eigen::Vector2d& ArmReaction::Step(const Eigen::Vector2d& zmp_error_m, bool drive) noexcept {
  const double vmax = config_.max_speed_rad_s, qmax = config_.max_offset_rad;
  const bool driven = drive && zmp_error_m.allFinite() && config_.zmp_gain > 0.0;
  for (int a = 0; a < 2; ++a) {
    // a = 0: ShoulderPitch (x), 1: ShoulderRoll (y)
    const double hz = a == 0 && config_.pitch_return_hz > 0.0 ? config_.pitch_return_hz : config_.return_hz;
    const double w = 2.0 * kPi * hz;
    double acc = -w * w * offset_(a) - 2.0 * config_.damping_ratio * w * rate_(a);
    if (driven && std::abs(lever_(a)) > 1e-9) acc += -config_.zmp_gain * zmp_error_m(a) / lever_(a);
    rate_(a) = std::clamp(rate_(a) + acc * dt_s_, -vmax, vmax);
    const double next = offset_(a) + rate_(a) * dt_s_;
    offset_(a) = std::clamp(next, -qmax, qmax);
    if (offset_(a) != next) rate_(a) = 0.0;
  }
  slow_ += (offset_ - slow_) * (dt_s_ / (config_.ik_lag_s + dt_s_));
  if (!config_.ik_compensation_pitch) slow_.x() = 0.0;
  if (!config_.ik_compensation_roll) slow_.y() = 0.0;
  return offset_;
}

void ArmReaction::Apply(const Eigen::Vector2d& offset, JointArray* q) const noexcept {
  if (q == nullptr || !offset.allFinite()) return;
  Turn(offset.x(), offset.y(), q);
  for (Side s : {Side::kLeft, Side::kRight}) {
    for (int k : {kShoulderPitch, kShoulderRoll}) {
      const std::size_t j = At(s, k);
      (*q)[j] = std::clamp((*q)[j], limits_[j].lower_rad, limits_[j].upper_rad);
    }
  }
}

}  // namespace naokick

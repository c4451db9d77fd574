#include "naokick/nao_leg_ik.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace naokick {
namespace internal {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kQuarterPi = kPi / 4.0;

Eigen::Matrix3d RotX(double a) noexcept {
  const double c = std::cos(a);
  const double s = std::sin(a);
  Eigen::Matrix3d r;
  r << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c;
  return r;
}

Eigen::Matrix3d RotY(double a) noexcept {
  const double c = std::cos(a);
  const double s = std::sin(a);
  Eigen::Matrix3d r;
  r << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
  return r;
}

Eigen::Matrix3d RotZ(double a) noexcept {
  const double c = std::cos(a);
  const double s = std::sin(a);
  Eigen::Matrix3d r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

// Rotation about the hip yaw-pitch axis a_σ by q. With a_left = −R_x(π/4) e_z and
// a_right = R_x(−π/4) e_z: Rot(a_left, q) = R_x(π/4) R_z(−q) R_x(−π/4),
// Rot(a_right, q) = R_x(−π/4) R_z(q) R_x(π/4).
Eigen::Matrix3d HipYawPitchRotation(Side side, double q) noexcept {
  const double sigma = SideSign(side);
  return RotX(sigma * kQuarterPi) * RotZ(-sigma * q) * RotX(-sigma * kQuarterPi);
}

// Wraps an angle to (−π, π] (IEEE remainder by 2π, with −π mapped to π); exact, and no
// trigonometry on the per-tick path.
double Wrap(double a) noexcept {
  const double r = std::remainder(a, 2.0 * M_PI);
  return r <= -M_PI ? r + 2.0 * M_PI : r;
}

double Clamp(double v, double lo, double hi) noexcept { return std::min(std::max(v, lo), hi); }

bool AllFinite(const Eigen::Isometry3d& t) noexcept { return t.matrix().allFinite(); }

bool AllFinite(const std::array<double, 6>& q) noexcept {
  for (double v : q) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// Scales v onto the shell min_len ≤ |v| ≤ max_len; `fallback` is the direction used when v is
// (numerically) zero. Returns true if v was changed.
bool ScaleOntoShell(double min_len, double max_len, const Eigen::Vector3d& fallback,
                    Eigen::Vector3d* v) noexcept {
  const double len = v->norm();
  if (len > max_len) {
    *v *= max_len / len;
    return true;
  }
  if (len < min_len) {
    if (len > 1e-12) {
      *v *= min_len / len;
    } else {
      *v = fallback * min_len;
    }
    return true;
  }
  return false;
}

// Knee angle from the cosine rule |v|² = A² + B² + 2AB cos q3 (knee bends backwards, q3 ≥ 0).
double KneeFromDistance(double a, double b, double dist) noexcept {
  const double c = (dist * dist - a * a - b * b) / (2.0 * a * b);
  return std::acos(Clamp(c, -1.0, 1.0));
}

}  // namespace
}  // namespace internal

namespace {

void CheckPositive(const char* field, double v) {
  if (!(std::isfinite(v) && v > 0.0)) {
    throw std::invalid_argument(std::string("NaoLegIK: LegDimensions.") + field + " = " +
                                std::to_string(v) + " m; accepted: finite and > 0");
  }
}

}  // namespace

NaoLegIK::NaoLegIK(const LegDimensions& dims, const std::array<JointLimits, kNumJoints>& limits)
    : dims_(dims), limits_(limits) {
  CheckPositive("hip_offset_y_m", dims.hip_offset_y_m);
  CheckPositive("hip_offset_z_m", dims.hip_offset_z_m);
  CheckPositive("thigh_length_m", dims.thigh_length_m);
  CheckPositive("tibia_length_m", dims.tibia_length_m);
  CheckPositive("foot_height_m", dims.foot_height_m);
  for (Side side : {Side::kLeft, Side::kRight}) {
    for (int k = 0; k < kNumLegJoints; ++k) {
      const int j = LegJoint(side, k);
      const JointLimits& l = limits[static_cast<std::size_t>(j)];
      if (!(std::isfinite(l.lower_rad) && std::isfinite(l.upper_rad) &&
            l.lower_rad <= l.upper_rad)) {
        throw std::invalid_argument(
            std::string("NaoLegIK: limits[") + std::string(kJointNames[static_cast<std::size_t>(j)]) +
            "] = [" + std::to_string(l.lower_rad) + ", " + std::to_string(l.upper_rad) +
            "] rad; accepted: finite with lower_rad <= upper_rad");
      }
    }
  }
}

namespace {

std::array<JointLimits, kNumJoints> LimitsOf(const RobotModel& model) {
  std::array<JointLimits, kNumJoints> limits{};
  for (int j = 0; j < kNumJoints; ++j) limits[static_cast<std::size_t>(j)] = model.limits(j);
  return limits;
}

}  // namespace

NaoLegIK::NaoLegIK(const RobotModel& model) : NaoLegIK(model.leg_dimensions(), LimitsOf(model)) {}

Eigen::Vector3d NaoLegIK::HipInTorso(Side side) const noexcept {
  return Eigen::Vector3d(0.0, SideSign(side) * dims_.hip_offset_y_m, -dims_.hip_offset_z_m);
}

void NaoLegIK::SafePose(Side side, std::array<double, 6>* q) const noexcept {
  for (int k = 0; k < kNumLegJoints; ++k) {
    const JointLimits& l = leg_limits(side, k);
    (*q)[static_cast<std::size_t>(k)] = internal::Clamp(0.0, l.lower_rad, l.upper_rad);
  }
}

bool NaoLegIK::ClampToLimits(Side side, std::array<double, 6>* q) const noexcept {
  bool hit = false;
  for (int k = 0; k < kNumLegJoints; ++k) {
    const JointLimits& l = leg_limits(side, k);
    double& v = (*q)[static_cast<std::size_t>(k)];
    if (v < l.lower_rad - kLimitToleranceRad || v > l.upper_rad + kLimitToleranceRad) hit = true;
    v = internal::Clamp(v, l.lower_rad, l.upper_rad);
  }
  return hit;
}

Eigen::Isometry3d NaoLegIK::ForwardLeg(Side side, const std::array<double, 6>& q) const noexcept {
  using internal::RotX;
  using internal::RotY;
  const Eigen::Matrix3d r_hip = internal::HipYawPitchRotation(side, q[0]) * RotX(q[1]);
  const Eigen::Matrix3d r_thigh = r_hip * RotY(q[2]);
  const Eigen::Matrix3d r_tibia = r_thigh * RotY(q[3]);
  const Eigen::Matrix3d r_foot = r_tibia * RotY(q[4]) * RotX(q[5]);
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r_foot;
  t.translation() = HipInTorso(side) - dims_.thigh_length_m * (r_thigh * ez) -
                    dims_.tibia_length_m * (r_tibia * ez) - dims_.foot_height_m * (r_foot * ez);
  return t;
}

IkStatus NaoLegIK::SolveLeg(Side side, const Eigen::Isometry3d& torso,
                            const Eigen::Isometry3d& sole,
                            std::array<double, 6>* q) const noexcept {
  using internal::RotX;
  using internal::RotY;
  if (!internal::AllFinite(torso) || !internal::AllFinite(sole)) {
    SafePose(side, q);
    return IkStatus::kInvalid;
  }
  const double a = dims_.thigh_length_m;
  const double b = dims_.tibia_length_m;
  const Eigen::Matrix3d r_sole = sole.linear();
  const Eigen::Vector3d p_hip = torso * HipInTorso(side);
  const Eigen::Vector3d p_ankle = sole.translation() + r_sole.col(2) * dims_.foot_height_m;

  // ankle → hip in the sole frame, scaled onto the reachable shell if needed
  Eigen::Vector3d r = r_sole.transpose() * (p_hip - p_ankle);
  bool clamped = internal::ScaleOntoShell(std::abs(a - b), a + b, Eigen::Vector3d::UnitZ(), &r);

  std::array<double, 6> out{};
  out[3] = internal::KneeFromDistance(a, b, r.norm());
  // r = R_x(−q5) v with v = (v_x, 0, v_z) in the ankle-pitch plane; pick |q5| < π/2, i.e.
  // sign(v_z) = sign(r_z)
  const double sign_vz = r.z() >= 0.0 ? 1.0 : -1.0;
  out[5] = std::atan2(sign_vz * r.y(), sign_vz * r.z());
  const double v_z = sign_vz * std::hypot(r.y(), r.z());
  // v = R_y(−q4) w with w = (−A sin q3, 0, A cos q3 + B); atan2(x, z) angles subtract
  const double phi_w = -std::atan2(a * std::sin(out[3]), a * std::cos(out[3]) + b);
  out[4] = internal::Wrap(phi_w - std::atan2(r.x(), v_z));

  // hip rotation M = Rot(a_σ, q0) R_x(q1) R_y(q2), then N = R_x(−σπ/4) M
  // = R_z(−σ q0) R_x(q1 − σπ/4) R_y(q2): z-x-y Euler angles
  const double sigma = SideSign(side);
  const Eigen::Matrix3d m = torso.linear().transpose() * r_sole * RotX(-out[5]) *
                            RotY(-out[3] - out[4]);
  const Eigen::Matrix3d n = RotX(-sigma * internal::kQuarterPi) * m;
  const double beta = std::atan2(n(2, 1), std::hypot(n(2, 0), n(2, 2)));
  const double gamma = std::atan2(-n(2, 0), n(2, 2));
  const double alpha = std::atan2(-n(0, 1), n(1, 1));
  out[0] = -sigma * alpha;
  out[1] = beta + sigma * internal::kQuarterPi;
  out[2] = gamma;

  if (!internal::AllFinite(out)) {
    SafePose(side, q);
    return IkStatus::kInvalid;
  }
  clamped = ClampToLimits(side, &out) || clamped;
  *q = out;
  return clamped ? IkStatus::kClamped : IkStatus::kOk;
}

IkStatus NaoLegIK::SolveLegWithHipYawPitch(Side side, const Eigen::Isometry3d& torso,
                                           const Eigen::Isometry3d& sole,
                                           double hip_yaw_pitch_rad,
                                           std::array<double, 6>* q) const noexcept {
  using internal::RotX;
  using internal::RotY;
  if (!internal::AllFinite(torso) || !internal::AllFinite(sole) ||
      !std::isfinite(hip_yaw_pitch_rad)) {
    SafePose(side, q);
    return IkStatus::kInvalid;
  }
  const double a = dims_.thigh_length_m;
  const double b = dims_.tibia_length_m;
  std::array<double, 6> out{};
  const JointLimits& l0 = leg_limits(side, 0);
  out[0] = internal::Clamp(hip_yaw_pitch_rad, l0.lower_rad, l0.upper_rad);
  bool clamped = hip_yaw_pitch_rad < l0.lower_rad - kLimitToleranceRad ||
                 hip_yaw_pitch_rad > l0.upper_rad + kLimitToleranceRad;

  // everything in the torso frame
  const Eigen::Isometry3d sole_t = torso.inverse(Eigen::Isometry) * sole;
  const Eigen::Matrix3d r_sole = sole_t.linear();
  const Eigen::Vector3d p_ankle = sole_t.translation() + r_sole.col(2) * dims_.foot_height_m;
  const Eigen::Matrix3d r_yp = internal::HipYawPitchRotation(side, out[0]);

  // hip → ankle after the yaw-pitch joint: d = R_x(q1) R_y(q2) [(0,0,−A) + R_y(q3)(0,0,−B)]
  Eigen::Vector3d d = r_yp.transpose() * (p_ankle - HipInTorso(side));
  clamped = internal::ScaleOntoShell(std::abs(a - b), a + b, -Eigen::Vector3d::UnitZ(), &d) ||
            clamped;
  out[3] = internal::KneeFromDistance(a, b, d.norm());
  out[1] = std::atan2(d.y(), -d.z());
  out[2] = internal::Wrap(std::atan2(-d.x(), std::hypot(d.y(), d.z())) -
                          std::atan2(b * std::sin(out[3]), a + b * std::cos(out[3])));

  // ankle pitch/roll put the sole normal where it is asked: n = R_y(q4) R_x(q5) e_z
  const Eigen::Matrix3d r_tibia = r_yp * RotX(out[1]) * RotY(out[2] + out[3]);
  const Eigen::Vector3d nrm = r_tibia.transpose() * r_sole.col(2);
  out[5] = std::atan2(-nrm.y(), std::hypot(nrm.x(), nrm.z()));
  out[4] = std::atan2(nrm.x(), nrm.z());

  if (!internal::AllFinite(out)) {
    SafePose(side, q);
    return IkStatus::kInvalid;
  }
  clamped = ClampToLimits(side, &out) || clamped;
  *q = out;
  return clamped ? IkStatus::kClamped : IkStatus::kOk;
}

IkStatus NaoLegIK::SolveLegs(const Eigen::Isometry3d& torso, const Eigen::Isometry3d& left_sole,
                             const Eigen::Isometry3d& right_sole, Side primary,
                             JointArray* q) const noexcept {
  const Side other = Other(primary);
  const Eigen::Isometry3d& primary_sole = primary == Side::kLeft ? left_sole : right_sole;
  const Eigen::Isometry3d& other_sole = primary == Side::kLeft ? right_sole : left_sole;
  std::array<double, 6> qp{};
  std::array<double, 6> qo{};
  const IkStatus sp = SolveLeg(primary, torso, primary_sole, &qp);
  IkStatus so = IkStatus::kInvalid;
  if (sp != IkStatus::kInvalid) {
    so = SolveLegWithHipYawPitch(other, torso, other_sole, qp[0], &qo);
  }
  IkStatus status = std::max(sp, so);
  if (status == IkStatus::kInvalid) {
    SafePose(primary, &qp);
    SafePose(other, &qo);
  }
  for (int k = 0; k < kNumLegJoints; ++k) {
    (*q)[static_cast<std::size_t>(LegJoint(primary, k))] = qp[static_cast<std::size_t>(k)];
    (*q)[static_cast<std::size_t>(LegJoint(other, k))] = qo[static_cast<std::size_t>(k)];
  }
  return status;
}

}  // namespace naokick

#pragma once
/// @file easing.h
/// Easing of point-to-point motions (the foot's lift, swing back, return and put down; the ZMP
/// reference's ramps) and the pose interpolation they drive. Header-only, allocation-free.

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace naokick {

/// e(s) = 3s² − 2s³ for s clamped to [0, 1]: zero velocity at both ends.
inline double SmoothStep(double s) noexcept {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

/// Pose between `a` (s = 0) and `b` (s = 1): the translation linear in s, the rotation by
/// quaternion slerp.
inline Eigen::Isometry3d LerpPose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) noexcept {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = a.translation() + s * (b.translation() - a.translation());
  out.linear() = Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return out;
}

/// A point-to-point move of the kicking sole in a timed phase (lift, swing back, return, put
/// down) along one path in space: at path progress s ∈ [0, 1] the position of
/// LerpPose(from, to, e(s / position_share)) and the rotation of LerpPose(from, to,
/// e(s / rotation_share)) (with position_share < 1 the sole arrives before it has finished
/// turning, with rotation_share < 1 it turns before it has arrived), raised by
/// rise_m · sin(π e(s / position_share)) (rise_m > 0: over the ball's path after a kick), so the
/// foot starts and stops at rest in every direction. Its time law: s(t) linear between the samples
/// (i / kSamples, time_s[i]); time_s[i] = i T / kSamples for the nominal phase of T seconds, and
/// longer where the joints need it (KickPlanner::TimeMove).
struct FootMove {
  static constexpr int kSamples = 24;
  Eigen::Isometry3d from = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d to = Eigen::Isometry3d::Identity();
  double rise_m = 0.0;                       ///< [m]
  double position_share = 1.0;               ///< path progress at which the position arrives, (0, 1]
  double rotation_share = 1.0;               ///< path progress at which the rotation arrives, (0, 1]
  std::array<double, kSamples + 1> time_s{};  ///< [s] elapsed at path progress i / kSamples

  /// The pose at path progress `s` (clamped to [0, 1]).
  Eigen::Isometry3d At(double s) const noexcept {
    const double e = SmoothStep(s);
    const double e_p = position_share > 0.0 && position_share < 1.0 ? SmoothStep(s / position_share) : e;
    const double e_r = rotation_share > 0.0 && rotation_share < 1.0 ? SmoothStep(s / rotation_share) : e;
    Eigen::Isometry3d p = LerpPose(from, to, e_r);
    p.translation() = from.translation() + e_p * (to.translation() - from.translation());
    if (rise_m != 0.0) p.translation().z() += rise_m * std::sin(3.14159265358979323846 * e_p);
    return p;
  }
  /// Sets the nominal time law: a phase of `duration_s` [s], uniform in s.
  void Nominal(double duration_s) noexcept {
    for (int i = 0; i <= kSamples; ++i) time_s[static_cast<std::size_t>(i)] = duration_s * i / kSamples;
  }
  /// [s] the move's length.
  double duration_s() const noexcept { return time_s[kSamples]; }
  /// [s] when the move is at path progress `s` (clamped to [0, 1]; linear between the samples).
  double TimeAt(double s) const noexcept {
    const double x = std::clamp(s, 0.0, 1.0) * kSamples;
    const int i = std::min(kSamples - 1, static_cast<int>(x));
    const double a = time_s[static_cast<std::size_t>(i)], b = time_s[static_cast<std::size_t>(i + 1)];
    return a + (x - i) * (b - a);
  }
  /// Path progress after `elapsed_s` [s] of the move, in [0, 1].
  double Progress(double elapsed_s) const noexcept {
    if (!(duration_s() > 0.0) || !(elapsed_s < duration_s())) return 1.0;
    int i = 0;
    while (i < kSamples - 1 && time_s[static_cast<std::size_t>(i + 1)] <= elapsed_s) ++i;
    const double a = time_s[static_cast<std::size_t>(i)], b = time_s[static_cast<std::size_t>(i + 1)];
    const double f = b > a ? std::clamp((elapsed_s - a) / (b - a), 0.0, 1.0) : 1.0;
    return (i + f) / kSamples;
  }
};

}  // namespace naokick

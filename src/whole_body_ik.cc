#include "naokick/whole_body_ik.h"

#include <algorithm>
#include <cmath>

namespace naokick {

WholeBodyIK::WholeBodyIK(const WholeBodyConfig& config, const RobotModel& model, const NaoLegIK& ik,
                         const Stance& stance) noexcept
    : config_(config), model_(model), ik_(ik), stance_(stance) {
  Reset();
}

void WholeBodyIK::Reset() noexcept {
  torso_ = stance_.torso();
  torso_yaw_ = 0.0;
  yaw_slope_ = 2.0;
}

Eigen::Isometry3d WholeBodyIK::RelaxedKickSole(Side kick_side, const Eigen::Isometry3d& torso,
                                               const Eigen::Isometry3d& sole) const noexcept {
  const LegDimensions& d = ik_.dimensions();
  const Eigen::Vector3d hip = torso * Eigen::Vector3d(0.0, SideSign(kick_side) * d.hip_offset_y_m, -d.hip_offset_z_m);
  const Eigen::Vector3d ankle = sole * Eigen::Vector3d(0.0, 0.0, d.foot_height_m);
  const Eigen::Vector3d r = sole.linear().transpose() * (hip - ankle);
  const double roll = std::atan2(r.y(), r.z());
  const JointLimits& lim = ik_.leg_limits(kick_side, 5);
  constexpr double kMarginRad = 0.05;
  const double allowed = std::clamp(roll, lim.lower_rad + kMarginRad, lim.upper_rad - kMarginRad);
  Eigen::Isometry3d out = sole;
  out.linear() = sole.linear() * Eigen::AngleAxisd(allowed - roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return out;
}

bool WholeBodyIK::LegReaches(Side kick_side, const Eigen::Isometry3d& torso, const Eigen::Isometry3d& sole,
                             double tolerance_m) const noexcept {
  const Eigen::Isometry3d relaxed = RelaxedKickSole(kick_side, torso, sole);
  std::array<double, 6> q{};
  if (ik_.SolveLeg(kick_side, torso, relaxed, &q) == IkStatus::kInvalid) return false;
  const Eigen::Vector3d reached = torso * ik_.ForwardLeg(kick_side, q).translation();
  return (reached - relaxed.translation()).norm() < tolerance_m;
}

Eigen::Isometry3d WholeBodyIK::CommandedSole(Side kick_side, const JointArray& q) const noexcept {
  const Side support = Other(kick_side);
  return stance_.ground_sole(support) * model_.SolePose(support, q).inverse() * model_.SolePose(kick_side, q);
}

bool WholeBodyIK::Solve(const Eigen::Vector2d& com_target, Side kick_side, bool foot_in_air,
                        const Eigen::Isometry3d& kick_sole_target, JointArray* q) noexcept {
  const Side support = Other(kick_side);
  const Side primary = foot_in_air ? support : Side::kLeft;
  Eigen::Isometry3d left = stance_.ground_sole(Side::kLeft), right = stance_.ground_sole(Side::kRight);
  IkStatus status = IkStatus::kOk;
  const Eigen::Matrix3d upright = stance_.torso().linear();
  const double max_step = config_.max_torso_step_m, max_yaw = config_.max_torso_yaw_rad;
  // the previous yaw step's torso yaw and yaw error (the secant of yaw_slope_), this call only
  double last_yaw = 0.0, last_error = 0.0;
  bool have_last = false;
  if (!foot_in_air) yaw_slope_ = 2.0;
  for (int i = 0; i < 3; ++i) {
    torso_.linear() = Eigen::AngleAxisd(torso_yaw_, Eigen::Vector3d::UnitZ()) * upright;
    const Eigen::Isometry3d kick_sole =
        foot_in_air ? RelaxedKickSole(kick_side, torso_, kick_sole_target) : kick_sole_target;
    (kick_side == Side::kLeft ? left : right) = kick_sole;
    status = ik_.SolveLegs(torso_, left, right, primary, q);
    const Eigen::Vector2d c = (torso_ * model_.CenterOfMass(*q)).head<2>();
    const Eigen::Vector2d step = stance_.com_shift_gain() * (com_target - c);
    if (!step.allFinite()) break;
    torso_.translation().head<2>() += step.cwiseMax(-max_step).cwiseMin(max_step);
    // the coupled hip yaw-pitch: the support leg fixes it, so the kicking foot's yaw is reached
    // by turning the torso (about half the foot yaw): a step of the yaw error over yaw_slope_.
    double desired = 0.0;
    if (foot_in_air) {
      std::array<double, 6> leg{};
      for (int k = 0; k < 6; ++k) leg[static_cast<std::size_t>(k)] = (*q)[static_cast<std::size_t>(LegJoint(kick_side, k))];
      const Eigen::Matrix3d reached = torso_.linear() * ik_.ForwardLeg(kick_side, leg).linear();
      const double want = std::atan2(kick_sole.linear()(1, 0), kick_sole.linear()(0, 0));
      const double have = std::atan2(reached(1, 0), reached(0, 0));
      const double error = std::remainder(want - have, 2.0 * M_PI);
      if (have_last && std::abs(torso_yaw_ - last_yaw) > 1e-5) {
        const double slope = (last_error - error) / (torso_yaw_ - last_yaw);
        if (std::isfinite(slope)) yaw_slope_ = std::clamp(slope, 2.0, 4.0);
      }
      last_yaw = torso_yaw_;
      last_error = error;
      have_last = true;
      desired = torso_yaw_ + error / yaw_slope_;
    }
    const double yaw_change =
        std::isfinite(desired) ? std::abs(std::clamp(desired, -max_yaw, max_yaw) - torso_yaw_) : 0.0;
    if (std::isfinite(desired)) torso_yaw_ = std::clamp(desired, -max_yaw, max_yaw);
    // converged: the CoM within 1 µm of its target and the yaw settled.
    if (step.norm() < 1e-6 && yaw_change < 1e-6) break;
  }
  torso_.linear() = Eigen::AngleAxisd(torso_yaw_, Eigen::Vector3d::UnitZ()) * upright;
  status = ik_.SolveLegs(torso_, left, right, primary, q);
  return status == IkStatus::kOk;
}

}  // namespace naokick

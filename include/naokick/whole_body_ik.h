#pragma once
/// @file whole_body_ik.h
/// From task-space targets to leg joint angles: the torso placed so that the whole-body CoM is
/// on its target, the kicking foot's yaw reached through the coupled hip yaw-pitch (by turning
/// the torso), both legs by the analytic NaoLegIK. Keeps the torso pose from tick to tick (the
/// fixed-point iteration starts from the last solution). Allocation-free.

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naokick/joints.h"
#include "naokick/nao_leg_ik.h"
#include "naokick/kick_engine_config.h"
#include "naokick/robot_model.h"
#include "naokick/stance.h"

namespace naokick {

class WholeBodyIK {
 public:
  /// `config`: the largest torso yaw and torso shift per iteration of Solve().
  WholeBodyIK(const WholeBodyConfig& config, const RobotModel& model, const NaoLegIK& ik,
              const Stance& stance) noexcept;

  /// Back to the stand pose's torso, no yaw.
  void Reset() noexcept;

  /// Solves the legs for the kicking foot at `kick_sole` (ground frame; the other foot on its
  /// ground pose) with the whole-body CoM (the arms as in `q`) at `com_target` [m]: up to three
  /// steps torso_xy += g·(c* − c(q)) with g = Stance::com_shift_gain() (each at most
  /// WholeBodyConfig::max_torso_step_m per axis); with `foot_in_air`, the torso yaw
  /// ψ ← ψ + e/k, e = yaw wanted − yaw reached of the kicking foot (the hip yaw-pitch is shared,
  /// docs/method.md), k = ∂(yaw reached)/∂ψ by the secant of this call's steps, within [2, 4]
  /// (2: a free leg; more at the leg's limits, where the half step overshot), |ψ| ≤
  /// max_torso_yaw_rad, and the kicking sole relaxed by RelaxedKickSole(). Writes the leg joints of `q`.
  /// @return true if both legs reached their targets (else clamped by the IK).
  bool Solve(const Eigen::Vector2d& com_target, Side kick_side, bool foot_in_air,
             const Eigen::Isometry3d& kick_sole, JointArray* q) noexcept;

  /// `sole` tilted about its x axis so that the ankle roll the IK needs, atan2(r_y, r_z)
  /// (docs/method.md), stays inside the kicking leg's AnkleRoll range less 0.05 rad: a foot in
  /// the air may roll with the leg.
  Eigen::Isometry3d RelaxedKickSole(Side kick_side, const Eigen::Isometry3d& torso,
                                    const Eigen::Isometry3d& sole) const noexcept;
  /// Where the joints `q` place the kicking sole (ground frame): FK of both legs, the support
  /// sole on its ground pose, T = G_support · S_support(q)⁻¹ · S_kick(q).
  Eigen::Isometry3d CommandedSole(Side kick_side, const JointArray& q) const noexcept;
  /// The kicking leg reaches the relaxed `sole` from `torso` within `tolerance_m` [m] (FK of the
  /// IK answer; KickPlanner::Plan() holds the kick curve to 1 mm, the other checks to 5 mm).
  bool LegReaches(Side kick_side, const Eigen::Isometry3d& torso, const Eigen::Isometry3d& sole,
                  double tolerance_m = 0.005) const noexcept;

  const Eigen::Isometry3d& torso() const noexcept { return torso_; }
  double torso_yaw() const noexcept { return torso_yaw_; }
  const NaoLegIK& ik() const noexcept { return ik_; }
  const RobotModel& model() const noexcept { return model_; }

 private:
  WholeBodyConfig config_;
  const RobotModel& model_;
  const NaoLegIK& ik_;
  const Stance& stance_;
  Eigen::Isometry3d torso_ = Eigen::Isometry3d::Identity();
  double torso_yaw_ = 0.0;
  /// d(foot yaw reached)/d(torso yaw), measured between the yaw steps of one Solve (secant),
  /// within [2, 4]: 2 with the leg inside its ranges (the torso turns the foot by about twice its
  /// own yaw through the shared hip yaw-pitch); more where the kicking leg is clamped at a limit,
  /// where the half step overshoots and the yaw alternated tick by tick.
  double yaw_slope_ = 2.0;
};

}  // namespace naokick

#pragma once
/// @file leg_counterweight.h
/// The lifted leg as a counterweight while the robot holds the lift pose on one foot
/// (docs/method.md, "Balance: the lifted leg"). A sideways push tips the support foot onto its
/// edge within a tick or two: the ankle has nothing left to give, and the robot turns about the
/// edge as one rigid body (measured in kick_sim: c̈ ≈ 0.68 ω²(c − p), the NAO's roll radius of
/// gyration about its CoM is ~0.17 m against z_c = 0.26 m), so the pendulum bound v₀²/(2ω²d) is
/// out of reach with the body's shape held. The lifted leg is free in the hold and carries ~1/5
/// of the mass below the CoM: turning its HipRoll by θ moves the whole-body CoM sideways by s·θ
/// (s = ∂c_y/∂θ from the model at the stand pose, ≈ 2.4 cm/rad), and accelerating it pushes the
/// rest of the body the other way low down, where the reaction acts against the tipping. The
/// counterweight sets
///   θ = −(g_p e_p + g_c e_c) / s,
/// e_p = p_measured − p_model (the FSR centre of pressure against the cart-table ZMP, the first
/// sign of a push: it jumps to the edge while the CoM has barely moved) and e_c = ĉ − c_plan (the
/// estimated CoM against the preview plan: keeps the leg out while the body is still off), both
/// along the torso's lateral axis, low-passed with filter_s (a stiffer servo than the NAO's
/// otherwise rings on the CoP term) and rate-limited; with the drive off (any phase but the lift
/// hold, no feedback) it returns to zero at that rate. Allocation-free after construction.

#include <array>

#include <Eigen/Geometry>

#include "naokick/joints.h"
#include "naokick/robot_model.h"

namespace naokick {

/// Gains of the lifted leg's counterweight (config keys balance.counterweight.*).
struct LegCounterweightConfig {
  /// g_p: fraction of the ZMP error e_p by which the leg moves the whole-body CoM against it,
  /// [0, 1]; with com_gain 0 turns the counterweight off.
  double zmp_gain = 0.08;
  /// g_c: fraction of the CoM error e_c by which the leg moves the CoM against it, [0, 0.9]
  /// (the leg's CoM shift closes a loop on the CoM: 1 would cancel it).
  double com_gain = 0.2;
  /// Time constant of the low-pass of the leg's target [s], [0, 1].
  double filter_s = 0.015;
  /// Largest HipRoll offset [rad], [0, 0.5].
  double max_offset_rad = 0.3;
  /// Largest offset speed [rad/s], (0, 10].
  double max_speed_rad_s = 5.0;
  /// Throws std::invalid_argument naming the first bad field, its value and the accepted range.
  void Validate() const;
};

class LegCounterweight {
 public:
  /// `stand_pose`/`stand_torso`: the pose whose lever s is computed and its torso frame in the
  /// ground frame; `dt_s` the tick [s]. Throws std::invalid_argument for a bad `config`.
  LegCounterweight(const LegCounterweightConfig& config, const RobotModel& model, const JointArray& stand_pose,
                   const Eigen::Isometry3d& stand_torso, double dt_s);
  /// Leg at its planned pose (offset 0).
  void Reset() noexcept;
  /// One tick with the lifted leg on side `lifted`. `zmp_error_m`, `com_error_m`: ground frame
  /// [m]; `torso_yaw_rad` turns them onto the torso's lateral axis. With `drive` false (or a
  /// non-finite input) the offset returns to zero. Returns the HipRoll offset [rad].
  double Step(Side lifted, const Eigen::Vector2d& zmp_error_m, const Eigen::Vector2d& com_error_m,
              double torso_yaw_rad, bool drive) noexcept;
  /// Adds the offset to the HipRoll of the `lifted` leg in `q`, clamped to its limits.
  void Apply(Side lifted, JointArray* q) const noexcept;
  /// s per leg [m/rad]: lateral whole-body CoM shift per HipRoll angle (Side order).
  double lever(Side s) const noexcept { return lever_[static_cast<std::size_t>(s)]; }
  double offset() const noexcept { return offset_; }

 private:
  LegCounterweightConfig config_;
  double dt_s_;
  std::array<double, 2> lever_{};
  std::array<JointLimits, 2> limits_{};
  double target_ = 0.0;
  double offset_ = 0.0;
};

}  // namespace naokick

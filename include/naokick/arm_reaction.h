#pragma once
/// @file arm_reaction.h
/// The arms as a reaction mass (docs/method.md, "Balance: arms"). Accelerating the arms moves
/// the ZMP: with link masses m_i at heights z_i, the multi-body ZMP is
///   p = Σ m_i x_i (z̈_i + g) / Σ m_i (z̈_i + g) − Σ m_i z_i ẍ_i / (M g) − L̇ / (M g),
/// so turning both shoulders with acceleration θ̈ shifts it by Δp ≈ k·θ̈ with
///   k = −Σ_arm m_i z_i (∂x_i/∂θ) / (M g)   [m per rad/s²]   (x for ShoulderPitch, y for ShoulderRoll),
/// taken from the model at the stand pose. The controller drives the arms so that their
/// reaction cancels a fraction g_p of the ZMP error e = p_measured − p_planned (the FSR centre of
/// pressure against the cart-table model's ZMP), and pulls them back to neutral with a
/// critically damped spring:
///   θ̈ = −g_p e / k − ω_r² θ − 2 ζ ω_r θ̇,
/// integrated each tick with |θ̇| and |θ| limited. The whole-body IK places the CoM with the arms
/// at neutral (or, with ik_compensation_*, at their slow offset), so it does not cancel this motion.
/// Allocation-free after construction.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naokick/joints.h"
#include "naokick/robot_model.h"

namespace naokick {

/// Gains of the arms' reaction (config keys arms.reaction.*).
struct ArmReactionConfig {
  /// Fraction g_p of the ZMP error the arms' reaction cancels, [0, 5]; 0 turns it off.
  double zmp_gain = 0.6;
  /// Natural frequency ω_r/2π of the return to neutral [Hz], [0.1, 10] (both axes, unless
  /// pitch_return_hz is set).
  double return_hz = 1.0;
  /// Natural frequency of the ShoulderPitch (sagittal) return [Hz]: 0 = return_hz, else
  /// [0.1, 10]. The reaction's ZMP shift is the error high-passed by the return's second-order
  /// filter, s²/(s² + 2ζω_r s + ω_r²): at the sole's heel-toe rocking (about 2.2 Hz on one or both
  /// feet) a 1 Hz return leads the error by only ~48° (mostly a spring, the arms store an offset
  /// and pay it back after the put-down), 1.5 Hz by ~68° (mostly a damper). The roll axis keeps
  /// return_hz: after a side-back kick it must carry a long outward push.
  double pitch_return_hz = 1.5;
  /// Damping ratio ζ of the return, [0.1, 5].
  double damping_ratio = 1.0;
  /// Largest shoulder speed of the reaction [rad/s], (0, 10].
  double max_speed_rad_s = 5.0;
  /// Largest reaction offset per joint [rad], [0, 1.5].
  double max_offset_rad = 0.6;
  /// Whether the whole-body IK compensates the ShoulderPitch offset low-passed with ik_lag_s (the
  /// torso then cancels the arms' slow sagittal CoM shift). On by default: without it the strong
  /// kick rocks on toe and heel after the put-down in 5 of 209 ticks (kick_sim), more than 2 %.
  bool ik_compensation_pitch = true;
  /// The same for the ShoulderRoll offset. Off by default: the whole roll offset is added after the
  /// IK, like the leg counterweight's, so the arms' static lateral shift stays in the CoM. The
  /// reaction, driven by a CoP out towards the support sole's edge, holds the arms towards the other
  /// side, which moves the CoM back towards the plan; the IK moving the torso against it took that
  /// away (kick_sim: the CoM's largest deviation rose above the no-arms run after the kick's return,
  /// and a lift hold settled further out than without arms).
  bool ik_compensation_roll = false;
  /// Time constant τ of the low-pass of the offset that the whole-body IK compensates [s], [0, 5]
  /// (on an axis with ik_compensation_pitch / ik_compensation_roll on).
  double ik_lag_s = 0.2;
  /// Throws std::invalid_argument naming the first bad field, its value and the accepted range.
  void Validate() const;
};

class ArmReaction {
 public:
  /// `stand_pose`/`stand_torso`: the pose whose lever k is computed (arms at their neutral
  /// angles in it) and its torso frame in the ground frame; `dt_s` the tick [s].
  /// Throws std::invalid_argument for a bad `config` (naming the field).
  ArmReaction(const ArmReactionConfig& config, const RobotModel& model, const JointArray& stand_pose,
              const Eigen::Isometry3d& stand_torso, double gravity_m_s2, double dt_s);
  /// Arms at rest at neutral.
  void Reset() noexcept;
  /// One tick. `zmp_error_m` = measured CoP − planned ZMP (ground frame) [m]; with `drive` false
  /// (or a non-finite error) only the return acts. Returns the (pitch, roll) offsets [rad].
  const Eigen::Vector2d& Step(const Eigen::Vector2d& zmp_error_m, bool drive) noexcept;
  /// Adds `offset` (pitch, roll) [rad] to both shoulders of `q` (roll: + moves both arms to the
  /// left), clamped to the joint limits.
  void Apply(const Eigen::Vector2d& offset, JointArray* q) const noexcept;
  /// k per axis [m per rad/s²]: ZMP shift per shoulder acceleration (x: pitch, y: roll).
  const Eigen::Vector2d& lever() const noexcept { return lever_; }
  const Eigen::Vector2d& offset() const noexcept { return offset_; }
  /// The part [rad] (pitch, roll) the whole-body IK compensates: the offset low-passed with
  /// τ = ik_lag_s on an axis whose ik_compensation_* is on, else zero.
  const Eigen::Vector2d& slow_offset() const noexcept { return slow_; }

 private:
  ArmReactionConfig config_;
  double dt_s_;
  std::array<JointLimits, kNumJoints> limits_{};
  Eigen::Vector2d lever_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d offset_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d rate_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d slow_ = Eigen::Vector2d::Zero();
};

}  // namespace naokick

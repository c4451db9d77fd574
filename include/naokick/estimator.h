#pragma once
/// @file estimator.h
/// What the engine knows of the robot each tick, from its sensors: the whole-body CoM and its
/// velocity, the centre of pressure from the FSRs, the load on each foot, the capture point,
/// and whether the robot is falling. Allocation-free. (The joint follow check reads the encoders on its own.)

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naokick/robot_model.h"
#include "naokick/robot_state.h"
#include "naokick/stance.h"

namespace naokick {

struct BalanceConfig;
struct EstimatorConfig;

/// The estimate of one tick, in the kick's ground frame [m, m/s].
struct EstimatedState {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();           ///< whole-body CoM c (x, y filtered)
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();  ///< ċ (x, y filtered; z by difference)
  Eigen::Vector3d com_tilt_filtered = Eigen::Vector3d::Zero();  ///< c from the joints and the filtered tilt (no Kalman lag)
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();           ///< centre of pressure (FSRs); the CoM when unloaded
  bool cop_valid = false;                                  ///< the feet carry more than kMinFootLoadN
  std::array<double, 2> foot_load_n{};                     ///< total FSR force per foot [N] (Side order)
  Eigen::Vector2d capture_point = Eigen::Vector2d::Zero(); ///< ξ = c + ċ/ω, ω = √(g/z_c)
  Eigen::Vector2d tilt_rad = Eigen::Vector2d::Zero();      ///< filtered torso roll, pitch
};

/// Estimates the state from the measured joints, the IMU (angles and gyro) and the FSRs:
/// - torso roll/pitch θ by a complementary filter, θ ← α(θ + ω_gyro Δt) + (1 − α) θ_IMU with
///   α = τ/(τ + Δt) (τ = tilt_filter_s), and the planned torso yaw ψ: R = R_z(ψ) R_y(pitch) R_x(roll);
///   the torso's position puts the soles the plan has on the ground on the ground;
/// - c_m = T_torso · Σ m_j (p_j + R_j ĉ_j) / M from the forward kinematics of the joints
///   (EstimatedState::com_tilt_filtered);
/// - c, ċ (x and y) by a steady-state Kalman filter on the LIPM: predicted with c̈ = ω²(c − p)
///   (p the measured CoP), corrected by c_m; gains from com_noise_m and com_accel_noise_m_s2;
/// - CoP = Σ f_i p_i / Σ f_i over the 8 FSRs at their positions in the soles.
/// Falling (latched): the raw tilt over fall_tilt_rad, or ξ more than fall_capture_margin_m
/// outside the support polygon of the feet on the ground for fall_capture_s (in consecutive
/// ticks). Released when the tilt stays below fall_release_tilt_rad with ξ inside the polygon for
/// fall_release_s: the robot is up again.
class Estimator {
 public:
  /// Total FSR force below which the feet count as unloaded [N].
  static constexpr double kMinFootLoadN = 2.0;

  Estimator(const EstimatorConfig& config, const BalanceConfig& fall, const RobotModel& model,
            const Stance& stance, double dt_s, double com_height_m, double gravity_m_s2);

  /// Forgets the history (filters, fall state).
  void Reset() noexcept;
  /// One tick's estimate, `support` the feet the plan has on the ground, `torso_yaw_rad` the
  /// planned torso yaw.
  const EstimatedState& Update(const RobotState& state, Support support, double torso_yaw_rad) noexcept;
  const EstimatedState& state() const noexcept { return est_; }
  /// A fall is detected and not yet released.
  bool falling() const noexcept { return falling_; }
  /// ω = √(g/z_c) [1/s].
  double omega() const noexcept { return omega_; }
  /// The steady-state Kalman gain [position, velocity] of the CoM filter.
  const Eigen::Vector2d& com_gain() const noexcept { return gain_; }

 private:
  const RobotModel& model_;
  const Stance& stance_;
  double dt_s_;
  double omega_;
  double tilt_alpha_;
  double tilt_limit_rad_;
  double capture_margin_m_;
  int capture_ticks_;
  double release_tilt_rad_;
  int release_ticks_;
  Eigen::Vector2d gain_ = Eigen::Vector2d::Zero();
  EstimatedState est_;
  bool have_prev_ = false;
  int capture_lost_ticks_ = 0;
  int calm_ticks_ = 0;
  bool falling_ = false;
};

}  // namespace naokick

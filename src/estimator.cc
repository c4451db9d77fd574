#include "naokick/estimator.h"

#include <algorithm>
#include <cmath>

#include "naokick/kick_engine_config.h"

namespace naokick {
namespace {

// Steady-state Kalman gain of x = [c, ċ], x_{k+1} = A x_k + G a_k + G w (w ~ N(0, σ_a²)),
// z = c + v (v ~ N(0, σ_c²)): the Riccati recursion iterated to convergence.
Eigen::Vector2d SteadyStateGain(double dt, double sigma_c, double sigma_a) {
  Eigen::Matrix2d a;
  a << 1.0, dt, 0.0, 1.0;
  const Eigen::Vector2d g(0.5 * dt * dt, dt);
  const Eigen::Matrix2d q = g * g.transpose() * sigma_a * sigma_a;
  const double r = sigma_c * sigma_c;
  Eigen::Matrix2d p = Eigen::Matrix2d::Identity() * r;
  Eigen::Vector2d k = Eigen::Vector2d::Zero();
  for (int i = 0; i < 100000; ++i) {
    const Eigen::Matrix2d prior = a * p * a.transpose() + q;
    const Eigen::Vector2d k_next = prior.col(0) / (prior(0, 0) + r);
    p = prior - k_next * prior.row(0);
    const bool done = (k_next - k).norm() < 1e-14;
    k = k_next;
    if (done) break;
  }
  return k;
}

}  // namespace

Estimator::Estimator(const EstimatorConfig& config, const BalanceConfig& fall, const RobotModel& model,
                     const Stance& stance, double dt_s, double com_height_m, double gravity_m_s2)
    : model_(model),
      stance_(stance),
      dt_s_(dt_s),
      omega_(std::sqrt(gravity_m_s2 / com_height_m)),
      tilt_alpha_(config.tilt_filter_s / (config.tilt_filter_s + dt_s)),
      tilt_limit_rad_(fall.fall_tilt_rad),
      capture_margin_m_(fall.fall_capture_margin_m),
      capture_ticks_(std::max(1, static_cast<int>(std::lround(fall.fall_capture_s / dt_s)))),
      release_tilt_rad_(config.fall_release_tilt_rad),
      release_ticks_(std::max(1, static_cast<int>(std::lround(config.fall_release_s / dt_s)))),
      gain_(SteadyStateGain(dt_s, config.com_noise_m, config.com_accel_noise_m_s2)) {}

void Estimator::Reset() noexcept {
  have_prev_ = false;
  capture_lost_ticks_ = 0;
  calm_ticks_ = 0;
  falling_ = false;
  est_ = EstimatedState{};
}

const EstimatedState& Estimator::Update(const RobotState& state, Support support, double torso_yaw_rad) noexcept {
  const Eigen::Vector2d imu = state.imu_rpy_rad.head<2>();
  est_.tilt_rad = have_prev_ ? Eigen::Vector2d(tilt_alpha_ * (est_.tilt_rad + state.gyro_rad_s.head<2>() * dt_s_) +
                                               (1.0 - tilt_alpha_) * imu)
                             : imu;
  RobotModel::LinkPoses poses;
  model_.ForwardKinematics(state.joint_angles_rad, &poses);
  const Eigen::Vector3d com_torso = model_.CenterOfMass(poses);
  // the torso in the ground frame: rotated by the filtered tilt and the planned yaw, placed so
  // that the soles on the ground are where the plan has them.
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(torso_yaw_rad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(est_.tilt_rad.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(est_.tilt_rad.x(), Eigen::Vector3d::UnitX())).toRotationMatrix();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  int n = 0;
  for (Side s : {Side::kLeft, Side::kRight}) {
    if (support != Support::kBoth && support != Stance::Only(s)) continue;
    const Eigen::Isometry3d& sole_t = poses[static_cast<std::size_t>(model_.sole_link(s))];
    offset += stance_.ground_sole(s).translation() - t.linear() * sole_t.translation();
    ++n;
  }
  t.translation() = offset / n;
  const Eigen::Vector3d com_prev = est_.com_tilt_filtered;
  const Eigen::Vector3d com_measured = t * com_torso;
  est_.com_tilt_filtered = com_measured;

  double total = 0.0;
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();
  est_.foot_load_n = {0.0, 0.0};
  for (int i = 0; i < kNumFsr; ++i) {
    const Side s = i < 4 ? Side::kLeft : Side::kRight;
    const double f = std::max(0.0, state.fsr_n[static_cast<std::size_t>(i)]);
    const Eigen::Isometry3d& sole_t = poses[static_cast<std::size_t>(model_.sole_link(s))];
    const Eigen::Vector2d& xy = model_.fsr_xy(s)[static_cast<std::size_t>(i % 4)];  // sole frame
    const Eigen::Vector3d p = t * (sole_t * Eigen::Vector3d(xy.x(), xy.y(), 0.0));
    cop += f * p.head<2>();
    total += f;
    est_.foot_load_n[static_cast<std::size_t>(s)] += f;
  }
  est_.cop_valid = total > kMinFootLoadN;
  est_.cop = est_.cop_valid ? Eigen::Vector2d(cop / total) : com_measured.head<2>();

  if (!have_prev_) {
    est_.com = com_measured;
    est_.com_velocity.setZero();
  } else {
    // LIPM prediction with the measured CoP, then the correction by this tick's CoM.
    const Eigen::Vector2d acc = est_.cop_valid ? Eigen::Vector2d(omega_ * omega_ * (est_.com.head<2>() - est_.cop))
                                               : Eigen::Vector2d::Zero();
    const Eigen::Vector2d c_pred = est_.com.head<2>() + dt_s_ * est_.com_velocity.head<2>() + 0.5 * dt_s_ * dt_s_ * acc;
    const Eigen::Vector2d v_pred = est_.com_velocity.head<2>() + dt_s_ * acc;
    const Eigen::Vector2d innovation = com_measured.head<2>() - c_pred;
    est_.com.head<2>() = c_pred + gain_(0) * innovation;
    est_.com_velocity.head<2>() = v_pred + gain_(1) * innovation;
    est_.com.z() = com_measured.z();
    est_.com_velocity.z() = (com_measured.z() - com_prev.z()) / dt_s_;
  }
  have_prev_ = true;

  est_.capture_point = est_.com.head<2>() + est_.com_velocity.head<2>() / omega_;
  const double margin = stance_.polygon(support).SignedDistance(est_.capture_point);
  capture_lost_ticks_ = margin < -capture_margin_m_ ? capture_lost_ticks_ + 1 : 0;
  const double tilt = std::max(std::abs(imu.x()), std::abs(imu.y()));
  if (tilt > tilt_limit_rad_ || capture_lost_ticks_ >= capture_ticks_) falling_ = true;
  if (falling_) {
    calm_ticks_ = tilt < release_tilt_rad_ && margin >= 0.0 ? calm_ticks_ + 1 : 0;
    if (calm_ticks_ >= release_ticks_) {
      falling_ = false;
      calm_ticks_ = 0;
      capture_lost_ticks_ = 0;
    }
  }
  return est_;
}

}  // namespace naokick

#include "naokick/preview_controller.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace naokick {
namespace internal {
namespace {

[[noreturn]] void RefuseField(const char* field, double value, const char* range) {
  std::ostringstream msg;
  msg.precision(10);
  msg << "PreviewControllerConfig." << field << " = " << value << " is out of range; accepted "
      << range;
  throw std::invalid_argument(msg.str());
}

// lo < v <= hi, false for NaN.
bool InHalfOpen(double v, double lo, double hi) { return v > lo && v <= hi; }

bool AllFinite(const Eigen::Vector2d& v) noexcept { return std::isfinite(v.x()) && std::isfinite(v.y()); }

}  // namespace

/// One step of the Riccati difference equation in Joseph form,
///   P⁺ = (A − BK)ᵀ P (A − BK) + KᵀRK + Qc,  K = (R + BᵀPB)⁻¹ BᵀPA,
/// algebraically equal to eq. (3.21)'s right-hand side but a sum of positive semidefinite terms,
/// so the iteration does not lose precision to the cancellation in AᵀPA − AᵀPB(…)⁻¹BᵀPA.
template <int Dim>
Eigen::Matrix<double, Dim, Dim> RiccatiStep(const Eigen::Matrix<double, Dim, Dim>& p,
                                            const Eigen::Matrix<double, Dim, Dim>& a,
                                            const Eigen::Matrix<double, Dim, 1>& b,
                                            const Eigen::Matrix<double, Dim, Dim>& qc, double r) {
  const double s = r + b.dot(p * b);
  const Eigen::Matrix<double, 1, Dim> k = (b.transpose() * p * a) / s;
  const Eigen::Matrix<double, Dim, Dim> ac = a - b * k;
  Eigen::Matrix<double, Dim, Dim> next = ac.transpose() * p * ac + r * k.transpose() * k + qc;
  return 0.5 * (next + next.transpose());
}

/// Iterates RiccatiStep from P₀ = Qc until ‖P⁺ − P‖_F ≤ tol ‖P⁺‖_F. Returns the iteration count;
/// throws std::runtime_error naming `what` if the budget runs out or P turns non-finite.
template <int Dim>
int SolveDare(const Eigen::Matrix<double, Dim, Dim>& a, const Eigen::Matrix<double, Dim, 1>& b,
              const Eigen::Matrix<double, Dim, Dim>& qc, double r, int max_iterations,
              double tolerance, const char* what, Eigen::Matrix<double, Dim, Dim>* p) {
  *p = qc;
  double change = std::numeric_limits<double>::infinity();
  for (int it = 1; it <= max_iterations; ++it) {
    const Eigen::Matrix<double, Dim, Dim> next = RiccatiStep<Dim>(*p, a, b, qc, r);
    if (!next.allFinite()) break;
    change = (next - *p).norm() / next.norm();
    *p = next;
    if (change <= tolerance) return it;
  }
  std::ostringstream msg;
  msg.precision(3);
  msg << "PreviewController: the " << what << " Riccati iteration did not converge within "
      << "max_iterations = " << max_iterations << " (last relative change " << change
      << ", tolerance " << tolerance << "); raise max_iterations/tolerance or change q, r, dt_s";
  throw std::runtime_error(msg.str());
}

}  // namespace internal

void PreviewControllerConfig::Validate() const {
  using internal::InHalfOpen;
  using internal::RefuseField;
  if (!InHalfOpen(com_height_m, 0.05, 2.0)) RefuseField("com_height_m", com_height_m, "(0.05, 2] m");
  if (!InHalfOpen(dt_s, 0.0, 0.1)) RefuseField("dt_s", dt_s, "(0, 0.1] s");
  if (!InHalfOpen(q, 0.0, 1e12)) RefuseField("q", q, "(0, 1e12]");
  if (!InHalfOpen(r, 0.0, 1e12)) RefuseField("r", r, "(0, 1e12]");
  if (!InHalfOpen(gravity_m_s2, 0.0, 100.0)) {
    RefuseField("gravity_m_s2", gravity_m_s2, "(0, 100] m/s^2");
  }
  const double steps = std::round(horizon_s / dt_s);
  if (!(steps >= 1.0 && steps <= PreviewController::kMaxPreview)) {
    std::ostringstream msg;
    msg.precision(10);
    msg << "PreviewControllerConfig.horizon_s = " << horizon_s << " is out of range; accepted "
        << "round(horizon_s / dt_s) in [1, " << PreviewController::kMaxPreview
        << "] preview steps, i.e. horizon_s in [" << 0.5 * dt_s << ", "
        << (PreviewController::kMaxPreview + 0.5) * dt_s << ") s for dt_s = " << dt_s;
    throw std::invalid_argument(msg.str());
  }
  if (!(max_iterations >= 1 && max_iterations <= 100000000)) {
    RefuseField("max_iterations", max_iterations, "[1, 1e8]");
  }
  if (!InHalfOpen(tolerance, 0.0, 1e-3)) RefuseField("tolerance", tolerance, "(0, 1e-3]");
}

PreviewController::PreviewController(const PreviewControllerConfig& config) : config_(config) {
  config_.Validate();
  n_ = static_cast<int>(std::round(config_.horizon_s / config_.dt_s));
  const double dt = config_.dt_s;
  // eq. (3.16): cart-table model discretised with a zero-order hold on the jerk
  a_ << 1.0, dt, 0.5 * dt * dt,
        0.0, 1.0, dt,
        0.0, 0.0, 1.0;
  b_ << dt * dt * dt / 6.0, 0.5 * dt * dt, dt;
  c_ << 1.0, 0.0, -config_.com_height_m / config_.gravity_m_s2;
  SolvePlain();
  if (config_.integral) SolveIntegral();
  window_.fill(Eigen::Vector2d::Zero());
  (void)Reset(Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
}

void PreviewController::SolvePlain() {
  const double q = config_.q;
  const double r = config_.r;
  const Eigen::Matrix3d qc = c_.transpose() * q * c_;
  iterations_ = internal::SolveDare<3>(a_, b_, qc, r, config_.max_iterations, config_.tolerance,
                                       "plain", &p_);
  const double s = r + b_.dot(p_ * b_);
  k_ = (b_.transpose() * p_ * a_) / s;  // eq. (3.19)
  // eq. (3.20): f_i = s⁻¹ Bᵀ X_i with X_1 = CᵀQ, X_{i+1} = (A − BK)ᵀ X_i
  const Eigen::Matrix3d ac_t = (a_ - b_ * k_).transpose();
  Eigen::Vector3d xi = c_.transpose() * q;
  f_.fill(0.0);
  for (int i = 0; i < n_; ++i) {
    f_[static_cast<std::size_t>(i)] = b_.dot(xi) / s;
    xi = ac_t * xi;
  }
}

void PreviewController::SolveIntegral() {
  const double q = config_.q;
  const double r = config_.r;
  // augmented increment system X = [e, Δx], Ã = [[1, CA], [0, A]], B̃ = [CB; B]
  Eigen::Matrix4d at = Eigen::Matrix4d::Zero();
  at(0, 0) = 1.0;
  at.block<1, 3>(0, 1) = c_ * a_;
  at.block<3, 3>(1, 1) = a_;
  Eigen::Vector4d bt;
  bt(0) = c_.dot(b_);
  bt.tail<3>() = b_;
  Eigen::Matrix4d qt = Eigen::Matrix4d::Zero();
  qt(0, 0) = q;
  iterations_aug_ = internal::SolveDare<4>(at, bt, qt, r, config_.max_iterations,
                                           config_.tolerance, "integral (augmented)", &p_aug_);
  const double s = r + bt.dot(p_aug_ * bt);
  const Eigen::RowVector4d kt = (bt.transpose() * p_aug_ * at) / s;
  // Ã [1 0 0 0]ᵀ = [1 0 0 0]ᵀ, so the first entry of K̃ is G_I and the rest is G_x
  g_i_ = kt(0);
  g_x_ = kt.tail<3>();
  const Eigen::Matrix4d ac_t = (at - bt * kt).transpose();
  Eigen::Vector4d xj = p_aug_.col(0);  // P̃ [1 0 0 0]ᵀ
  g_d_.fill(0.0);
  for (int j = 0; j < n_; ++j) {
    g_d_[static_cast<std::size_t>(j)] = -bt.dot(xj) / s;
    xj = ac_t * xj;
  }
}

double PreviewController::preview_gain(int i) const noexcept {
  return (i >= 1 && i <= n_) ? f_[static_cast<std::size_t>(i - 1)] : 0.0;
}

double PreviewController::integral_preview_gain(int j) const noexcept {
  return (j >= 1 && j <= n_) ? g_d_[static_cast<std::size_t>(j - 1)] : 0.0;
}

Eigen::Vector2d PreviewController::zmp() const noexcept { return (c_ * x_).transpose(); }

Eigen::Vector2d PreviewController::Preview(int i) const noexcept {
  const int clamped = i < 0 ? 0 : (i > n_ ? n_ : i);
  return window_[static_cast<std::size_t>((head_ + clamped) % (n_ + 1))];
}

bool PreviewController::Reset(const Eigen::Vector2d& com_m, const Eigen::Vector2d& zmp_ref_m) noexcept {
  bool ok = true;
  Eigen::Vector2d com = x_.row(0).transpose();
  Eigen::Vector2d ref;
  for (int axis = 0; axis < 2; ++axis) {
    if (std::isfinite(com_m(axis))) {
      com(axis) = com_m(axis);
    } else {
      ok = false;
    }
    if (std::isfinite(zmp_ref_m(axis))) {
      ref(axis) = zmp_ref_m(axis);
    } else {
      ref(axis) = com(axis);
      ok = false;
    }
  }
  x_.setZero();
  x_.row(0) = com.transpose();
  u_.setZero();
  head_ = 0;
  for (int i = 0; i <= n_; ++i) window_[static_cast<std::size_t>(i)] = ref;
  InitIntegralState();
  return ok;
}

void PreviewController::InitIntegralState() noexcept {
  error_sum_.setZero();
  if (!config_.integral) return;
  // choose the error sum so that u_k = 0 at the current state and window: the incremental
  // controller started from rest (u_{-1} = 0, Δx = 0); the next Step() adds e_k itself
  Eigen::Vector2d gd_ref = Eigen::Vector2d::Zero();
  for (int j = 1; j <= n_; ++j) {
    const double gd = g_d_[static_cast<std::size_t>(j - 1)];
    gd_ref += gd * Preview(j);
  }
  const Eigen::Vector2d e_now = zmp() - Preview(0);
  const Eigen::Vector2d gx_x = (g_x_ * x_).transpose();
  error_sum_ = -(gx_x + gd_ref) / g_i_ - e_now;
}

bool PreviewController::PushReference(const Eigen::Vector2d& zmp_ref_m) noexcept {
  const Eigen::Vector2d last = Preview(n_);
  Eigen::Vector2d next = zmp_ref_m;
  bool ok = true;
  for (int axis = 0; axis < 2; ++axis) {
    if (!std::isfinite(next(axis))) {
      next(axis) = last(axis);
      ok = false;
    }
  }
  // the slot of p_ref(k) becomes the slot of p_ref(k+1+N)
  window_[static_cast<std::size_t>(head_)] = next;
  head_ = (head_ + 1) % (n_ + 1);
  return ok;
}

bool PreviewController::FillReference(const Eigen::Vector2d& zmp_ref_m) noexcept {
  if (!internal::AllFinite(zmp_ref_m)) return false;
  for (int i = 0; i <= n_; ++i) window_[static_cast<std::size_t>(i)] = zmp_ref_m;
  return true;
}

Eigen::Vector2d PreviewController::ControlInput() const noexcept {
  // Σ_{i=1..N} gain_i p_ref(k+i), walking the ring buffer in its two contiguous pieces
  const std::array<double, kMaxPreview>& gains = config_.integral ? g_d_ : f_;
  Eigen::Vector2d preview = Eigen::Vector2d::Zero();
  const int size = n_ + 1;
  int slot = head_ + 1 == size ? 0 : head_ + 1;
  for (int i = 0; i < n_; ++i) {
    preview += gains[static_cast<std::size_t>(i)] * window_[static_cast<std::size_t>(slot)];
    slot = slot + 1 == size ? 0 : slot + 1;
  }
  if (!config_.integral) {
    return -(k_ * x_).transpose() + preview;  // eq. (3.18)
  }
  return -g_i_ * error_sum_ - (g_x_ * x_).transpose() - preview;
}

bool PreviewController::Step() noexcept {
  const Eigen::Vector2d saved_sum = error_sum_;
  if (config_.integral) error_sum_ += zmp() - Preview(0);
  const Eigen::Vector2d u = ControlInput();
  const Eigen::Matrix<double, 3, 2> next = a_ * x_ + b_ * u.transpose();
  if (!u.allFinite() || !next.allFinite() || !error_sum_.allFinite()) {
    error_sum_ = saved_sum;
    u_.setZero();
    return false;
  }
  u_ = u;
  x_ = next;
  return true;
}

bool PreviewController::SetState(Axis axis, const Eigen::Vector3d& state) noexcept {
  if (!state.allFinite()) return false;
  x_.col(static_cast<int>(axis)) = state;
  return true;
}

}  // namespace naokick

#include "naokick/ball_filter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "config_check.h"

namespace naokick {

using detail::In;
using detail::Require;

namespace {

// the planner re-plans for a ball that moved more than this (KickPlan::replans) [m]
constexpr double kReplanM = 1e-4;
// a spread below this is a clean ball (the sums of identical positions leave ulps) [m]
constexpr double kCleanM = 1e-6;
// the window's slope counts as motion beyond this many standard errors (a still ball with noise
// reads so on a fraction exp(−25/2) ≈ 4e-6 of the ticks; at 3 it was 1 %, and every such tick
// moved the estimate to the noisier end of the line: the ±120° kicks erred more)
constexpr double kSlopeSigmas = 5.0;
// a noisy ball's moves are judged on a σ̂ of at least this many positions (from 3, a small σ̂ by
// chance made ordinary positions look far, and the window restarted again and again)
constexpr int kMinNoisyPositions = 10;

}  // namespace

void BallFilterConfig::Validate() const {
  Require(In(dt_s, 0.0, 0.1) && dt_s > 0.0, "ball_filter.dt_s", dt_s, "(0, 0.1] s");
  const double max_window = BallFilter::kMaxWindowTicks * dt_s;
  if (!In(window_s, dt_s - 1e-12, max_window + 1e-12)) {
    char range[96];
    std::snprintf(range, sizeof(range), "[dt_s, %d dt_s] = [%g, %g] s", BallFilter::kMaxWindowTicks, dt_s, max_window);
    Require(false, "ball_filter.window_s", window_s, range);
  }
  Require(In(replan_sigmas, 1.0, 10.0), "ball_filter.replan_sigmas", replan_sigmas, "[1, 10]");
  Require(In(move_sigmas, 1.0, 10.0), "ball_filter.move_sigmas", move_sigmas, "[1, 10]");
  Require(In(freeze_swing_back, 0.0, 1.0), "ball_filter.freeze_swing_back", freeze_swing_back, "[0, 1]");
}

BallFilter::BallFilter(const BallFilterConfig& config) : config_(config) {
  config_.Validate();
  window_ticks_ = std::clamp(static_cast<int>(std::lround(config_.window_s / config_.dt_s)), 1, kMaxWindowTicks);
  Reset();
}

void BallFilter::Reset() noexcept {
  next_ = 0;
  size_ = 0;
  mean_.setZero();
  sigma_ = 0.0;
  planned_.setConstant(std::numeric_limits<double>::quiet_NaN());
  have_planned_ = false;
  pending_ = false;
  moves_ = 0;
}

void BallFilter::Push(const Eigen::Vector2d& p) noexcept {
  ring_[static_cast<std::size_t>(next_)] = p;
  next_ = (next_ + 1) % window_ticks_;
  if (size_ < window_ticks_) ++size_;
}

void BallFilter::Restart(const Eigen::Vector2d* positions, int count) noexcept {
  next_ = 0;
  size_ = 0;
  for (int i = 0; i < count; ++i) Push(positions[i]);
  Statistics();
}

// The window's positions oldest first at t = 0 .. n−1 [ticks]: the least-squares line
// p(t) = m + v (t − t̄), its residual spread σ̂ (pooled over both coordinates, n − 2 degrees of
// freedom each), and the estimate of now: the line at t = n − 1 when its slope is significant
// (|v| > kSlopeSigmas · σ̂ / √S_tt: the ball moves), else the mean (a still ball).
void BallFilter::Statistics() noexcept {
  const int n = size_;
  const int oldest = size_ < window_ticks_ ? 0 : next_;
  const auto at = [&](int i) -> const Eigen::Vector2d& {
    return ring_[static_cast<std::size_t>((oldest + i) % window_ticks_)];
  };
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) sum += at(i);
  mean_ = sum / n;
  estimate_ = mean_;
  velocity_.setZero();
  sigma_ = 0.0;
  standard_error_ = 0.0;
  if (n < 3) return;
  const double t_mean = 0.5 * (n - 1);
  double stt = 0.0;
  Eigen::Vector2d stp = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    const double dt = i - t_mean;
    stt += dt * dt;
    stp += dt * (at(i) - mean_);
  }
  const Eigen::Vector2d v = stp / stt;  // [m/tick]
  double ss = 0.0;
  for (int i = 0; i < n; ++i) ss += (at(i) - mean_ - (i - t_mean) * v).squaredNorm();
  sigma_ = std::sqrt(ss / (2.0 * (n - 2)));
  const double se_v = sigma_ / std::sqrt(stt);
  if (v.norm() > kSlopeSigmas * se_v) {
    velocity_ = v;
    estimate_ = mean_ + t_mean * v;
    standard_error_ = sigma_ * std::sqrt(1.0 / n + t_mean * t_mean / stt);
  } else {
    standard_error_ = sigma_ / std::sqrt(static_cast<double>(n));
  }
}

void BallFilter::MoveTo(const Eigen::Vector2d& p) noexcept {
  if (have_planned_) ++moves_;
  planned_ = p;
  have_planned_ = true;
}

void BallFilter::Observe(const Eigen::Vector2d& z) noexcept {
  if (!z.allFinite()) return;
  if (!config_.enabled) {
    MoveTo(z);
    return;
  }
  if (!have_planned_) {
    Restart(&z, 1);
    MoveTo(z);
    return;
  }
  // a moved ball: far from where the window says it is now (judged once it has a spread)
  const double far = config_.move_sigmas * sigma_ + kReplanM;
  const Eigen::Vector2d predicted = estimate_ + velocity_;
  if (size_ >= 3 && (z - predicted).norm() > far && (sigma_ < kCleanM || size_ >= kMinNoisyPositions)) {
    if (sigma_ < kCleanM) {  // a clean ball moved: take it at once
      pending_ = false;
      Restart(&z, 1);
      MoveTo(z);
      return;
    }
    if (pending_ && (z - pending_position_).norm() <= far) {  // confirmed by a second far position
      const Eigen::Vector2d both[2] = {pending_position_, z};
      pending_ = false;
      Restart(both, 2);
      MoveTo(mean_);
      return;
    }
    pending_ = true;  // an outlier until the next position says otherwise
    pending_position_ = z;
    return;
  }
  pending_ = false;
  Push(z);
  Statistics();
  // the estimate moved more than its own noise (or than the planner's threshold for a clean ball)
  if ((estimate_ - planned_).norm() > std::max(kReplanM, config_.replan_sigmas * standard_error_)) MoveTo(estimate_);
}

}  // namespace naokick

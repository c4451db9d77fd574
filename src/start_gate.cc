#include "naokick/start_gate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "config_check.h"

namespace naokick {

using detail::In;
using detail::Require;

void StartGateConfig::Validate() const {
  Require(In(dt_s, 0.0, 0.1) && dt_s > 0.0, "gate.dt_s", dt_s, "(0, 0.1] s");
  Require(In(calm_gyro_rad_s, 0.0, 10.0) && calm_gyro_rad_s > 0.0, "gate.calm_gyro_rad_s", calm_gyro_rad_s,
          "(0, 10] rad/s");
  Require(In(calm_s, 0.0, 2.0), "gate.calm_s", calm_s, "[0, 2] s");
  const double max_window = StartGate::kMaxWindowTicks * dt_s;
  if (!(In(ball_window_s, 2.0 * dt_s - 1e-12, max_window + 1e-12))) {
    char range[96];
    std::snprintf(range, sizeof(range), "[2 dt_s, %d dt_s] = [%g, %g] s", StartGate::kMaxWindowTicks, 2.0 * dt_s,
                  max_window);
    Require(false, "gate.ball_window_s", ball_window_s, range);
  }
  Require(In(ball_still_m_s, 0.0, 2.0) && ball_still_m_s > 0.0, "gate.ball_still_m_s", ball_still_m_s,
          "(0, 2] m/s");
  Require(In(max_wait_s, 0.0, 30.0), "gate.max_wait_s", max_wait_s, "[0, 30] s");
}

StartGate::StartGate(const StartGateConfig& config) : config_(config) {
  config_.Validate();
  calm_ticks_needed_ = static_cast<int>(std::lround(config_.calm_s / config_.dt_s));
  window_ticks_ = static_cast<int>(std::lround(config_.ball_window_s / config_.dt_s));
  if (window_ticks_ < 2) window_ticks_ = 2;
  if (window_ticks_ > kMaxWindowTicks) window_ticks_ = kMaxWindowTicks;
  Reset();
}

void StartGate::Reset() noexcept {
  tick_ = 0;
  calm_run_ = 0;
  gyro_rad_s_ = 0.0;
  ring_next_ = 0;
  ring_size_ = 0;
  ball_speed_m_s_ = 0.0;
  waiting_ = false;
  checked_ = false;
  waiting_id_ = 0;
  wait_ticks_ = 0;
}

void StartGate::Observe(const Eigen::Vector3d& gyro_rad_s, const Eigen::Vector2d& ball_m) noexcept {
  ++tick_;
  // a wait lasts over consecutive checked ticks only
  if (!checked_) waiting_ = false;
  checked_ = false;
  gyro_rad_s_ = gyro_rad_s.allFinite() ? gyro_rad_s.norm() : std::numeric_limits<double>::infinity();
  calm_run_ = gyro_rad_s_ < config_.calm_gyro_rad_s ? calm_run_ + 1 : 0;
  if (ball_m.allFinite()) {
    ring_[static_cast<std::size_t>(ring_next_)] = Sample{tick_, ball_m};
    ring_next_ = (ring_next_ + 1) % kMaxWindowTicks;
    if (ring_size_ < kMaxWindowTicks) ++ring_size_;
  }
  FitBallSpeed();
}

// v = Σ (t_i − t̄)(p_i − p̄) / Σ (t_i − t̄)² over the positions of the last window_ticks_ ticks.
void StartGate::FitBallSpeed() noexcept {
  int n = 0;
  double t_sum = 0.0;
  Eigen::Vector2d p_sum = Eigen::Vector2d::Zero();
  for (int k = 0; k < ring_size_; ++k) {
    const Sample& s = ring_[static_cast<std::size_t>((ring_next_ - 1 - k + kMaxWindowTicks) % kMaxWindowTicks)];
    if (s.tick <= tick_ - window_ticks_) break;  // older than the window (the ring is in tick order)
    ++n;
    t_sum += static_cast<double>(s.tick - tick_);
    p_sum += s.ball;
  }
  if (n < 2) {
    ball_speed_m_s_ = 0.0;  // no evidence of motion
    return;
  }
  const double t_mean = t_sum / n;
  const Eigen::Vector2d p_mean = p_sum / n;
  double stt = 0.0;
  Eigen::Vector2d stp = Eigen::Vector2d::Zero();
  for (int k = 0; k < n; ++k) {
    const Sample& s = ring_[static_cast<std::size_t>((ring_next_ - 1 - k + kMaxWindowTicks) % kMaxWindowTicks)];
    const double dt = static_cast<double>(s.tick - tick_) - t_mean;
    stt += dt * dt;
    stp += dt * (s.ball - p_mean);
  }
  ball_speed_m_s_ = stt > 0.0 ? (stp / stt).norm() / config_.dt_s : 0.0;
}

WaitReason StartGate::blocking() const noexcept {
  if (!config_.enabled) return WaitReason::kNone;
  // calm: every tick of the last calm_s (or, right after a reset, every tick seen so far)
  const std::int64_t needed = std::min<std::int64_t>(calm_ticks_needed_, tick_);
  const bool calm = calm_run_ >= needed && (needed > 0 || gyro_rad_s_ < config_.calm_gyro_rad_s);
  const bool still = ball_speed_m_s_ < config_.ball_still_m_s;
  const int bits = (calm ? 0 : static_cast<int>(WaitReason::kRobotSwaying)) |
                   (still ? 0 : static_cast<int>(WaitReason::kBallRolling));
  return static_cast<WaitReason>(bits);
}

StartGate::Verdict StartGate::Check(std::uint32_t id) noexcept {
  const bool continuing = waiting_ && id == waiting_id_;
  checked_ = true;
  if (!continuing) {
    waiting_ = true;
    waiting_id_ = id;
    wait_ticks_ = 0;
  }
  if (blocking() == WaitReason::kNone) {
    waiting_ = false;
    return Verdict::kPass;
  }
  const int max_wait_ticks = static_cast<int>(std::lround(config_.max_wait_s / config_.dt_s));
  if (wait_ticks_ >= max_wait_ticks) {
    waiting_ = false;
    return Verdict::kGiveUp;
  }
  ++wait_ticks_;
  return Verdict::kWait;
}

}  // namespace naokick

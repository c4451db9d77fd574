#pragma once
/// @file ball_filter.h
/// The ball the kick is planned for, from the requests' ball positions as perception gives them
/// (late and noisy, issue 13): the planned ball moves only when the ball moved more than the
/// noise explains, so a noisy position does not make the swing-back foot jitter; and the engine
/// freezes it once it can no longer re-plan safely.

#include <array>
#include <cstdint>

#include <Eigen/Core>

namespace naokick {

/// How the planned ball follows the requests' ball positions.
///
/// The filter fits a line to the positions of the last window_s (a sliding window): its residual
/// spread σ̂ (pooled over both coordinates) is the noise. The estimate of now, e, is the window's
/// mean for a still ball, or the line at the newest position when its slope is significant
/// (more than 5 standard errors: the ball rolls, and the mean would lag). The planned
/// ball b moves to e when |e − b| exceeds replan_sigmas standard errors of e (it moved more than
/// the noise explains) or 0.1 mm (the planner's own re-plan threshold). A position farther than
/// move_sigmas · σ̂ (+ 0.1 mm) from the prediction is a moved ball (a teleport, a kick): with
/// σ̂ ≈ 0 (a clean ball) it is taken at once; with noise, once the next position is far too (one
/// far position is an outlier), and the window starts again from them. So a clean ball is
/// planned for as before: a still one is b = its position, a moved one is taken the tick it
/// moves, a rolling one is followed (the line at its newest position).
struct BallFilterConfig {
  bool enabled = true;          ///< false: the planned ball is the latest position (the old behaviour)
  double window_s = 0.2;        ///< window of positions [s], [dt, kMaxWindowTicks dt]
  double replan_sigmas = 3.0;   ///< the planned ball moves beyond this many standard errors, [1, 10]
  double move_sigmas = 5.0;     ///< a position this many σ̂ from the prediction is a moved ball, [1, 10]
  /// The planned ball (and target) is frozen from this fraction of the swing back on until the
  /// kick has ended: a change later would move the foot's target in the last ticks of its swing
  /// back or the curve the foot is on, [0, 1] (1: frozen from the kick phase, as the curve is).
  double freeze_swing_back = 0.5;
  double dt_s = 0.01;           ///< tick [s], (0, 0.1]; the engine sets it from KickEngineConfig::dt_s
  /// Throws std::invalid_argument naming the first bad field (ball_filter.*) and its accepted range.
  void Validate() const;
};

/// Fixed-size, allocation-free, deterministic.
class BallFilter {
 public:
  static constexpr int kMaxWindowTicks = 100;

  /// Validates `config` (std::invalid_argument).
  explicit BallFilter(const BallFilterConfig& config);

  /// Forgets every position.
  void Reset() noexcept;

  /// One tick's ball position [m] (non-finite: none this tick; the planned ball stays).
  void Observe(const Eigen::Vector2d& ball_m) noexcept;

  /// The ball to plan for [m] (the latest position when disabled; NaN before the first).
  const Eigen::Vector2d& ball() const noexcept { return planned_; }
  /// The ball's velocity [m/s]: the window line's slope where it is significant (the ball
  /// rolls), else zero.
  Eigen::Vector2d velocity_mps() const noexcept { return velocity_ / config_.dt_s; }
  /// σ̂ of the window [m], the residual spread about its line (0 with fewer than 3 positions).
  double noise_m() const noexcept { return sigma_; }
  /// Times the planned ball moved since Reset() [1].
  std::int64_t moves() const noexcept { return moves_; }

 private:
  void Restart(const Eigen::Vector2d* positions, int count) noexcept;
  void Push(const Eigen::Vector2d& p) noexcept;
  void Statistics() noexcept;
  void MoveTo(const Eigen::Vector2d& p) noexcept;

  BallFilterConfig config_;
  int window_ticks_ = 1;
  std::array<Eigen::Vector2d, kMaxWindowTicks> ring_{};
  int next_ = 0;
  int size_ = 0;
  Eigen::Vector2d mean_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d estimate_ = Eigen::Vector2d::Zero();   // of the newest tick
  Eigen::Vector2d velocity_ = Eigen::Vector2d::Zero();   // [m/tick], zero unless significant
  double sigma_ = 0.0;
  double standard_error_ = 0.0;                          // of estimate_
  Eigen::Vector2d planned_;
  bool have_planned_ = false;
  bool pending_ = false;  // the last position was far from the window (a possible move)
  Eigen::Vector2d pending_position_ = Eigen::Vector2d::Zero();
  std::int64_t moves_ = 0;
};

}  // namespace naokick

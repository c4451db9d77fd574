#pragma once
/// @file start_gate.h
/// The start gate of a kick (issue 13): a kick request starts only when the robot is calm and the
/// ball lies still, and is given up after a bounded wait. Balance actions (lean, lift) are not
/// gated: they are what keeps a swaying robot up, and they do not touch the ball.

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "naokick/kick_phase.h"

namespace naokick {

/// When a kick may start.
///
/// Calm: the gyro magnitude |ω| stays below calm_gyro_rad_s for calm_s. Still: the speed of the
/// ball, the least-squares slope of the requests' ball positions over the last ball_window_s,
/// is below ball_still_m_s. With white position noise σ per coordinate and N = ball_window_s/Δt
/// positions, the slope's noise per axis is σ/Δt · √(12 / (N (N² − 1))): 0.021 m/s for σ = 1 cm
/// over the default 30 ticks, so a still ball with 1 cm noise reads below 0.05 m/s on 94 % of
/// the ticks (1 − exp(−½ (0.05/0.021)²)); a rolling ball at 0.05 m/s (0.13 m/s² carpet) has
/// 1 cm left to roll.
struct StartGateConfig {
  bool enabled = true;               ///< false: every kick request starts at once (the old behaviour)
  double calm_gyro_rad_s = 0.15;     ///< |gyro| below this counts as calm [rad/s], (0, 10]
  double calm_s = 0.1;               ///< calm for this long before a kick starts [s], [0, 2]
  double ball_window_s = 0.3;        ///< window of the ball-speed fit [s], [2 Δt, kMaxWindowTicks Δt]
  double ball_still_m_s = 0.05;      ///< ball speed below this counts as still [m/s], (0, 2]
  double max_wait_s = 2.5;           ///< a request that waited this long is given up [s], [0, 30]
  double dt_s = 0.01;                ///< tick [s], (0, 0.1]; the engine sets it from KickEngineConfig::dt_s
  /// Throws std::invalid_argument naming the first bad field (gate.*) and its accepted range.
  void Validate() const;
};

/// The gate's state over the ticks (fixed-size, allocation-free, deterministic).
///
/// Observe() every tick with the measured gyro and the ball of that tick's request, then, while
/// a kick request stands at the gate, Check() it. Right after construction or Reset() the gate
/// judges on the ticks it has seen: calm if every tick so far was calm, the ball's speed from
/// the positions so far, and still with fewer than two (no evidence of motion). So a request on
/// the engine's first tick starts at once; one on a later tick is judged on up to the full
/// windows. A behaviour should send the ball with its stand requests too, so that the window is
/// full when it asks for the kick (a ball that jumps holds the kick for up to ball_window_s).
class StartGate {
 public:
  /// Longest ball window [ticks].
  static constexpr int kMaxWindowTicks = 200;

  enum class Verdict : int {
    kPass = 0,  ///< calm and still: the kick may start
    kWait,      ///< not yet (blocking() says why)
    kGiveUp,    ///< it waited max_wait_s: the request is given up
  };

  /// Validates `config` (std::invalid_argument).
  explicit StartGate(const StartGateConfig& config);

  /// Forgets the history and any wait.
  void Reset() noexcept;

  /// One tick: the measured gyro [rad/s] (non-finite: counts as not calm) and the ball of this
  /// tick's request [m] (non-finite: no position this tick).
  void Observe(const Eigen::Vector3d& gyro_rad_s, const Eigen::Vector2d& ball_m) noexcept;

  /// For the kick request `id` standing at the gate on this tick (after Observe()). Its wait
  /// starts on the first tick it is checked (again after a tick without a check or with another
  /// id) and counts the ticks it is held; at max_wait_s of them it is given up.
  Verdict Check(std::uint32_t id) noexcept;

  /// What holds a kick now (kNone: nothing; always kNone when disabled).
  WaitReason blocking() const noexcept;
  /// The ball speed of the last Observe() [m/s] (0 with fewer than two positions in the window).
  double ball_speed_m_s() const noexcept { return ball_speed_m_s_; }
  /// The gyro magnitude of the last Observe() [rad/s].
  double gyro_rad_s() const noexcept { return gyro_rad_s_; }
  /// How long the request checked last has waited [s].
  double waited_s() const noexcept { return wait_ticks_ * config_.dt_s; }

 private:
  struct Sample {
    std::int64_t tick = 0;
    Eigen::Vector2d ball = Eigen::Vector2d::Zero();
  };
  void FitBallSpeed() noexcept;

  StartGateConfig config_;
  int calm_ticks_needed_ = 0;
  int window_ticks_ = 0;
  std::int64_t tick_ = 0;       // Observe() calls since Reset()
  std::int64_t calm_run_ = 0;   // consecutive calm ticks up to the last one
  double gyro_rad_s_ = 0.0;
  std::array<Sample, kMaxWindowTicks> ring_{};
  int ring_next_ = 0;
  int ring_size_ = 0;
  double ball_speed_m_s_ = 0.0;
  bool waiting_ = false;
  bool checked_ = false;        // Check() was called since the last Observe()
  std::uint32_t waiting_id_ = 0;
  int wait_ticks_ = 0;
};

}  // namespace naokick

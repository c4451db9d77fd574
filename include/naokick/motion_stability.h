#pragma once
/// @file motion_stability.h
/// Whether the body is still enough for perception to trust the camera (JointCommand::
/// motion_stable, issue 13): false while the body swings (any phase but stand, or falling) and
/// for a settling time after it stands again, until the estimated CoM velocity and the gyro
/// have been small for that long.

#include <cstdint>

namespace naokick {

struct MotionStabilityConfig {
  /// The CoM speed and the gyro must stay small this long in the stand phase [s], [0, 5].
  double settle_s = 0.3;
  /// Largest horizontal speed of the estimated CoM that counts as still [m/s], (0, 1].
  double com_speed_m_s = 0.02;
  /// Largest gyro magnitude that counts as still [rad/s], (0, 10].
  double gyro_rad_s = 0.1;
  double dt_s = 0.01;  ///< tick [s], (0, 0.1]; the engine sets it from KickEngineConfig::dt_s
  /// Throws std::invalid_argument naming the first bad field (stable.*) and its accepted range.
  void Validate() const;
};

/// Counts the consecutive still ticks in the stand phase. Fixed-size, allocation-free.
class MotionStability {
 public:
  /// Validates `config` (std::invalid_argument).
  explicit MotionStability(const MotionStabilityConfig& config);

  void Reset() noexcept { still_ticks_ = 0; }

  /// One tick: `standing` (the stand phase, not falling), the estimated CoM's horizontal speed
  /// [m/s] and the gyro magnitude [rad/s] (non-finite: not still). Returns stable().
  bool Update(bool standing, double com_speed_m_s, double gyro_rad_s) noexcept;

  /// Standing and still for settle_s (right after construction or Reset() too: the settling
  /// time counts from then).
  bool stable() const noexcept { return still_ticks_ >= needed_ticks_ && still_ticks_ > 0; }

 private:
  MotionStabilityConfig config_;
  std::int64_t needed_ticks_ = 0;
  std::int64_t still_ticks_ = 0;
};

}  // namespace naokick

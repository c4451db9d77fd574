#pragma once
/// @file joint_follow_monitor.h
/// Detects a joint that no longer follows its commands (a broken or limp motor, a blocked
/// joint): the engine then aborts the kick instead of balancing on a leg that is not there.

#include <array>
#include <cstdint>

#include "naokick/joints.h"

namespace naokick {

/// Thresholds of the joint-following check.
///
/// A position-controlled NAO joint lags its command by the actuator delay plus the servo's
/// time constant, so the measured angle of a healthy joint stays close to one of its last few
/// commands, or moves towards them. Measured in kick_sim (default plant; kicks, balance
/// scenarios and test/sim_faults.cmake's fault matrix): healthy leg joints come up to 0.06 rad
/// from the nearest of their last 5 commands (0.155 rad with a 30 ms delay, 0.51 rad with
/// 100 ms) and the arms up to 0.71 rad (their motors saturate under the arm controller's
/// steps), always closing the gap; none is reported. A limp knee in the air is reported
/// 0.16 s after it fails, a limp support knee 0.31 s after (`kick_sim --broken-joint`).
struct JointFollowConfig {
  /// false: no check (for plants whose encoders are not the commanded joints), default true.
  bool enabled = true;
  /// Tracking error above which a tick counts as "not following", for the 12 leg joints (the
  /// balance depends on them, and they move slowly enough to track closely) [rad], [0.02, 1.5].
  double leg_error_limit_rad = 0.1;
  /// The same for arms, head and hands (their motors saturate under the arm controller's
  /// steps and lag further) [rad], [0.05, 1.5].
  double error_limit_rad = 0.3;
  /// How long a joint must not follow before it is reported [s], [dt_s, 100 dt_s]: that many
  /// consecutive ticks, round(report_after_s / dt_s).
  double report_after_s = 0.05;
  /// How far back the commands the measurement is compared against reach (this tick's and the
  /// ones before it; covers the actuator delay) [s], [dt_s, 16 dt_s]: round(history_s / dt_s) commands.
  double history_s = 0.05;
  /// A joint far from its commands still counts as following while it moves towards the
  /// latest command at least this fast [rad/s], [0, 10] (a healthy joint whose motor saturates
  /// lags far behind a large step but closes the gap; a limp or blocked one does not).
  double min_speed_rad_s = 0.5;
  /// Tick period [s], (0, 0.1]; the engine sets it from KickEngineConfig::dt_s.
  double dt_s = 0.01;

  /// Throws std::invalid_argument naming the first bad field, its value and the accepted range.
  void Validate() const;
};

/// Tracking error of joint j at tick k against the last H commands u:
///   e_j(k) = min_{i = 0..H−1} |q_j(k) − u_j(k − i)|,
/// and its speed towards the latest command v_j(k) = (q_j(k) − q_j(k−1))/Δt · sgn(u_j(k) − q_j(k)).
/// A tick with e_j > error_limit and v_j < min_speed counts against the joint; a joint is "not
/// following" after report_after_s of consecutive such ticks. The report latches until Reset().
/// Real-time safe: fixed-size state, no allocation.
class JointFollowMonitor {
 public:
  /// Validates `config`; throws std::invalid_argument otherwise.
  explicit JointFollowMonitor(const JointFollowConfig& config);

  /// Forgets the command history, the counters and a latched report.
  void Reset() noexcept;

  /// Records the command sent this tick (after the check of this tick's measurement).
  void Commanded(const JointArray& command_rad) noexcept;

  /// Checks this tick's measured joint angles against the recorded commands. Returns the index
  /// (JointId) of the first joint that has not followed for report_after_s (latched), or −1.
  /// Non-finite measurements are ignored (the caller rejects such states).
  int Check(const JointArray& measured_rad) noexcept;

  /// Largest e_j of the last Check() over all joints [rad] (0 before the first command).
  double max_error_rad() const noexcept { return max_error_; }
  /// Largest e_j of the last Check() over the leg joints [rad].
  double max_leg_error_rad() const noexcept { return max_leg_error_; }
  /// The latched joint, or −1.
  int failed_joint() const noexcept { return failed_; }

 private:
  static constexpr int kMaxHistory = 16;
  JointFollowConfig config_;
  int report_ticks_ = 5;   // round(report_after_s / dt_s)
  int history_ticks_ = 5;  // round(history_s / dt_s), ≤ kMaxHistory
  std::array<JointArray, kMaxHistory> history_{};
  int stored_ = 0;  // commands in history_ (≤ history_ticks_)
  int next_ = 0;    // ring position of the next command
  std::array<int, kNumJoints> count_{};
  JointArray previous_{};   // last checked measurement
  bool have_previous_ = false;
  double max_error_ = 0.0;
  double max_leg_error_ = 0.0;
  std::array<bool, kNumJoints> is_leg_{};
  int failed_ = -1;
};

}  // namespace naokick

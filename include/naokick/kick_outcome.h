#pragma once
/// @file kick_outcome.h
/// The done signal (issue 13): which action (kick, lean or lift request) the engine is on or was
/// on last, how it stands or ended, and at which tick it ended, so that a behaviour knows when a
/// kick is over and what came of it without reading phases. Plain bookkeeping, fixed-size.

#include <cstdint>

#include "naokick/kick_phase.h"

namespace naokick {

struct JointCommand;

/// The record of the current/last action. The engine reports each step; Fill() copies the record
/// into a command.
class KickOutcomeRecord {
 public:
  /// Back to "no action" (construction, KickEngine::Reset()).
  void Reset() noexcept { *this = KickOutcomeRecord{}; }

  /// The kick request `id` waits at the start gate because of `why`.
  void Waiting(std::uint32_t id, WaitReason why) noexcept;
  /// The action of request `id` starts (its first phase).
  void Started(std::uint32_t id) noexcept;
  /// The running action will not finish (abort, fall); it ends when Standing() is called.
  void Aborted() noexcept;
  /// The engine stands again at RobotState tick `tick`, time `time_s` [s]: a running action ends
  /// finished, an aborted one ends aborted. No-op otherwise.
  void Standing(std::int64_t tick, double time_s) noexcept;
  /// The kick request `id` was refused by the planner, at `tick` / `time_s` [s].
  void Refused(std::uint32_t id, std::int64_t tick, double time_s) noexcept;
  /// The kick request `id` was given up at the start gate (still held by `why`), at `tick` / `time_s` [s].
  void GaveUp(std::uint32_t id, WaitReason why, std::int64_t tick, double time_s) noexcept;

  /// JointCommand::kick_id, outcome, end_tick, end_time_s and wait_reason.
  void Fill(JointCommand* command) const noexcept;

  KickOutcome outcome() const noexcept { return outcome_; }
  std::uint32_t id() const noexcept { return id_; }
  std::int64_t end_tick() const noexcept { return end_tick_; }

 private:
  void End(KickOutcome outcome, std::int64_t tick, double time_s) noexcept;

  std::uint32_t id_ = 0;
  KickOutcome outcome_ = KickOutcome::kNone;
  bool aborting_ = false;      // aborted, not yet standing again
  std::int64_t end_tick_ = -1;
  double end_time_s_ = 0.0;
  WaitReason wait_reason_ = WaitReason::kNone;
};

}  // namespace naokick

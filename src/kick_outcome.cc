#include "naokick/kick_outcome.h"

#include "naokick/joint_command.h"

namespace naokick {

void KickOutcomeRecord::Waiting(std::uint32_t id, WaitReason why) noexcept {
  id_ = id;
  outcome_ = KickOutcome::kWaiting;
  aborting_ = false;
  end_tick_ = -1;
  end_time_s_ = 0.0;
  wait_reason_ = why;
}

void KickOutcomeRecord::Started(std::uint32_t id) noexcept {
  id_ = id;
  outcome_ = KickOutcome::kRunning;
  aborting_ = false;
  end_tick_ = -1;
  end_time_s_ = 0.0;
  wait_reason_ = WaitReason::kNone;
}

void KickOutcomeRecord::Aborted() noexcept {
  if (outcome_ == KickOutcome::kRunning) {
    outcome_ = KickOutcome::kAborted;
    aborting_ = true;
  } else if (outcome_ == KickOutcome::kWaiting) {
    // nothing moved yet: it ends here (its tick is set by the next Standing())
    outcome_ = KickOutcome::kAborted;
    aborting_ = true;
    wait_reason_ = WaitReason::kNone;
  }
}

void KickOutcomeRecord::Standing(std::int64_t tick, double time_s) noexcept {
  if (outcome_ == KickOutcome::kRunning) {
    End(KickOutcome::kFinished, tick, time_s);
  } else if (aborting_) {
    End(KickOutcome::kAborted, tick, time_s);
  }
}

void KickOutcomeRecord::Refused(std::uint32_t id, std::int64_t tick, double time_s) noexcept {
  id_ = id;
  wait_reason_ = WaitReason::kNone;
  End(KickOutcome::kRefused, tick, time_s);
}

void KickOutcomeRecord::GaveUp(std::uint32_t id, WaitReason why, std::int64_t tick, double time_s) noexcept {
  id_ = id;
  wait_reason_ = why;
  End(KickOutcome::kGaveUp, tick, time_s);
}

void KickOutcomeRecord::End(KickOutcome outcome, std::int64_t tick, double time_s) noexcept {
  outcome_ = outcome;
  aborting_ = false;
  end_tick_ = tick;
  end_time_s_ = time_s;
}

void KickOutcomeRecord::Fill(JointCommand* c) const noexcept {
  c->kick_id = id_;
  c->outcome = outcome_;
  c->end_tick = end_tick_;
  c->end_time_s = end_time_s_;
  c->wait_reason = wait_reason_;
}

}  // namespace naokick

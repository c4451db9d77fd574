// KickOutcomeRecord: the done signal's bookkeeping (id, outcome, end tick and time, wait reason).
#include "naokick/kick_outcome.h"

#include <gtest/gtest.h>

#include "naokick/joint_command.h"

namespace naokick {
namespace {

JointCommand Filled(const KickOutcomeRecord& r) {
  JointCommand c;
  r.Fill(&c);
  return c;
}

TEST(KickOutcomeRecordTest, WaitingRunningFinished) {
  KickOutcomeRecord r;
  JointCommand c = Filled(r);
  EXPECT_EQ(c.outcome, KickOutcome::kNone);
  EXPECT_EQ(c.kick_id, 0U);
  EXPECT_EQ(c.end_tick, -1);
  r.Waiting(5, WaitReason::kBallRolling);
  c = Filled(r);
  EXPECT_EQ(c.outcome, KickOutcome::kWaiting);
  EXPECT_EQ(c.kick_id, 5U);
  EXPECT_EQ(c.wait_reason, WaitReason::kBallRolling);
  r.Started(5);
  r.Standing(200, 2.0);  // a Standing() of a running action: it finished here
  c = Filled(r);
  EXPECT_EQ(c.outcome, KickOutcome::kFinished);
  EXPECT_EQ(c.wait_reason, WaitReason::kNone);
  EXPECT_EQ(c.end_tick, 200);
  EXPECT_EQ(c.end_time_s, 2.0);
  r.Standing(300, 3.0);  // later stand ticks change nothing
  EXPECT_EQ(Filled(r).end_tick, 200);
  r.Aborted();  // nor does an abort (a fall) after the end
  EXPECT_EQ(Filled(r).outcome, KickOutcome::kFinished);
}

TEST(KickOutcomeRecordTest, AbortedEndsWhenStandingAgain) {
  KickOutcomeRecord r;
  r.Started(9);
  r.Aborted();
  JointCommand c = Filled(r);
  EXPECT_EQ(c.outcome, KickOutcome::kAborted);
  EXPECT_EQ(c.end_tick, -1) << "still returning to the stand";
  r.Standing(120, 1.2);
  c = Filled(r);
  EXPECT_EQ(c.outcome, KickOutcome::kAborted);
  EXPECT_EQ(c.end_tick, 120);
  // a waiting request that is aborted (a joint fault, a fall) ends at the next Standing()
  r.Waiting(10, WaitReason::kRobotSwaying);
  r.Aborted();
  r.Standing(130, 1.3);
  c = Filled(r);
  EXPECT_EQ(c.kick_id, 10U);
  EXPECT_EQ(c.outcome, KickOutcome::kAborted);
  EXPECT_EQ(c.end_tick, 130);
}

TEST(KickOutcomeRecordTest, RefusedAndGaveUpEndAtOnce) {
  KickOutcomeRecord r;
  r.Refused(3, 4, 0.04);
  JointCommand c = Filled(r);
  EXPECT_EQ(c.outcome, KickOutcome::kRefused);
  EXPECT_EQ(c.kick_id, 3U);
  EXPECT_EQ(c.end_tick, 4);
  r.Waiting(4, WaitReason::kSwayingAndRolling);
  EXPECT_EQ(Filled(r).end_tick, -1);
  r.GaveUp(4, WaitReason::kRobotSwaying, 260, 2.6);
  c = Filled(r);
  EXPECT_EQ(c.outcome, KickOutcome::kGaveUp);
  EXPECT_EQ(c.wait_reason, WaitReason::kRobotSwaying);
  EXPECT_EQ(c.end_tick, 260);
  EXPECT_EQ(c.end_time_s, 2.6);
  r.Reset();
  EXPECT_EQ(Filled(r).outcome, KickOutcome::kNone);
}

}  // namespace
}  // namespace naokick

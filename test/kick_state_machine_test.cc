// KickStateMachine: the phase table, durations, leg and strength choice (incl. the cross kick),
// abort paths and bad configurations.
#include "naokick/kick_state_machine.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace naokick {
namespace {

class KickStateMachineTest : public ::testing::Test {
 protected:
  KickStateMachineConfig config_;
  KickStateMachine machine_{config_};

  KickRequest Kick(double bx, double by, double tx, double ty) const {
    KickRequest r;
    r.action = KickAction::kKick;
    r.ball_m = {bx, by};
    r.target_m = {tx, ty};
    return r;
  }

  // runs to the end; returns the phases with their tick counts.
  std::vector<std::pair<Phase, int>> Run(int max_ticks = 10000) {
    std::vector<std::pair<Phase, int>> seen;
    seen.push_back({machine_.phase(), 0});
    for (int i = 0; i < max_ticks && machine_.phase() != Phase::kStand && machine_.phase() != Phase::kHold; ++i) {
      ++seen.back().second;
      if (machine_.Next()) seen.push_back({machine_.phase(), 0});
    }
    return seen;
  }
};

TEST_F(KickStateMachineTest, KickRunsThroughTheSevenPhasesInOrder) {
  const KickChoice c = machine_.Choose(Kick(0.17, -0.05, 2.0, 0.0));
  machine_.Start(KickAction::kKick, c);
  const auto seen = Run();
  const std::vector<Phase> order = {Phase::kLean,   Phase::kLift,    Phase::kSwingBack, Phase::kKick,
                                    Phase::kReturn, Phase::kPutDown, Phase::kCenter,    Phase::kStand};
  ASSERT_EQ(seen.size(), order.size());
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(seen[i].first, order[i]) << i;
  // durations: config seconds / dt; the kick phase lasts one tick per interpolation point.
  EXPECT_EQ(seen[0].second, std::lround(config_.durations.lean_s / config_.dt_s));
  EXPECT_EQ(seen[1].second, std::lround(config_.durations.lift_s / config_.dt_s));
  EXPECT_EQ(seen[2].second, std::lround(config_.durations.swing_back_s / config_.dt_s));
  EXPECT_EQ(seen[3].second, c.num_points);
  EXPECT_EQ(seen[4].second, std::lround(config_.durations.return_s / config_.dt_s));
  EXPECT_EQ(seen[5].second, std::lround(config_.durations.put_down_s / config_.dt_s));
  EXPECT_EQ(seen[6].second, std::lround(config_.durations.center_s / config_.dt_s));
  EXPECT_EQ(machine_.action(), KickAction::kStand);
}

// StretchPhase lengthens a timed phase of the running action (never shortens it below its
// nominal length), takes effect for that phase, and is forgotten at the next Start(); the
// nominal length (and KickDuration) stays as configured.
TEST_F(KickStateMachineTest, AStretchedPhaseLastsLongerUntilTheNextStart) {
  const KickChoice c = machine_.Choose(Kick(0.17, -0.05, 2.0, 0.0));
  machine_.Start(KickAction::kKick, c);
  const int nominal = machine_.NominalTicks(Phase::kReturn);
  const double duration = machine_.KickDuration(c.num_points);
  machine_.StretchPhase(Phase::kReturn, nominal + 7);
  machine_.StretchPhase(Phase::kPutDown, 1);  // shorter than nominal: stays nominal
  machine_.StretchPhase(Phase::kStand, 50);   // not timed: no effect
  EXPECT_EQ(machine_.PhaseTicks(Phase::kReturn), nominal + 7);
  EXPECT_EQ(machine_.PhaseTicks(Phase::kPutDown), machine_.NominalTicks(Phase::kPutDown));
  EXPECT_EQ(machine_.PhaseTicks(Phase::kStand), 1);
  EXPECT_DOUBLE_EQ(machine_.KickDuration(c.num_points), duration);
  const auto seen = Run();
  ASSERT_EQ(seen[4].first, Phase::kReturn);
  EXPECT_EQ(seen[4].second, nominal + 7);
  EXPECT_EQ(seen[5].second, machine_.NominalTicks(Phase::kPutDown));
  machine_.Start(KickAction::kKick, c);
  EXPECT_EQ(machine_.PhaseTicks(Phase::kReturn), nominal);
}

TEST_F(KickStateMachineTest, BalanceActionsEndInHold) {
  machine_.Start(KickAction::kLean, KickChoice{});
  auto seen = Run();
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[1].first, Phase::kHold);
  EXPECT_FALSE(machine_.FootInAir());
  machine_.Start(KickAction::kLift, KickChoice{});
  seen = Run();
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[1].first, Phase::kLift);
  EXPECT_EQ(seen[2].first, Phase::kHold);
  EXPECT_TRUE(machine_.FootInAir());
  // holding never ends by itself.
  for (int i = 0; i < 1000; ++i) EXPECT_FALSE(machine_.Next());
}

TEST_F(KickStateMachineTest, LegChoiceByBallSideAndTarget) {
  // ball clearly right / left → that leg.
  EXPECT_EQ(machine_.Choose(Kick(0.17, -0.05, 2.0, 0.0)).kick_side, Side::kRight);
  EXPECT_EQ(machine_.Choose(Kick(0.17, 0.05, 2.0, 0.0)).kick_side, Side::kLeft);
  // central ball: target right → left leg, target left → right leg.
  EXPECT_EQ(machine_.Choose(Kick(0.17, 0.0, 2.0, -1.0)).kick_side, Side::kLeft);
  EXPECT_EQ(machine_.Choose(Kick(0.17, 0.0, 2.0, 1.0)).kick_side, Side::kRight);
  // cross kick: ball in front of the left foot, target far left → the right foot kicks.
  EXPECT_EQ(machine_.Choose(Kick(0.17, 0.05, 0.3, 2.0)).kick_side, Side::kRight);
  EXPECT_EQ(machine_.Choose(Kick(0.17, -0.05, 0.3, -2.0)).kick_side, Side::kLeft);
  // a ball beside the right foot kicked to the right is a side kick of the right foot.
  EXPECT_EQ(machine_.Choose(Kick(0.05, -0.18, 0.05, -2.0)).kick_side, Side::kRight);
  // a ball behind a foot kicked steeply towards its side is a heel kick of that foot, no cross
  // kick (the other foot cannot cross behind the support foot).
  EXPECT_EQ(machine_.Choose(Kick(-0.12, 0.09, -2.05, 0.61)).kick_side, Side::kLeft);
  EXPECT_EQ(machine_.Choose(Kick(-0.13, -0.06, -2.13, -0.06)).kick_side, Side::kRight);
  // a moderate angle towards the ball's side stays with that leg (below 60°).
  EXPECT_EQ(machine_.Choose(Kick(0.17, 0.05, 2.0, 1.5)).kick_side, Side::kLeft);
  // the request overrides.
  KickRequest r = Kick(0.17, -0.05, 2.0, 0.0);
  r.leg = KickLeg::kLeft;
  EXPECT_EQ(machine_.Choose(r).kick_side, Side::kLeft);
}

TEST_F(KickStateMachineTest, StrengthByTargetDistance) {
  const KickChoice near = machine_.Choose(Kick(0.17, -0.05, 2.0, 0.0));
  EXPECT_FALSE(near.strong);
  EXPECT_EQ(near.num_control_points, 4);
  EXPECT_EQ(near.num_points, 20);  // 0.2 s at 10 ms
  const KickChoice far = machine_.Choose(Kick(0.17, -0.05, 4.0, 0.0));
  EXPECT_TRUE(far.strong);
  EXPECT_EQ(far.num_control_points, 3);
  EXPECT_EQ(far.num_points, 14);  // 0.14 s
  EXPECT_LT(far.num_points, near.num_points);
  KickRequest r = Kick(0.17, -0.05, 4.0, 0.0);
  r.mode = KickMode::kPrecise;
  EXPECT_FALSE(machine_.Choose(r).strong);
  r.mode = KickMode::kStrong;
  r.target_m = {0.5, 0.0};
  EXPECT_TRUE(machine_.Choose(r).strong);
}

TEST_F(KickStateMachineTest, AbortPathsLeadBackToStanding) {
  const KickChoice c = machine_.Choose(Kick(0.17, -0.05, 2.0, 0.0));
  struct Case {
    Phase abort_in;
    Phase first_after;
  };
  for (const Case& k : {Case{Phase::kLean, Phase::kCenter}, Case{Phase::kLift, Phase::kPutDown},
                        Case{Phase::kSwingBack, Phase::kPutDown}, Case{Phase::kKick, Phase::kPutDown},
                        Case{Phase::kReturn, Phase::kPutDown}, Case{Phase::kCenter, Phase::kCenter}}) {
    machine_.Start(KickAction::kKick, c);
    while (machine_.phase() != k.abort_in) {
      ASSERT_NE(machine_.phase(), Phase::kStand);
      machine_.Next();
    }
    machine_.Abort();
    EXPECT_TRUE(machine_.aborted());
    EXPECT_EQ(machine_.phase(), k.first_after) << PhaseName(k.abort_in);
    const auto seen = Run();
    EXPECT_EQ(seen.back().first, Phase::kStand);
    for (const auto& [p, n] : seen) {
      EXPECT_NE(p, Phase::kKick) << "an aborted kick never kicks";
    }
  }
  // a held lift aborts through put_down, a held lean straight to center.
  machine_.Start(KickAction::kLift, KickChoice{});
  Run();
  machine_.Abort();
  EXPECT_EQ(machine_.phase(), Phase::kPutDown);
  machine_.Start(KickAction::kLean, KickChoice{});
  Run();
  machine_.Abort();
  EXPECT_EQ(machine_.phase(), Phase::kCenter);
}

TEST_F(KickStateMachineTest, NotReadyWaitsAtMostMaxWait) {
  machine_.Start(KickAction::kKick, machine_.Choose(Kick(0.17, -0.05, 2.0, 0.0)));
  int ticks = 0;
  while (machine_.phase() == Phase::kLean && ticks < 10000) {
    machine_.Next(false);
    ++ticks;
  }
  EXPECT_EQ(ticks, std::lround((config_.durations.lean_s + KickStateMachine::kMaxWaitS) / config_.dt_s));
}

TEST(KickStateMachineConfigTest, BadValuesAreRefusedWithTheFieldName) {
  const auto refused = [](KickStateMachineConfig c, const char* field) {
    try {
      c.Validate();
      return false;
    } catch (const std::invalid_argument& e) {
      return std::string(e.what()).find(field) != std::string::npos;
    }
  };
  KickStateMachineConfig c;
  c.dt_s = 0.0;
  EXPECT_TRUE(refused(c, "dt_s"));
  c = {};
  c.durations.lean_s = std::nan("");
  EXPECT_TRUE(refused(c, "lean_s"));
  c = {};
  c.precise_control_points = 5;
  EXPECT_TRUE(refused(c, "precise_control_points"));
  c = {};
  c.durations.kick_strong_s = 0.01;  // one tick: fewer than 2 points
  EXPECT_TRUE(refused(c, "kick_strong_s"));
  c = {};
  c.strong_distance_m = -1.0;
  EXPECT_TRUE(refused(c, "strong_distance_m"));
  c.strong_distance_m = 61.0;
  EXPECT_TRUE(refused(c, "strong_distance_m"));
  c = {};
  c.central_band_m = 0.6;
  EXPECT_TRUE(refused(c, "central_band_m"));
  c = {};
  c.cross_kick_max_abs_y_m = 0.6;
  EXPECT_TRUE(refused(c, "cross_kick_max_abs_y_m"));
  c = {};
  c.cross_kick_bearing_rad = 4.0;
  EXPECT_TRUE(refused(c, "cross_kick_bearing_rad"));
  EXPECT_NO_THROW(KickStateMachineConfig{}.Validate());
}

}  // namespace
}  // namespace naokick

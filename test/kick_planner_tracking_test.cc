// KickPlanner's prediction of the real kicking foot (PredictedFootGap) and the refusal it drives
// (tracking.check), over seeded random requests around the feet: with servos stiff, fast and
// strong the prediction is the command; with the plant's servos a plan is accepted exactly when
// its prediction keeps tracking.min_gap_m; planning with the check allocates nothing.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "counting_new.h"
#include "kick_planner_world.h"
#include "naokick/foot_prediction.h"

namespace naokick {
namespace {

class KickPlannerTrackingTest : public KickPlannerWorld {
 protected:
  // seeded random kicks: balls around the feet, half of them within 3 cm of the placement
  KickRequest Request(std::mt19937* rng, int i) {
    std::uniform_real_distribution<double> bx(-0.25, 0.28), by(-0.26, 0.26), bearing(-M_PI, M_PI), jitter(-0.03, 0.03);
    KickRequest r;
    r.action = KickAction::kKick;
    r.mode = i % 3 == 0 ? KickMode::kStrong : KickMode::kPrecise;
    const double b = bearing(*rng);
    r.ball_m = {bx(*rng), by(*rng)};
    const Eigen::Vector2d j(jitter(*rng), jitter(*rng));
    if (i % 2 == 1) r.ball_m = planner_.Placement(b, r.mode, KickLeg::kAuto, KickRegionTable{}).placement + j;
    r.target_m = r.ball_m + 2.0 * Eigen::Vector2d(std::cos(b), std::sin(b));
    return r;
  }

  // the prediction as Plan() makes it: the plan timed from the stand pose
  double Predict(KickPlan plan) const {
    const Side support = Other(plan.choice.kick_side);
    Eigen::Isometry3d torso = stance_.torso();
    torso.translation().head<2>() += stance_.SoleCenter(support) - stance_.Center();
    torso.linear() = Eigen::AngleAxisd(0.5 * plan.foot_yaw_rad, Eigen::Vector3d::UnitZ()) * stance_.torso().linear();
    planner_.Time(torso, stance_.pose()[static_cast<std::size_t>(Index(JointId::kLHipYawPitch))], &plan);
    return planner_.PredictedFootGap(plan, stance_.SoleCenter(support), stance_.pose()).predicted_m;
  }
};

// Servos 7000 times as stiff, critically damped, without delay or torque limit follow the command
// within a fraction of a millimetre: the predicted foot's gap is the commanded foot's (to 1 mm).
// The commanded foot is not the planned one: the whole-body IK turns the torso for the foot's
// yaw over several ticks, relaxes the sole's roll, and the limiter holds the leg back, so some
// commanded outlines come inside the margin the planned ones keep (printed).
TEST_F(KickPlannerTrackingTest, WithIdealServosThePredictedFootIsTheCommandedOne) {
  FootTrackingConfig& t = config_.tracking;
  t.check = true;
  // beyond the ranges a configuration accepts: ω = √(k / I) ≈ 4000 rad/s for I ≈ 0.06 kg·m²,
  // critically damped (b = 2√(k I)), a lag 2/ω ≈ 0.5 ms; the torque never saturates
  t.stiffness_nm_per_rad = 1e6;
  t.damping_nm_s_per_rad = 490.0;
  t.pitch_torque_nm = 1e9;
  t.roll_torque_nm = 1e9;
  t.delay_s = 0.0;
  t.min_gap_m = -0.01;
  std::mt19937 rng(31);
  int accepted = 0, inside = 0;
  double lowest = 1e9;
  for (int i = 0; i < 300; ++i) {
    const KickRequest r = Request(&rng, i);
    const KickPlan plan = planner_.Plan(r, machine_.Choose(r));
    if (!plan.accepted()) continue;
    ++accepted;
    ASSERT_TRUE(std::isfinite(plan.predicted_gap_m));
    lowest = std::min(lowest, plan.commanded_gap_m);
    if (plan.commanded_gap_m < config_.bezier.support_margin_m) ++inside;
    ASSERT_NEAR(plan.predicted_gap_m, plan.commanded_gap_m, 0.001)
        << "ball " << r.ball_m.transpose() << " target " << r.target_m.transpose();
  }
  std::printf("%d accepted plans; %d commanded feet inside the planned margin, to %.4f m\n", accepted, inside, lowest);
  EXPECT_GT(accepted, 50);
}

// With the plant's servos: a plan is accepted with its best face exactly when that face's
// prediction (check off) keeps min_gap_m, and every accepted plan's prediction keeps it; a
// refused one names the feet (or tries the next face, which then keeps it).
TEST_F(KickPlannerTrackingTest, APlanIsAcceptedExactlyWhenItsPredictedFootKeepsTheGap) {
  config_.tracking.min_gap_m = 0.004;
  std::mt19937 rng(32);
  int compared = 0, refused = 0, other_face = 0;
  double below_margin = 0.0;
  for (int i = 0; i < 300; ++i) {
    const KickRequest r = Request(&rng, i);
    const KickChoice choice = machine_.Choose(r);
    config_.tracking.check = false;
    const KickPlan free = planner_.Plan(r, choice);
    config_.tracking.check = true;
    const KickPlan checked = planner_.Plan(r, choice);
    if (!free.accepted()) {
      EXPECT_FALSE(checked.accepted()) << "the check only refuses";
      continue;
    }
    ++compared;
    const double g = Predict(free);
    below_margin = std::max(below_margin, config_.bezier.support_margin_m - g);
    if (checked.accepted()) {
      EXPECT_GE(checked.predicted_gap_m, config_.tracking.min_gap_m);
      if (checked.face_normal_rad == free.face_normal_rad) {
        EXPECT_GE(g, config_.tracking.min_gap_m) << "ball " << r.ball_m.transpose();
        EXPECT_NEAR(checked.predicted_gap_m, g, 1e-9);
      } else {
        ++other_face;
        EXPECT_LT(g, config_.tracking.min_gap_m);
      }
    } else {
      ++refused;
      EXPECT_LT(g, config_.tracking.min_gap_m) << "ball " << r.ball_m.transpose();
      EXPECT_EQ(checked.refusal, KickRefusal::kFeetTooClose);
    }
  }
  std::printf("%d plans compared: %d refused for the predicted foot, %d with another face; the prediction came "
              "up to %.4f m inside the planned margin\n",
              compared, refused, other_face, below_margin);
  EXPECT_GT(compared, 50);
}

// The engine's return lasts at least the ticks the check flew it for (KickPlan::predicted_*_ticks):
// a plan keeps its prediction's return ticks, at least the nominal return, the raised one (over the
// ball) at least as long as the level one.
TEST_F(KickPlannerTrackingTest, APlanKeepsTheReturnTicksItsPredictionFlew) {
  config_.tracking.check = true;
  config_.tracking.min_gap_m = -0.01;
  std::mt19937 rng(34);
  const int nominal_return = static_cast<int>(std::lround(config_.phases.durations.return_s / config_.dt_s));
  int accepted = 0, longer = 0;
  for (int i = 0; i < 200; ++i) {
    const KickRequest r = Request(&rng, i);
    const KickPlan plan = planner_.Plan(r, machine_.Choose(r));
    if (!plan.accepted()) continue;
    ++accepted;
    EXPECT_GE(plan.predicted_return_ticks, nominal_return);
    EXPECT_GE(plan.predicted_raised_return_ticks, plan.predicted_return_ticks);
    if (plan.predicted_raised_return_ticks > nominal_return) ++longer;
    const Side support = Other(plan.choice.kick_side);
    const KickPlanner::FootGaps gaps = planner_.PredictedFootGap(plan, stance_.SoleCenter(support), stance_.pose());
    EXPECT_EQ(gaps.return_ticks, plan.predicted_return_ticks);
    EXPECT_EQ(gaps.raised_return_ticks, plan.predicted_raised_return_ticks);
  }
  std::printf("%d accepted plans, %d with a raised return longer than the nominal\n", accepted, longer);
  EXPECT_GT(accepted, 40);
  EXPECT_GT(longer, 0);
}

// The engine predicts a new kick in slices (tracking.slice_ticks) while the kick waits to start:
// FootPrediction run in slices of any size gives the gaps and return ticks of the prediction in
// one go, bit for bit, in ⌈units / slice⌉ calls; and planning as the engine does it (PlanFaces
// without the prediction, the prediction of the face it took, the next rank where it refuses)
// ends in Plan()'s plan: the same face, refusal, predicted gap and return ticks (half the requests
// with a 15 mm gap, so that some plans take a face after one the prediction refused).
TEST_F(KickPlannerTrackingTest, APredictionInSlicesIsThePredictionInOneGo) {
  config_.tracking.check = true;
  std::mt19937 rng(35);
  int compared = 0, next_face = 0, refused_late = 0;
  for (int i = 0; i < 360; ++i) {
    config_.tracking.min_gap_m = 0.002;
    const KickRequest r = Request(&rng, i / 2);
    // every other request with a wide gap: the prediction refuses more faces, and the next is tried
    if (i % 2 == 1) config_.tracking.min_gap_m = 0.015;
    const KickChoice choice = machine_.Choose(r);
    const KickPlan whole = planner_.Plan(r, choice);
    // the engine's way
    KickRefusal first = KickRefusal::kNone;
    KickPlan sliced = planner_.PlanFaces(r, choice, 0, false, &first);
    const int slice = 1 + i % 30;
    FootPrediction prediction(planner_);
    int calls = 0, faces = 0;
    while (sliced.accepted()) {
      planner_.StartPrediction(&sliced, &prediction);
      ++faces;
      int units = 0;
      while (!prediction.Advance(slice)) {
        ++calls;
        ++units;
        ASSERT_LT(units, 1000) << "a prediction ends";
      }
      ++calls;
      if (planner_.FinishPrediction(prediction, &sliced)) break;
      if (first == KickRefusal::kNone) first = KickRefusal::kFeetTooClose;
      sliced = planner_.PlanFaces(r, choice, sliced.face_rank + 1, false, &first);
    }
    EXPECT_EQ(sliced.refusal, whole.refusal) << "ball " << r.ball_m.transpose();
    if (!whole.accepted()) {
      if (whole.refusal == KickRefusal::kFeetTooClose) ++refused_late;
      continue;
    }
    ++compared;
    EXPECT_EQ(sliced.face_rank, whole.face_rank);
    EXPECT_EQ(sliced.face_normal_rad, whole.face_normal_rad);
    if (faces > 1) ++next_face;
    EXPECT_EQ(sliced.predicted_gap_m, whole.predicted_gap_m);
    EXPECT_EQ(sliced.commanded_gap_m, whole.commanded_gap_m);
    EXPECT_EQ(sliced.predicted_return_ticks, whole.predicted_return_ticks);
    EXPECT_EQ(sliced.predicted_raised_return_ticks, whole.predicted_raised_return_ticks);
    EXPECT_EQ(sliced.kick_time_s, whole.kick_time_s);
    // one go: the same gaps from the same start
    const Side support = Other(sliced.choice.kick_side);
    const KickPlanner::FootGaps once = planner_.PredictedFootGap(sliced, stance_.SoleCenter(support), stance_.pose());
    EXPECT_EQ(once.predicted_m, sliced.predicted_gap_m);
    EXPECT_EQ(once.return_ticks, sliced.predicted_return_ticks);
    // the slices bound the work per call: a prediction is ~130 ticks and 6 move timings
    EXPECT_LE(calls, faces * (300 / slice + 2));
  }
  std::printf("%d accepted plans compared (%d after a face the prediction refused), %d refused for the foot\n",
              compared, next_face, refused_late);
  EXPECT_GT(compared, 60);
  EXPECT_GT(next_face, 0);
}

// Plan() with the check runs in the tick that accepts a kick: the prediction copies the engine's
// whole-body IK and an output limiter onto the stack, nothing on the heap.
TEST_F(KickPlannerTrackingTest, PlanningWithThePredictionAllocatesNothing) {
#ifndef NAOKICK_COUNT_ALLOCATIONS
  GTEST_SKIP() << "allocation counting is disabled under AddressSanitizer";
#else
  config_.tracking.check = true;
  std::mt19937 rng(33);
  int predicted = 0;
  for (int i = 0; i < 60; ++i) {
    const KickRequest r = Request(&rng, i);
    const KickChoice choice = machine_.Choose(r);
    naokick_test::g_news = 0;
    naokick_test::g_counting = true;
    const KickPlan plan = planner_.Plan(r, choice);
    naokick_test::g_counting = false;
    EXPECT_EQ(naokick_test::g_news.load(), 0) << "ball " << r.ball_m.transpose();
    if (std::isfinite(plan.predicted_gap_m)) ++predicted;
  }
  EXPECT_GT(predicted, 10);
#endif
}

}  // namespace
}  // namespace naokick

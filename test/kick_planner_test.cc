// KickPlanner against independent geometry, over seeded random requests around the feet: the
// kicking foot's outline keeps the margin to the support foot along the whole swing back and
// kick (rectangle distance by edge pairs, not the planner's Minkowski obstacle), the striking
// face faces the kick direction, the kick curve ends on the line through the ball, and the leg
// reaches every point of the curve (FK by RobotModel of the IK's answer).
#include "naokick/kick_planner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "kick_planner_world.h"

#include "naokick/arm_p_controller.h"
#include "naokick/easing.h"
#include "naokick/kick_distance.h"
#include "naokick/kick_engine_config.h"
#include "naokick/nao_leg_ik.h"
#include "naokick/robot_model.h"
#include "naokick/stance.h"
#include "naokick/whole_body_ik.h"

namespace naokick {
namespace {

using Quad = std::array<Eigen::Vector2d, 4>;

Quad Outline(const FootOutline& f, const Eigen::Isometry3d& sole) {
  Quad q;
  const Eigen::Vector2d h = 0.5 * f.size_m;
  const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
  for (int i = 0; i < 4; ++i) {
    q[static_cast<std::size_t>(i)] =
        (sole * Eigen::Vector3d(f.center_m.x() + sx[i] * h.x(), f.center_m.y() + sy[i] * h.y(), 0.0)).head<2>();
  }
  return q;
}

double PointSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double s = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (a + s * e - p).norm();
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool Inside(const Eigen::Vector2d& p, const Quad& q) {  // convex, either orientation
  int pos = 0, neg = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const double c = Cross(q[(i + 1) % 4] - q[i], p - q[i]);
    (c >= 0 ? pos : neg)++;
  }
  return pos == 4 || neg == 4;
}

// distance between two quads' outlines, −1 if they overlap
double QuadDistance(const Quad& a, const Quad& b) {
  for (const auto& p : a) if (Inside(p, b)) return -1.0;
  for (const auto& p : b) if (Inside(p, a)) return -1.0;
  double best = 1e9;
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 4; ++j) {
      const Eigen::Vector2d &a0 = a[i], &a1 = a[(i + 1) % 4], &b0 = b[j], &b1 = b[(j + 1) % 4];
      const double d1 = Cross(a1 - a0, b0 - a0), d2 = Cross(a1 - a0, b1 - a0);
      const double d3 = Cross(b1 - b0, a0 - b0), d4 = Cross(b1 - b0, a1 - b0);
      if (d1 * d2 < 0 && d3 * d4 < 0) return -1.0;  // the edges cross
      best = std::min({best, PointSegment(a0, b0, b1), PointSegment(a1, b0, b1), PointSegment(b0, a0, a1),
                       PointSegment(b1, a0, a1)});
    }
  }
  return best;
}

class KickPlannerTest : public KickPlannerWorld {
 protected:
  // the swing back as the engine moves it: from the lifted neutral sole to the swing-back sole at
  // the plan's swing_back_position_share
  FootMove SwingBackAsFlown(const KickPlan& plan) const {
    FootMove m;
    m.from = stance_.LiftedNeutral(plan.choice.kick_side);
    m.to = KickPlanner::SoleAtStrike(plan, plan.swing_back);
    m.position_share = plan.swing_back_position_share;
    return m;
  }

  // accepted plans for seeded random balls around the feet and random bearings
  template <typename Check>
  int ForAcceptedPlans(unsigned seed, int requests, Check check) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> bx(-0.25, 0.28), by(-0.26, 0.26), bearing(-M_PI, M_PI), jitter(-0.03, 0.03);
    int accepted = 0;
    for (int i = 0; i < requests; ++i) {
      KickRequest r;
      r.action = KickAction::kKick;
      r.mode = i % 3 == 0 ? KickMode::kStrong : KickMode::kPrecise;
      const double b = bearing(rng);
      r.ball_m = {bx(rng), by(rng)};
      if (i % 2 == 1) {  // half of them within 3 cm of the placement for the bearing
        const KickPlacement p = planner_.Placement(b, r.mode, KickLeg::kAuto, KickRegionTable{});
        r.ball_m = p.placement + Eigen::Vector2d(jitter(rng), jitter(rng));
      }
      r.target_m = r.ball_m + 2.0 * Eigen::Vector2d(std::cos(b), std::sin(b));
      const KickChoice choice = machine_.Choose(r);
      const KickPlan plan = planner_.Plan(r, choice);
      if (!plan.accepted()) continue;
      ++accepted;
      check(r, plan);
      if (::testing::Test::HasFailure()) return accepted;
    }
    return accepted;
  }
};

// The kick curve keeps support_margin_m (the planner checks it continuously), and so does the
// swing back as the engine moves it: FootMove from the lifted neutral sole to the swing-back sole
// at the plan's swing_back_position_share (where turning in step would come too close, the foot
// arrives first and turns there). Before the planner checked the turning path, its corners came
// within 1.0 mm of the support foot over these plans.
TEST_F(KickPlannerTest, TheFeetKeepTheirGapAlongTheWholeSwingBackAndKick) {
  double worst = 1e9, worst_swing = 1e9;
  const int accepted = ForAcceptedPlans(11u, 1500, [&](const KickRequest&, const KickPlan& plan) {
    const Side side = plan.choice.kick_side;
    const Quad support = Outline(model_.foot_outline(Other(side)), stance_.ground_sole(Other(side)));
    const FootMove swing_back = SwingBackAsFlown(plan);
    for (int k = 0; k <= 400; ++k) {
      const double t = k / 400.0;
      const double swing = QuadDistance(Outline(model_.foot_outline(side), swing_back.At(t)), support);
      const double kick = QuadDistance(
          Outline(model_.foot_outline(side), KickPlanner::SoleAtStrike(plan, plan.curve.Evaluate(t))), support);
      worst = std::min(worst, kick);
      worst_swing = std::min(worst_swing, swing);
      ASSERT_GE(swing, config_.bezier.support_margin_m - 1e-6) << "swing back, t " << t;
      ASSERT_GE(kick, config_.bezier.support_margin_m - 1e-6) << "kick, t " << t;
    }
  });
  std::printf("%d accepted plans; smallest gap between the feet: kick %.5f m, swing back %.5f m (margin %.3f m)\n",
              accepted, worst, worst_swing, config_.bezier.support_margin_m);
  EXPECT_GT(accepted, 50);
}

// A kick aborted with the foot in the air goes straight down from where it is, turning in step or
// back first (KickPlanner::PutDownShare): the share it names keeps the margin to the support foot
// by the independent rectangle distance (400 poses). Abort points: along the swing back and the
// first half of the curve.
TEST_F(KickPlannerTest, AnAbortedKicksPutDownKeepsTheGapWhereAShareDoes) {
  int poses = 0, turned_first = 0, none = 0;
  const int accepted = ForAcceptedPlans(13u, 600, [&](const KickRequest&, const KickPlan& plan) {
    const Side side = plan.choice.kick_side;
    const Quad support = Outline(model_.foot_outline(Other(side)), stance_.ground_sole(Other(side)));
    const FootMove swing_back = SwingBackAsFlown(plan);
    std::array<Eigen::Isometry3d, 6> from = {swing_back.At(0.25), swing_back.At(0.5), swing_back.At(0.75), swing_back.At(1.0),
                                             KickPlanner::SoleAtStrike(plan, plan.curve.Evaluate(0.25)),
                                             KickPlanner::SoleAtStrike(plan, plan.curve.Evaluate(0.5))};
    for (const Eigen::Isometry3d& f : from) {
      auto gap = [&](double share) {
        FootMove down;
        down.from = f;
        down.to = stance_.ground_sole(side);
        down.rotation_share = share;
        double g = 1e9;
        for (int k = 0; k <= 400; ++k) g = std::min(g, QuadDistance(Outline(model_.foot_outline(side), down.At(k / 400.0)), support));
        return g;
      };
      const double need = config_.bezier.support_margin_m - 1e-6;
      const bool some = gap(1.0) >= need || gap(KickPlanner::kReturnRotationShare) >= need;  // by this test's measure
      const double share = planner_.PutDownShare(side, f);
      ++poses;
      if (share > 0.0 && share != 1.0) ++turned_first;
      if (share < 0.0) {  // the planner's check (100 poses and a guard) is the stricter one
        ++none;
        continue;
      }
      EXPECT_TRUE(some);
      ASSERT_GE(gap(share), need) << "share " << share;
      // turning in step where that clears the margin by more than the planner's sampling and guard
      if (gap(1.0) >= need + 0.002) {
        EXPECT_EQ(share, 1.0);
      }
    }
  });
  std::printf("%d accepted plans, %d abort poses: %d put down turned back first, %d with no share the planner finds to keep the margin\n",
              accepted, poses, turned_first, none);
  EXPECT_GT(accepted, 20);
  EXPECT_LT(none, poses / 10) << "31 of 1176 when this test was written";
}

TEST_F(KickPlannerTest, TheStrikingFaceFacesTheKickAndTheCurveEndsOnTheBallLine) {
  ForAcceptedPlans(12u, 1500, [&](const KickRequest& r, const KickPlan& plan) {
    const Eigen::Vector2d d = (r.target_m - r.ball_m).normalized();
    // the strike point is the foot's extreme point along d: on the outline's supporting line in
    // the direction d (in the sole frame), so no point of the foot lies further along d
    const FootOutline& f = model_.foot_outline(plan.choice.kick_side);
    const Eigen::Vector2d d_sole = Eigen::Rotation2Dd(-plan.foot_yaw_rad).toRotationMatrix() * d;
    const Eigen::Vector2d h = 0.5 * f.size_m;
    const double support = f.center_m.dot(d_sole) + h.x() * std::abs(d_sole.x()) + h.y() * std::abs(d_sole.y());
    EXPECT_NEAR(plan.strike_offset.head<2>().dot(d_sole), support, 1e-9) << "strike offset " << plan.strike_offset.transpose();
    // and it lies on (or within 10° of a face normal, on the middle of) a face looking along d
    const Eigen::Vector2d local = plan.strike_offset.head<2>() - f.center_m;
    EXPECT_LE(std::abs(local.x()), h.x() + 0.02);
    EXPECT_LE(std::abs(local.y()), h.y() + 0.02);
    // the foot turns by no more than allowed
    EXPECT_LE(std::abs(plan.foot_yaw_rad), config_.max_foot_yaw_rad + 1e-12);
    // the curve ends follow_through past the contact point ball − r·d, moving along d
    const Eigen::Vector3d end = plan.curve.Evaluate(1.0);
    const Eigen::Vector2d contact = r.ball_m - config_.bezier.ball_radius_m * d;
    const Eigen::Vector2d past = end.head<2>() - contact;
    EXPECT_NEAR(past.dot(d), plan.follow_through_m, 1e-9);
    EXPECT_NEAR(Cross(d, past), 0.0, 1e-9);
    const Eigen::Vector3d tangent = plan.curve.Evaluate(1.0) - plan.curve.Evaluate(0.999);
    EXPECT_GT(tangent.head<2>().normalized().dot(d), 0.999);
  });
}

// A plan aimed off the target (KickPlan::aim_offset_rad, AimConfig) is the plan for the target
// turned about the ball by the offset: its face, foot yaw, strike point and curve are those of
// the unaimed plan for the turned target, to the last bit (seeded random requests), while the
// plan keeps the target it was asked for (a re-plan for the same request counts none). The
// offset comes from aim.fixed or from the region table's entry for the kick's bearing, for the
// table's (default) leg and speed-controlled kicks only.
TEST_F(KickPlannerTest, AnAimedPlanIsThePlanForTheTargetTurnedAboutTheBall) {
  constexpr double kOffset = 0.12;
  KickEngineConfig aimed_config = config_;
  aimed_config.aim.fixed = true;
  aimed_config.aim.fixed_offset_rad = kOffset;
  const KickPlanner aimed(aimed_config, stance_, body_, Limits());
  const Eigen::Matrix2d turn = Eigen::Rotation2Dd(kOffset).toRotationMatrix();
  int compared = 0;
  ForAcceptedPlans(31u, 600, [&](const KickRequest& r, const KickPlan&) {
    KickRequest turned = r;
    turned.target_m = r.ball_m + turn * (r.target_m - r.ball_m);
    const KickChoice choice = machine_.Choose(r);
    const KickPlan a = aimed.Plan(r, choice), b = planner_.Plan(turned, choice);
    ASSERT_EQ(a.accepted(), b.accepted());
    if (!a.accepted()) return;
    ++compared;
    EXPECT_DOUBLE_EQ(a.aim_offset_rad, kOffset);
    EXPECT_DOUBLE_EQ(b.aim_offset_rad, 0.0);
    EXPECT_EQ(a.face_normal_rad, b.face_normal_rad);
    EXPECT_NEAR(a.foot_yaw_rad, b.foot_yaw_rad, 1e-12);
    EXPECT_LT((a.strike_offset - b.strike_offset).norm(), 1e-12);
    ASSERT_EQ(a.curve.num_control_points(), b.curve.num_control_points());
    for (int i = 0; i < a.curve.num_control_points(); ++i) {
      EXPECT_LT((a.curve.control_point(i) - b.curve.control_point(i)).norm(), 1e-9) << "control point " << i;
    }
    EXPECT_LT((a.planned_target - r.target_m).norm(), 1e-15);  // the target asked for
    EXPECT_LT((a.AimedOffset() - (turned.target_m - r.ball_m)).norm(), 1e-12);
    KickPlan again = a;
    EXPECT_TRUE(aimed.UpdateSwingBack(r, &again));
    EXPECT_EQ(again.replans, 0);
    EXPECT_LT((again.swing_back - a.swing_back).norm(), 1e-12);
  });
  EXPECT_GT(compared, 100);
  // from the region table: its entry's offset at a calibrated bearing, interpolated between two,
  // for the default leg (left at 60°) only
  KickRegionTable table;
  table.precise_count = 3;
  table.precise[0].bearing_rad = 0.0;
  table.precise[1].bearing_rad = M_PI / 3.0;
  table.precise[1].aim_offset_rad = 0.1;
  table.precise[2].bearing_rad = M_PI / 2.0;
  KickEngineConfig controlled = config_;  // a speed-controlled kick, as the table was measured
  controlled.distance.foot_speed_mps = 0.6;
  KickPlanner from_table(controlled, stance_, body_, Limits());
  from_table.SetRegionTable(&table);
  KickPlanner full_speed(config_, stance_, body_, Limits());  // no distance model: the table's turn does not apply
  full_speed.SetRegionTable(&table);
  const KickPlacement p = planner_.Placement(M_PI / 3.0, KickMode::kPrecise, KickLeg::kAuto, KickRegionTable{});
  ASSERT_EQ(p.status, PlacementStatus::kOk);
  for (const double bearing : {M_PI / 3.0, M_PI / 3.0 + M_PI / 12.0}) {
    KickRequest r;
    r.action = KickAction::kKick;
    r.ball_m = p.placement;
    r.target_m = r.ball_m + 2.0 * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    KickChoice choice = machine_.Choose(r);
    ASSERT_EQ(choice.kick_side, Side::kLeft);
    const double expected = bearing == M_PI / 3.0 ? 0.1 : 0.05;  // half-way to the 90° entry's 0
    const KickPlan left = from_table.Plan(r, choice);
    ASSERT_TRUE(left.accepted());
    EXPECT_NEAR(left.aim_offset_rad, expected, 1e-12);
    EXPECT_DOUBLE_EQ(full_speed.Plan(r, choice).aim_offset_rad, 0.0);
    choice.kick_side = Side::kRight;  // not the leg the table was measured with
    EXPECT_DOUBLE_EQ(from_table.Plan(r, choice).aim_offset_rad, 0.0);
  }
}

// A distance model of one precise toe table at 0° whose measured bias runs linearly from lo_deg at
// 0.2 m/s to hi_deg at 1.0 m/s.
KickDistanceModel ToeBiasModel(double lo_deg, double hi_deg) {
  return KickDistanceModel::Parse("ball: {rolling_deceleration_m_s2: 0.13}\nprecise:\n  toe:\n"
                                  "    - {bearing_deg: 0, foot_speed_mps: [0.2, 1.0], launch_speed_mps: [0.3, 1.5], "
                                  "roll_fraction: 1.0, direction_bias_deg: [" + std::to_string(lo_deg) + ", " +
                                  std::to_string(hi_deg) + "]}\n", "bias.yaml");
}

// With a distance model whose tables measured a direction bias, the face turns against it
// (KickPlanner::BiasTrimFor, aim.correct_bias): by −bias at the speed command the kick gets (a
// fixed command, or the model's for the requested distance), for the leg the model was measured
// with (the default leg) only, and the plan is then the one aimed by that offset (aim.fixed).
TEST_F(KickPlannerTest, TheFaceTurnsAgainstTheModelsMeasuredBiasAtTheKicksSpeed) {
  const KickDistanceModel model = ToeBiasModel(1.0, 5.0);
  const double deg = M_PI / 180.0;
  const KickPlacement p = planner_.Placement(0.0, KickMode::kPrecise, KickLeg::kAuto, KickRegionTable{});
  ASSERT_EQ(p.status, PlacementStatus::kOk);
  ASSERT_EQ(p.leg, Side::kRight);
  KickRequest r;
  r.action = KickAction::kKick;
  r.mode = KickMode::kPrecise;
  r.ball_m = p.placement;
  r.target_m = r.ball_m + Eigen::Vector2d(2.0, 0.0);
  KickChoice choice = machine_.Choose(r);
  choice.kick_side = Side::kRight;
  // a fixed command of 0.6 m/s: bias 3°
  KickEngineConfig fixed = config_;
  fixed.distance.foot_speed_mps = 0.6;
  KickPlanner at_fixed(fixed, stance_, body_, Limits());
  at_fixed.SetDistanceModel(&model);
  const KickPlan trimmed = at_fixed.Plan(r, choice);
  ASSERT_TRUE(trimmed.accepted());
  EXPECT_EQ(trimmed.face_normal_rad, 0.0);
  EXPECT_NEAR(trimmed.aim_offset_rad, -3.0 * deg, 1e-9);
  // the same plan as one aimed by that offset without the trim
  KickEngineConfig probe = fixed;
  probe.aim.correct_bias = false;
  probe.aim.fixed = true;
  probe.aim.fixed_offset_rad = -3.0 * deg;
  KickPlanner aimed(probe, stance_, body_, Limits());
  aimed.SetDistanceModel(&model);
  const KickPlan same = aimed.Plan(r, choice);
  ASSERT_TRUE(same.accepted());
  EXPECT_NEAR(same.aim_offset_rad, trimmed.aim_offset_rad, 1e-12);
  EXPECT_NEAR(same.foot_yaw_rad, trimmed.foot_yaw_rad, 1e-12);
  EXPECT_LT((same.curve.Evaluate(1.0) - trimmed.curve.Evaluate(1.0)).norm(), 1e-12);
  // under distance control: the bias at the model's command for the requested distance
  KickPlanner controlled(config_, stance_, body_, Limits());
  controlled.SetDistanceModel(&model);
  const double v = model.FootSpeedFor(2.0, false, StrikeFace::kToe, 0.0, nullptr);
  ASSERT_GT(v, 0.2);
  ASSERT_LT(v, 1.0);
  const KickPlan by_distance = controlled.Plan(r, choice);
  ASSERT_TRUE(by_distance.accepted());
  EXPECT_NEAR(by_distance.aim_offset_rad, -(1.0 + 4.0 * (v - 0.2) / 0.8) * deg, 1e-9);
  // not for the other leg, nor with aim.correct_bias off, nor without a model
  choice.kick_side = Side::kLeft;
  const KickPlan left = at_fixed.Plan(r, choice);
  if (left.accepted()) {
    EXPECT_DOUBLE_EQ(left.aim_offset_rad, 0.0);
  }
  EXPECT_DOUBLE_EQ(at_fixed.BiasTrimFor(r, 0.0, choice), 0.0);
  choice.kick_side = Side::kRight;
  KickEngineConfig off = fixed;
  off.aim.correct_bias = false;
  KickPlanner untrimmed(off, stance_, body_, Limits());
  untrimmed.SetDistanceModel(&model);
  EXPECT_DOUBLE_EQ(untrimmed.Plan(r, choice).aim_offset_rad, 0.0);
  KickPlanner no_model(fixed, stance_, body_, Limits());
  EXPECT_DOUBLE_EQ(no_model.Plan(r, choice).aim_offset_rad, 0.0);
  // the trim never refuses a kick: where the face turned by it is refused (a bias of 20° at the
  // straight kick from 0.17, -0.05, whose heel would then come too close to the support foot),
  // the face is planned as the table aims it
  const KickDistanceModel large = ToeBiasModel(20.0, 20.0);
  KickRequest edge = r;
  edge.ball_m = Eigen::Vector2d(0.17, -0.05);
  edge.target_m = edge.ball_m + Eigen::Vector2d(2.0, 0.0);
  KickEngineConfig turned = fixed;
  turned.aim.fixed = true;
  turned.aim.fixed_offset_rad = -20.0 * deg;
  turned.aim.correct_bias = false;
  KickPlanner probe_turned(turned, stance_, body_, Limits());
  ASSERT_FALSE(probe_turned.Plan(edge, choice).accepted());
  ASSERT_TRUE(untrimmed.Plan(edge, choice).accepted());
  KickPlanner with_large(fixed, stance_, body_, Limits());
  with_large.SetDistanceModel(&large);
  EXPECT_NEAR(with_large.BiasTrimFor(edge, 0.0, choice), -20.0 * deg, 1e-12);
  const KickPlan kept = with_large.Plan(edge, choice);
  ASSERT_TRUE(kept.accepted());
  EXPECT_DOUBLE_EQ(kept.aim_offset_rad, 0.0);
  // nor turns the face past the foot's yaw limit (max_foot_yaw_rad, 0.8 rad): a bias of ±30° (the
  // largest a table may hold) at a face that needs no yaw is trimmed in full; at a toe face turned
  // 0.7 rad the other way, whose foot already needs 0.7 rad of yaw in the trim's direction, by the
  // 0.1 rad left only
  for (const double bias_deg : {30.0, -30.0}) {
    const KickDistanceModel large_bias = ToeBiasModel(bias_deg, bias_deg);
    KickPlanner with_bias(fixed, stance_, body_, Limits());
    with_bias.SetDistanceModel(&large_bias);
    const double sign = bias_deg > 0.0 ? 1.0 : -1.0;
    EXPECT_NEAR(with_bias.BiasTrimFor(r, 0.0, choice), -bias_deg * deg, 1e-12) << bias_deg;
    const double turned_face = 0.7 * sign;
    ASSERT_EQ(StrikeFaceFor(turned_face, false), StrikeFace::kToe);
    EXPECT_NEAR(with_bias.BiasTrimFor(r, turned_face, choice), -sign * (fixed.max_foot_yaw_rad - 0.7), 1e-12)
        << bias_deg;
  }
}

// The robot is mirror-symmetric, so the trim of a left-leg kick towards b is the negative of the
// right-leg kick's towards −b from the mirrored ball. Just counter-clockwise of 0° the left leg
// kicks, between the 0° table (right-leg kicks only) and the 15° one (left-leg): a bias of 6° at 0°
// and 2° at 15° (−2° at −15°, its mirror) gives at −5° (right leg) 2/3 · 6° + 1/3 · (−2°) = 3.33°,
// so the left-leg kick towards +5° is trimmed by +3.33°, not by −(2/3 · 6° + 1/3 · 2°).
TEST_F(KickPlannerTest, TheBiasTrimIsMirrorSymmetricAcrossTheLegChangeAtZero) {
  auto table = [](int bearing_deg, double bias_deg) {
    return "    - {bearing_deg: " + std::to_string(bearing_deg) +
           ", foot_speed_mps: [0.2, 1.0], launch_speed_mps: [0.3, 1.5], roll_fraction: 1.0, direction_bias_deg: [" +
           std::to_string(bias_deg) + ", " + std::to_string(bias_deg) + "]}\n";
  };
  const KickDistanceModel model = KickDistanceModel::Parse(
      "ball: {rolling_deceleration_m_s2: 0.13}\nprecise:\n  toe:\n" + table(-15, -2.0) + table(0, 6.0) + table(15, 2.0),
      "mirror.yaml");
  const double deg = M_PI / 180.0;
  KickEngineConfig fixed = config_;
  fixed.distance.foot_speed_mps = 0.6;
  KickPlanner planner(fixed, stance_, body_, Limits());
  planner.SetDistanceModel(&model);
  KickRequest right;
  right.action = KickAction::kKick;
  right.mode = KickMode::kPrecise;
  right.ball_m = Eigen::Vector2d(0.19, -0.07);
  right.target_m = right.ball_m + 2.0 * Eigen::Vector2d(std::cos(-5.0 * deg), std::sin(-5.0 * deg));
  KickRequest left = right;
  left.ball_m.y() = -right.ball_m.y();
  left.target_m.y() = -right.target_m.y();
  KickChoice choice = machine_.Choose(right);
  choice.kick_side = Side::kRight;
  const double trim_right = planner.BiasTrimFor(right, 0.0, choice);
  EXPECT_NEAR(trim_right, -(2.0 / 3.0 * 6.0 - 1.0 / 3.0 * 2.0) * deg, 1e-9);
  choice.kick_side = Side::kLeft;
  EXPECT_NEAR(planner.BiasTrimFor(left, 0.0, choice), -trim_right, 1e-12);
}

TEST_F(KickPlannerTest, TheLegReachesEveryPointOfTheCurve) {
  int worst_count = 0;
  double worst = 0.0;
  ForAcceptedPlans(13u, 600, [&](const KickRequest&, const KickPlan& plan) {
    const Side side = plan.choice.kick_side;
    Eigen::Isometry3d torso = stance_.torso();
    torso.translation().head<2>() += stance_.SoleCenter(Other(side)) - stance_.Center();
    torso.linear() = Eigen::AngleAxisd(0.5 * plan.foot_yaw_rad, Eigen::Vector3d::UnitZ()) * stance_.torso().linear();
    for (int k = 0; k <= 50; ++k) {
      const Eigen::Isometry3d sole =
          body_.RelaxedKickSole(side, torso, KickPlanner::SoleAtStrike(plan, plan.curve.Evaluate(k / 50.0)));
      std::array<double, 6> leg{};
      (void)ik_.SolveLeg(side, torso, sole, &leg);
      JointArray q = stance_.pose();
      for (int j = 0; j < 6; ++j) q[static_cast<std::size_t>(LegJoint(side, j))] = leg[static_cast<std::size_t>(j)];
      const Eigen::Vector3d reached = torso * model_.SolePose(side, q).translation();
      const double miss = (reached - sole.translation()).norm();
      worst = std::max(worst, miss);
      if (miss > 0.005) ++worst_count;
    }
  });
  std::printf("largest miss of the leg along accepted curves %.4f m; %d samples beyond 5 mm\n", worst, worst_count);
  EXPECT_EQ(worst_count, 0);
}

// Distance control's time law (distance.foot_speed_mps fixed): the strike point meets the ball at
// the asked speed along the kick direction (or slower where the joints cannot; on a raised path
// the speed with which it arrives at the contact plane), measured
// independently of the plan's own figure by sampling the engine's time law tick by tick; the
// kick phase covers the whole curve; the time law is monotone.
TEST_F(KickPlannerTest, TheTimeLawMeetsTheBallAtTheAskedSpeed) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> speed(0.2, 0.8);
  int checked = 0, joint_limited = 0;
  ForAcceptedPlans(29u, 300, [&](const KickRequest& r, const KickPlan& accepted) {
    KickPlan plan = accepted;
    const double v = speed(rng);
    config_.distance.foot_speed_mps = v;
    Eigen::Isometry3d torso = stance_.torso();
    torso.translation().head<2>() += stance_.SoleCenter(Other(plan.choice.kick_side)) - stance_.Center();
    planner_.Time(torso, stance_.pose()[static_cast<std::size_t>(Index(JointId::kLHipYawPitch))], &plan);
    config_.distance.foot_speed_mps = 0.0;
    ASSERT_TRUE(plan.time_scaled);
    EXPECT_DOUBLE_EQ(plan.target_contact_speed_mps, v);
    EXPECT_GE(plan.choice.num_points * config_.dt_s, plan.kick_time_s - 1e-9);
    EXPECT_LT((plan.choice.num_points - 1) * config_.dt_s, plan.kick_time_s);
    for (int i = 1; i <= KickPlan::kTimingSamples; ++i) {
      ASSERT_GT(plan.time_s[static_cast<std::size_t>(i)], plan.time_s[static_cast<std::size_t>(i - 1)]);
    }
    // the oracle: positions along the engine's time law, 1 ms apart, around the contact time
    const Eigen::Vector2d d = (r.target_m - r.ball_m).normalized();
    const double tc = KickPlanner::PhaseFraction(plan, plan.lift_slope > 0.0 ? plan.lift_parameter : plan.contact_parameter) *
                      plan.kick_time_s;
    auto along = [&](double tau) {
      const Eigen::Vector3d p = plan.curve.Evaluate(KickPlanner::CurveParameter(plan, tau / plan.kick_time_s));
      return p.x() * d.x() + p.y() * d.y();
    };
    // a raised path (distance.lift_slope) turns upward at the contact: the speed it arrives with
    // (its rise starts at the last timing sample before the contact plane)
    const double measured = plan.lift_slope > 0.0 ? (along(tc) - along(tc - 0.001)) / 0.001
                                                  : (along(tc + 0.002) - along(tc - 0.002)) / 0.004;
    EXPECT_NEAR(measured, plan.contact_speed_mps, 0.05 * v) << "ball " << r.ball_m.transpose();
    // faster only where the kick phase hit max_kick_ticks and the law was compressed
    if (plan.kick_time_s < config_.max_kick_ticks * config_.dt_s - 1e-9) {
      EXPECT_LE(plan.contact_speed_mps, 1.03 * v);
    }
    if (plan.contact_speed_mps < 0.97 * v) ++joint_limited;
    ++checked;
  });
  std::printf("%d plans, %d of them slower than asked (joint limits)\n", checked, joint_limited);
  EXPECT_GT(checked, 50);
  EXPECT_LT(joint_limited, checked / 4);
}

// Distance control raises the precise kick's toe from the contact on (distance.lift_slope; the
// strong kick's stays level, distance.strong_lift_slope 0): Time() sets the slope
// and where the rise starts (the last timing sample before the contact plane of the request's
// own ball and direction), StrikePoint() is the curve before it and rises by slope × the
// distance past it along the request's direction, and the leg reaches
// every raised path (FK of the IK's answer within 5 mm; where it would not, Time() ends the rise
// lower or keeps the path level); without distance control the path is the curve.
TEST_F(KickPlannerTest, DistanceControlRaisesTheToePastTheContact) {
  int checked = 0, raised_plans = 0, raised = 0, worst_count = 0, level_strong = 0;
  double worst = 0.0;
  ForAcceptedPlans(31u, 300, [&](const KickRequest& r, const KickPlan& accepted) {
    const Side side = accepted.choice.kick_side;
    Eigen::Isometry3d torso = stance_.torso();
    torso.translation().head<2>() += stance_.SoleCenter(Other(side)) - stance_.Center();
    torso.linear() = Eigen::AngleAxisd(0.5 * accepted.foot_yaw_rad, Eigen::Vector3d::UnitZ()) * stance_.torso().linear();
    const double hyp = stance_.pose()[static_cast<std::size_t>(Index(JointId::kLHipYawPitch))];
    KickPlan level = accepted;
    planner_.Time(torso, hyp, &level);
    EXPECT_EQ(level.lift_slope, 0.0);
    for (int k = 0; k <= 20; ++k) {
      const Eigen::Vector3d a = KickPlanner::StrikePoint(level, k / 20.0), b = level.curve.Evaluate(k / 20.0);
      ASSERT_EQ(a, b);
    }
    KickPlan plan = accepted;
    config_.distance.foot_speed_mps = 0.4;
    planner_.Time(torso, hyp, &plan);
    config_.distance.foot_speed_mps = 0.0;
    if (plan.choice.strong) {  // the strong kick keeps its toe level by default (distance.strong_lift_slope)
      EXPECT_EQ(plan.lift_slope, config_.distance.strong_lift_slope);
      ++level_strong;
      return;
    }
    ++checked;
    if (plan.lift_slope == 0.0) return;  // the leg would not reach the raised path
    ASSERT_EQ(plan.lift_slope, config_.distance.lift_slope);
    ASSERT_GT(plan.lift_max_m, 0.0);
    ++raised_plans;
    const Eigen::Vector2d d = (r.target_m - r.ball_m).normalized();
    const Eigen::Vector2d c = r.ball_m - config_.bezier.ball_radius_m * d;
    // the rise starts at most one timing sample before the contact plane, and not after it
    const Eigen::Vector2d from = plan.curve.Evaluate(plan.lift_parameter).head<2>();
    EXPECT_LE((from - c).dot(d), 1e-9);
    EXPECT_GE((plan.curve.Evaluate(plan.lift_parameter + 1.0 / KickPlan::kTimingSamples).head<2>() - c).dot(d), -1e-9);
    for (int k = 0; k <= 50; ++k) {
      const Eigen::Vector3d on_curve = plan.curve.Evaluate(k / 50.0), p = KickPlanner::StrikePoint(plan, k / 50.0);
      const double past = (on_curve.head<2>() - from).dot(d);
      EXPECT_EQ(p.head<2>(), on_curve.head<2>());
      EXPECT_NEAR(p.z() - on_curve.z(), std::min(plan.lift_max_m, config_.distance.lift_slope * std::max(0.0, past)), 1e-9);
      if (past > 0.0) ++raised;
      const Eigen::Isometry3d sole = body_.RelaxedKickSole(side, torso, KickPlanner::SoleAtStrike(plan, p));
      std::array<double, 6> leg{};
      (void)ik_.SolveLeg(side, torso, sole, &leg);
      JointArray q = stance_.pose();
      for (int j = 0; j < 6; ++j) q[static_cast<std::size_t>(LegJoint(side, j))] = leg[static_cast<std::size_t>(j)];
      const double miss = (torso * model_.SolePose(side, q).translation() - sole.translation()).norm();
      worst = std::max(worst, miss);
      if (miss > 0.005) ++worst_count;
    }
  });
  std::printf("%d precise plans, %d raised (%d raised samples); largest miss of the leg along the raised paths %.4f m, "
              "%d beyond 5 mm; %d strong plans, level\n", checked, raised_plans, raised, worst, worst_count, level_strong);
  EXPECT_GT(checked, 50);
  EXPECT_GT(level_strong, 0);
  EXPECT_GT(raised_plans, checked * 3 / 4);
  EXPECT_GT(raised, raised_plans);  // every raised curve's follow-through rises
  EXPECT_EQ(worst_count, 0);
}

}  // namespace
}  // namespace naokick

namespace naokick {
namespace {

// BallAlongKick, what the distance model's launch gain takes: for plans of the placement query's
// face (same foot yaw, from a placement the ring search did not move), the ball's offset along the kick direction from the query's geometric
// placement, whatever the ball's offset across it.
TEST_F(KickPlannerTest, BallAlongKickIsTheOffsetFromTheGeometricPlacementAlongTheKick) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> bearing(-M_PI, M_PI), offset(-0.01, 0.01);
  int checked = 0;
  for (int i = 0; i < 40; ++i) {
    const double b = bearing(rng);
    const Eigen::Vector2d d(std::cos(b), std::sin(b)), n(-d.y(), d.x());
    const KickPlacement p = planner_.Placement(b, KickMode::kPrecise, KickLeg::kAuto, KickRegionTable{});
    // (where the ring search moved the placement, its plan's face may not be the ranked one whose
    // yaw the geometric placement uses)
    if (p.status != PlacementStatus::kOk || (p.placement - p.geometric).norm() > 1e-12) continue;
    KickRequest r;
    r.action = KickAction::kKick;
    r.mode = KickMode::kPrecise;
    const double du = offset(rng);
    r.ball_m = p.placement + du * d + offset(rng) * n;
    r.target_m = r.ball_m + 2.0 * d;
    const KickPlan plan = planner_.Plan(r, machine_.Choose(r));
    if (!plan.accepted() || plan.choice.kick_side != p.leg || std::abs(plan.foot_yaw_rad - p.foot_yaw_rad) > 1e-12) continue;
    ++checked;
    EXPECT_NEAR(planner_.BallAlongKick(plan), (r.ball_m - p.geometric).dot(d), 1e-9) << "bearing " << b;
  }
  EXPECT_GE(checked, 20);
}

}  // namespace
// FootMove::position_share: the position arrives at that path progress (smoothstep in
// s / share), the rotation only at 1 (smoothstep in s); share 1 is LerpPose(from, to, e(s));
// rotation_share the same for the rotation.
TEST_F(KickPlannerTest, AFootMoveWithAPositionOrRotationShareArrivesOrTurnsFirst) {
  FootMove move;
  move.from = stance_.LiftedNeutral(Side::kLeft);
  move.to = move.from;
  move.to.translation() += Eigen::Vector3d(-0.06, 0.04, 0.0);
  move.to.linear() = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()).toRotationMatrix() * move.from.linear();
  auto yaw = [](const Eigen::Isometry3d& p) { return std::atan2(p.linear()(1, 0), p.linear()(0, 0)); };
  for (double s : {0.0, 0.2, 0.5, 0.9, 1.0}) {
    const Eigen::Isometry3d lerp = LerpPose(move.from, move.to, SmoothStep(s));
    EXPECT_TRUE(move.At(s).isApprox(lerp, 1e-12)) << s;
  }
  move.position_share = 2.0 / 3.0;
  EXPECT_TRUE(move.At(0.0).isApprox(move.from, 1e-12));
  EXPECT_TRUE(move.At(1.0).isApprox(move.to, 1e-12));
  const Eigen::Isometry3d arrived = move.At(2.0 / 3.0);
  EXPECT_NEAR((arrived.translation() - move.to.translation()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(yaw(arrived) - yaw(move.from), 0.6 * SmoothStep(2.0 / 3.0), 1e-9);  // 0.44 of 0.6 rad turned
  const Eigen::Isometry3d half = move.At(1.0 / 3.0);
  EXPECT_NEAR((half.translation() - move.from.translation()).norm(), 0.5 * (move.to.translation() - move.from.translation()).norm(),
              1e-12);
  EXPECT_NEAR(yaw(half) - yaw(move.from), 0.6 * SmoothStep(1.0 / 3.0), 1e-9);
  // rotation_share: the mirror, turned at 2/3, arrived at 1
  move.position_share = 1.0;
  move.rotation_share = 2.0 / 3.0;
  const Eigen::Isometry3d turned = move.At(2.0 / 3.0);
  EXPECT_NEAR(yaw(turned) - yaw(move.from), 0.6, 1e-9);
  EXPECT_NEAR((turned.translation() - move.from.translation()).norm(),
              SmoothStep(2.0 / 3.0) * (move.to.translation() - move.from.translation()).norm(), 1e-12);
  EXPECT_TRUE(move.At(1.0).isApprox(move.to, 1e-12));
}

// KickPlanner::TimeMove: a move the joints can make at its nominal length keeps it (the uniform
// time law); one they cannot is lengthened where it needs to be, and then, stepped tick by tick
// through the whole-body IK (independently of the planner's samples), no leg joint moves faster
// than its velocity limit. The same move at the nominal law does exceed it (the check can fail).
TEST_F(KickPlannerTest, AFootMoveIsTimedForTheJointsVelocityLimits) {
  const Side kick = Side::kRight;
  const Eigen::Vector2d com = stance_.SoleCenter(Other(kick));
  JointArray q = stance_.pose();
  body_.Reset();
  for (int i = 0; i < 20; ++i) (void)body_.Solve(com, kick, true, stance_.LiftedNeutral(kick), &q);

  const auto steps = [&](const FootMove& move, const JointArray& start) {
    WholeBodyIK probe = body_;
    JointArray now = start, before = start;
    double worst = 0.0;  // the largest joint step as a share of its limit x dt
    const int ticks = static_cast<int>(std::ceil(move.duration_s() / config_.dt_s - 1e-9));
    for (int k = 1; k <= ticks; ++k) {
      (void)probe.Solve(com, kick, true, move.At(move.Progress(k * config_.dt_s)), &now);
      for (Side leg : {Side::kLeft, Side::kRight}) {
        for (int j = 0; j < kNumLegJoints; ++j) {
          const int id = LegJoint(leg, j);
          worst = std::max(worst, std::abs(now[static_cast<std::size_t>(id)] - before[static_cast<std::size_t>(id)]) /
                                      (model_.limits(id).velocity_rad_s * config_.dt_s));
        }
      }
      before = now;
    }
    return worst;
  };

  FootMove slow;
  slow.from = stance_.LiftedNeutral(kick);
  slow.to = slow.from;
  slow.to.translation().x() += 0.01;
  slow.Nominal(0.25);
  planner_.TimeMove(kick, com, q, false, 0.25, &slow);
  EXPECT_NEAR(slow.duration_s(), 0.25, 1e-12);
  for (int i = 0; i <= FootMove::kSamples; ++i) EXPECT_NEAR(slow.time_s[static_cast<std::size_t>(i)], 0.25 * i / FootMove::kSamples, 1e-12);

  FootMove fast;
  fast.from = stance_.LiftedNeutral(kick);
  fast.to = fast.from;
  fast.to.translation() += Eigen::Vector3d(0.08, -0.03, 0.0);
  fast.to.linear() = Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix() * fast.to.linear();
  fast.rise_m = 0.03;
  fast.Nominal(0.1);
  EXPECT_GT(steps(fast, q), 1.2) << "the nominal law should be too fast for the joints";
  planner_.TimeMove(kick, com, q, false, 0.1, &fast);
  EXPECT_GT(fast.duration_s(), 0.1);
  EXPECT_LE(fast.duration_s(), KickPlanner::kMaxMoveS);
  for (int i = 1; i <= FootMove::kSamples; ++i) {
    EXPECT_GE(fast.time_s[static_cast<std::size_t>(i)] - fast.time_s[static_cast<std::size_t>(i - 1)],
              0.1 / FootMove::kSamples - 1e-12);
  }
  EXPECT_LE(steps(fast, q), 1.0);
  // the time law: the path from rest to rest, progress monotone in time
  EXPECT_DOUBLE_EQ(fast.Progress(0.0), 0.0);
  EXPECT_DOUBLE_EQ(fast.Progress(fast.duration_s()), 1.0);
  double last = 0.0;
  for (double t = 0.0; t <= fast.duration_s(); t += 0.005) {
    EXPECT_GE(fast.Progress(t), last);
    last = fast.Progress(t);
  }
  EXPECT_TRUE(fast.At(0.0).isApprox(fast.from, 1e-12));
  EXPECT_TRUE(fast.At(1.0).isApprox(fast.to, 1e-9));
}

}  // namespace naokick

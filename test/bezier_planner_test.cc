#include "naokick/bezier_planner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace naokick {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- independent reference geometry: oriented rectangles in the ground plane -------------

struct Rect {
  Eigen::Vector2d center;
  Eigen::Vector2d ex;  // unit axes
  Eigen::Vector2d ey;
  double hx;
  double hy;
  std::array<Eigen::Vector2d, 4> Corners() const {
    return {center + hx * ex + hy * ey, center - hx * ex + hy * ey, center - hx * ex - hy * ey,
            center + hx * ex - hy * ey};
  }
};

double PointSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double s = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (p - (a + s * e)).norm();
}

// separating-axis test: the shortest shift along `axis` that separates the projections
// (negative: already separated by that much)
double AxisOverlap(const Rect& a, const Rect& b, const Eigen::Vector2d& axis) {
  double amin = 1e9, amax = -1e9, bmin = 1e9, bmax = -1e9;
  for (const auto& c : a.Corners()) {
    amin = std::min(amin, c.dot(axis));
    amax = std::max(amax, c.dot(axis));
  }
  for (const auto& c : b.Corners()) {
    bmin = std::min(bmin, c.dot(axis));
    bmax = std::max(bmax, c.dot(axis));
  }
  return std::min(amax - bmin, bmax - amin);
}

// distance between the rectangles, or minus the penetration depth (SAT) if they overlap
double RectGap(const Rect& a, const Rect& b) {
  double depth = 1e9;
  for (const Eigen::Vector2d& axis : {a.ex, a.ey, b.ex, b.ey}) {
    depth = std::min(depth, AxisOverlap(a, b, axis));
  }
  if (depth > 0.0) return -depth;
  double gap = 1e9;
  const auto ca = a.Corners();
  const auto cb = b.Corners();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      gap = std::min(gap, PointSegment(ca[i], cb[j], cb[(j + 1) % 4]));
      gap = std::min(gap, PointSegment(cb[i], ca[j], ca[(j + 1) % 4]));
    }
  }
  return gap;
}

class BezierPlannerTest : public ::testing::Test {
 protected:
  BezierPlannerConfig config_;
  BezierPlanner planner_{config_};
  std::mt19937 rng_{777u};

  static Eigen::Isometry3d SolePose(double x, double y, double yaw = 0.0) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    t.translation() = Eigen::Vector3d(x, y, 0.0);
    return t;
  }

  // the kicking foot's outline when its strike point is at p (foot without yaw)
  Rect KickRect(Side side, const Eigen::Vector3d& p, const Eigen::Vector2d& d) const {
    const Eigen::Vector3d sole = p - planner_.StrikeOffset(side, d);
    return Rect{sole.head<2>() + Eigen::Vector2d(config_.foot_center_m.x(),
                                                 SideSign(side) * config_.foot_center_m.y()),
                Eigen::Vector2d::UnitX(), Eigen::Vector2d::UnitY(), 0.5 * config_.foot_size_m.x(),
                0.5 * config_.foot_size_m.y()};
  }
  Rect SupportRect(Side support, const Eigen::Isometry3d& sole) const {
    const Eigen::Vector2d ex = sole.linear().col(0).head<2>().normalized();
    const Eigen::Vector2d ey(-ex.y(), ex.x());
    return Rect{sole.translation().head<2>() + config_.foot_center_m.x() * ex +
                    SideSign(support) * config_.foot_center_m.y() * ey,
                ex, ey, 0.5 * config_.foot_size_m.x(), 0.5 * config_.foot_size_m.y()};
  }
  double Gap(Side side, const Eigen::Vector3d& p, const Eigen::Vector2d& d,
             const Eigen::Isometry3d& support_sole) const {
    return RectGap(KickRect(side, p, d), SupportRect(Other(side), support_sole));
  }
};

TEST_F(BezierPlannerTest, ContactPointIsOnTheTargetLineAtBallRadius) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector2d ball(0.3 * u(rng_), 0.3 * u(rng_));
    const Eigen::Vector2d target(3.0 * u(rng_), 3.0 * u(rng_));
    const Eigen::Vector3d c = planner_.ContactPoint(ball, target);
    const Eigen::Vector2d w = c.head<2>() - ball;
    const Eigen::Vector2d to_target = target - ball;
    EXPECT_NEAR(w.norm(), config_.ball_radius_m, 1e-12);
    // on the line from the target through the ball centre, on the far side from the target
    EXPECT_NEAR(w.x() * to_target.y() - w.y() * to_target.x(), 0.0, 1e-12);
    EXPECT_LT(w.dot(to_target), 0.0);
    EXPECT_DOUBLE_EQ(c.z(), config_.strike_height_m);
  }
}

TEST_F(BezierPlannerTest, StrikeOffsetFacesTheKickDirection) {
  const double a = 0.5 * config_.foot_size_m.x();
  const double b = 0.5 * config_.foot_size_m.y();
  for (Side side : {Side::kLeft, Side::kRight}) {
    const Eigen::Vector2d c(config_.foot_center_m.x(), SideSign(side) * config_.foot_center_m.y());
    // axis directions: the centre of the face
    EXPECT_LT((planner_.StrikeOffset(side, {1, 0}).head<2>() - (c + Eigen::Vector2d(a, 0))).norm(), 1e-12);
    EXPECT_LT((planner_.StrikeOffset(side, {-1, 0}).head<2>() - (c - Eigen::Vector2d(a, 0))).norm(), 1e-12);
    EXPECT_LT((planner_.StrikeOffset(side, {0, 1}).head<2>() - (c + Eigen::Vector2d(0, b))).norm(), 1e-12);
    EXPECT_LT((planner_.StrikeOffset(side, {0, -1}).head<2>() - (c - Eigen::Vector2d(0, b))).norm(), 1e-12);
    Eigen::Vector2d prev = planner_.StrikeOffset(side, {1, 0}).head<2>();
    for (int k = 0; k <= 3600; ++k) {
      const double angle = 2.0 * kPi * k / 3600.0;
      const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
      const Eigen::Vector3d o = planner_.StrikeOffset(side, d);
      EXPECT_DOUBLE_EQ(o.z(), config_.strike_face_height_m);
      // on the outline's supporting line: no corner lies further along d
      double support = -1e9;
      for (double sx : {-1.0, 1.0}) {
        for (double sy : {-1.0, 1.0}) support = std::max(support, d.dot(c + Eigen::Vector2d(sx * a, sy * b)));
      }
      EXPECT_NEAR(d.dot(o.head<2>()), support, 1e-12);
      // close to the outline (within the face blend) and continuous in d
      const Eigen::Vector2d rel = o.head<2>() - c;
      EXPECT_LE(std::abs(rel.x()), a + 0.015);
      EXPECT_LE(std::abs(rel.y()), b + 0.015);
      EXPECT_LT((o.head<2>() - prev).norm(), 0.002) << "angle " << angle;
      prev = o.head<2>();
    }
  }
  // mirror symmetry left/right
  const Eigen::Vector3d l = planner_.StrikeOffset(Side::kLeft, {0.6, 0.8});
  const Eigen::Vector3d r = planner_.StrikeOffset(Side::kRight, {0.6, -0.8});
  EXPECT_NEAR(l.x(), r.x(), 1e-12);
  EXPECT_NEAR(l.y(), -r.y(), 1e-12);
  // sole = strike point − offset
  const Eigen::Vector3d p(0.1, 0.2, 0.05);
  EXPECT_LT((planner_.SoleFromStrike(Side::kLeft, p, {0.6, 0.8}) - (p - l)).norm(), 1e-15);
}

TEST_F(BezierPlannerTest, FootGapMatchesIndependentRectangleDistance) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Side side = trial % 2 == 0 ? Side::kLeft : Side::kRight;
    const Eigen::Isometry3d support = SolePose(0.05 * u(rng_), -SideSign(side) * 0.05 + 0.05 * u(rng_), 0.6 * u(rng_));
    const Eigen::Vector3d p(0.25 * u(rng_), 0.25 * u(rng_), 0.05);
    const Eigen::Vector2d d(u(rng_), u(rng_));
    const double expected = Gap(side, p, d, support);
    EXPECT_NEAR(planner_.FootGap(side, p, d, support), expected, 1e-9) << "trial " << trial;
  }
}

TEST_F(BezierPlannerTest, SwingBackPointIsOnTheCircleOppositeTheContact) {
  // support foot far away: no cropping
  const Eigen::Isometry3d far_support = SolePose(0.0, -5.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d neutral(0.05 * u(rng_), 0.06 + 0.02 * u(rng_), 0.05);
    const Eigen::Vector2d ball(0.2 + 0.1 * u(rng_), 0.05 + 0.1 * u(rng_));
    const Eigen::Vector2d target(2.0 * u(rng_), 2.0 * u(rng_));
    const Eigen::Vector3d p0 = planner_.SwingBackPoint(Side::kLeft, neutral, far_support, ball, target);
    const Eigen::Vector3d contact = planner_.ContactPoint(ball, target);
    EXPECT_NEAR((p0 - neutral).norm(), config_.swing_back_radius_m, 1e-12);
    EXPECT_DOUBLE_EQ(p0.z(), neutral.z());
    const Eigen::Vector2d out = (p0 - neutral).head<2>().normalized();
    const Eigen::Vector2d to_contact = (contact - neutral).head<2>().normalized();
    EXPECT_NEAR(out.dot(to_contact), -1.0, 1e-12);
  }
}

// where the curve last crosses the plane through c normal to d: the miss distance from c
double ContactMiss(const BezierCurve& curve, const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  const int n = 20000;
  for (int k = n; k > 0; --k) {
    const Eigen::Vector3d a = curve.Evaluate((k - 1.0) / n);
    const Eigen::Vector3d b = curve.Evaluate(static_cast<double>(k) / n);
    const double da = d.dot(a - c);
    const double db = d.dot(b - c);
    if (da <= 0.0 && db >= 0.0) {
      const double w = db - da > 0.0 ? -da / (db - da) : 0.0;
      return (a + w * (b - a) - c).norm();
    }
  }
  return 1e9;
}

TEST_F(BezierPlannerTest, KickCurveEndsAlongTheKickDirection) {
  const Eigen::Isometry3d support = SolePose(0.0, -0.05);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int accepted = 0;
  int trials = 0;
  double worst_miss = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    // balls ahead of the kicking (left) foot, kicked from 46° inward to 20° outward (kicked
    // further outward, the line behind the ball crosses the support foot's margin: cross kick)
    const Eigen::Vector2d ball(0.21 + 0.04 * u(rng_), 0.15 + 0.02 * u(rng_));
    const double bearing = -0.225 + 0.575 * u(rng_);
    const Eigen::Vector2d target = ball + 2.0 * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    const Eigen::Vector2d d = (target - ball).normalized();
    const Eigen::Vector3d d3(d.x(), d.y(), 0.0);
    const Eigen::Vector3d neutral =
        Eigen::Vector3d(0.0, 0.06, 0.03) + planner_.StrikeOffset(Side::kLeft, d);
    for (int n : {3, 4}) {
      ++trials;
      const Eigen::Vector3d p0 = planner_.SwingBackPoint(Side::kLeft, neutral, support, ball, target);
      BezierCurve curve;
      const bool ok = planner_.BuildKickCurve(Side::kLeft, p0, ball, target, n, support, &curve);
      EXPECT_EQ(curve.num_control_points(), n);
      const Eigen::Vector3d contact = planner_.ContactPoint(ball, target);
      const Eigen::Vector3d end = contact + config_.follow_through_m * d3;
      EXPECT_LT((curve.Evaluate(0.0) - p0).norm(), 1e-12);
      EXPECT_LT((curve.Evaluate(1.0) - end).norm(), 1e-12);
      const Eigen::Vector3d tangent = curve.Derivative(1.0).normalized();
      const double angle = std::acos(std::clamp(tangent.dot(d3), -1.0, 1.0));
      EXPECT_LT(angle, kPi / 180.0) << "n " << n << " trial " << trial;
      if (!ok) continue;
      ++accepted;
      // the foot passes the contact point (where it crosses the plane through c normal to d)
      const double miss = ContactMiss(curve, contact, d3);
      worst_miss = std::max(worst_miss, miss);
      EXPECT_LT(miss, 0.003) << "n " << n << " trial " << trial;
    }
  }
  std::printf("kick curves: %d of %d accepted, worst contact miss %.2f mm\n", accepted, trials,
              1e3 * worst_miss);
  // these balls are well clear of the support foot: the planner must find curves
  EXPECT_GT(accepted, 0.95 * trials);
}

TEST_F(BezierPlannerTest, FourPointCurveIsSymmetric) {
  const Eigen::Isometry3d far_support = SolePose(0.0, -5.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d p0(-0.05 + 0.03 * u(rng_), 0.08 + 0.03 * u(rng_), 0.05 + 0.01 * u(rng_));
    const Eigen::Vector2d ball(0.2 + 0.05 * u(rng_), 0.05 * u(rng_));
    const Eigen::Vector2d target(2.0, 1.5 * u(rng_));
    BezierCurve curve;
    ASSERT_TRUE(planner_.BuildKickCurve(Side::kLeft, p0, ball, target, 4, far_support, &curve));
    const Eigen::Vector3d& q0 = curve.control_point(0);
    const Eigen::Vector3d& q1 = curve.control_point(1);
    const Eigen::Vector3d& q2 = curve.control_point(2);
    const Eigen::Vector3d& q3 = curve.control_point(3);
    // triangles P1P0P3 and P2P3P0 similar: corresponding sides in the same ratio
    const double s1 = (q1 - q0).norm() / (q2 - q3).norm();
    const double s2 = (q0 - q3).norm() / (q3 - q0).norm();
    const double s3 = (q3 - q1).norm() / (q0 - q2).norm();
    EXPECT_NEAR(s1, s2, 1e-9);
    EXPECT_NEAR(s3, s2, 1e-9);
    // and the angles at P0 and P3 agree
    const double angle0 = std::acos((q1 - q0).normalized().dot((q3 - q0).normalized()));
    const double angle3 = std::acos((q2 - q3).normalized().dot((q0 - q3).normalized()));
    EXPECT_NEAR(angle0, angle3, 1e-9);
    // the curve is its own mirror image in the bisector plane of P0P3, traversed backwards
    const Eigen::Vector3d c = (q3 - q0).normalized();
    const Eigen::Vector3d mid = 0.5 * (q0 + q3);
    for (int k = 0; k <= 20; ++k) {
      const Eigen::Vector3d a = curve.Evaluate(k / 20.0);
      const Eigen::Vector3d mirrored = a - 2.0 * (a - mid).dot(c) * c;
      EXPECT_LT((mirrored - curve.Evaluate(1.0 - k / 20.0)).norm(), 1e-12);
    }
  }
}

// every ball on a grid around the feet, every 30° of target bearing, both stances, 3 and 4
// control points: whenever the planner accepts, the kicking foot keeps the margin at the
// swing-back point and along the whole curve (checked with the independent rectangle gap)
TEST_F(BezierPlannerTest, CroppingKeepsTheMarginOnAGridOfBallsAndBearings) {
  int cases = 0;
  int accepted = 0;
  int swing_back_feasible = 0;
  for (double stance_y : {0.05, 0.06}) {
    for (int ix = 0; ix <= 25; ++ix) {
      for (int iy = 0; iy <= 25; ++iy) {
        const Eigen::Vector2d ball(-0.2 + 0.02 * ix, -0.25 + 0.02 * iy);
        const Side side = ball.y() >= 0.0 ? Side::kLeft : Side::kRight;
        const Eigen::Isometry3d support = SolePose(0.0, -SideSign(side) * stance_y);
        for (int ib = 0; ib < 12; ++ib) {
          const double bearing = -kPi + ib * kPi / 6.0;
          const Eigen::Vector2d d(std::cos(bearing), std::sin(bearing));
          const Eigen::Vector2d target = ball + 1.5 * d;
          const Eigen::Vector3d neutral =
              Eigen::Vector3d(0.0, SideSign(side) * stance_y, 0.03) + planner_.StrikeOffset(side, d);
          const Eigen::Vector3d p0 = planner_.SwingBackPoint(side, neutral, support, ball, target);
          ASSERT_TRUE(p0.allFinite());
          EXPECT_LE((p0 - neutral).norm(), config_.swing_back_radius_m + 1e-9);
          const double gap0 = Gap(side, p0, d, support);
          swing_back_feasible += gap0 >= config_.support_margin_m ? 1 : 0;
          for (int n : {3, 4}) {
            ++cases;
            BezierCurve curve;
            const bool ok = planner_.BuildKickCurve(side, p0, ball, target, n, support, &curve);
            for (int k = 0; k <= 64; k += 8) ASSERT_TRUE(curve.Evaluate(k / 64.0).allFinite());
            if (!ok) continue;
            ++accepted;
            ASSERT_GE(gap0, config_.support_margin_m) << "swing back, ball " << ball.transpose();
            double lowest = 1e9;
            for (int k = 0; k <= 300; ++k) {
              lowest = std::min(lowest, Gap(side, curve.Evaluate(k / 300.0), d, support));
            }
            ASSERT_GE(lowest, config_.support_margin_m)
                << "ball " << ball.transpose() << " bearing " << bearing << " n " << n;
          }
        }
      }
    }
  }
  RecordProperty("cases", cases);
  RecordProperty("accepted", accepted);
  std::printf("grid: %d cases, %d accepted, %d swing-back points keep the margin (of %d)\n", cases,
              accepted, swing_back_feasible, cases / 2);
  // the check above is vacuous if the planner refuses everything (many grid balls lie on or
  // behind the feet, or need the foot to cross the support foot: refusing those is right)
  EXPECT_GT(accepted, cases / 3);
}

TEST_F(BezierPlannerTest, CropMovesTheSwingBackPointAwayFromTheSupportFoot) {
  // left foot kicking to the right: the ideal swing-back point lies towards the support foot
  const Eigen::Isometry3d support = SolePose(0.0, -0.05);
  const Eigen::Vector2d ball(0.15, 0.0);
  const Eigen::Vector2d target(0.5, -1.5);
  const Eigen::Vector2d d = (target - ball).normalized();
  const Eigen::Vector3d neutral = Eigen::Vector3d(0.0, 0.07, 0.03) + planner_.StrikeOffset(Side::kLeft, d);
  const Eigen::Vector3d contact = planner_.ContactPoint(ball, target);
  const Eigen::Vector3d ideal =
      neutral + config_.swing_back_radius_m *
                    Eigen::Vector3d((neutral - contact).x(), (neutral - contact).y(), 0).normalized();
  ASSERT_LT(Gap(Side::kLeft, ideal, d, support), config_.support_margin_m);  // needs cropping
  const Eigen::Vector3d p0 = planner_.SwingBackPoint(Side::kLeft, neutral, support, ball, target);
  EXPECT_GE(Gap(Side::kLeft, p0, d, support), config_.support_margin_m);
  EXPECT_LE((p0 - neutral).norm(), config_.swing_back_radius_m + 1e-12);
  // cropped, not collapsed: the crop boundary leaves most of the swing
  EXPECT_GT((p0 - neutral).norm(), 0.5 * config_.swing_back_radius_m);
  // and the linear swing-back motion keeps the margin
  for (int k = 0; k <= 100; ++k) {
    EXPECT_GE(Gap(Side::kLeft, neutral + (p0 - neutral) * (k / 100.0), d, support),
              config_.support_margin_m);
  }
}

TEST_F(BezierPlannerTest, NonFiniteInputGivesFiniteOutputAndFalse) {
  const Eigen::Isometry3d support = SolePose(0.0, -0.05);
  const Eigen::Vector3d p0(-0.05, 0.08, 0.05);
  const Eigen::Vector2d ball(0.2, 0.12);
  const Eigen::Vector2d target(2.0, 0.12);
  const Eigen::Vector3d bad3(kNaN, 0.0, 0.0);
  const Eigen::Vector2d bad2(0.0, kNaN);
  Eigen::Isometry3d bad_pose = support;
  bad_pose.translation().x() = kNaN;
  BezierCurve curve;
  EXPECT_FALSE(planner_.BuildKickCurve(Side::kLeft, bad3, ball, target, 3, support, &curve));
  EXPECT_TRUE(curve.Evaluate(0.5).allFinite());
  EXPECT_FALSE(planner_.BuildKickCurve(Side::kLeft, p0, bad2, target, 4, support, &curve));
  EXPECT_TRUE(curve.Evaluate(0.5).allFinite());
  EXPECT_FALSE(planner_.BuildKickCurve(Side::kLeft, p0, ball, bad2, 4, support, &curve));
  EXPECT_TRUE(curve.Evaluate(0.5).allFinite());
  EXPECT_FALSE(planner_.BuildKickCurve(Side::kLeft, p0, ball, target, 3, bad_pose, &curve));
  EXPECT_TRUE(curve.Evaluate(0.5).allFinite());
  EXPECT_FALSE(planner_.BuildKickCurve(Side::kLeft, p0, ball, target, 5, support, &curve));
  EXPECT_FALSE(planner_.BuildKickCurve(Side::kLeft, p0, ball, target, 3, support, nullptr));
  EXPECT_TRUE(planner_.BuildKickCurve(Side::kLeft, p0, ball, target, 3, support, &curve));

  EXPECT_TRUE(planner_.SwingBackPoint(Side::kLeft, bad3, support, ball, target).allFinite());
  EXPECT_TRUE(planner_.SwingBackPoint(Side::kLeft, p0, bad_pose, ball, target).allFinite());
  EXPECT_TRUE(planner_.SwingBackPoint(Side::kLeft, p0, support, bad2, target).allFinite());
  EXPECT_TRUE(planner_.SwingBackPoint(Side::kLeft, p0, support, ball, bad2).allFinite());
  EXPECT_TRUE(planner_.StrikeOffset(Side::kRight, bad2).allFinite());
  EXPECT_TRUE(planner_.StrikeOffset(Side::kRight, Eigen::Vector2d::Zero()).allFinite());
  EXPECT_TRUE(planner_.ContactPoint(bad2, target).allFinite());
  EXPECT_TRUE(std::isfinite(planner_.FootGap(Side::kLeft, bad3, bad2, bad_pose)));
  EXPECT_TRUE(Interpolate(bad3, p0, 0.5).allFinite());
  EXPECT_TRUE(Interpolate(p0, p0, kNaN).allFinite());
}

TEST_F(BezierPlannerTest, InterpolateLinearAndSmoothstep) {
  const Eigen::Vector3d a(0.0, 0.1, 0.02);
  const Eigen::Vector3d b(-0.05, 0.12, 0.05);
  for (Easing e : {Easing::kLinear, Easing::kSmoothstep}) {
    EXPECT_LT((Interpolate(a, b, 0.0, e) - a).norm(), 1e-15);
    EXPECT_LT((Interpolate(a, b, 1.0, e) - b).norm(), 1e-15);
    EXPECT_LT((Interpolate(a, b, 0.5, e) - 0.5 * (a + b)).norm(), 1e-15);
    EXPECT_LT((Interpolate(a, b, 7.0, e) - b).norm(), 1e-15);
  }
  EXPECT_LT((Interpolate(a, b, 0.25) - (a + 0.25 * (b - a))).norm(), 1e-15);
  EXPECT_LT((Interpolate(a, b, 0.25, Easing::kSmoothstep) - (a + 0.15625 * (b - a))).norm(), 1e-15);
  // smoothstep starts and ends at rest
  const double h = 1e-4;
  EXPECT_LT((Interpolate(a, b, h, Easing::kSmoothstep) - a).norm(), 1e-6);
}

TEST_F(BezierPlannerTest, ConfigRefusesBadValues) {
  auto refused = [](void (*mutate)(BezierPlannerConfig*), const std::string& field) {
    BezierPlannerConfig c;
    mutate(&c);
    try {
      BezierPlanner p(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what()).find(field) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(refused([](BezierPlannerConfig* c) { c->ball_radius_m = 0.0; }, "ball_radius_m"));
  EXPECT_TRUE(refused([](BezierPlannerConfig* c) { c->swing_back_radius_m = -0.01; }, "swing_back_radius_m"));
  EXPECT_TRUE(refused([](BezierPlannerConfig* c) { c->support_margin_m = kNaN; }, "support_margin_m"));
  EXPECT_TRUE(refused([](BezierPlannerConfig* c) { c->strike_height_m = 0.5; }, "strike_height_m"));
  EXPECT_TRUE(refused([](BezierPlannerConfig* c) { c->follow_through_m = -1.0; }, "follow_through_m"));
  EXPECT_TRUE(refused([](BezierPlannerConfig* c) { c->four_point_ratio = 0.6; }, "four_point_ratio"));
  EXPECT_TRUE(refused([](BezierPlannerConfig* c) { c->strike_face_height_m = 0.2; }, "strike_face_height_m"));
  EXPECT_TRUE(refused([](BezierPlannerConfig* c) { c->foot_size_m.x() = 0.0; }, "foot_size_m.x"));
  EXPECT_TRUE(refused([](BezierPlannerConfig* c) { c->foot_center_m.y() = 0.5; }, "foot_center_m.y"));
  EXPECT_NO_THROW(BezierPlanner(BezierPlannerConfig{}));
}

}  // namespace
}  // namespace naokick

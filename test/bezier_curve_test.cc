#include "naokick/bezier_curve.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace naokick {
namespace {

// de Casteljau's algorithm: repeated linear interpolation, independent of the Bernstein form
Eigen::Vector3d DeCasteljau(std::vector<Eigen::Vector3d> p, double t) {
  for (std::size_t level = p.size(); level > 1; --level) {
    for (std::size_t i = 0; i + 1 < level; ++i) p[i] = (1.0 - t) * p[i] + t * p[i + 1];
  }
  return p[0];
}

// arc length by a fine polyline (independent of the quadrature table)
double PolylineLength(const std::vector<Eigen::Vector3d>& p, double t0, double t1, int n) {
  double s = 0.0;
  Eigen::Vector3d prev = DeCasteljau(p, t0);
  for (int k = 1; k <= n; ++k) {
    const Eigen::Vector3d q = DeCasteljau(p, t0 + (t1 - t0) * k / n);
    s += (q - prev).norm();
    prev = q;
  }
  return s;
}

class BezierCurveTest : public ::testing::Test {
 protected:
  std::vector<Eigen::Vector3d> RandomPoints(int count) {
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    std::vector<Eigen::Vector3d> p;
    for (int i = 0; i < count; ++i) p.emplace_back(u(rng_), u(rng_), u(rng_));
    return p;
  }
  static BezierCurve Make(const std::vector<Eigen::Vector3d>& p) {
    BezierCurve::ControlPoints cp;
    cp.fill(Eigen::Vector3d::Zero());
    for (std::size_t i = 0; i < p.size(); ++i) cp[i] = p[i];
    BezierCurve c;
    EXPECT_TRUE(c.Set(cp, static_cast<int>(p.size())));
    return c;
  }
  std::mt19937 rng_{20240611u};
};

TEST_F(BezierCurveTest, EndpointsAreFirstAndLastControlPoints) {
  for (int count = 1; count <= 4; ++count) {
    for (int trial = 0; trial < 20; ++trial) {
      const auto p = RandomPoints(count);
      const BezierCurve c = Make(p);
      EXPECT_EQ(c.num_control_points(), count);
      EXPECT_LT((c.Evaluate(0.0) - p.front()).norm(), 1e-12);
      EXPECT_LT((c.Evaluate(1.0) - p.back()).norm(), 1e-12);
      EXPECT_LT((c.Point(0, 7) - p.front()).norm(), 1e-12);
      EXPECT_LT((c.Point(7, 7) - p.back()).norm(), 1e-12);
    }
  }
}

TEST_F(BezierCurveTest, EndTangentsFollowTheControlPolygon) {
  for (int count = 2; count <= 4; ++count) {
    for (int trial = 0; trial < 20; ++trial) {
      const auto p = RandomPoints(count);
      const BezierCurve c = Make(p);
      const double n = count - 1;
      // C'(0) = n (P1 − P0), C'(1) = n (Pn − Pn−1)
      EXPECT_LT((c.Derivative(0.0) - n * (p[1] - p[0])).norm(), 1e-12);
      EXPECT_LT((c.Derivative(1.0) - n * (p[count - 1] - p[count - 2])).norm(), 1e-12);
    }
  }
}

TEST_F(BezierCurveTest, MatchesDeCasteljauAndFiniteDifferences) {
  for (int count = 1; count <= 4; ++count) {
    for (int trial = 0; trial < 20; ++trial) {
      const auto p = RandomPoints(count);
      const BezierCurve c = Make(p);
      for (int k = 0; k <= 50; ++k) {
        const double t = k / 50.0;
        EXPECT_LT((c.Evaluate(t) - DeCasteljau(p, t)).norm(), 1e-12) << "count " << count;
        const double h = 1e-6;
        const double ta = std::max(0.0, t - h);
        const double tb = std::min(1.0, t + h);
        const Eigen::Vector3d fd = (DeCasteljau(p, tb) - DeCasteljau(p, ta)) / (tb - ta);
        EXPECT_LT((c.Derivative(t) - fd).norm(), 1e-5);
      }
    }
  }
}

TEST_F(BezierCurveTest, InterpolationCountPointsAreUniformInT) {
  const auto p = RandomPoints(4);
  const BezierCurve c = Make(p);
  for (int n : {1, 5, 10}) {
    for (int k = 0; k <= n; ++k) {
      EXPECT_LT((c.Point(k, n) - DeCasteljau(p, static_cast<double>(k) / n)).norm(), 1e-12);
    }
    EXPECT_LT((c.Point(n + 3, n) - p.back()).norm(), 1e-12);  // clamped
    EXPECT_LT((c.Point(-2, n) - p.front()).norm(), 1e-12);
  }
}

TEST_F(BezierCurveTest, StraightLineLengthIsTheDistance) {
  const Eigen::Vector3d a(0.01, -0.1, 0.03);
  const Eigen::Vector3d b(0.25, 0.05, 0.05);
  // collinear, ordered inner points (non-uniform speed)
  const BezierCurve c({a, a + 0.1 * (b - a), a + 0.8 * (b - a), b});
  EXPECT_NEAR(c.length_m(), (b - a).norm(), 1e-12);
  EXPECT_NEAR(c.ArcLengthAt(1.0), (b - a).norm(), 1e-12);
  // on a straight line, the point at arc length s is s along the line
  for (int k = 0; k <= 20; ++k) {
    const double s = c.length_m() * k / 20.0;
    EXPECT_LT((c.EvaluateByArcLength(s) - (a + s * (b - a).normalized())).norm(), 1e-9);
  }
}

TEST_F(BezierCurveTest, ArcLengthMatchesPolylineOnCurvedCurves) {
  for (int trial = 0; trial < 20; ++trial) {
    const auto p = RandomPoints(4);
    const BezierCurve c = Make(p);
    EXPECT_NEAR(c.length_m(), PolylineLength(p, 0.0, 1.0, 20000), 1e-6);
    EXPECT_NEAR(c.ArcLengthAt(0.37), PolylineLength(p, 0.0, 0.37, 20000), 1e-6);
  }
}

TEST_F(BezierCurveTest, EvaluateByArcLengthIsMonotoneAndUniform) {
  for (int trial = 0; trial < 20; ++trial) {
    const auto p = RandomPoints(4);
    const BezierCurve c = Make(p);
    const double total = c.length_m();
    double t_prev = -1.0;
    double s_prev = -1.0;
    for (int k = 0; k <= 1000; ++k) {
      const double s = total * k / 1000.0;
      const double t = c.ParameterAtArcLength(s);
      EXPECT_GE(t, t_prev);
      t_prev = t;
      // the parameter found really is at arc length s (checked with the polyline)
      if (k % 100 == 0) {
        EXPECT_NEAR(PolylineLength(p, 0.0, t, 20000), s, 1e-6);
      }
      const double s_at = c.ArcLengthAt(t);
      EXPECT_GE(s_at, s_prev - 1e-12);
      s_prev = s_at;
    }
    // uniform arc points: equal spacing along the curve
    const int n = 8;
    for (int k = 0; k < n; ++k) {
      const double piece = c.ArcLengthAt(c.ParameterAtArcLength(total * (k + 1) / n)) -
                           c.ArcLengthAt(c.ParameterAtArcLength(total * k / n));
      EXPECT_NEAR(piece, total / n, 1e-9);
    }
    EXPECT_LT((c.ArcPoint(n, n) - p.back()).norm(), 1e-9);
    EXPECT_LT((c.ArcPoint(0, n) - p.front()).norm(), 1e-12);
  }
}

TEST_F(BezierCurveTest, InvalidInputGivesFiniteSafeCurve) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  BezierCurve::ControlPoints cp;
  cp.fill(Eigen::Vector3d(0.1, 0.2, 0.3));
  cp[1] = Eigen::Vector3d(nan, 0.0, 0.0);
  BezierCurve c;
  EXPECT_FALSE(c.Set(cp, 4));
  EXPECT_FALSE(c.Set(cp, 0));
  EXPECT_FALSE(c.Set(cp, 5));
  EXPECT_TRUE(c.Evaluate(0.5).allFinite());
  for (double t : {nan, inf, -inf, -1.0, 2.0}) {
    EXPECT_TRUE(c.Evaluate(t).allFinite());
    EXPECT_TRUE(c.Derivative(t).allFinite());
    EXPECT_TRUE(c.EvaluateByArcLength(t).allFinite());
  }
  EXPECT_THROW(BezierCurve({Eigen::Vector3d(nan, 0, 0)}), std::invalid_argument);
  EXPECT_THROW(BezierCurve({}), std::invalid_argument);
  const BezierCurve ok({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()});
  EXPECT_LT((ok.Evaluate(nan) - Eigen::Vector3d::Zero()).norm(), 1e-15);
  EXPECT_LT((ok.Evaluate(inf) - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  EXPECT_TRUE(ok.EvaluateByArcLength(nan).allFinite());
}

}  // namespace
}  // namespace naokick

// convex::Hull, convex::SignedDistance, convex::Gap, convex::Intersect, convex::Area and
// convex::IsConvexCounterClockwise against brute-force oracles over random point sets:
// the hull's vertices are input points, turn left, contain every input point and reach as far
// as the points in every direction; the signed distance has the sign of a ray-crossing
// point-in-polygon test and the magnitude of the smallest point-to-segment distance (computed
// in long double, the segment sampled by its closest-point parameter found by ternary search);
// the intersection of two hulls holds a sample point exactly where both do (ray crossing), and its
// area is the sampled share of the box.
#include "naokick/convex_polygon.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace naokick {
namespace {

using Points = std::vector<Eigen::Vector2d>;

// crossings of a ray from p towards +x with the polygon's edges (odd: inside)
bool InsideByRayCrossing(const Points& poly, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

// distance from p to the segment ab by ternary search of the convex |a + t(b − a) − p|², t ∈ [0, 1]
long double SegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  auto d2 = [&](long double t) {
    const long double x = a.x() + t * (static_cast<long double>(b.x()) - a.x()) - p.x();
    const long double y = a.y() + t * (static_cast<long double>(b.y()) - a.y()) - p.y();
    return x * x + y * y;
  };
  long double lo = 0.0L, hi = 1.0L;
  for (int i = 0; i < 200; ++i) {
    const long double m1 = lo + (hi - lo) / 3.0L, m2 = hi - (hi - lo) / 3.0L;
    if (d2(m1) < d2(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return std::sqrt(std::min({d2(0.0L), d2(1.0L), d2(0.5L * (lo + hi))}));
}

Points RandomPoints(std::mt19937* rng, int n) {
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  Points pts(static_cast<std::size_t>(n));
  for (auto& p : pts) p = Eigen::Vector2d(u(*rng), u(*rng));
  return pts;
}

Points HullOf(Points pts) {
  std::array<Eigen::Vector2d, convex::kMaxHullPoints> hull;
  const int n = convex::Hull(pts.data(), static_cast<int>(pts.size()), hull.data(), convex::kMaxHullPoints);
  return Points(hull.begin(), hull.begin() + n);
}

TEST(ConvexPolygonTest, HullIsConvexContainsEveryPointAndReachesAsFarInEveryDirection) {
  std::mt19937 rng(15);
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 3 + trial % (convex::kMaxHullPoints - 2);
    const Points pts = RandomPoints(&rng, n);
    const Points hull = HullOf(pts);
    ASSERT_GE(hull.size(), 3u);
    for (const Eigen::Vector2d& v : hull) {
      EXPECT_TRUE(std::any_of(pts.begin(), pts.end(), [&](const Eigen::Vector2d& p) { return p == v; }));
    }
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const Eigen::Vector2d& a = hull[i];
      const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
      const Eigen::Vector2d& c = hull[(i + 2) % hull.size()];
      EXPECT_GT((b - a).x() * (c - b).y() - (b - a).y() * (c - b).x(), 0.0) << "trial " << trial;  // left turn
      for (const Eigen::Vector2d& p : pts) {
        EXPECT_GE((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x(), -1e-12) << "trial " << trial;
      }
    }
    for (int k = 0; k < 32; ++k) {
      const double angle = 2.0 * M_PI * k / 32.0;
      const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
      double reach_pts = -1e9, reach_hull = -1e9;
      for (const Eigen::Vector2d& p : pts) reach_pts = std::max(reach_pts, d.dot(p));
      for (const Eigen::Vector2d& v : hull) reach_hull = std::max(reach_hull, d.dot(v));
      EXPECT_DOUBLE_EQ(reach_hull, reach_pts);
    }
  }
}

TEST(ConvexPolygonTest, SignedDistanceMatchesPointInPolygonAndTheNearestEdge) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int trial = 0; trial < 300; ++trial) {
    const Points hull = HullOf(RandomPoints(&rng, 4 + trial % 12));
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector2d p(u(rng), u(rng));
      long double oracle = std::numeric_limits<long double>::infinity();
      for (std::size_t i = 0; i < hull.size(); ++i) {
        oracle = std::min(oracle, SegmentDistance(hull[i], hull[(i + 1) % hull.size()], p));
      }
      if (InsideByRayCrossing(hull, p)) oracle = -oracle;
      Eigen::Vector2d nearest, normal;
      const double d = convex::SignedDistance(hull.data(), static_cast<int>(hull.size()), p, &nearest, &normal);
      EXPECT_NEAR(d, static_cast<double>(oracle), 1e-12) << "trial " << trial << " point " << p.transpose();
      EXPECT_NEAR((nearest - p).norm(), std::abs(d), 1e-12);
      EXPECT_NEAR(normal.norm(), 1.0, 1e-12);
      // the nearest point plus the signed distance along the normal gives p back
      EXPECT_NEAR((nearest + d * normal - p).norm(), 0.0, 1e-9) << "trial " << trial;
    }
  }
}

// both feet's corners as kick_sim's plant computes them: the rear corners' x differ by ulps, so
// sorted by (x, y) they do not run along the rear edge in order; a collinearity tolerance in the
// hull then dropped the outer rear corner (the polygon was not convex, margins 3 cm off)
TEST(ConvexPolygonTest, NearlyVerticalCollinearCornersKeepTheExtremeOnes) {
  Points pts = {{-0.057500000000000037, 0.012500000000000004}, {-0.057500000000000037, 0.10250000000000001},
                {-0.057500000000000023, -0.10250000000000001}, {-0.057500000000000023, -0.012500000000000004},
                {0.10249999999999998, -0.10250000000000001}, {0.10249999999999998, -0.012500000000000004},
                {0.10249999999999997, 0.012500000000000004}, {0.10249999999999997, 0.10250000000000001}};
  const Points hull = HullOf(pts);
  for (const Eigen::Vector2d& p : pts) {
    EXPECT_LE(convex::SignedDistance(hull.data(), static_cast<int>(hull.size()), p), 1e-12) << p.transpose();
  }
  EXPECT_NEAR(convex::SignedDistance(hull.data(), static_cast<int>(hull.size()), Eigen::Vector2d(0.0225, 0.0)), -0.08, 1e-12);
}

TEST(ConvexPolygonTest, DegenerateInputs) {
  std::array<Eigen::Vector2d, 3> line = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 2)};
  std::array<Eigen::Vector2d, 4> hull;
  EXPECT_EQ(convex::Hull(line.data(), 3, hull.data(), 4), 2);
  EXPECT_EQ(convex::Hull(line.data(), 1, hull.data(), 4), 0);
  std::array<Eigen::Vector2d, 4> same;
  same.fill(Eigen::Vector2d(0.1, 0.2));
  EXPECT_LT(convex::Hull(same.data(), 4, hull.data(), 4), 3);
  EXPECT_EQ(convex::SignedDistance(hull.data(), 0, Eigen::Vector2d::Zero()), -std::numeric_limits<double>::infinity());
  // a square: 0.5 inside from the centre, 1 outside beyond an edge
  std::array<Eigen::Vector2d, 4> sq = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 1)};
  EXPECT_DOUBLE_EQ(convex::SignedDistance(sq.data(), 4, Eigen::Vector2d(0.5, 0.5)), -0.5);
  EXPECT_DOUBLE_EQ(convex::SignedDistance(sq.data(), 4, Eigen::Vector2d(2.0, 0.5)), 1.0);
}

// convex::Gap of random rectangle pairs (the use: two turned foot outlines) against sampling: they
// overlap if a point of a 40 × 40 grid over one lies inside the other by ray crossing, and then
// Gap ≤ 0; else Gap is their distance, the smallest distance from 400 points along each edge of one
// to the other (within the sampling's 1e-6 m).
TEST(ConvexPolygonTest, GapOfRectanglesMatchesSampling) {
  std::mt19937 rng(11u);
  std::uniform_real_distribution<double> pos(-0.2, 0.2), size(0.02, 0.2), yaw(-M_PI, M_PI);
  auto rect = [&](Points* r) {
    const Eigen::Vector2d c(pos(rng), pos(rng)), h(0.5 * size(rng), 0.5 * size(rng));
    const Eigen::Rotation2Dd turn(yaw(rng));
    *r = {c + turn * Eigen::Vector2d(-h.x(), -h.y()), c + turn * Eigen::Vector2d(h.x(), -h.y()),
          c + turn * Eigen::Vector2d(h.x(), h.y()), c + turn * Eigen::Vector2d(-h.x(), h.y())};
  };
  int apart = 0, overlapping = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Points a, b;
    rect(&a);
    rect(&b);
    bool overlap = false;
    for (int i = 0; i <= 40 && !overlap; ++i) {
      for (int j = 0; j <= 40 && !overlap; ++j) {
        const Eigen::Vector2d p = a[0] + (i / 40.0) * (a[1] - a[0]) + (j / 40.0) * (a[3] - a[0]);
        overlap = InsideByRayCrossing(b, p);
      }
    }
    const double gap = convex::Gap(a.data(), 4, b.data(), 4);
    if (overlap) {
      ++overlapping;
      EXPECT_LE(gap, 0.0) << "trial " << trial;
      continue;
    }
    double sampled = std::numeric_limits<double>::infinity();
    for (const Points* from : {&a, &b}) {
      const Points& other = from == &a ? b : a;
      for (std::size_t e = 0; e < 4; ++e) {
        for (int k = 0; k <= 400; ++k) {
          const Eigen::Vector2d p = (*from)[e] + (k / 400.0) * ((*from)[(e + 1) % 4] - (*from)[e]);
          sampled = std::min(sampled, convex::SignedDistance(other.data(), 4, p));
        }
      }
    }
    if (sampled <= 0.0) continue;  // touching within the grid's resolution: not decided here
    ++apart;
    EXPECT_LE(gap, sampled + 1e-12) << "trial " << trial;
    EXPECT_GE(gap, sampled - 1e-6) << "trial " << trial;
  }
  EXPECT_GT(apart, 50);
  EXPECT_GT(overlapping, 50);
  // two bars crossing like a plus sign: no vertex of either inside the other, yet they overlap
  const std::array<Eigen::Vector2d, 4> h = {Eigen::Vector2d(-1, -0.1), Eigen::Vector2d(1, -0.1), Eigen::Vector2d(1, 0.1),
                                            Eigen::Vector2d(-1, 0.1)};
  const std::array<Eigen::Vector2d, 4> v = {Eigen::Vector2d(-0.1, -1), Eigen::Vector2d(0.1, -1), Eigen::Vector2d(0.1, 1),
                                            Eigen::Vector2d(-0.1, 1)};
  EXPECT_LE(convex::Gap(h.data(), 4, v.data(), 4), 0.0);
  EXPECT_EQ(convex::Gap(h.data(), 0, v.data(), 4), std::numeric_limits<double>::infinity());
}

TEST(ConvexPolygonTest, IntersectionHoldsExactlyThePointsInBothAndItsAreaMatchesSampling) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  int overlapping = 0, apart = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Points a = HullOf(RandomPoints(&rng, 3 + trial % 14));
    Points moved = RandomPoints(&rng, 3 + (trial * 7) % 14);
    const Eigen::Vector2d offset(u(rng), u(rng));
    for (auto& p : moved) p = 0.7 * p + offset;
    const Points b = HullOf(moved);
    if (a.size() < 3 || b.size() < 3) continue;
    ASSERT_TRUE(convex::IsConvexCounterClockwise(a.data(), static_cast<int>(a.size())));
    std::array<Eigen::Vector2d, convex::kMaxIntersectionVertices> out;
    const int n = convex::Intersect(a.data(), static_cast<int>(a.size()), b.data(), static_cast<int>(b.size()), out.data(),
                                    convex::kMaxIntersectionVertices);
    const Points c(out.begin(), out.begin() + n);
    int in_both = 0, samples = 0;
    for (int i = 0; i < 120; ++i) {
      for (int j = 0; j < 120; ++j) {
        const Eigen::Vector2d p(-0.4 + (i + 0.5) * 0.8 / 120, -0.4 + (j + 0.5) * 0.8 / 120);
        const bool both = InsideByRayCrossing(a, p) && InsideByRayCrossing(b, p);
        ++samples;
        in_both += both;
        if (n >= 3 && std::abs(convex::SignedDistance(c.data(), n, p)) > 1e-9) {
          EXPECT_EQ(InsideByRayCrossing(c, p), both) << "trial " << trial << " at " << p.transpose();
        }
      }
    }
    if (n == 0) {
      ++apart;
      EXPECT_LE(in_both, 2) << "trial " << trial << ": no intersection, yet sample points in both";
      continue;
    }
    ++overlapping;
    EXPECT_TRUE(convex::IsConvexCounterClockwise(c.data(), n)) << "trial " << trial;
    EXPECT_NEAR(convex::Area(c.data(), n), 0.64 * in_both / samples, 0.64 * 0.02 + 0.005 * 0.64) << "trial " << trial;
  }
  EXPECT_GT(overlapping, 50);
  EXPECT_GT(apart, 10);
}

TEST(ConvexPolygonTest, AreaConvexityAndDegenerateIntersections) {
  const std::array<Eigen::Vector2d, 4> square = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1),
                                                 Eigen::Vector2d(0, 1)};
  const std::array<Eigen::Vector2d, 4> clockwise = {square[0], square[3], square[2], square[1]};
  EXPECT_DOUBLE_EQ(convex::Area(square.data(), 4), 1.0);
  EXPECT_DOUBLE_EQ(convex::Area(clockwise.data(), 4), -1.0);
  EXPECT_TRUE(convex::IsConvexCounterClockwise(square.data(), 4));
  EXPECT_FALSE(convex::IsConvexCounterClockwise(clockwise.data(), 4));
  const std::array<Eigen::Vector2d, 4> repeated = {square[0], square[1], square[1], square[2]};
  EXPECT_FALSE(convex::IsConvexCounterClockwise(repeated.data(), 4));
  // a pentagram's points: every turn to the left, yet twice around
  std::array<Eigen::Vector2d, 5> star;
  for (int i = 0; i < 5; ++i) star[static_cast<std::size_t>(i)] = Eigen::Vector2d(std::cos(4 * M_PI * i / 5), std::sin(4 * M_PI * i / 5));
  EXPECT_FALSE(convex::IsConvexCounterClockwise(star.data(), 5));
  std::array<Eigen::Vector2d, convex::kMaxIntersectionVertices> out;
  // the square with itself: itself; sharing only an edge or a corner: none
  EXPECT_EQ(convex::Intersect(square.data(), 4, square.data(), 4, out.data(), convex::kMaxIntersectionVertices), 4);
  EXPECT_DOUBLE_EQ(convex::Area(out.data(), 4), 1.0);
  // a rectangle sharing the square's bottom edge line, and one sharing its corner (1, 0) along
  // that line: no vertex on a straight edge in the result
  const std::array<Eigen::Vector2d, 4> flat = {Eigen::Vector2d(0.5, 0), Eigen::Vector2d(2, 0), Eigen::Vector2d(2, 0.5),
                                               Eigen::Vector2d(0.5, 0.5)};
  EXPECT_EQ(convex::Intersect(square.data(), 4, flat.data(), 4, out.data(), convex::kMaxIntersectionVertices), 4);
  EXPECT_TRUE(convex::IsConvexCounterClockwise(out.data(), 4));
  EXPECT_DOUBLE_EQ(convex::Area(out.data(), 4), 0.25);
  std::array<Eigen::Vector2d, 4> right = square, corner = square;
  for (auto& p : right) p.x() += 1.0;
  for (auto& p : corner) p += Eigen::Vector2d(1.0, 1.0);
  EXPECT_EQ(convex::Intersect(square.data(), 4, right.data(), 4, out.data(), convex::kMaxIntersectionVertices), 0);
  EXPECT_EQ(convex::Intersect(square.data(), 4, corner.data(), 4, out.data(), convex::kMaxIntersectionVertices), 0);
  EXPECT_EQ(convex::Intersect(square.data(), 2, square.data(), 4, out.data(), convex::kMaxIntersectionVertices), 0);
  // room for fewer vertices than the intersection has: as many as there is room for, inside it
  std::array<Eigen::Vector2d, 4> turned;
  for (int i = 0; i < 4; ++i) {
    const double a = M_PI / 2 * i;  // a diamond whose corners stick out of the square
    turned[static_cast<std::size_t>(i)] = Eigen::Vector2d(0.5, 0.5) + 0.7 * Eigen::Vector2d(std::cos(a), std::sin(a));
  }
  EXPECT_EQ(convex::Intersect(square.data(), 4, turned.data(), 4, out.data(), convex::kMaxIntersectionVertices), 8);
  EXPECT_EQ(convex::Intersect(square.data(), 4, turned.data(), 4, out.data(), 5), 5);
  for (int i = 0; i < 5; ++i) EXPECT_LE(convex::SignedDistance(square.data(), 4, out[static_cast<std::size_t>(i)]), 1e-12);
}

}  // namespace
}  // namespace naokick

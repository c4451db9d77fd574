#include "naokick/convex_polygon.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace naokick {
namespace convex {
namespace {

// > 0: o → a → b turns left (counter-clockwise)
double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) noexcept {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// a point is dropped when o → a → p does not turn left by the exact sign of the cross product:
// a tolerance (such as 1e-15 m²) drops extreme points when nearly vertical collinear points
// differ in x by an ulp, so that the sort order runs against y along the line (the two feet's
// rear corners in kick_sim: the hull lost a corner and was not convex)
constexpr double kCollinear = 0.0;

}  // namespace

int Hull(Eigen::Vector2d* points, int n, Eigen::Vector2d* hull, int max_vertices) noexcept {
  n = std::clamp(n, 0, kMaxHullPoints);
  if (n < 2 || max_vertices <= 0) return 0;
  std::sort(points, points + n, [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::array<Eigen::Vector2d, 2 * kMaxHullPoints + 1> h;
  int k = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = points[i];
    while (k >= 2 && Cross(h[static_cast<std::size_t>(k - 2)], h[static_cast<std::size_t>(k - 1)], p) <= kCollinear) --k;
    h[static_cast<std::size_t>(k++)] = p;
  }
  const int lower = k + 1;
  for (int i = n - 2; i >= 0; --i) {
    const Eigen::Vector2d& p = points[i];
    while (k >= lower && Cross(h[static_cast<std::size_t>(k - 2)], h[static_cast<std::size_t>(k - 1)], p) <= kCollinear) {
      --k;
    }
    h[static_cast<std::size_t>(k++)] = p;
  }
  const int count = std::min(k - 1, max_vertices);
  for (int i = 0; i < count; ++i) hull[i] = h[static_cast<std::size_t>(i)];
  return count;
}

double SignedDistance(const Eigen::Vector2d* v, int n, const Eigen::Vector2d& p, Eigen::Vector2d* nearest,
                      Eigen::Vector2d* normal) noexcept {
  bool inside = true;
  double best2 = std::numeric_limits<double>::infinity();
  int best_edge = 0;
  Eigen::Vector2d best_point = p;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = v[i];
    const Eigen::Vector2d e = v[i + 1 < n ? i + 1 : 0] - a;
    const Eigen::Vector2d w = p - a;
    if (e.x() * w.y() - e.y() * w.x() < 0.0) inside = false;
    const double len2 = e.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp(e.dot(w) / len2, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d r = w - s * e;
    const double dist2 = r.squaredNorm();
    if (dist2 < best2) {
      best2 = dist2;
      best_edge = i;
      best_point = p - r;
    }
  }
  const double best = std::sqrt(best2);
  if (nearest != nullptr) *nearest = best_point;
  if (normal != nullptr) {
    if (!inside && best > 1e-12) {
      *normal = (p - best_point) / best;
    } else if (n > 0) {
      const Eigen::Vector2d e = v[best_edge + 1 < n ? best_edge + 1 : 0] - v[best_edge];
      const double len = e.norm();
      *normal = len > 0.0 ? Eigen::Vector2d(e.y() / len, -e.x() / len) : Eigen::Vector2d::UnitX();
    } else {
      *normal = Eigen::Vector2d::UnitX();
    }
  }
  return inside ? -best : best;
}

namespace {

// whether the segments [p, q] and [r, s] cross at a point inside both (touching ends included)
bool SegmentsCross(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r,
                   const Eigen::Vector2d& s) noexcept {
  const double d1 = Cross(p, q, r), d2 = Cross(p, q, s), d3 = Cross(r, s, p), d4 = Cross(r, s, q);
  return ((d1 <= 0.0 && d2 >= 0.0) || (d1 >= 0.0 && d2 <= 0.0)) && ((d3 <= 0.0 && d4 >= 0.0) || (d3 >= 0.0 && d4 <= 0.0)) &&
         !(d1 == 0.0 && d2 == 0.0 && d3 == 0.0 && d4 == 0.0);
}

}  // namespace

double Gap(const Eigen::Vector2d* a, int na, const Eigen::Vector2d* b, int nb) noexcept {
  if (na <= 0 || nb <= 0) return std::numeric_limits<double>::infinity();
  double gap = std::numeric_limits<double>::infinity();
  for (int i = 0; i < na; ++i) gap = std::min(gap, SignedDistance(b, nb, a[i]));
  for (int j = 0; j < nb; ++j) gap = std::min(gap, SignedDistance(a, na, b[j]));
  if (gap <= 0.0) return gap;
  // no vertex inside the other: they overlap only if two edges cross (e.g. a cross of two bars)
  for (int i = 0; i < na; ++i) {
    for (int j = 0; j < nb; ++j) {
      if (SegmentsCross(a[i], a[i + 1 < na ? i + 1 : 0], b[j], b[j + 1 < nb ? j + 1 : 0])) return 0.0;
    }
  }
  return gap;
}

double Area(const Eigen::Vector2d* v, int n) noexcept {
  if (n < 3) return 0.0;
  double twice = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = v[i];
    const Eigen::Vector2d& q = v[i + 1 < n ? i + 1 : 0];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * twice;
}

bool IsConvexCounterClockwise(const Eigen::Vector2d* v, int n) noexcept {
  if (n < 3) return false;
  for (int i = 0; i < n; ++i) {
    if (!v[i].allFinite()) return false;
    if (!(Cross(v[i], v[(i + 1) % n], v[(i + 2) % n]) > 0.0)) return false;
  }
  // every turn to the left and the turns add up to one revolution (no star-shaped winding)
  return Area(v, n) > 0.0 && [&] {
    double turn = 0.0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d e0 = v[(i + 1) % n] - v[i], e1 = v[(i + 2) % n] - v[(i + 1) % n];
      turn += std::atan2(e0.x() * e1.y() - e0.y() * e1.x(), e0.dot(e1));
    }
    return std::abs(turn - 2.0 * M_PI) < 1e-6;
  }();
}

int Intersect(const Eigen::Vector2d* a, int na, const Eigen::Vector2d* b, int nb, Eigen::Vector2d* out,
              int max_vertices) noexcept {
  na = std::clamp(na, 0, kMaxHullPoints);
  nb = std::clamp(nb, 0, kMaxHullPoints);
  if (na < 3 || nb < 3 || max_vertices <= 0) return 0;
  // clipping a convex polygon by a half-plane adds at most one vertex: na + nb bound the result
  std::array<Eigen::Vector2d, kMaxIntersectionVertices + 1> cur, next;
  int n = na;
  for (int i = 0; i < na; ++i) cur[static_cast<std::size_t>(i)] = a[i];
  for (int j = 0; j < nb && n > 0; ++j) {
    const Eigen::Vector2d& e0 = b[j];
    const Eigen::Vector2d& e1 = b[j + 1 < nb ? j + 1 : 0];
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d& p = cur[static_cast<std::size_t>(i)];
      const Eigen::Vector2d& q = cur[static_cast<std::size_t>(i + 1 < n ? i + 1 : 0)];
      const double sp = Cross(e0, e1, p), sq = Cross(e0, e1, q);  // ≥ 0: on the inner side of the edge
      if (sp >= 0.0 && m <= kMaxIntersectionVertices) next[static_cast<std::size_t>(m++)] = p;
      if (((sp >= 0.0) != (sq >= 0.0)) && m <= kMaxIntersectionVertices) {
        next[static_cast<std::size_t>(m++)] = p + (sp / (sp - sq)) * (q - p);
      }
    }
    n = std::min(m, kMaxIntersectionVertices);
    std::swap(cur, next);
  }
  // drop repeated vertices (a vertex of a on an edge of b comes out twice)
  int k = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = cur[static_cast<std::size_t>(i)];
    if (k > 0 && (p - cur[static_cast<std::size_t>(k - 1)]).squaredNorm() < 1e-24) continue;
    cur[static_cast<std::size_t>(k++)] = p;
  }
  while (k > 1 && (cur[static_cast<std::size_t>(k - 1)] - cur[0]).squaredNorm() < 1e-24) --k;
  // and vertices on a straight edge (two collinear edges of a and b, or rounding: the sine of
  // the turn below 1e-12), so every turn of the result is to the left
  for (int i = 0; k >= 3 && i < k;) {
    const Eigen::Vector2d& p = cur[static_cast<std::size_t>((i + k - 1) % k)];
    const Eigen::Vector2d& q = cur[static_cast<std::size_t>(i)];
    const Eigen::Vector2d& r = cur[static_cast<std::size_t>((i + 1) % k)];
    if (Cross(p, q, r) <= 1e-12 * (q - p).norm() * (r - q).norm()) {
      for (int j = i; j + 1 < k; ++j) cur[static_cast<std::size_t>(j)] = cur[static_cast<std::size_t>(j + 1)];
      --k;
      i = 0;  // (the neighbours' turns changed)
    } else {
      ++i;
    }
  }
  if (k < 3 || !(Area(cur.data(), k) > 1e-18)) return 0;
  const int count = std::min(k, max_vertices);
  for (int i = 0; i < count; ++i) out[i] = cur[static_cast<std::size_t>(i)];
  return count;
}

}  // namespace convex
}  // namespace naokick

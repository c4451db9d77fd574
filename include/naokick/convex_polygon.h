#pragma once
/// @file convex_polygon.h
/// The two routines on small convex polygons that the support polygon (SupportPolygon) and the
/// kicking foot's obstacle (BezierPlanner) share: the convex hull of a few points and the
/// signed distance of a point to a convex polygon. Allocation-free, at most kMaxHullPoints
/// input points.

#include <Eigen/Core>

namespace naokick {
namespace convex {

/// Largest number of input points of Hull().
inline constexpr int kMaxHullPoints = 16;

/// Convex hull of `points[0, n)` (Andrew's monotone chain): writes its vertices counter-clockwise
/// to `hull` (room for `max_vertices`) and returns their number (at most `max_vertices`; 0 for
/// n < 2, fewer than 3 for points on one line). Points on an edge (cross product ≤ 0 in
/// floating point) are dropped; nearly collinear ones may stay (harmless for the distance). Sorts `points` lexicographically by (x, y) in place; n is clamped to
/// [0, kMaxHullPoints].
int Hull(Eigen::Vector2d* points, int n, Eigen::Vector2d* hull, int max_vertices) noexcept;

/// Signed distance of `p` to the boundary of the convex polygon `v[0, n)` (counter-clockwise)
/// [m]: > 0 outside, < 0 inside, the distance to the nearest point of an edge either way
/// (−∞ for n = 0). If given, `nearest` gets that boundary point and `normal` the unit direction
/// from it towards p outside, the outward normal of the nearest edge inside or on the boundary.
double SignedDistance(const Eigen::Vector2d* v, int n, const Eigen::Vector2d& p,
                      Eigen::Vector2d* nearest = nullptr, Eigen::Vector2d* normal = nullptr) noexcept;

/// Gap between the convex polygons `a[0, na)` and `b[0, nb)` (counter-clockwise) [m]: their
/// distance when they are apart (the smallest distance of a vertex of one to the other, where
/// the distance of disjoint convex polygons is attained); ≤ 0 when they touch or overlap (a
/// vertex inside the other, or two edges crossing: then 0 or the deepest vertex's −depth, not a
/// penetration depth). +∞ if either is empty.
double Gap(const Eigen::Vector2d* a, int na, const Eigen::Vector2d* b, int nb) noexcept;

}  // namespace convex
}  // namespace naokick

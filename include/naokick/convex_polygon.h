#pragma once
/// @file convex_polygon.h
/// Routines on small convex polygons that the support polygon (SupportPolygon), the kicking
/// foot's obstacle (BezierPlanner) and the placement regions (RegionFor) share: the convex hull of
/// a few points, the signed distance of a point to a convex polygon, the gap between two, their
/// intersection and area. Allocation-free, at most kMaxHullPoints input points.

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

/// Area of the simple polygon `v[0, n)` by the shoelace formula [m²]: > 0 counter-clockwise,
/// < 0 clockwise, 0 for n < 3.
double Area(const Eigen::Vector2d* v, int n) noexcept;

/// Whether `v[0, n)` is a strictly convex counter-clockwise polygon: n ≥ 3, every vertex finite
/// and every turn o → a → b to the left (cross product > 0, so no repeated or collinear vertex).
bool IsConvexCounterClockwise(const Eigen::Vector2d* v, int n) noexcept;

/// Largest number of vertices of Intersect()'s output.
inline constexpr int kMaxIntersectionVertices = 2 * kMaxHullPoints;

/// Intersection of the convex counter-clockwise polygons `a[0, na)` and `b[0, nb)` (na, nb ≤
/// kMaxHullPoints; clipped to it), by clipping a against each edge of b (Sutherland–Hodgman):
/// writes its vertices counter-clockwise, every turn to the left (repeated and collinear vertices
/// dropped), to `out` (room for `max_vertices`) and returns their number (0: they do not overlap, or only along an edge or at a point; at most max_vertices,
/// further vertices dropped, which leaves a polygon inside the intersection).
int Intersect(const Eigen::Vector2d* a, int na, const Eigen::Vector2d* b, int nb, Eigen::Vector2d* out,
              int max_vertices) noexcept;

}  // namespace convex
}  // namespace naokick

#pragma once
/// @file support_polygon.h
/// The support polygon of one or both feet: the convex hull of the sole rectangles projected on
/// the ground, with the queries balance control needs (containment, distance to the edge along a
/// direction for the capture-point bound). Fixed size, allocation-free.

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naokick/robot_model.h"

namespace naokick {

class SupportPolygon {
 public:
  static constexpr int kMaxVertices = 8;

  SupportPolygon() = default;

  /// Hull of the given feet. `sole_*` are sole poses in the ground frame; a foot with
  /// `*_down == false` is left out. No foot down → an empty polygon.
  static SupportPolygon FromFeet(const FootOutline& left_outline, const Eigen::Isometry3d& left_sole,
                                 bool left_down, const FootOutline& right_outline,
                                 const Eigen::Isometry3d& right_sole, bool right_down) noexcept;

  int size() const noexcept { return size_; }
  const Eigen::Vector2d& vertex(int i) const noexcept { return vertices_[static_cast<std::size_t>(i)]; }

  /// Signed distance of `p` to the boundary [m]: > 0 inside, < 0 outside.
  double SignedDistance(const Eigen::Vector2d& p) const noexcept;
  bool Contains(const Eigen::Vector2d& p) const noexcept { return SignedDistance(p) >= 0.0; }

  /// Distance from `p` (inside) along the unit direction `dir` to the boundary [m]; 0 if `p`
  /// is outside or the polygon is empty.
  double DistanceToEdge(const Eigen::Vector2d& p, const Eigen::Vector2d& dir) const noexcept;

  /// Centroid of the vertices.
  Eigen::Vector2d Center() const noexcept;

 private:
  std::array<Eigen::Vector2d, kMaxVertices> vertices_{};  // counter-clockwise
  int size_ = 0;
};

}  // namespace naokick

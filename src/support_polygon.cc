#include "naokick/support_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace naokick {
namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

void AddCorners(const FootOutline& outline, const Eigen::Isometry3d& sole,
                std::array<Eigen::Vector2d, 8>* points, int* n) {
  const Eigen::Vector2d half = 0.5 * outline.size_m;
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const Eigen::Vector3d corner(outline.center_m.x() + sx * half.x(),
                                   outline.center_m.y() + sy * half.y(), 0.0);
      (*points)[static_cast<std::size_t>((*n)++)] = (sole * corner).head<2>();
    }
  }
}

}  // namespace

SupportPolygon SupportPolygon::FromFeet(const FootOutline& left_outline,
                                        const Eigen::Isometry3d& left_sole, bool left_down,
                                        const FootOutline& right_outline,
                                        const Eigen::Isometry3d& right_sole,
                                        bool right_down) noexcept {
  std::array<Eigen::Vector2d, 8> pts;
  int n = 0;
  if (left_down) AddCorners(left_outline, left_sole, &pts, &n);
  if (right_down) AddCorners(right_outline, right_sole, &pts, &n);
  SupportPolygon poly;
  if (n == 0) return poly;
  // Andrew's monotone chain on at most 8 points.
  // insertion sort by (x, y): at most 8 points.
  for (int i = 1; i < n; ++i) {
    const Eigen::Vector2d key = pts[static_cast<std::size_t>(i)];
    int j = i - 1;
    while (j >= 0 && (pts[static_cast<std::size_t>(j)].x() > key.x() ||
                      (pts[static_cast<std::size_t>(j)].x() == key.x() &&
                       pts[static_cast<std::size_t>(j)].y() > key.y()))) {
      pts[static_cast<std::size_t>(j + 1)] = pts[static_cast<std::size_t>(j)];
      --j;
    }
    pts[static_cast<std::size_t>(j + 1)] = key;
  }
  std::array<Eigen::Vector2d, 2 * 8> hull;
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && Cross(hull[static_cast<std::size_t>(k - 2)], hull[static_cast<std::size_t>(k - 1)],
                           pts[static_cast<std::size_t>(i)]) <= 0.0) {
      --k;
    }
    hull[static_cast<std::size_t>(k++)] = pts[static_cast<std::size_t>(i)];
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && Cross(hull[static_cast<std::size_t>(k - 2)], hull[static_cast<std::size_t>(k - 1)],
                               pts[static_cast<std::size_t>(i)]) <= 0.0) {
      --k;
    }
    hull[static_cast<std::size_t>(k++)] = pts[static_cast<std::size_t>(i)];
  }
  poly.size_ = std::min(k - 1, kMaxVertices);
  for (int i = 0; i < poly.size_; ++i) poly.vertices_[static_cast<std::size_t>(i)] = hull[static_cast<std::size_t>(i)];
  return poly;
}

double SupportPolygon::SignedDistance(const Eigen::Vector2d& p) const noexcept {
  if (size_ < 3) return -std::numeric_limits<double>::infinity();
  double inside = std::numeric_limits<double>::infinity();  // min distance to edge lines
  double outside = 0.0;
  bool is_inside = true;
  double nearest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < size_; ++i) {
    const Eigen::Vector2d& a = vertices_[static_cast<std::size_t>(i)];
    const Eigen::Vector2d& b = vertices_[static_cast<std::size_t>((i + 1) % size_)];
    const Eigen::Vector2d e = b - a;
    const double len = e.norm();
    if (len <= 0.0) continue;
    const double side = (e.x() * (p - a).y() - e.y() * (p - a).x()) / len;  // > 0: left = inside
    if (side < 0.0) is_inside = false;
    inside = std::min(inside, side);
    const double t = std::clamp((p - a).dot(e) / (len * len), 0.0, 1.0);
    nearest = std::min(nearest, (a + t * e - p).norm());
  }
  outside = nearest;
  return is_inside ? inside : -outside;
}

double SupportPolygon::DistanceToEdge(const Eigen::Vector2d& p, const Eigen::Vector2d& dir) const noexcept {
  if (size_ < 3 || !Contains(p) || !(dir.norm() > 0.0)) return 0.0;
  const Eigen::Vector2d d = dir.normalized();
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < size_; ++i) {
    const Eigen::Vector2d& a = vertices_[static_cast<std::size_t>(i)];
    const Eigen::Vector2d e = vertices_[static_cast<std::size_t>((i + 1) % size_)] - a;
    const double denom = d.x() * e.y() - d.y() * e.x();
    if (std::abs(denom) < 1e-12) continue;
    const Eigen::Vector2d ap = a - p;
    const double t = (ap.x() * e.y() - ap.y() * e.x()) / denom;   // along d
    const double s = (ap.x() * d.y() - ap.y() * d.x()) / denom;   // along the edge
    if (t >= 0.0 && s >= -1e-12 && s <= 1.0 + 1e-12) best = std::min(best, t);
  }
  return std::isfinite(best) ? best : 0.0;
}

Eigen::Vector2d SupportPolygon::Center() const noexcept {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  if (size_ == 0) return c;
  for (int i = 0; i < size_; ++i) c += vertices_[static_cast<std::size_t>(i)];
  return c / size_;
}

}  // namespace naokick

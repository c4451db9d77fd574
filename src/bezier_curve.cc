#include "naokick/bezier_curve.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace naokick {
namespace {

constexpr int kIntervals = BezierCurve::kArcTableSize - 1;
constexpr int kNewtonSteps = 2;

// binomial coefficients C(n, i) for n <= 3
constexpr double kBinomial[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};

// 3-point Gauss–Legendre nodes and weights on [-1, 1]
constexpr double kGaussNode = 0.7745966692414834;  // sqrt(3/5)
constexpr double kGaussWeightOuter = 5.0 / 9.0;
constexpr double kGaussWeightCenter = 8.0 / 9.0;

double ClampUnit(double t) noexcept {
  if (!std::isfinite(t)) return t > 0.0 ? 1.0 : 0.0;  // +inf -> 1, -inf and NaN -> 0
  return std::clamp(t, 0.0, 1.0);
}

bool AllFinite(const Eigen::Vector3d& p) noexcept { return p.allFinite(); }

// sum_{i=0..n} C(n,i) t^i (1-t)^(n-i) q_i for n = count - 1
template <typename Get>
Eigen::Vector3d Bernstein(int count, double t, Get q) noexcept {
  const int n = count - 1;
  const double u = 1.0 - t;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i <= n; ++i) {
    double b = kBinomial[n][i];
    for (int k = 0; k < i; ++k) b *= t;
    for (int k = 0; k < n - i; ++k) b *= u;
    sum += b * q(i);
  }
  return sum;
}

}  // namespace

BezierCurve::BezierCurve() noexcept {
  points_.fill(Eigen::Vector3d::Zero());
  count_ = 1;
  arc_m_.fill(0.0);
}

BezierCurve::BezierCurve(std::initializer_list<Eigen::Vector3d> points) : BezierCurve() {
  if (points.size() < 1 || points.size() > static_cast<std::size_t>(kMaxControlPoints)) {
    throw std::invalid_argument("BezierCurve: " + std::to_string(points.size()) +
                                " control points given, accepted 1..4");
  }
  ControlPoints p;
  p.fill(Eigen::Vector3d::Zero());
  int count = 0;
  for (const Eigen::Vector3d& q : points) {
    if (!AllFinite(q)) {
      throw std::invalid_argument("BezierCurve: control point " + std::to_string(count) +
                                  " is not finite");
    }
    p[static_cast<std::size_t>(count++)] = q;
  }
  if (!Set(p, count)) throw std::invalid_argument("BezierCurve: invalid control points");
}

bool BezierCurve::Set(const ControlPoints& points, int count) noexcept {
  bool ok = count >= 1 && count <= kMaxControlPoints;
  const int n = std::clamp(count, 1, kMaxControlPoints);
  for (int i = 0; ok && i < n; ++i) ok = AllFinite(points[static_cast<std::size_t>(i)]);
  if (ok) {
    points_ = points;
    for (int i = n; i < kMaxControlPoints; ++i) points_[static_cast<std::size_t>(i)] = points_[0];
    count_ = n;
  } else {
    // safe fallback: a constant at the first finite point given (or the origin)
    Eigen::Vector3d safe = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i) {
      if (AllFinite(points[static_cast<std::size_t>(i)])) {
        safe = points[static_cast<std::size_t>(i)];
        break;
      }
    }
    points_.fill(safe);
    count_ = 1;
  }
  BuildArcTable();
  return ok;
}

const Eigen::Vector3d& BezierCurve::control_point(int i) const noexcept {
  return points_[static_cast<std::size_t>(std::clamp(i, 0, count_ - 1))];
}

Eigen::Vector3d BezierCurve::Evaluate(double t) const noexcept {
  t = ClampUnit(t);
  return Bernstein(count_, t,
                   [this](int i) { return points_[static_cast<std::size_t>(i)]; });
}

Eigen::Vector3d BezierCurve::Derivative(double t) const noexcept {
  if (count_ < 2) return Eigen::Vector3d::Zero();
  t = ClampUnit(t);
  const double n = static_cast<double>(count_ - 1);
  return n * Bernstein(count_ - 1, t, [this](int i) {
           return Eigen::Vector3d(points_[static_cast<std::size_t>(i + 1)] -
                                  points_[static_cast<std::size_t>(i)]);
         });
}

double BezierCurve::SpeedIntegral(double t0, double t1) const noexcept {
  const double half = 0.5 * (t1 - t0);
  const double mid = 0.5 * (t0 + t1);
  return half * (kGaussWeightOuter * Derivative(mid - half * kGaussNode).norm() +
                 kGaussWeightCenter * Derivative(mid).norm() +
                 kGaussWeightOuter * Derivative(mid + half * kGaussNode).norm());
}

void BezierCurve::BuildArcTable() noexcept {
  arc_m_[0] = 0.0;
  const double h = 1.0 / kIntervals;
  for (int k = 0; k < kIntervals; ++k) {
    const double t0 = k * h;
    arc_m_[static_cast<std::size_t>(k + 1)] =
        arc_m_[static_cast<std::size_t>(k)] + SpeedIntegral(t0, t0 + h);
  }
}

double BezierCurve::ArcLengthAt(double t) const noexcept {
  t = ClampUnit(t);
  const int k = std::min(static_cast<int>(t * kIntervals), kIntervals - 1);
  const double tk = static_cast<double>(k) / kIntervals;
  return arc_m_[static_cast<std::size_t>(k)] + SpeedIntegral(tk, t);
}

double BezierCurve::ParameterAtArcLength(double s_m) const noexcept {
  const double total = length_m();
  if (!(total > 0.0)) return 0.0;
  if (!std::isfinite(s_m)) s_m = s_m > 0.0 ? total : 0.0;
  s_m = std::clamp(s_m, 0.0, total);
  // the interval k with arc_m_[k] <= s_m <= arc_m_[k+1]
  const auto begin = arc_m_.begin();
  const auto it = std::upper_bound(begin + 1, arc_m_.end(), s_m);
  const int k = std::clamp(static_cast<int>(it - begin) - 1, 0, kIntervals - 1);
  const double s0 = arc_m_[static_cast<std::size_t>(k)];
  const double s1 = arc_m_[static_cast<std::size_t>(k + 1)];
  const double h = 1.0 / kIntervals;
  const double t0 = k * h;
  const double t1 = t0 + h;
  if (!(s1 - s0 > 0.0)) return t0;
  double t = t0 + h * (s_m - s0) / (s1 - s0);
  // Newton steps on s(t) - s_m = 0, kept inside the interval (keeps t(s) monotone)
  for (int step = 0; step < kNewtonSteps; ++step) {
    const double speed = Derivative(t).norm();
    if (!(speed > 1e-12)) break;
    t = std::clamp(t - (s0 + SpeedIntegral(t0, t) - s_m) / speed, t0, t1);
  }
  return t;
}

Eigen::Vector3d BezierCurve::EvaluateByArcLength(double s_m) const noexcept {
  return Evaluate(ParameterAtArcLength(s_m));
}

Eigen::Vector3d BezierCurve::Point(int k, int num_points) const noexcept {
  if (num_points < 1) return Evaluate(1.0);
  k = std::clamp(k, 0, num_points);
  return Evaluate(static_cast<double>(k) / static_cast<double>(num_points));
}

Eigen::Vector3d BezierCurve::ArcPoint(int k, int num_points) const noexcept {
  if (num_points < 1) return Evaluate(1.0);
  k = std::clamp(k, 0, num_points);
  return EvaluateByArcLength(length_m() * static_cast<double>(k) /
                             static_cast<double>(num_points));
}

}  // namespace naokick

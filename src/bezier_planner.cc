#include "naokick/bezier_planner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "naokick/convex_polygon.h"
#include "naokick/easing.h"

namespace naokick {
namespace {

/// A convex polygon (counter-clockwise, fixed storage) in the plane of the strike point: the
/// configuration-space obstacle Q = S ⊕ K − (c_K − o) of the kicking foot (see the class
/// comment of BezierPlanner).
struct FootObstacle {
  static constexpr int kMaxVertices = 16;
  std::array<Eigen::Vector2d, kMaxVertices> v;
  int n = 0;
  Eigen::Vector2d support_center = Eigen::Vector2d::Zero();  // centre of S (ground frame)

  /// Distance of p to Q, negative (minus the distance to the boundary) inside; `nearest` and
  /// `normal` as in convex::SignedDistance.
  double SignedDistance(const Eigen::Vector2d& p, Eigen::Vector2d* nearest = nullptr,
                        Eigen::Vector2d* normal = nullptr) const noexcept {
    return convex::SignedDistance(v.data(), n, p, nearest, normal);
  }

  /// The point nearest to p whose signed distance is `clearance` (> 0), for p closer than that.
  Eigen::Vector2d ProjectOut(const Eigen::Vector2d& p, double clearance) const noexcept {
    Eigen::Vector2d nearest;
    Eigen::Vector2d normal;
    SignedDistance(p, &nearest, &normal);
    return nearest + clearance * normal;
  }
};

constexpr double kGuardM = BezierPlanner::kGapGuardM;
// the strike point slides from the facing corner to the middle of the facing face when the kick
// direction is within this angle of the face normal (continuity across the axes)
constexpr double kStrikeBlendRad = 10.0 * 3.14159265358979323846 / 180.0;
// path checks: samples over t in [0, 1] and bisection depth of inconclusive intervals
constexpr int kPathSamples = 64;
constexpr int kPathDepth = 6;
// the chord between close samples underestimates the arc by far less than this factor
constexpr double kArcOverChord = 1.02;
constexpr double kMinInnerM = 0.01;
constexpr double kMinChordCos = 0.25;
constexpr std::array<double, 9> kInnerScales = {1.0, 1.25, 0.8, 1.5, 0.65, 2.0, 0.5, 2.5, 3.0};
constexpr int kOutwardSteps = 6;
// a curve that passes the contact point closer than this is preferred (1.5 mm: ~2° of ball
// direction for a corner hit on the 5 cm ball)
constexpr double kContactMissM = 1.5e-3;
constexpr double kOutwardStepM = 0.02;
// swing-back search on the circle: angular step and bisection iterations
constexpr int kCircleSteps = 90;
constexpr int kBisections = 30;
constexpr int kGridRadii = 8;
constexpr int kGridAngles = 48;
constexpr double kPi = 3.14159265358979323846;

std::string FormatDouble(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

void CheckRange(const char* field, double value, double lo, double hi, bool lo_open) {
  const bool ok = std::isfinite(value) && (lo_open ? value > lo : value >= lo) && value <= hi;
  if (!ok) {
    throw std::invalid_argument(std::string("BezierPlannerConfig.") + field + " = " +
                                FormatDouble(value) + " is out of range " +
                                (lo_open ? "(" : "[") + FormatDouble(lo) + ", " +
                                FormatDouble(hi) + "]");
  }
}

Eigen::Isometry3d SafePose(const Eigen::Isometry3d& pose) noexcept {
  return pose.matrix().allFinite() ? pose : Eigen::Isometry3d::Identity();
}

Eigen::Vector3d Horizontal(const Eigen::Vector2d& d) noexcept {
  return Eigen::Vector3d(d.x(), d.y(), 0.0);
}

// true if the path eval(t), t in [0, 1], keeps signed distance >= need to the obstacle. The
// gap is 1-Lipschitz in the point, so a piece of (arc) length l with end gaps g_a, g_b >= 0 has
// a true gap >= need - kGuardM = margin if (g_a + g_b - l) / 2 >= -kGuardM; pieces where that
// bound is not conclusive are bisected (adaptive, depth <= kPathDepth). `min_gap` gets the
// lowest sampled gap up to the first violation (a score for the least-bad fallback).
template <typename Eval>
bool PathKeepsGap(const Eval& eval, const FootObstacle& q, double need,
                  double* min_gap) noexcept {
  struct Piece {
    double t0, t1, g0, g1;
    Eigen::Vector2d p0, p1;
    int depth;
  };
  auto conclusive = [](const Piece& piece) {
    return 0.5 * (piece.g0 + piece.g1 - kArcOverChord * (piece.p1 - piece.p0).norm()) >= -kGuardM;
  };
  bool ok = true;
  Eigen::Vector2d prev = eval(0.0);
  double g_prev = q.SignedDistance(prev) - need;
  double lowest = g_prev;
  if (g_prev < 0.0) ok = false;
  const double h = 1.0 / kPathSamples;
  for (int k = 1; k <= kPathSamples && ok; ++k) {
    const Eigen::Vector2d p = eval(k * h);
    const double g = q.SignedDistance(p) - need;
    lowest = std::min(lowest, g);
    if (g < 0.0) {
      ok = false;
      break;
    }
    std::array<Piece, kPathDepth + 2> stack;
    int top = 0;
    stack[static_cast<std::size_t>(top++)] = Piece{(k - 1) * h, k * h, g_prev, g, prev, p, 0};
    while (top > 0 && ok) {
      const Piece piece = stack[static_cast<std::size_t>(--top)];
      if (conclusive(piece)) continue;
      if (piece.depth >= kPathDepth) {
        ok = false;
        break;
      }
      const double tm = 0.5 * (piece.t0 + piece.t1);
      const Eigen::Vector2d pm = eval(tm);
      const double gm = q.SignedDistance(pm) - need;
      lowest = std::min(lowest, gm);
      if (gm < 0.0) {
        ok = false;
        break;
      }
      stack[static_cast<std::size_t>(top++)] =
          Piece{piece.t0, tm, piece.g0, gm, piece.p0, pm, piece.depth + 1};
      stack[static_cast<std::size_t>(top++)] =
          Piece{tm, piece.t1, gm, piece.g1, pm, piece.p1, piece.depth + 1};
    }
    prev = p;
    g_prev = g;
  }
  if (min_gap != nullptr) *min_gap = lowest;
  return ok;
}

// distance from c of the curve where it last crosses the plane through c normal to d (d unit);
// the distance to the start if the curve never reaches that plane
// a trial curve: the control points evaluated directly (no arc-length table needed)
struct TrialCurve {
  const BezierCurve::ControlPoints& p;
  int count;
  Eigen::Vector3d Evaluate(double t) const noexcept {
    const double u = 1.0 - t;
    if (count == 3) return u * u * p[0] + 2.0 * u * t * p[1] + t * t * p[2];
    return u * u * u * p[0] + 3.0 * u * u * t * p[1] + 3.0 * u * t * t * p[2] + t * t * t * p[3];
  }
};

double ContactMiss(const TrialCurve& curve, const Eigen::Vector3d& c,
                   const Eigen::Vector3d& d) noexcept {
  auto along = [&](double t) { return d.dot(curve.Evaluate(t) - c); };
  const double h = 1.0 / kPathSamples;
  if (along(1.0) <= 0.0) return (curve.Evaluate(1.0) - c).norm();
  for (int k = kPathSamples - 1; k >= 0; --k) {
    if (along(k * h) > 0.0) continue;
    double lo = k * h;  // along <= 0
    double hi = lo + h;  // along > 0
    for (int it = 0; it < kBisections; ++it) {
      const double mid = 0.5 * (lo + hi);
      (along(mid) <= 0.0 ? lo : hi) = mid;
    }
    return (curve.Evaluate(0.5 * (lo + hi)) - c).norm();
  }
  return (curve.Evaluate(0.0) - c).norm();
}

}  // namespace

void BezierPlannerConfig::Validate() const {
  CheckRange("ball_radius_m", ball_radius_m, 0.0, 0.2, true);
  CheckRange("swing_back_radius_m", swing_back_radius_m, 0.0, 0.2, false);
  CheckRange("support_margin_m", support_margin_m, 0.0, 0.1, false);
  CheckRange("strike_height_m", strike_height_m, 0.0, 0.2, false);
  CheckRange("follow_through_m", follow_through_m, 0.0, 0.2, false);
  CheckRange("four_point_ratio", four_point_ratio, 0.0, 0.5, true);
  CheckRange("strike_face_height_m", strike_face_height_m, 0.0, 0.1, false);
  CheckRange("foot_center_m.x", std::abs(foot_center_m.x()), 0.0, 0.1, false);
  CheckRange("foot_center_m.y", std::abs(foot_center_m.y()), 0.0, 0.1, false);
  CheckRange("foot_size_m.x", foot_size_m.x(), 0.0, 0.3, true);
  CheckRange("foot_size_m.y", foot_size_m.y(), 0.0, 0.3, true);
}

Eigen::Vector3d Interpolate(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double s,
                            Easing easing) noexcept {
  const bool a_ok = a.allFinite();
  const bool b_ok = b.allFinite();
  if (!a_ok || !b_ok) {
    if (a_ok) return a;
    if (b_ok) return b;
    return Eigen::Vector3d::Zero();
  }
  if (!std::isfinite(s)) s = s > 0.0 ? 1.0 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  if (easing == Easing::kSmoothstep) s = SmoothStep(s);
  return a + s * (b - a);
}

BezierPlanner::BezierPlanner(const BezierPlannerConfig& config) : config_(config) {
  config_.Validate();
}

Eigen::Vector2d BezierPlanner::KickDirection(const Eigen::Vector2d& ball,
                                             const Eigen::Vector2d& target) noexcept {
  const Eigen::Vector2d w = target - ball;
  const double len = w.norm();
  if (!std::isfinite(len) || len < 1e-9) return Eigen::Vector2d::UnitX();
  return w / len;
}

Eigen::Vector3d BezierPlanner::ContactPoint(const Eigen::Vector2d& ball,
                                            const Eigen::Vector2d& target) const noexcept {
  const Eigen::Vector2d safe_ball = ball.allFinite() ? ball : Eigen::Vector2d::Zero();
  const Eigen::Vector2d c = safe_ball - config_.ball_radius_m * KickDirection(ball, target);
  return Eigen::Vector3d(c.x(), c.y(), config_.strike_height_m);
}

Eigen::Vector3d BezierPlanner::StrikeOffset(Side kick_side,
                                            const Eigen::Vector2d& dir) const noexcept {
  Eigen::Vector2d d = Eigen::Vector2d::UnitX();
  const double len = dir.norm();
  if (std::isfinite(len) && len > 1e-12) d = dir / len;
  const double a = 0.5 * config_.foot_size_m.x();
  const double b = 0.5 * config_.foot_size_m.y();
  // the facing corner, slid towards the middle of the facing face when d is within
  // kStrikeBlendRad of that face's normal (w = 0 on the normal, 1 beyond the blend angle)
  const double sx = d.x() < 0.0 ? -1.0 : 1.0;
  const double sy = d.y() < 0.0 ? -1.0 : 1.0;
  Eigen::Vector2d s;
  if (std::abs(d.x()) >= std::abs(d.y())) {  // front or back face
    const double w = SmoothStep(std::atan2(std::abs(d.y()), std::abs(d.x())) / kStrikeBlendRad);
    s = Eigen::Vector2d(sx * a, w * sy * b);
  } else {  // inner or outer face
    const double w = SmoothStep(std::atan2(std::abs(d.x()), std::abs(d.y())) / kStrikeBlendRad);
    s = Eigen::Vector2d(w * sx * a, sy * b);
  }
  // onto the rectangle's supporting line in direction d
  const double support = a * std::abs(d.x()) + b * std::abs(d.y());
  s += (support - d.dot(s)) * d;
  const Eigen::Vector2d center(config_.foot_center_m.x(),
                               SideSign(kick_side) * config_.foot_center_m.y());
  const Eigen::Vector2d offset = center + s;
  return Eigen::Vector3d(offset.x(), offset.y(), config_.strike_face_height_m);
}

Eigen::Vector3d BezierPlanner::SoleFromStrike(Side kick_side, const Eigen::Vector3d& strike_point,
                                              const Eigen::Vector2d& dir) const noexcept {
  const Eigen::Vector3d p = strike_point.allFinite() ? strike_point : Eigen::Vector3d::Zero();
  return p - StrikeOffset(kick_side, dir);
}

namespace {

// the obstacle of the kicking foot's strike point (see BezierPlanner's class comment)
FootObstacle MakeObstacle(const BezierPlannerConfig& c, const Eigen::Vector3d& strike_offset,
                          Side kick_side, const Eigen::Isometry3d& support_sole) noexcept {
  const Side support_side = Other(kick_side);
  const double hx = 0.5 * c.foot_size_m.x();
  const double hy = 0.5 * c.foot_size_m.y();
  Eigen::Vector2d ex = support_sole.linear().col(0).head<2>();
  ex = ex.norm() > 1e-9 ? Eigen::Vector2d(ex / ex.norm()) : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d ey(-ex.y(), ex.x());
  FootObstacle q;
  q.support_center = support_sole.translation().head<2>() + c.foot_center_m.x() * ex +
                     SideSign(support_side) * c.foot_center_m.y() * ey;
  const Eigen::Vector2d kick_center(c.foot_center_m.x(), SideSign(kick_side) * c.foot_center_m.y());
  const Eigen::Vector2d shift = kick_center - strike_offset.head<2>();
  std::array<Eigen::Vector2d, 16> pts;
  int k = 0;
  for (int i = 0; i < 4; ++i) {
    const double sx = (i & 1) != 0 ? 1.0 : -1.0;
    const double sy = (i & 2) != 0 ? 1.0 : -1.0;
    const Eigen::Vector2d corner = q.support_center + sx * hx * ex + sy * hy * ey;
    for (int j = 0; j < 4; ++j) {
      const double kx = (j & 1) != 0 ? 1.0 : -1.0;
      const double ky = (j & 2) != 0 ? 1.0 : -1.0;
      pts[static_cast<std::size_t>(k++)] = corner + Eigen::Vector2d(kx * hx, ky * hy) - shift;
    }
  }
  q.n = convex::Hull(pts.data(), static_cast<int>(pts.size()), q.v.data(), FootObstacle::kMaxVertices);
  return q;
}

}  // namespace

double BezierPlanner::FootGap(Side kick_side, const Eigen::Vector3d& strike_point,
                              const Eigen::Vector2d& dir,
                              const Eigen::Isometry3d& support_sole) const noexcept {
  return FootGapFor(kick_side, dir, support_sole)(strike_point);
}

BezierPlanner::FootGapQuery BezierPlanner::FootGapFor(Side kick_side, const Eigen::Vector2d& dir,
                                                      const Eigen::Isometry3d& support_sole) const noexcept {
  const FootObstacle q =
      MakeObstacle(config_, StrikeOffset(kick_side, dir), kick_side, SafePose(support_sole));
  static_assert(FootObstacle::kMaxVertices == 16, "FootGapQuery holds the obstacle's vertices");
  FootGapQuery query;
  query.vertices_ = q.v;
  query.size_ = q.n;
  return query;
}

double BezierPlanner::FootGapQuery::operator()(const Eigen::Vector3d& strike_point) const noexcept {
  const Eigen::Vector2d p =
      strike_point.allFinite() ? Eigen::Vector2d(strike_point.head<2>()) : Eigen::Vector2d::Zero();
  return convex::SignedDistance(vertices_.data(), size_, p);
}

Eigen::Vector3d BezierPlanner::SwingBackPoint(Side kick_side, const Eigen::Vector3d& neutral,
                                              const Eigen::Isometry3d& support_sole,
                                              const Eigen::Vector2d& ball,
                                              const Eigen::Vector2d& target) const noexcept {
  if (!neutral.allFinite()) return Eigen::Vector3d::Zero();
  const Eigen::Vector2d d = KickDirection(ball, target);
  const FootObstacle q =
      MakeObstacle(config_, StrikeOffset(kick_side, d), kick_side, SafePose(support_sole));
  const double need = config_.support_margin_m + kGuardM;
  const double radius = config_.swing_back_radius_m;
  const Eigen::Vector2d n0 = neutral.head<2>();
  auto lift = [&neutral](const Eigen::Vector2d& p) {
    return Eigen::Vector3d(p.x(), p.y(), neutral.z());
  };
  auto gap = [&q, need](const Eigen::Vector2d& p) { return q.SignedDistance(p) - need; };

  // direction opposite the contact point (or the kick direction)
  Eigen::Vector2d u = -d;
  if (!config_.swing_back_along_kick_line && ball.allFinite() && target.allFinite()) {
    const Eigen::Vector2d w = n0 - ContactPoint(ball, target).head<2>();
    if (w.norm() > 1e-9) u = w / w.norm();
  }
  const Eigen::Vector2d ideal = n0 + radius * u;
  const bool neutral_ok = gap(n0) >= 0.0;

  // candidate: the ideal point, else its projection on the crop boundary, else the crossing
  // of the crop boundary with the circle nearest (in angle) to the ideal point
  bool found = false;
  Eigen::Vector2d candidate = ideal;
  if (gap(ideal) >= 0.0) {
    found = true;
  } else {
    const Eigen::Vector2d projected = q.ProjectOut(ideal, need + 1e-9);
    if ((projected - n0).norm() <= radius && gap(projected) >= 0.0) {
      candidate = projected;
      found = true;
    } else if (radius > 0.0) {
      const double base = std::atan2(u.y(), u.x());
      auto on_circle = [&](double angle) {
        return Eigen::Vector2d(n0 + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
      };
      const double step = kPi / kCircleSteps;
      for (int j = 1; j <= kCircleSteps && !found; ++j) {
        for (double sign : {1.0, -1.0}) {
          if (found) break;
          const double hit = base + sign * j * step;
          if (gap(on_circle(hit)) < 0.0) continue;
          // bisect between the infeasible angle before and the feasible one
          double bad = base + sign * (j - 1) * step;
          double good = hit;
          for (int it = 0; it < kBisections; ++it) {
            const double mid = 0.5 * (bad + good);
            (gap(on_circle(mid)) >= 0.0 ? good : bad) = mid;
          }
          candidate = on_circle(good);
          found = true;
        }
      }
    }
  }

  if (neutral_ok) {
    if (found) {
      const auto segment = [&](double t) { return Eigen::Vector2d(n0 + t * (candidate - n0)); };
      if (PathKeepsGap(segment, q, need, nullptr)) return lift(candidate);
    }
    // last feasible point along the ray from neutral (conservative advancement: stepping by
    // the gap never crosses into the obstacle)
    double rho = 0.0;
    for (int it = 0; it < 200; ++it) {
      const double g = gap(n0 + rho * u);
      if (g < 1e-6) break;
      rho += g;
      if (rho >= radius) {
        rho = radius;
        break;
      }
    }
    return lift(n0 + rho * u);
  }
  if (found) return lift(candidate);

  // nothing in the disk keeps the margin: the disk point with the largest gap
  Eigen::Vector2d best = n0;
  double best_gap = gap(n0);
  for (int i = 1; i <= kGridRadii; ++i) {
    for (int j = 0; j < kGridAngles; ++j) {
      const double angle = 2.0 * kPi * j / kGridAngles;
      const Eigen::Vector2d p =
          n0 + (radius * i / kGridRadii) * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      const double g = gap(p);
      if (g > best_gap) {
        best_gap = g;
        best = p;
      }
    }
  }
  return lift(best);
}

bool BezierPlanner::BuildKickCurve(Side kick_side, const Eigen::Vector3d& p0,
                                   const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                                   int num_control_points, const Eigen::Isometry3d& support_sole,
                                   BezierCurve* curve) const noexcept {
  return BuildKickCurve(kick_side, p0, ball, target, num_control_points, support_sole,
                        config_.follow_through_m, curve);
}

bool BezierPlanner::BuildKickCurve(Side kick_side, const Eigen::Vector3d& p0,
                                   const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                                   int num_control_points, const Eigen::Isometry3d& support_sole,
                                   double follow_through_m, BezierCurve* curve) const noexcept {
  if (curve == nullptr) return false;
  if (!std::isfinite(follow_through_m)) follow_through_m = config_.follow_through_m;
  BezierCurve::ControlPoints cp;
  const bool inputs_ok = p0.allFinite() && ball.allFinite() && target.allFinite() &&
                         support_sole.matrix().allFinite() &&
                         (num_control_points == 3 || num_control_points == 4);
  if (!inputs_ok) {
    // a finite constant curve at the best point we know
    Eigen::Vector3d safe = Eigen::Vector3d::Zero();
    if (p0.allFinite()) {
      safe = p0;
    } else if (ball.allFinite()) {
      safe = ContactPoint(ball, target);
    }
    cp.fill(safe);
    (void)curve->Set(cp, num_control_points == 4 ? 4 : 3);
    return false;
  }

  const Eigen::Vector2d d = KickDirection(ball, target);
  const Eigen::Vector3d d3 = Horizontal(d);
  const Eigen::Vector3d end = ContactPoint(ball, target) + follow_through_m * d3;
  const FootObstacle q = MakeObstacle(config_, StrikeOffset(kick_side, d), kick_side, support_sole);
  const double need = config_.support_margin_m + kGuardM;
  const bool ends_ok = q.SignedDistance(p0.head<2>()) - need >= 0.0 &&
                       q.SignedDistance(end.head<2>()) - need >= 0.0;

  const Eigen::Vector3d chord = end - p0;
  const double chord_len = chord.norm();
  const Eigen::Vector3d chord_dir =
      chord_len > 1e-9 ? Eigen::Vector3d(chord / chord_len) : d3;
  const Eigen::Vector3d mid = 0.5 * (p0 + end);

  // nominal distance a of the last inner control point behind E along -d
  double a_nominal = 0.0;
  if (num_control_points == 3) {
    a_nominal = std::max({d3.dot(chord), 0.5 * chord_len, kMinInnerM});
  } else {
    a_nominal = std::max(config_.four_point_ratio * chord_len /
                             std::max(d3.dot(chord_dir), kMinChordCos),
                         kMinInnerM);
  }

  // control points for inner distance a; for 4 points, P1 mirrors P2 in the bisector plane
  // of P0P3, then is moved by `p1_shift` (zero keeps the curve symmetric)
  auto make = [&](double a, const Eigen::Vector3d& p1_shift) {
    BezierCurve::ControlPoints pts;
    pts[0] = p0;
    if (num_control_points == 3) {
      pts[1] = end - a * d3;
      pts[2] = end;
      pts[3] = end;
    } else {
      const Eigen::Vector3d p2 = end - a * d3;
      pts[1] = p2 - 2.0 * (p2 - mid).dot(chord_dir) * chord_dir + p1_shift;
      pts[2] = p2;
      pts[3] = end;
    }
    return pts;
  };
  // collision check (min gap) and the foot's miss distance at the contact point: |C(t*) − c|
  // where the curve last crosses the plane through c normal to d (there the ball is hit)
  const Eigen::Vector3d contact = end - follow_through_m * d3;
  auto evaluate = [&](const BezierCurve::ControlPoints& pts, double* min_gap, double* miss) {
    const TrialCurve trial{pts, num_control_points};
    const auto eval = [&trial](double t) { return Eigen::Vector2d(trial.Evaluate(t).head<2>()); };
    if (!PathKeepsGap(eval, q, need, min_gap)) return false;
    *miss = ContactMiss(trial, contact, d3);
    return true;
  };

  const Eigen::Vector3d no_shift = Eigen::Vector3d::Zero();
  // candidates, nominal first: a scaled (symmetric for 4 points), then for 4 points P1 moved
  // outward (horizontal, perpendicular to the chord, away from the support foot)
  Eigen::Vector2d out(-chord_dir.y(), chord_dir.x());
  out = out.norm() > 1e-6 ? Eigen::Vector2d(out / out.norm()) : Eigen::Vector2d(-d.y(), d.x());
  if (out.dot(q.support_center - mid.head<2>()) > 0.0) out = -out;
  const int num_candidates =
      static_cast<int>(kInnerScales.size()) + (num_control_points == 4 ? kOutwardSteps : 0);
  auto candidate = [&](int i) {
    const int num_scales = static_cast<int>(kInnerScales.size());
    if (i < num_scales) return make(kInnerScales[static_cast<std::size_t>(i)] * a_nominal, no_shift);
    return make(a_nominal, (i - num_scales + 1) * kOutwardStepM * Horizontal(out));
  };

  BezierCurve::ControlPoints best = make(a_nominal, no_shift);
  if (ends_ok) {
    // first the collision-free candidate that hits the contact point within kContactMissM,
    // else the first collision-free one, else the one with the largest gap
    int first_free = -1;
    double best_gap = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < num_candidates; ++i) {
      const BezierCurve::ControlPoints pts = candidate(i);
      double min_gap = 0.0;
      double miss = 0.0;
      const bool free = evaluate(pts, &min_gap, &miss);
      if (free && miss <= kContactMissM) return curve->Set(pts, num_control_points);
      if (free && first_free < 0) first_free = i;
      if (min_gap > best_gap) {
        best_gap = min_gap;
        best = pts;
      }
    }
    if (first_free >= 0) return curve->Set(candidate(first_free), num_control_points);
  }
  (void)curve->Set(best, num_control_points);
  return false;
}

}  // namespace naokick

#pragma once
/// @file bezier_planner.h
/// Trajectory planning of the kicking foot (docs/method.md, "Swing back" and "Kick trajectory:
/// Bézier curve"): the strike point of the foot, the swing-back point on the cropped circle,
/// and the Bézier kick curve through the contact point on the ball.

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naokick/bezier_curve.h"
#include "naokick/joints.h"

namespace naokick {

/// Parameters of the kick-foot planner. Lengths [m], all in the kick's ground frame (origin on
/// the ground between the feet, x forward, y left, z up).
struct BezierPlannerConfig {
  /// Ball radius, (0, 0.2]. SPL ball: diameter 0.1 m (models/nao_facts.yaml, spl_ball).
  double ball_radius_m = 0.05;
  /// Radius of the swing-back circle around the lifted neutral strike point, [0, 0.2]. The
  /// largest that keeps the robot up; tuned later in simulation.
  double swing_back_radius_m = 0.07;
  /// Gap kept between the kicking and the support foot outlines, [0, 0.1].
  double support_margin_m = 0.03;
  /// Height of the contact point (the ball centre height), [0, 0.2].
  double strike_height_m = 0.05;
  /// The curve ends this far past the contact point along the kick direction, [0, 0.2].
  double follow_through_m = 0.02;
  /// Symmetric 4-point curve: P2 is placed so that its projection on the chord P0P3 lies this
  /// fraction of the chord before P3 (P1 mirrors it), (0, 0.5].
  double four_point_ratio = 0.35;
  /// Height of the strike point above the sole plane, on the foot's face, [0, 0.1]. The V6
  /// foot collision box is 0.035 m high (models/nao_facts.yaml, foot.outline_estimates.
  /// v6_urdf_collision_box); the default hits the ball with the middle of the toe cap.
  double strike_face_height_m = 0.02;
  /// Where on the swing-back circle P0 lies: false = opposite the contact point (docs/method.md,
  /// "the point of the circle opposite the ball"); true = opposite the kick direction,
  /// P0 = neutral − R·d, so the foot runs up along the kick line — for side and back kicks
  /// and angled targets the contact point is not ahead of the neutral foot.
  bool swing_back_along_kick_line = false;
  /// Foot outline: a rectangle in the sole frame, centre for the LEFT foot (y mirrored for the
  /// right), each |component| <= 0.1. models/nao_facts.yaml, foot_outline: 0.160 × 0.090 m
  /// centred at x = +0.0225, y = ±0.0075 (outward).
  Eigen::Vector2d foot_center_m{0.0225, 0.0075};
  /// Foot outline length (x) and width (y), each in (0, 0.3].
  Eigen::Vector2d foot_size_m{0.16, 0.09};

  /// Throws std::invalid_argument naming the first bad field, its value and the accepted range.
  void Validate() const;
};

/// Easing of a point-to-point motion (swing back, return).
enum class Easing : int {
  kLinear = 0,  ///< s
  kSmoothstep,  ///< 3s² − 2s³ (zero velocity at both ends)
};

/// Interpolates a + e(s)(b − a), s clamped to [0, 1], e the easing. A non-finite s or endpoint
/// yields the finite one of a / b (or the origin). Real-time safe.
Eigen::Vector3d Interpolate(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double s,
                            Easing easing = Easing::kLinear) noexcept;

/// Plans the motion of the kicking foot's STRIKE POINT (the point of the foot that hits the
/// ball) and converts it to sole targets.
///
/// Model and assumptions:
/// - The kicking foot keeps the ground frame's orientation (no yaw, flat) during swing back
///   and kick, so sole position = strike point − StrikeOffset().
/// - Collisions are checked between the 2D outlines (foot rectangles projected on the
///   ground). The support foot is the rectangle of its sole pose (yaw taken from the sole's x
///   axis). The kicking-foot rectangle, moved by its strike point, collides with the support
///   rectangle exactly when the strike point enters Q = S ⊕ K − (c_K − o), the Minkowski sum of
///   the support rectangle S and the kicking rectangle K (c_K its centre, o the strike offset);
///   the gap between the outlines equals the signed distance of the strike point to Q. Sampled
///   points need gap ≥ support_margin_m + 0.25 mm (numerical guard) so that the continuous
///   path between them keeps ≥ support_margin_m.
/// - Kick direction d = unit(target − ball) (d = +x if target and ball coincide); contact point
///   c = ball − r·d at strike_height_m (docs/method.md: on the line from the target through the ball
///   centre, on the ball surface).
///
/// All methods are noexcept, allocation-free and return finite values for any input (non-finite
/// inputs are replaced by safe values and reported by BuildKickCurve's return value).
class BezierPlanner {
 public:
  /// Gap kept beyond support_margin_m [m] wherever a sampled path is checked against the support
  /// foot, so that rounding and the path between samples never eat the margin.
  static constexpr double kGapGuardM = 2.5e-4;

  /// Validates the configuration (throws std::invalid_argument).
  explicit BezierPlanner(const BezierPlannerConfig& config);

  const BezierPlannerConfig& config() const noexcept { return config_; }

  /// d = unit(target − ball) on the ground; +x for coincident or non-finite input.
  static Eigen::Vector2d KickDirection(const Eigen::Vector2d& ball,
                                       const Eigen::Vector2d& target) noexcept;

  /// Contact point c = (ball − r·d, strike_height_m) [m].
  Eigen::Vector3d ContactPoint(const Eigen::Vector2d& ball,
                               const Eigen::Vector2d& target) const noexcept;

  /// The strike point of the kicking foot for kick direction `dir`, as an offset in the sole
  /// frame [m]: the support point of the foot rectangle in direction d (the point facing d; no
  /// point of the outline lies further along d). For an oblique d that is the facing corner,
  /// which puts the ball's centre line through the corner, so the impulse points along d. The
  /// exact support point jumps between corners as d crosses a face normal (e.g. straight
  /// kicks), so within 10° of a face normal the point slides (smoothstep in the angle) to the
  /// middle of that face and is moved along d onto the supporting line h(d) = a|d_x| + b|d_y|
  /// (a, b the half sizes): continuous in d; there the ball is hit by the face and goes along
  /// its normal, within 10° of d. z = strike_face_height_m. `dir` need not be unit;
  /// zero/non-finite means +x.
  Eigen::Vector3d StrikeOffset(Side kick_side, const Eigen::Vector2d& dir) const noexcept;

  /// Sole position of the kicking foot whose strike point is at `strike_point` [m].
  Eigen::Vector3d SoleFromStrike(Side kick_side, const Eigen::Vector3d& strike_point,
                                 const Eigen::Vector2d& dir) const noexcept;

  /// Signed gap between the kicking foot outline (strike point at `strike_point`, kick
  /// direction `dir`) and the support foot outline [m]: the distance between the rectangles,
  /// negative (penetration depth) when they overlap.
  double FootGap(Side kick_side, const Eigen::Vector3d& strike_point, const Eigen::Vector2d& dir,
                 const Eigen::Isometry3d& support_sole) const noexcept;

  /// FootGap() for one side, direction and support pose at many strike points: the obstacle
  /// (the hull of the two outlines) is built once. gap(strike_point) == FootGap(...).
  class FootGapQuery {
   public:
    double operator()(const Eigen::Vector3d& strike_point) const noexcept;

   private:
    friend class BezierPlanner;
    std::array<Eigen::Vector2d, 16> vertices_{};
    int size_ = 0;
  };
  FootGapQuery FootGapFor(Side kick_side, const Eigen::Vector2d& dir,
                          const Eigen::Isometry3d& support_sole) const noexcept;

  /// Swing-back point P0 [m]. The ideal point is the point of the horizontal circle of radius
  /// R = swing_back_radius_m around `neutral` (the lifted neutral strike point) opposite the
  /// contact point: P0 = neutral + R·unit_xy(neutral − contact), z = neutral.z (−d if neutral
  /// and contact coincide). The circle is cropped on the support-leg side: if the ideal point
  /// leaves less than support_margin_m between the feet, it is pushed out of the cropped zone
  /// (nearest point on the crop boundary) or, if that leaves the disk, moved along the circle
  /// to where the circle crosses the crop boundary (nearest in angle). If `neutral` itself
  /// keeps the margin, the straight swing-back path neutral → P0 must keep it too, else P0 is
  /// the last point along the ray from `neutral` that does (so the linear swing-back motion
  /// never collides). If no point of the disk keeps the margin, the disk point with the
  /// largest gap is returned (BuildKickCurve then reports false for it). Non-finite `neutral`
  /// gives the origin; non-finite ball/target give P0 = neutral − R·x̂ (cropped likewise).
  Eigen::Vector3d SwingBackPoint(Side kick_side, const Eigen::Vector3d& neutral,
                                 const Eigen::Isometry3d& support_sole,
                                 const Eigen::Vector2d& ball,
                                 const Eigen::Vector2d& target) const noexcept;

  /// Builds the kick curve of the strike point from `p0` to the contact point plus
  /// follow-through, end E = c + f·d, into `curve`.
  /// - 3 control points (strong kick): P1 = E − a·d on the ball–target line behind the ball,
  ///   a = max(d·(E − P0), |E − P0| / 2, 1 cm) (the projection of P0 on the line, or further).
  /// - 4 control points (precise kick): P2 = E − a·d with a·(d·ĉ) = four_point_ratio·|P3 − P0|
  ///   (ĉ the chord direction, d·ĉ floored at 0.25), and P1 = the mirror image of P2 in the
  ///   perpendicular bisector plane of P0P3. The reflection swaps P0↔P3 and P1↔P2, so the
  ///   triangles P1P0P3 and P2P3P0 are congruent (similar) and the curve is symmetric.
  /// In both cases the end tangent is exactly d (P_{n−1} on the line, same height as E).
  /// Candidates, nominal first: `a` scaled by 0.5–3 (nearest first); for 4 points then P1
  /// alone moved outward (horizontal, perpendicular to the chord, away from the support foot,
  /// 2–12 cm; such a curve is no longer symmetric). The first candidate that keeps the margin
  /// and passes within 1.5 mm of the contact point c (where it crosses the plane through c
  /// normal to d) is taken, else the first that keeps the margin. The margin check samples the
  /// curve at 65 points and bisects every interval where the 1-Lipschitz bound of the gap,
  /// (g_a + g_b − length)/2, is not conclusive, so the whole continuous curve keeps the margin.
  /// Cost: ~10 µs typical, < 0.1 ms worst (all candidates rejected).
  /// Returns true for a curve that keeps the margin from P0 to E; false if none was found (the
  /// least-bad candidate is written — always finite), if p0 or E itself violates the margin
  /// (the nominal curve is written), or if an input is invalid (non-finite values,
  /// num_control_points not 3 or 4, null curve; a constant curve at a finite point is written).
  [[nodiscard]] bool BuildKickCurve(Side kick_side, const Eigen::Vector3d& p0,
                                    const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                                    int num_control_points, const Eigen::Isometry3d& support_sole,
                                    BezierCurve* curve) const noexcept;
  /// The same with the follow-through f = `follow_through_m` [m] (a non-finite value means
  /// follow_through_m of the configuration) instead of the configured one: a plan's own datum.
  [[nodiscard]] bool BuildKickCurve(Side kick_side, const Eigen::Vector3d& p0,
                                    const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                                    int num_control_points, const Eigen::Isometry3d& support_sole,
                                    double follow_through_m, BezierCurve* curve) const noexcept;

 private:
  BezierPlannerConfig config_;
};

}  // namespace naokick

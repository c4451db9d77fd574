#include "naokick/kick_planner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "naokick/convex_polygon.h"
#include "naokick/easing.h"
#include "naokick/kick_engine_config.h"

namespace naokick {
namespace {

// Swing-back re-planning: a planned swing back whose foot passes within kBallTouchM of the ball
// [m] is replaced by the point of a disk of radius ≤ 2·swing_back_radius_m (kSwingBackRadii ×
// kSwingBackAngles candidates, at most kSwingBackMaxTurnRad off the ideal direction) whose
// path, checked at kSwingBackSamples poses, keeps kBallClearanceM [m].
constexpr double kBallTouchM = 0.002;
constexpr double kBallClearanceM = 0.005;
constexpr int kSwingBackRadii = 7;
constexpr int kSwingBackAngles = 36;
constexpr int kSwingBackSamples = 8;
// the swing back kept is checked once more, densely: at this many poses (the gap check's 101; at 8
// the turning toe moves up to ~15 mm between poses) its outline must not overlap the ball's disk
// (with kBallTouchM there, a ball kick_sim showed untouched inside the 30° region was refused)
constexpr int kSwingBackFinalSamples = 101;
constexpr double kBallOverlapM = 0.0;
constexpr double kSwingBackMaxTurnRad = 0.5 * M_PI;
// Plan(): the leg reaches the kick curve at this many + 1 evenly spaced curve parameters
constexpr int kReachSamples = 100;
// Plan()'s reach check of the kick curve: FK of the IK answer within 1 mm of the commanded sole
// (with 5 mm, 3 of 303 sampled plans left the leg's reach by up to 3.93 mm, most at the curve's end)
constexpr double kCurveReachM = 0.001;

// the request with its target turned by `offset` [rad] about the ball (the aimed request)
KickRequest Aimed(const KickRequest& request, double offset) noexcept {
  KickRequest aimed = request;
  if (offset != 0.0) aimed.target_m = request.ball_m + Eigen::Rotation2Dd(offset).toRotationMatrix() * (request.target_m - request.ball_m);
  return aimed;
}

// The placement query's default leg for a kick along `bearing` [rad] (the region table's): left
// for bearings in (0, π), else right.
Side DefaultLeg(double bearing) noexcept {
  const double b = std::remainder(bearing, 2.0 * M_PI);
  return (b > 1e-9 && b < M_PI - 1e-9) ? Side::kLeft : Side::kRight;
}

// The kick's direction, atan2 of target − ball in the robot frame [rad] (the distance model's bearing).
double Bearing(const KickPlan& plan) noexcept {
  const Eigen::Vector2d d = plan.planned_target - plan.planned_ball;
  return std::atan2(d.y(), d.x());
}

}  // namespace

KickPlanner::KickPlanner(const KickEngineConfig& config, const Stance& stance, const WholeBodyIK& body,
                         const std::array<JointLimits, kNumJoints>& limits)
    : config_(config), stance_(stance), body_(body), limits_(limits), bezier_(config.bezier) {
  static_assert(kSwingBackRadii * kSwingBackAngles <= kMaxSwingBackCandidates, "room for every candidate");
  // the best-ranked face's miss bound (header, Plan()): the faces lie π/2 apart, so the nearest needs
  // |yaw| ≤ π/4, and the best costs no more: |y| + w·(|y| − θ_max) ≤ π/4 + Δp (Δp the penalties' spread)
  const FaceChoiceConfig& f = config_.faces;
  const double spread = std::max({0.0, f.outer_penalty_rad, f.inner_penalty_rad, f.heel_penalty_rad}) -
                        std::min({0.0, f.outer_penalty_rad, f.inner_penalty_rad, f.heel_penalty_rad});
  face_miss_bound_rad_ = std::max(0.0, (0.25 * M_PI + spread - config_.max_foot_yaw_rad) / (1.0 + f.over_yaw_weight)) + 1e-9;
  std::array<double, kMaxSwingBackCandidates> cost{};
  const double nominal = config_.bezier.swing_back_radius_m;
  int n = 0;
  for (int i = kSwingBackRadii; i >= 1; --i) {
    const double radius = 2.0 * nominal * i / kSwingBackRadii;
    for (int j = 0; j < kSwingBackAngles; ++j) {
      const double delta = std::remainder(2.0 * M_PI * j / kSwingBackAngles, 2.0 * M_PI);
      if (std::abs(delta) > kSwingBackMaxTurnRad) continue;
      cost[static_cast<std::size_t>(n)] = std::abs(delta) + 0.2 * std::abs(radius - nominal) / nominal;
      swing_back_candidates_[static_cast<std::size_t>(n++)] = {radius, delta};
    }
  }
  num_swing_back_candidates_ = n;
  for (Side s : {Side::kLeft, Side::kRight}) {
    ground_outline_[static_cast<std::size_t>(s)] = OutlineCorners(s, stance_.ground_sole(s));
  }
  std::array<int, kMaxSwingBackCandidates> order{};
  for (int k = 0; k < n; ++k) order[static_cast<std::size_t>(k)] = k;
  std::stable_sort(order.begin(), order.begin() + n, [&cost](int a, int b) {
    return cost[static_cast<std::size_t>(a)] < cost[static_cast<std::size_t>(b)];
  });
  const std::array<SwingBackCandidate, kMaxSwingBackCandidates> unsorted = swing_back_candidates_;
  for (int k = 0; k < n; ++k) {
    swing_back_candidates_[static_cast<std::size_t>(k)] = unsorted[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])];
  }
}

Eigen::Isometry3d KickPlanner::SoleAtStrike(const KickPlan& plan, const Eigen::Vector3d& strike) noexcept {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = Eigen::AngleAxisd(plan.foot_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.translation() = strike - p.linear() * plan.strike_offset;
  return p;
}

// The faces of the foot that can hit the ball, as normals in the sole frame: toe (0), outer side
// (±90°), inner side (∓90°: the cross kick) and heel (180°), ordered by how well they suit the
// kick direction d: the foot yaw θ that points the normal along d (|θ| at most max_foot_yaw_rad;
// the coupled hip yaw-pitch turns the torso by about θ/2), with a small preference for the toe.
void KickPlanner::RankFaces(Side side, const Eigen::Vector2d& d, std::array<double, 4>* normals) const noexcept {
  const double bearing = std::atan2(d.y(), d.x());
  const double out = SideSign(side) * 0.5 * M_PI;
  const std::array<double, 4> normal = {0.0, out, -out, M_PI};
  const FaceChoiceConfig& f = config_.faces;
  const std::array<double, 4> penalty = {0.0, f.outer_penalty_rad, f.inner_penalty_rad, f.heel_penalty_rad};
  std::array<double, 4> cost{};
  for (std::size_t i = 0; i < 4; ++i) {
    const double yaw = std::remainder(bearing - normal[i], 2.0 * M_PI);
    cost[i] = std::abs(yaw) + penalty[i] + f.over_yaw_weight * std::max(0.0, std::abs(yaw) - config_.max_foot_yaw_rad);
  }
  std::array<std::size_t, 4> order = {0, 1, 2, 3};
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] < cost[b]; });
  for (std::size_t i = 0; i < 4; ++i) (*normals)[i] = normal[order[i]];
}

double KickPlanner::FootYawFor(double face_normal, const Eigen::Vector2d& d) const noexcept {
  const double yaw = std::remainder(std::atan2(d.y(), d.x()) - face_normal, 2.0 * M_PI);
  return std::clamp(yaw, -config_.max_foot_yaw_rad, config_.max_foot_yaw_rad);
}

Eigen::Isometry3d KickPlanner::TorsoOverSupport(Side support, double foot_yaw) const noexcept {
  Eigen::Isometry3d t = stance_.torso();
  t.translation().head<2>() += stance_.SoleCenter(support) - stance_.Center();
  t.linear() = Eigen::AngleAxisd(0.5 * foot_yaw, Eigen::Vector3d::UnitZ()) * stance_.torso().linear();
  return t;
}

// the swing back, SwingBackMove(plan, strike, share) as the engine moves it, keeps `clearance_m`
// from the ball at kSwingBackSamples poses (MoveClearsBall)
bool KickPlanner::SwingBackClearsBall(const KickPlan& plan, const Eigen::Vector2d& ball, const Eigen::Vector3d& strike,
                                      double share, double clearance_m, int samples) const noexcept {
  return MoveClearsBall(plan.choice.kick_side, SwingBackMove(plan, strike, share), ball, Eigen::Vector2d::Zero(),
                        clearance_m, samples);
}

FootMove KickPlanner::SwingBackMove(const KickPlan& plan, const Eigen::Vector3d& strike, double share) const noexcept {
  FootMove move;
  move.from = stance_.LiftedNeutral(plan.choice.kick_side);
  move.to = SoleAtStrike(plan, strike);
  move.position_share = share;
  return move;
}

FootMove KickPlanner::ReturnMove(const KickPlan& plan, double share) const noexcept {
  FootMove move;
  move.from = SoleAtStrike(plan, plan.curve.Evaluate(1.0));
  move.to = stance_.LiftedNeutral(plan.choice.kick_side);
  move.rotation_share = share;
  return move;
}

double KickPlanner::ReturnShare(const KickPlan& plan) const noexcept {
  return FirstShareKeepingGap(plan.choice.kick_side, ReturnMove(plan, 1.0), &FootMove::rotation_share, kReturnRotationShare);
}

double KickPlanner::PutDownShare(Side kick_side, const Eigen::Isometry3d& from) const noexcept {
  if (!from.matrix().allFinite()) return -1.0;
  FootMove down;
  down.from = from;
  down.to = stance_.ground_sole(kick_side);
  return FirstShareKeepingGap(kick_side, down, &FootMove::rotation_share, kReturnRotationShare);
}

double KickPlanner::FirstShareKeepingGap(Side side, FootMove move, double FootMove::*share,
                                         double alternative) const noexcept {
  for (const double s : {1.0, alternative}) {
    move.*share = s;
    if (MoveKeepsGap(side, move)) return s;
  }
  return -1.0;
}

KickPlanner::FootRect KickPlanner::OutlineOf(Side side) const noexcept {
  return {Eigen::Vector2d(config_.bezier.foot_center_m.x(), SideSign(side) * config_.bezier.foot_center_m.y()),
          0.5 * config_.bezier.foot_size_m};
}

KickPlanner::Corners KickPlanner::OutlineCorners(Side side, const Eigen::Isometry3d& sole) const noexcept {
  const FootRect r = OutlineOf(side);
  const Eigen::Vector2d& h = r.half;
  const std::array<Eigen::Vector2d, 4> local = {Eigen::Vector2d(-h.x(), -h.y()), Eigen::Vector2d(h.x(), -h.y()),
                                                Eigen::Vector2d(h.x(), h.y()), Eigen::Vector2d(-h.x(), h.y())};
  Corners out{};
  for (std::size_t i = 0; i < 4; ++i) {
    out[i] = (sole * Eigen::Vector3d(r.center.x() + local[i].x(), r.center.y() + local[i].y(), 0.0)).head<2>();
  }
  return out;
}

bool KickPlanner::MoveKeepsGap(Side side, const FootMove& move) const noexcept {
  const Corners& support = ground_outline_[static_cast<std::size_t>(Other(side))];
  Corners kick{};
  // the kick curve's guard also covers the gap between the kSwingBackGapSamples poses (a pose every
  // 1 % of the move, the outline's corners moving up to ~1.5 mm between two: without it, a 400-pose
  // check of the swing backs found 10.00 mm, at the margin; with it 10.25 mm)
  const double need = config_.bezier.support_margin_m + BezierPlanner::kGapGuardM;
  const double reach = 0.5 * config_.bezier.foot_size_m.norm();  // the outline's corners from its centre
  // every 10th pose first, then the others: a move that comes too close most often fails early
  constexpr int kStride = 10;
  for (int first = 0; first < kStride; ++first) {
    for (int k = first; k <= kSwingBackGapSamples; k += kStride) {
      kick = OutlineCorners(side, move.At(static_cast<double>(k) / kSwingBackGapSamples));
      // the outline holds its centre and lies within `reach` of it: bounds on the gap either way
      const Eigen::Vector2d centre = 0.5 * (kick[0] + kick[2]);
      const double centre_gap = convex::SignedDistance(support.data(), 4, centre);
      if (centre_gap < need) return false;
      if (centre_gap - reach >= need) continue;
      if (convex::Gap(kick.data(), 4, support.data(), 4) < need) return false;
    }
  }
  return true;
}

double KickPlanner::SwingBackShare(const KickPlan& plan, const Eigen::Vector3d& strike) const noexcept {
  return FirstShareKeepingGap(plan.choice.kick_side, SwingBackMove(plan, strike, 1.0), &FootMove::position_share,
                              kSwingBackPositionShare);
}

bool KickPlanner::MoveClearsBall(Side side, const FootMove& move, const Eigen::Vector2d& ball_now,
                                 const Eigen::Vector2d& ball_velocity, double clearance_m, int samples) const noexcept {
  if (!ball_now.allFinite() || !ball_velocity.allFinite()) return false;
  const FootRect outline = OutlineOf(side);
  const Eigen::Vector2d& half = outline.half;
  const Eigen::Vector2d& center = outline.center;
  const double clear = config_.bezier.ball_radius_m + clearance_m;
  for (int k = 1; k <= samples; ++k) {
    const double s = static_cast<double>(k) / samples;
    const Eigen::Isometry3d sole = move.At(s);
    const Eigen::Vector2d ball = ball_now + ball_velocity * move.TimeAt(s);
    const Eigen::Vector2d local =
        (sole.linear().transpose() * (Eigen::Vector3d(ball.x(), ball.y(), sole.translation().z()) -
                                      sole.translation())).head<2>() - center;
    const Eigen::Vector2d outside = (local.cwiseAbs() - half).cwiseMax(0.0);
    if (outside.norm() < clear) return false;
  }
  return true;
}

KickPlanner::FaceFrame KickPlanner::SetFace(const KickRequest& request, const Eigen::Vector2d& d,
                                            KickPlan* plan) const noexcept {
  FaceFrame f;
  plan->foot_yaw_rad = FootYawFor(plan->face_normal_rad, d);
  f.to_f = Eigen::Isometry3d::Identity();
  f.to_f.linear() = Eigen::AngleAxisd(-plan->foot_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  f.back = f.to_f.linear().topLeftCorner<2, 2>();
  f.ball_f = f.back * request.ball_m;
  f.target_f = f.back * request.target_m;
  plan->strike_offset = bezier_.StrikeOffset(plan->choice.kick_side, f.back * d);
  return f;
}

double KickPlanner::FollowThrough(const KickPlan& plan) const noexcept {
  return plan.choice.strong && plan.face_normal_rad == 0.0 && std::abs(plan.foot_yaw_rad) <= 0.15
             ? config_.strong_toe_follow_through_m
             : config_.bezier.follow_through_m;
}

bool KickPlanner::CurveEndReaches(const KickRequest& request_in, KickPlan* plan) const noexcept {
  const KickRequest request = Aimed(request_in, plan->aim_offset_rad);
  const Eigen::Vector2d d = (request.target_m - request.ball_m).normalized();
  if (!d.allFinite() || !request.ball_m.allFinite()) return true;  // Geometry() decides
  const FaceFrame f = SetFace(request, d, plan);
  const Eigen::Vector2d d_f = BezierPlanner::KickDirection(f.ball_f, f.target_f);
  const Eigen::Vector3d end_f =
      bezier_.ContactPoint(f.ball_f, f.target_f) + FollowThrough(*plan) * Eigen::Vector3d(d_f.x(), d_f.y(), 0.0);
  const Eigen::Isometry3d torso = TorsoOverSupport(Other(plan->choice.kick_side), plan->foot_yaw_rad);
  return body_.LegReaches(plan->choice.kick_side, torso, SoleAtStrike(*plan, f.to_f.inverse() * end_f), kCurveReachM);
}

// The planner works in the frame F = the world turned by −θ about z (θ the foot yaw), where the
// kicking foot is not yawed, so its strike point, swing-back crop and support-foot clearance
// apply unchanged; the results are turned back by +θ.
bool KickPlanner::Geometry(const KickRequest& asked, bool with_curve, KickPlan* plan) const noexcept {
  const Side side = plan->choice.kick_side;
  const Side support = Other(side);
  // everything below is planned along the aimed direction (KickPlan::aim_offset_rad)
  const KickRequest request = Aimed(asked, plan->aim_offset_rad);
  const Eigen::Vector2d d = (request.target_m - request.ball_m).normalized();
  if (!d.allFinite() || !request.ball_m.allFinite()) return false;  // keep the last plan
  if (plan->have_request && ((plan->planned_ball - asked.ball_m).norm() > 1e-4 ||
                             (plan->planned_target - asked.target_m).norm() > 1e-4)) {
    ++plan->replans;
  }
  plan->have_request = true;
  plan->planned_ball = asked.ball_m;
  plan->planned_target = asked.target_m;
  const FaceFrame frame = SetFace(request, d, plan);
  const Eigen::Isometry3d& to_f = frame.to_f;
  const Eigen::Matrix2d& back = frame.back;
  const Eigen::Vector2d& ball_f = frame.ball_f;
  const Eigen::Vector2d& target_f = frame.target_f;
  const Eigen::Isometry3d support_f = to_f * stance_.ground_sole(support);
  const Eigen::Vector3d neutral_f = to_f * stance_.LiftedNeutral(side).translation() + plan->strike_offset;
  // the swing-back point depends only on the ball, the kick direction, the face and the side
  const bool cached = plan->swing_back_valid && (plan->swing_back_ball - request.ball_m).norm() < 1e-4 &&
                      (plan->swing_back_dir - d).norm() < 1e-4;
  Eigen::Vector3d p0_f = plan->swing_back_f;
  if (!cached) {
    p0_f = bezier_.SwingBackPoint(side, neutral_f, support_f, ball_f, target_f);
    plan->swing_back = to_f.inverse() * p0_f;
    double share = SwingBackShare(*plan, plan->swing_back);
    if (share < 0.0 || !SwingBackClearsBall(*plan, request.ball_m, plan->swing_back, share, kBallTouchM, kSwingBackSamples)) {
      // The swing back would push the ball before the kick (the support-foot crop moves its
      // point towards a ball beside the foot, and the yaw about the sole origin sweeps the toe
      // or heel through it). Instead: the candidate nearest (in angle, then radius) to the ideal
      // swing back whose whole path keeps the yawed foot off the ball and the support foot and
      // that the leg reaches; none → the planned one.
      const Eigen::Vector3d neutral = to_f.inverse() * neutral_f;
      const double base = std::atan2(-d.y(), -d.x());
      const double need = config_.bezier.support_margin_m + 0.001;
      const Eigen::Isometry3d torso_guess = TorsoOverSupport(support, plan->foot_yaw_rad);
      const BezierPlanner::FootGapQuery foot_gap = bezier_.FootGapFor(side, back * d, support_f);
      for (int k = 0; k < num_swing_back_candidates_; ++k) {
        const SwingBackCandidate& c = swing_back_candidates_[static_cast<std::size_t>(k)];
        const Eigen::Vector3d p =
            neutral + c.radius_m * Eigen::Vector3d(std::cos(base + c.turn_rad), std::sin(base + c.turn_rad), 0.0);
        const Eigen::Vector3d p_f = to_f * p;
        // the cheap checks first: the point's gap, the leg's reach, the paths' clearance from the
        // ball (8 poses each), and last their gap to the support foot (up to 101 poses each)
        if (foot_gap(p_f) < need) continue;
        if (!body_.LegReaches(side, torso_guess, SoleAtStrike(*plan, p))) continue;
        const bool clear_in_step = SwingBackClearsBall(*plan, request.ball_m, p, 1.0, kBallClearanceM, kSwingBackSamples);
        const bool clear_first =
            SwingBackClearsBall(*plan, request.ball_m, p, kSwingBackPositionShare, kBallClearanceM, kSwingBackSamples);
        if (!clear_in_step && !clear_first) continue;
        const double share_p = SwingBackShare(*plan, p);
        if (share_p < 0.0 || !(share_p == 1.0 ? clear_in_step : clear_first)) continue;
        plan->swing_back = p;  // the cheapest that passes
        share = share_p;
        p0_f = p_f;
        break;
      }
    }
    plan->swing_back_valid = true;
    plan->swing_back_ball = request.ball_m;
    plan->swing_back_dir = d;
    plan->swing_back_f = p0_f;
    plan->swing_back_cached = plan->swing_back;
    plan->swing_back_share_cached = share;  // −1: none keeps the margin, Plan() refuses
  } else {
    plan->swing_back = plan->swing_back_cached;
  }
  plan->swing_back_position_share = plan->swing_back_share_cached;
  if (!with_curve) return true;
  BezierCurve curve_f;
  // a strong, straight kick with the toe drives further through the ball (the foot lags its
  // command); with the foot yawed 30° it aimed 10° off (kick_sim), so only up to ~9°.
  plan->follow_through_m = FollowThrough(*plan);
  const int n = plan->choice.num_control_points;
  bool ok = bezier_.BuildKickCurve(side, p0_f, ball_f, target_f, n, support_f, plan->follow_through_m, &curve_f);
  if (!ok) {
    // the swing back is blocked (side kicks: the support foot is where the run-up would be):
    // kick from the lifted neutral position instead.
    ok = bezier_.BuildKickCurve(side, neutral_f, ball_f, target_f, n, support_f, plan->follow_through_m, &curve_f);
    if (ok) {
      // and swing back there: cached, so the swing back that follows the ball (with_curve false)
      // keeps this point and its share for an unchanged ball instead of the blocked one
      plan->swing_back = to_f.inverse() * neutral_f;
      plan->swing_back_position_share = SwingBackShare(*plan, plan->swing_back);
      plan->swing_back_f = neutral_f;
      plan->swing_back_cached = plan->swing_back;
      plan->swing_back_share_cached = plan->swing_back_position_share;
    }
  }
  BezierCurve::ControlPoints points = curve_f.control_points();
  for (int i = 0; i < curve_f.num_control_points(); ++i) {
    points[static_cast<std::size_t>(i)] = to_f.inverse() * points[static_cast<std::size_t>(i)];
  }
  return plan->curve.Set(points, curve_f.num_control_points()) && ok;
}

bool KickPlanner::FaceTurnsAlong(double face, double bearing) const noexcept {
  // only a face the foot yaw can turn along d (within the best face's bound): one turned
  // further off hits the ball moving across its normal, and the ball goes off by about as much
  return std::abs(std::remainder(bearing - face, 2.0 * M_PI)) - config_.max_foot_yaw_rad <= face_miss_bound_rad_;
}

KickRefusal KickPlanner::TryFace(const KickRequest& request, double face, bool swing_back_ball,
                                 KickPlan* plan) const noexcept {
  const Eigen::Vector2d d = request.target_m - request.ball_m;
  const double aim = AimOffsetFor(std::atan2(d.y(), d.x()), plan->choice);
  // the trim refines an accepted kick and never decides which are: the face as the table aims it
  // first (the region calibration measured those), then turned by the trim unless that face is
  // refused (e.g. its heel then comes within the margin of the support foot); a refused face does
  // not pay for the trim's lookup
  plan->aim_offset_rad = aim;
  const KickRefusal why = CheckFace(request, face, swing_back_ball, plan);
  if (why != KickRefusal::kNone) return why;
  const double trim = BiasTrimFor(request, face, plan->choice);
  if (trim == 0.0) return why;
  const KickPlan untrimmed = *plan;
  plan->aim_offset_rad = aim + trim;
  if (CheckFace(request, face, swing_back_ball, plan) != KickRefusal::kNone) *plan = untrimmed;
  return KickRefusal::kNone;
}

double KickPlanner::BiasTrimFor(const KickRequest& request, double face, const KickChoice& choice) const noexcept {
  const Eigen::Vector2d d = request.target_m - request.ball_m;
  const double bearing = std::atan2(d.y(), d.x());
  // the model was measured with the default leg
  if (!config_.aim.correct_bias || distance_ == nullptr || !d.allFinite() || !(d.norm() > 0.0) ||
      choice.kick_side != DefaultLeg(bearing)) {
    return 0.0;
  }
  const StrikeFace f = StrikeFaceFor(face, choice.kick_side == Side::kLeft);
  // a left-leg kick towards b is the mirror image of a right-leg one towards −b (its error and v
  // negated). The tables at 0° and 180° hold right-leg kicks only, and a left-leg kick just
  // counter-clockwise of them would blend them unmirrored with left-leg tables; asked mirrored,
  // every table the query blends holds right-leg kicks (the others are their mirror images).
  const double m = choice.kick_side == Side::kLeft ? -1.0 : 1.0;
  if (!distance_->has(choice.strong, f, m * bearing)) return 0.0;
  // the speed command the kick will get (TargetContactSpeed; the ball at the tables' reference)
  const double speed = config_.distance.foot_speed_mps > 0.0
                           ? config_.distance.foot_speed_mps
                           : distance_->FootSpeedFor(d.norm(), choice.strong, f, bearing, nullptr);
  // where the ball lies from this face's geometric placement, along the target direction and to its left
  const Eigen::Vector2d u_dir = d / d.norm();
  const Eigen::Vector2d off = request.ball_m - GeometricPlacement(choice.kick_side, FootYawFor(face, u_dir), u_dir);
  const double u = off.dot(u_dir), v = off.dot(Eigen::Vector2d(-u_dir.y(), u_dir.x()));
  const double trim = -m * distance_->DirectionBias(speed, choice.strong, f, m * bearing, u, m * v) * M_PI / 180.0;
  // never past the foot's yaw limit: the face would no longer point along the aimed direction
  // (at 45° the toe at its limit, turned 4° further, met the ball with its corner: 2.1 m and
  // 12.6° off for 0.5 m asked, against 0.8 m and 5.1° untrimmed)
  const double yaw = std::remainder(bearing + AimOffsetFor(bearing, choice) - face, 2.0 * M_PI);
  const double limit = config_.max_foot_yaw_rad;
  return std::clamp(trim, std::min(0.0, -limit - yaw), std::max(0.0, limit - yaw));
}

Eigen::Vector2d KickPlanner::AimedDirection(const KickRequest& request, const KickChoice& choice) const noexcept {
  const Eigen::Vector2d d = (request.target_m - request.ball_m).normalized();
  return Eigen::Rotation2Dd(AimOffsetFor(std::atan2(d.y(), d.x()), choice)).toRotationMatrix() * d;
}

bool KickPlanner::SpeedControlled() const noexcept {
  return distance_ != nullptr || config_.distance.foot_speed_mps > 0.0;
}

double KickPlanner::AimOffsetFor(double bearing, const KickChoice& choice) const noexcept {
  if (config_.aim.fixed) return config_.aim.fixed_offset_rad;
  // the table was measured for speed-controlled kicks (as Placement() uses it): not at full speed
  if (!SpeedControlled() || regions_ == nullptr || !std::isfinite(bearing) || choice.kick_side != DefaultLeg(bearing)) return 0.0;
  KickRegionEntry e;
  const bool found = choice.strong ? EntryFor(regions_->strong, regions_->strong_count, bearing, kRegionGapRad, &e)
                                   : EntryFor(regions_->precise, regions_->precise_count, bearing, kRegionGapRad, &e);
  return found ? e.aim_offset_rad : 0.0;
}

KickRefusal KickPlanner::CheckFace(const KickRequest& request, double face, bool swing_back_ball,
                                   KickPlan* plan) const noexcept {
  const Side support = Other(plan->choice.kick_side);
  plan->face_normal_rad = face;
  plan->swing_back_valid = false;  // a new face: a new swing back
  // the curve's end first: out of reach, the face fails the check below anyway, and this
  // skips the swing-back search and the curve (most of a refused request's cost)
  if (!CurveEndReaches(request, plan)) return KickRefusal::kOutOfReach;
  // no curve keeps the margin to the support foot
  if (!Geometry(request, true, plan)) return KickRefusal::kFeetTooClose;
  // no swing back keeps the margin to the support foot
  if (plan->swing_back_position_share < 0.0) return KickRefusal::kFeetTooClose;
  // the swing back kept (the planned one where no candidate passes, or the turn in place at the
  // lifted neutral point) may still push the ball: checked here, once per plan, not in the tick's
  // swing-back updates (which follow the ball and keep flying)
  if (swing_back_ball && !SwingBackClearsBall(*plan, request.ball_m, plan->swing_back, plan->swing_back_position_share,
                                              kBallOverlapM, kSwingBackFinalSamples)) {
    return KickRefusal::kBallInSwingPath;
  }
  const Eigen::Isometry3d t = TorsoOverSupport(support, plan->foot_yaw_rad);
  // the swing back and the whole curve (kReachSamples + 1 points, its end first: where a
  // refused curve most often leaves the leg's reach; every 5th point first, then the others, so
  // a refused curve costs few IK solutions)
  bool reaches = body_.LegReaches(plan->choice.kick_side, t, SoleAtStrike(*plan, plan->swing_back));
  constexpr int kReachStride = 5;
  for (int first = 0; first < kReachStride && reaches; ++first) {
    for (int i = kReachSamples - first; i >= 0 && reaches; i -= kReachStride) {
      reaches = body_.LegReaches(plan->choice.kick_side, t,
                                 SoleAtStrike(*plan, plan->curve.Evaluate(static_cast<double>(i) / kReachSamples)), kCurveReachM);
    }
  }
  if (!reaches) return KickRefusal::kOutOfReach;
  // the return to the lifted neutral pose keeps the margin too (turning back first if need be)
  const double return_share = ReturnShare(*plan);
  if (return_share < 0.0) return KickRefusal::kFeetTooClose;
  plan->return_rotation_share = return_share;
  plan->refusal = KickRefusal::kNone;
  plan->replans = 0;  // trying the faces is one planning step
  return KickRefusal::kNone;
}

bool KickPlanner::BallOnFoot(const Eigen::Vector2d& ball) const noexcept {
  for (Side s : {Side::kLeft, Side::kRight}) {
    if (stance_.polygon(Stance::Only(s)).SignedDistance(ball) > -config_.bezier.ball_radius_m) return true;
  }
  return false;
}

KickPlan KickPlanner::Plan(const KickRequest& request, const KickChoice& choice) const noexcept {
  KickPlan plan;
  plan.choice = choice;
  // a ball touching a standing foot cannot be kicked (and is not where a ball can lie).
  if (BallOnFoot(request.ball_m)) {
    plan.refusal = KickRefusal::kBallOnFoot;
    return plan;
  }
  std::array<double, 4> faces{};
  // the faces are ranked for the direction they are planned along (KickPlan::aim_offset_rad)
  const Eigen::Vector2d d = AimedDirection(request, choice);
  RankFaces(choice.kick_side, d, &faces);
  const double bearing = std::atan2(d.y(), d.x());
  // the refusal reports why the best-ranked face fails
  KickRefusal first_reason = KickRefusal::kNone;
  for (const double face : faces) {
    if (!FaceTurnsAlong(face, bearing)) continue;
    const KickRefusal why = TryFace(request, face, true, &plan);
    if (why == KickRefusal::kNone) return plan;
    if (first_reason == KickRefusal::kNone) first_reason = why;
  }
  plan.refusal = first_reason == KickRefusal::kNone ? KickRefusal::kOutOfReach : first_reason;
  return plan;
}

KickRefusal KickPlanner::Recheck(const KickRequest& request, const KickPlan& current, KickPlan* scratch) const noexcept {
  *scratch = KickPlan{};
  scratch->choice = current.choice;
  if (!request.ball_m.allFinite() || !request.target_m.allFinite() || !((request.target_m - request.ball_m).norm() > 0.0)) {
    return KickRefusal::kInvalidRequest;
  }
  if (BallOnFoot(request.ball_m)) return KickRefusal::kBallOnFoot;
  const Eigen::Vector2d d = AimedDirection(request, current.choice);
  // the foot yaw cannot turn the kept face along the new direction: no yaw of the leg reaches it
  if (!FaceTurnsAlong(current.face_normal_rad, std::atan2(d.y(), d.x()))) return KickRefusal::kOutOfReach;
  // the swing back's ball clearance is not a reason: the swing back is under way and follows the
  // ball (UpdateSwingBack); with zero margin it refused a perceived ball a few mm off its true one
  return TryFace(request, current.face_normal_rad, false, scratch);
}

bool KickPlanner::UpdateSwingBack(const KickRequest& request, KickPlan* plan) const noexcept {
  return Geometry(request, false, plan);
}

bool KickPlanner::StartCurve(const KickRequest& request, const Eigen::Isometry3d& foot_sole,
                             KickPlan* plan) const noexcept {
  (void)Geometry(request, true, plan);
  const Eigen::Vector3d start = foot_sole * plan->strike_offset;
  BezierCurve::ControlPoints points = plan->curve.control_points();
  points[0] = start;
  const bool ok = plan->curve.Set(points, plan->curve.num_control_points());
  plan->swing_back = start;
  // the curve's end may have moved with the ball: the return's share for this curve (none that
  // keeps the margin: the planned one; the kick is under way)
  const double return_share = ReturnShare(*plan);
  if (return_share > 0.0) plan->return_rotation_share = return_share;
  return ok;
}

void KickPlanner::Time(const Eigen::Isometry3d& torso, double hip_yaw_pitch_rad, KickPlan* plan) const noexcept {
  const Side s = plan->choice.kick_side;
  const NaoLegIK& ik = body_.ik();
  std::array<double, 6> previous{}, q{};
  plan->contact_parameter = ContactParameter(*plan);  // the geometry: the same for every time law
  const double v_c = TargetContactSpeed(plan);
  plan->target_contact_speed_mps = v_c;
  plan->expected_distance_m = 0.0;
  // under distance control the toe rises past the contact plane (KickDistanceConfig::lift_slope)
  plan->lift_slope = 0.0;
  plan->lift_max_m = 0.0;
  const Eigen::Vector2d offset = plan->AimedOffset();
  if (v_c > 0.0 && offset.norm() > 0.0) {
    // from the last timing sample at or before the contact: the steps before it keep their
    // joint timing, so the foot arrives as fast as on the level curve
    plan->lift_dir = offset / offset.norm();
    const Eigen::Vector2d c = plan->planned_ball - config_.bezier.ball_radius_m * plan->lift_dir;
    int i_l = static_cast<int>(std::floor(plan->contact_parameter * KickPlan::kTimingSamples));
    while (i_l > 0 && (plan->curve.Evaluate(static_cast<double>(i_l) / KickPlan::kTimingSamples).head<2>() - c).dot(plan->lift_dir) > 0.0) --i_l;
    plan->lift_parameter = static_cast<double>(i_l) / KickPlan::kTimingSamples;
    plan->lift_from_m = plan->curve.Evaluate(plan->lift_parameter).head<2>();
    // the rise up to the curve's end, else the highest of 3/4, 1/2, 1/4 of it that the leg
    // reaches (LegReaches: within 5 mm) at every raised sample, else none: the path stays level
    const double slope = config_.distance.LiftSlope(plan->choice.strong);
    const double full = slope *
                        std::max(0.0, (plan->curve.Evaluate(1.0).head<2>() - plan->lift_from_m).dot(plan->lift_dir));
    plan->lift_slope = 0.0;
    for (int share = 4; share >= 1 && plan->lift_slope == 0.0 && full > 0.0; --share) {
      plan->lift_slope = slope;
      plan->lift_max_m = full * share / 4.0;
      for (int i = i_l; i <= KickPlan::kTimingSamples && plan->lift_slope > 0.0; ++i) {
        const double t = static_cast<double>(i) / KickPlan::kTimingSamples;
        if (!body_.LegReaches(s, torso, SoleAtStrike(*plan, StrikePoint(*plan, t)))) plan->lift_slope = 0.0;
      }
    }
    if (plan->lift_slope == 0.0) plan->lift_max_m = 0.0;
  }
  plan->time_s[0] = 0.0;
  constexpr int kSamples = KickPlan::kTimingSamples;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = static_cast<double>(i) / kSamples;
    const Eigen::Isometry3d sole = body_.RelaxedKickSole(s, torso, SoleAtStrike(*plan, StrikePoint(*plan, t)));
    (void)ik.SolveLegWithHipYawPitch(s, torso, sole, hip_yaw_pitch_rad, &q);
    if (i > 0) {
      double dt = 0.0;
      for (int k = 0; k < 6; ++k) {
        const double v = limits_[static_cast<std::size_t>(LegJoint(s, k))].velocity_rad_s * config_.kick_speed_fraction;
        dt = std::max(dt, std::abs(q[static_cast<std::size_t>(k)] - previous[static_cast<std::size_t>(k)]) / v);
      }
      plan->time_s[static_cast<std::size_t>(i)] =
          plan->time_s[static_cast<std::size_t>(i - 1)] + (std::isfinite(dt) ? dt : 0.0);
    }
    previous = q;
  }
  if (v_c > 0.0) {
    // the speed profile along the arc length (see the header), never faster than the joints
    const BezierCurve& curve = plan->curve;
    const double length = curve.length_m();
    const double t_c = plan->contact_parameter;
    const double s_c = curve.ArcLengthAt(t_c);
    // v_c is the speed along the kick direction: along the path, v_c / cos(tangent, d)
    const Eigen::Vector2d d2 = plan->AimedOffset().normalized();
    const Eigen::Vector3d tangent = curve.Derivative(t_c).normalized();
    const double along = std::max(0.3, tangent.x() * d2.x() + tangent.y() * d2.y());
    const double v_path = v_c / (std::isfinite(along) ? along : 1.0);
    // (a raised path: before the rise, so the foot arrives there at speed)
    const double s_lift = plan->lift_slope > 0.0 ? std::min(s_c, curve.ArcLengthAt(plan->lift_parameter)) : s_c;
    const double s_a = std::max(0.005, s_lift - config_.distance.cruise_before_contact_m);
    const double s_d = std::min(length, s_c + v_path * config_.distance.foot_lag_s + 0.005);
    double s_prev = 0.0, joint_prev = 0.0;
    for (int i = 1; i <= kSamples; ++i) {
      const double s_i = curve.ArcLengthAt(static_cast<double>(i) / kSamples);
      const double mid = 0.5 * (s_i + s_prev);
      double v = v_path;
      if (mid < s_a) v = v_path * std::sqrt(std::max(mid, 1e-6) / s_a);
      if (mid > s_d && length > s_d) v = v_path * std::max(0.3, std::sqrt(std::max(0.0, length - mid) / (length - s_d)));
      const double joint_dt = plan->time_s[static_cast<std::size_t>(i)] - joint_prev;
      joint_prev = plan->time_s[static_cast<std::size_t>(i)];
      plan->time_s[static_cast<std::size_t>(i)] =
          plan->time_s[static_cast<std::size_t>(i - 1)] + std::max((s_i - s_prev) / v, joint_dt);
      s_prev = s_i;
    }
    // at most max_kick_ticks: a slower profile is compressed uniformly (the foot meets the
    // ball faster than asked: the shortest kick there is)
    const double cap = config_.max_kick_ticks * config_.dt_s;
    const bool compressed = plan->time_s[kSamples] > cap;
    if (compressed) {
      const double k = cap / plan->time_s[kSamples];
      for (double& x : plan->time_s) x *= k;
    }
    plan->time_scaled = true;
    plan->kick_time_s = plan->time_s[kSamples];
    plan->choice.num_points = TicksFor(plan->kick_time_s);
    SetContactSpeed(plan);
    const StrikeFace face = StrikeFaceFor(plan->face_normal_rad, plan->choice.kick_side == Side::kLeft);
    const double bearing = Bearing(*plan);
    if (distance_ != nullptr && distance_->has(plan->choice.strong, face, bearing)) {
      // the table's foot speed is the time law's command v_c (the joints cap it sample by sample,
      // and the calibration measured the launch over the command)
      plan->expected_distance_m = distance_->Distance(v_c, plan->choice.strong, face, bearing, plan->ball_along_kick_m);
      if (plan->distance_limit == DistanceLimit::kNone && compressed) plan->distance_limit = DistanceLimit::kShortest;
    }
    return;
  }
  const double total = plan->time_s[kSamples];
  const int needed = static_cast<int>(std::ceil(total / config_.dt_s - 1e-9));
  // only a strong kick is re-timed. A precise one keeps its points and the uniform t = k /
  // points, which aims better in kick_sim: time-scaled, the 150° side-back kick erred 49°
  // instead of 22°, and with its phase merely stretched the cross kick 15.8° instead of 8.4°.
  if (!plan->choice.strong) {
    plan->time_scaled = false;
    plan->kick_time_s = config_.phases.durations.kick_precise_s;
    plan->choice.num_points = TicksFor(plan->kick_time_s);
    SetContactSpeed(plan);
    return;
  }
  const int points = static_cast<int>(std::max(1L, std::lround(config_.phases.durations.kick_strong_s / config_.dt_s)));
  plan->time_scaled = needed > points;
  plan->choice.num_points = std::min(std::max(points, needed), config_.max_kick_ticks);
  plan->kick_time_s = plan->choice.num_points * config_.dt_s;
  SetContactSpeed(plan);
}

Eigen::Vector3d KickPlanner::StrikePoint(const KickPlan& plan, double t) noexcept {
  Eigen::Vector3d p = plan.curve.Evaluate(t);
  if (plan.lift_slope > 0.0) {
    p.z() += std::min(plan.lift_max_m, plan.lift_slope * std::max(0.0, (p.head<2>() - plan.lift_from_m).dot(plan.lift_dir)));
  }
  return p;
}

void KickPlanner::TimeMove(Side kick_side, const Eigen::Vector2d& com_target, const JointArray& q, bool catch_up,
                           double nominal_s, FootMove* move) const noexcept {
  constexpr int kSamples = FootMove::kSamples;
  WholeBodyIK probe = body_;
  JointArray now = q, before = q;
  // need[i]: [s] the joints' way over sample interval i at f v_j; with catch_up the first
  // interval's way also takes each joint from its command q_j to the start
  std::array<double, kSamples + 1> need{};
  for (int i = 0; i <= kSamples; ++i) {
    (void)probe.Solve(com_target, kick_side, true, move->At(static_cast<double>(i) / kSamples), &now);
    if (i > 0) {
      for (Side leg : {Side::kLeft, Side::kRight}) {
        for (int k = 0; k < kNumLegJoints; ++k) {
          const std::size_t j = static_cast<std::size_t>(LegJoint(leg, k));
          const double way = std::abs(now[j] - before[j]) + (i == 1 && catch_up ? std::abs(before[j] - q[j]) : 0.0);
          const double t = way / (limits_[j].velocity_rad_s * config_.kick_speed_fraction);
          if (std::isfinite(t)) need[static_cast<std::size_t>(i)] = std::max(need[static_cast<std::size_t>(i)], t);
        }
      }
    }
    before = now;
  }
  // an interval lasts what its joints need, or its neighbours' rate (the rate may peak between
  // two samples, at a kink of q(s), e.g. where the torso yaw reaches its bound; the first
  // interval's catch-up is its own), at least the nominal share
  move->time_s[0] = 0.0;
  for (int i = 1; i <= kSamples; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    double interval = std::max(nominal_s / kSamples, need[u]);
    if (i > 2) interval = std::max(interval, need[u - 1]);
    if (i > 1 && i < kSamples) interval = std::max(interval, need[u + 1]);
    move->time_s[u] = move->time_s[u - 1] + interval;
  }
  if (move->duration_s() > kMaxMoveS) {
    const double k = kMaxMoveS / move->duration_s();
    for (double& t : move->time_s) t *= k;
  }
}

int KickPlanner::TicksFor(double kick_time_s) const noexcept {
  const int n = static_cast<int>(std::ceil(kick_time_s / config_.dt_s - 1e-6));
  return std::clamp(n, 1, config_.max_kick_ticks);
}

double KickPlanner::PhaseFraction(const KickPlan& plan, double t) noexcept {
  constexpr int kSamples = KickPlan::kTimingSamples;
  const double total = plan.time_s[kSamples];
  const double u = std::clamp(t, 0.0, 1.0);
  if (!plan.time_scaled || !(total > 0.0)) return u;
  const double x = u * kSamples;
  const int i = std::min(kSamples - 1, static_cast<int>(x));
  const double a = plan.time_s[static_cast<std::size_t>(i)], b = plan.time_s[static_cast<std::size_t>(i + 1)];
  return (a + (x - i) * (b - a)) / total;
}

double KickPlanner::ContactParameter(const KickPlan& plan) const noexcept {
  const Eigen::Vector2d d2 = plan.AimedOffset();
  if (!(d2.norm() > 0.0) || plan.curve.num_control_points() < 2) return 1.0;
  const Eigen::Vector3d d(d2.x() / d2.norm(), d2.y() / d2.norm(), 0.0);
  const Eigen::Vector3d c(plan.planned_ball.x() - config_.bezier.ball_radius_m * d.x(),
                          plan.planned_ball.y() - config_.bezier.ball_radius_m * d.y(), 0.0);
  constexpr int kSteps = 200;
  double best_t = 1.0, best = -1e9;
  for (int i = 0; i <= kSteps; ++i) {
    const double t = static_cast<double>(i) / kSteps;
    const double along = (plan.curve.Evaluate(t) - c).dot(d);
    if (along >= 0.0) return t;
    if (along > best) {
      best = along;
      best_t = t;
    }
  }
  return best_t;
}

double KickPlanner::TargetContactSpeed(KickPlan* plan) const noexcept {
  plan->requested_distance_m = (plan->planned_target - plan->planned_ball).norm();
  plan->ball_along_kick_m = BallAlongKick(*plan);
  plan->distance_limit = DistanceLimit::kUncontrolled;
  if (config_.distance.foot_speed_mps > 0.0) return config_.distance.foot_speed_mps;
  const StrikeFace face = StrikeFaceFor(plan->face_normal_rad, plan->choice.kick_side == Side::kLeft);
  const double bearing = Bearing(*plan);
  if (distance_ == nullptr || !distance_->has(plan->choice.strong, face, bearing)) return 0.0;
  return distance_->FootSpeedFor(plan->requested_distance_m, plan->choice.strong, face, bearing, &plan->distance_limit,
                                plan->ball_along_kick_m);
}

Eigen::Vector2d KickPlanner::GeometricPlacement(Side side, double foot_yaw_rad, const Eigen::Vector2d& d) const noexcept {
  const Eigen::Matrix2d turn = Eigen::Rotation2Dd(foot_yaw_rad).toRotationMatrix();
  const Eigen::Vector3d offset = bezier_.StrikeOffset(side, turn.transpose() * d);
  const Eigen::Vector2d strike = stance_.LiftedNeutral(side).translation().head<2>() + turn * offset.head<2>();
  return strike + (kPlacementApproachM + config_.bezier.ball_radius_m) * d;
}

double KickPlanner::BallAlongKick(const KickPlan& plan) const noexcept {
  const Eigen::Vector2d offset = plan.AimedOffset();
  if (!(offset.norm() > 0.0) || !plan.planned_ball.allFinite()) return 0.0;
  const Eigen::Vector2d d = offset / offset.norm();
  return (plan.planned_ball - GeometricPlacement(plan.choice.kick_side, plan.foot_yaw_rad, d)).dot(d);
}

void KickPlanner::SetContactSpeed(KickPlan* plan) const noexcept {
  const Eigen::Vector2d d2 = plan->AimedOffset();
  if (!(d2.norm() > 0.0) || plan->curve.num_control_points() < 2) {
    plan->contact_speed_mps = 0.0;
    return;
  }
  const Eigen::Vector3d d(d2.x() / d2.norm(), d2.y() / d2.norm(), 0.0);
  constexpr double h = 0.02;
  // a raised path turns upward at its lift parameter (and the joints may slow it there): the
  // speed it arrives with
  // (its last timing step; the first one where the rise starts at the curve's start)
  const bool raised = plan->lift_slope > 0.0;
  constexpr double step = 1.0 / KickPlan::kTimingSamples;
  const double t1 = raised ? std::max(plan->lift_parameter, step) : std::min(1.0, plan->contact_parameter + h);
  const double t0 = raised ? t1 - step : std::max(0.0, plan->contact_parameter - h);
  const double dtime = plan->kick_time_s * (PhaseFraction(*plan, t1) - PhaseFraction(*plan, t0));
  plan->contact_speed_mps = dtime > 0.0 ? (plan->curve.Evaluate(t1) - plan->curve.Evaluate(t0)).dot(d) / dtime : 0.0;
}

double KickPlanner::CurveParameter(const KickPlan& plan, double f) noexcept {
  constexpr int kSamples = KickPlan::kTimingSamples;
  const double total = plan.time_s[kSamples];
  if (!plan.time_scaled || !(total > 0.0)) return std::clamp(f, 0.0, 1.0);
  const double tau = std::clamp(f, 0.0, 1.0) * total;
  int i = 0;
  while (i < kSamples - 1 && plan.time_s[static_cast<std::size_t>(i + 1)] < tau) ++i;
  const double a = plan.time_s[static_cast<std::size_t>(i)], b = plan.time_s[static_cast<std::size_t>(i + 1)];
  const double w = b > a ? (tau - a) / (b - a) : 1.0;
  return (static_cast<double>(i) + std::clamp(w, 0.0, 1.0)) / kSamples;
}

bool KickPlanner::SearchRings(const KickChoice& choice, KickRequest* request, KickPlan* plan) const noexcept {
  const Eigen::Vector2d center = request->ball_m, offset = request->target_m - request->ball_m;
  const int rings = static_cast<int>(std::lround(kPlacementSearchM / kPlacementStepM));
  for (int ring = 0; ring <= rings; ++ring) {
    const int around = ring == 0 ? 1 : 16 * ring;
    for (int k = 0; k < around; ++k) {
      const double a = 2.0 * M_PI * k / around;
      request->ball_m = center + ring * kPlacementStepM * Eigen::Vector2d(std::cos(a), std::sin(a));
      request->target_m = request->ball_m + offset;
      *plan = Plan(*request, choice);
      if (plan->accepted()) return true;
    }
  }
  request->ball_m = center;
  request->target_m = center + offset;
  return false;
}

bool KickPlanner::NearestAccepted(const KickRequest& request, const KickChoice& choice, Eigen::Vector2d* ball) const noexcept {
  if (!request.ball_m.allFinite() || !request.target_m.allFinite()) return false;
  KickRequest r = request;
  KickPlan plan;
  if (!SearchRings(choice, &r, &plan)) return false;
  if (ball != nullptr) *ball = r.ball_m;
  return true;
}

KickPlacement KickPlanner::Placement(double bearing_rad, KickMode mode, KickLeg leg,
                                     const KickRegionTable& table) const noexcept {
  KickPlacement out;
  if (!std::isfinite(bearing_rad)) {
    out.status = PlacementStatus::kInvalidBearing;
    return out;
  }
  const double b = std::remainder(bearing_rad, 2.0 * M_PI);
  out.bearing_rad = b;
  out.strong = mode == KickMode::kStrong;
  const Side rule = DefaultLeg(b);
  // the table was measured for speed-controlled kicks (a distance model, or a fixed speed
  // command): a kick at full speed aims differently there, so it gets the geometric placement
  const bool controlled = SpeedControlled();
  KickRegionEntry size;
  bool calibrated =
      controlled && (out.strong ? RegionFor(table.strong, table.strong_count, b, kRegionGapRad, &size)
                                : RegionFor(table.precise, table.precise_count, b, kRegionGapRad, &size));
  // the table was measured with the default leg: another leg's kick is not calibrated (its faces,
  // strike points and reach differ; the shift and region would be another leg's)
  const Side side = leg == KickLeg::kLeft ? Side::kLeft : leg == KickLeg::kRight ? Side::kRight : rule;
  calibrated = calibrated && side == rule;
  // between two calibrated bearings measured with different legs (around 0° and 180°, where the
  // default leg changes): the shift of the neighbour measured with this leg, no region
  const auto& entries = out.strong ? table.strong : table.precise;
  const int count = out.strong ? table.strong_count : table.precise_count;
  int lo = 0, hi = 0;
  if (calibrated && RegionNeighbours(entries, count, b, &lo, &hi)) {
    const KickRegionEntry& e_lo = entries[static_cast<std::size_t>(lo)];
    const KickRegionEntry& e_hi = entries[static_cast<std::size_t>(hi)];
    // (at a calibrated bearing, −180° being 180°, RegionFor gave that entry's own)
    const auto at = [b](const KickRegionEntry& e) { return std::abs(std::remainder(e.bearing_rad - b, 2.0 * M_PI)) < 1e-9; };
    if (!at(e_lo) && !at(e_hi) && DefaultLeg(e_lo.bearing_rad) != DefaultLeg(e_hi.bearing_rad)) {
      size = DefaultLeg(e_lo.bearing_rad) == side ? e_lo : e_hi;
      size.bearing_rad = b;
      size.region_size = 0;
    }
  }
  out.leg = side;
  KickChoice choice;
  choice.kick_side = side;
  choice.strong = out.strong;
  choice.num_points = static_cast<int>(std::lround(
      (out.strong ? config_.phases.durations.kick_strong_s : config_.phases.durations.kick_precise_s) / config_.dt_s));
  choice.num_control_points = out.strong ? config_.phases.strong_control_points : config_.phases.precise_control_points;
  const Eigen::Vector2d d(std::cos(b), std::sin(b));
  // the geometric placement for the best face
  std::array<double, 4> faces{};
  RankFaces(side, d, &faces);
  const Eigen::Vector2d ideal = GeometricPlacement(side, FootYawFor(faces[0], d), d);
  out.geometric = ideal;
  // the calibrated placement: shifted from the geometric one to the middle of the measured region
  const Eigen::Vector2d n(-d.y(), d.x());
  const Eigen::Vector2d start = calibrated ? Eigen::Vector2d(ideal + size.shift_u_m * d + size.shift_v_m * n) : ideal;
  // the nearest position from which the planner accepts the kick
  KickRequest request;
  request.action = KickAction::kKick;
  request.mode = out.strong ? KickMode::kStrong : KickMode::kPrecise;
  KickPlan plan;
  request.ball_m = start;
  request.target_m = start + 2.0 * d;
  const bool found = SearchRings(choice, &request, &plan);
  if (!found) {
    out.status = PlacementStatus::kNoKick;
    out.placement = start;
    return out;
  }
  out.placement = request.ball_m;
  out.face_normal_rad = plan.face_normal_rad;
  out.foot_yaw_rad = plan.foot_yaw_rad;
  // the kick's expectations (for the 2 m kick planned here): the kick phase timed from the support
  // foot (the whole kick's duration: KickEngine::Placement, from the phase records)
  Time(TorsoOverSupport(Other(side), plan.foot_yaw_rad), stance_.pose()[static_cast<std::size_t>(Index(JointId::kLHipYawPitch))],
       &plan);
  out.kick_ticks = plan.choice.num_points;
  const StrikeFace face = StrikeFaceFor(plan.face_normal_rad, side == Side::kLeft);
  if (distance_ != nullptr && distance_->has(out.strong, face, b)) {
    out.min_distance_m = distance_->MinDistance(out.strong, face, b, plan.ball_along_kick_m);  // (Time() set it)
    out.max_distance_m = distance_->MaxDistance(out.strong, face, b, plan.ball_along_kick_m);
    out.direction_spread_deg = distance_->DirectionSpread(out.strong, face, b);
    out.distance_spread = distance_->DistanceSpread(out.strong, face, b);
  }
  // an entry without vertices records a bearing measured to have no region (so does a bearing
  // between it and a neighbour without one); a placement the ring search moved off the calibrated
  // one claims none either (the region was measured around the calibrated one)
  // one too small for a ball placed within 2 cm (the 2 cm disk, 16 cm^2: ClaimsRegion) claims none either
  const bool moved = (request.ball_m - start).norm() > 1e-9;
  if (calibrated && !moved && ClaimsRegion(size)) {
    for (int i = 0; i < size.region_size; ++i) {
      const Eigen::Vector2d& uv = size.region[static_cast<std::size_t>(i)];
      out.region[static_cast<std::size_t>(i)] = ideal + uv.x() * d + uv.y() * n;
    }
    out.region_size = size.region_size;
    out.region_min_foot_speed_mps = size.min_foot_speed_mps;
    out.region_max_foot_speed_mps = size.max_foot_speed_mps;
  }
  return out;
}

}  // namespace naokick

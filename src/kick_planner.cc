#include "naokick/kick_planner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "kick_planner_internal.h"
#include "naokick/convex_polygon.h"
#include "naokick/foot_prediction.h"
#include "naokick/kick_engine_config.h"

namespace naokick {
using planner_internal::Bearing;
using planner_internal::DefaultLeg;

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

KickRefusal KickPlanner::TryFace(const KickRequest& request, double face, bool swing_back_ball, KickPlan* plan,
                                 bool predict) const noexcept {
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
  if (trim != 0.0) {
    const KickPlan untrimmed = *plan;
    plan->aim_offset_rad = aim + trim;
    if (CheckFace(request, face, swing_back_ball, plan) != KickRefusal::kNone) *plan = untrimmed;
  }
  // a new plan: the real foot, lagging and overshooting its command, keeps clear of the support
  // foot too. Not for a kick under way (Recheck), which keeps the prediction of its plan: its
  // re-planned swing backs follow a ball that moved a few mm, and a prediction costs several
  // times the rest of a plan (once, for the face as it will fly).
  // Without `predict` the caller predicts the face it takes (StartPrediction).
  return predict && swing_back_ball && !PredictionKeepsGap(plan) ? KickRefusal::kFeetTooClose : KickRefusal::kNone;
}

bool KickPlanner::PredictionKeepsGap(KickPlan* plan) const noexcept {
  FootPrediction prediction(*this);
  StartPrediction(plan, &prediction);
  if (!config_.tracking.check) return true;
  while (!prediction.Advance(std::numeric_limits<int>::max())) {
  }
  return FinishPrediction(prediction, plan);
}

void KickPlanner::StartPrediction(KickPlan* plan, FootPrediction* prediction) const noexcept {
  plan->predicted_gap_m = plan->commanded_gap_m = std::numeric_limits<double>::infinity();
  plan->predicted_return_ticks = plan->predicted_raised_return_ticks = 0;
  if (!config_.tracking.check) return;
  // timed as the engine will time it from the stand pose
  const Side support = Other(plan->choice.kick_side);
  Time(TorsoOverSupport(support, plan->foot_yaw_rad), stance_.pose()[static_cast<std::size_t>(Index(JointId::kLHipYawPitch))],
       plan);
  prediction->Start(*plan, stance_.SoleCenter(support), stance_.pose());
}

bool KickPlanner::FinishPrediction(const FootPrediction& prediction, KickPlan* plan) const noexcept {
  const FootGaps& gaps = prediction.gaps();
  plan->predicted_gap_m = gaps.predicted_m;
  plan->commanded_gap_m = gaps.commanded_m;
  plan->predicted_return_ticks = gaps.return_ticks;
  plan->predicted_raised_return_ticks = gaps.raised_return_ticks;
  return plan->predicted_gap_m >= config_.tracking.min_gap_m;  // false for NaN too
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
  KickRefusal first_reason = KickRefusal::kNone;
  return PlanFaces(request, choice, 0, true, &first_reason);
}

KickPlan KickPlanner::PlanFaces(const KickRequest& request, const KickChoice& choice, int first_face, bool predict,
                                KickRefusal* first_reason) const noexcept {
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
  for (int rank = std::max(0, first_face); rank < static_cast<int>(faces.size()); ++rank) {
    const double face = faces[static_cast<std::size_t>(rank)];
    if (!FaceTurnsAlong(face, bearing)) continue;
    const KickRefusal why = TryFace(request, face, true, &plan, predict);
    if (why == KickRefusal::kNone) {
      plan.face_rank = rank;
      return plan;
    }
    if (*first_reason == KickRefusal::kNone) *first_reason = why;
  }
  plan.refusal = *first_reason == KickRefusal::kNone ? KickRefusal::kOutOfReach : *first_reason;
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

}  // namespace naokick

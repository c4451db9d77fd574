// KickPlanner's timing: the kick curve's time law for the joints' velocity limits and the asked
// contact speed (Time, SetContactSpeed, CurveParameter), the point-to-point foot moves' (TimeMove),
// and the kick phase's ticks.
#include <algorithm>
#include <array>
#include <cmath>

#include "kick_planner_internal.h"
#include "naokick/kick_engine_config.h"
#include "naokick/kick_planner.h"

namespace naokick {
using planner_internal::Bearing;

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
                           double nominal_s, FootMove* move, const WholeBodyIK* from_body) const noexcept {
  constexpr int kSamples = FootMove::kSamples;
  WholeBodyIK probe = from_body != nullptr ? *from_body : body_;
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

int KickPlanner::FitToTicks(int nominal_ticks, FootMove* move) const noexcept {
  const int ticks = std::max(nominal_ticks, static_cast<int>(std::ceil(move->duration_s() / config_.dt_s - 0.5)));
  const double scale = move->duration_s() > 0.0 ? ticks * config_.dt_s / move->duration_s() : 1.0;
  for (double& t : move->time_s) t *= scale;
  return ticks;
}

int KickPlanner::FootLagTicks() const noexcept {
  return std::max(0, static_cast<int>(std::ceil(config_.distance.foot_lag_s / config_.dt_s - 1e-6)));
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

}  // namespace naokick

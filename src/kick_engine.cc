#include "naokick/kick_engine.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "naokick/arm_p_controller.h"
#include "naokick/bezier_curve.h"
#include "naokick/bezier_planner.h"
#include "naokick/joint_follow_monitor.h"
#include "naokick/kick_state_machine.h"
#include "naokick/nao_leg_ik.h"
#include "naokick/preview_controller.h"
#include "naokick/robot_model.h"
#include "naokick/support_polygon.h"

namespace naokick {
namespace {

// FSR positions in the ankle frame [m] (nao_params.yaml foot.fsr_positions_ankle_frame), in the
// RobotState order FL, FR, RL, RR for the left and then the right foot.
constexpr double kFsrXy[kNumFsr][2] = {
    {0.07025, 0.0299},  {0.07025, -0.0231}, {-0.03025, 0.0299},  {-0.02965, -0.0191},
    {0.07025, 0.0231},  {0.07025, -0.0299}, {-0.03025, 0.0191},  {-0.02965, -0.0299}};

// total FSR force below which a foot is not considered loaded [N].
constexpr double kMinFootLoadN = 2.0;
// Swing-back re-planning (issue 4): a planned swing back whose foot passes within kBallTouchM
// of the ball [m] is replaced by the point of a disk of radius ≤ 2·swing_back_radius_m (in
// kSwingBackRadii × kSwingBackAngles candidates, at most kSwingBackMaxTurnRad off the ideal
// direction) whose path, checked at kSwingBackSamples poses, keeps kBallClearanceM [m].
constexpr double kBallTouchM = 0.002;
constexpr double kBallClearanceM = 0.005;
constexpr int kSwingBackRadii = 7;
constexpr int kSwingBackAngles = 36;
constexpr int kSwingBackSamples = 8;
constexpr double kSwingBackMaxTurnRad = 0.5 * M_PI;

double SmoothStep(double s) noexcept {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

Eigen::Isometry3d Lerp(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) noexcept {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = a.translation() + s * (b.translation() - a.translation());
  out.linear() = Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return out;
}

template <std::size_t N>
bool Finite(const std::array<double, N>& a) noexcept {
  for (double x : a) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

// ZMP reference as a function of the tick: up to three linear ramps (smoothstep) with holds
// between them; before the first ramp the start value, after the last the final value.
struct ZmpSchedule {
  struct Ramp {
    std::int64_t start = 0;
    std::int64_t end = 0;
    Eigen::Vector2d from = Eigen::Vector2d::Zero();
    Eigen::Vector2d to = Eigen::Vector2d::Zero();
  };
  std::array<Ramp, 3> ramps;
  int count = 0;
  Eigen::Vector2d initial = Eigen::Vector2d::Zero();

  void Constant(const Eigen::Vector2d& p) noexcept {
    count = 0;
    initial = p;
  }
  void Add(std::int64_t start, std::int64_t end, const Eigen::Vector2d& from,
           const Eigen::Vector2d& to) noexcept {
    if (count < 3) ramps[static_cast<std::size_t>(count++)] = {start, std::max(end, start + 1), from, to};
  }
  Eigen::Vector2d At(std::int64_t k) const noexcept {
    Eigen::Vector2d p = initial;
    for (int i = 0; i < count; ++i) {
      const Ramp& r = ramps[static_cast<std::size_t>(i)];
      if (k < r.start) break;
      const double s = SmoothStep(static_cast<double>(k - r.start) / static_cast<double>(r.end - r.start));
      p = r.from + s * (r.to - r.from);
    }
    return p;
  }
};

}  // namespace

struct KickEngine::Impl {
  KickEngineConfig config;
  RobotModel model;
  NaoLegIK ik;
  PreviewController preview;
  ArmPController arms;
  BezierPlanner planner;
  BezierPlanner strong_toe_planner;  // the same with strong_toe_follow_through_m
  KickStateMachine machine;
  JointFollowMonitor follow;
  std::array<JointLimits, kNumJoints> limits{};

  // stance, fixed at construction
  JointArray stand_pose{};
  Eigen::Isometry3d stand_torso = Eigen::Isometry3d::Identity();
  std::array<Eigen::Isometry3d, 2> ground_sole{};   // sole poses on the ground (stand)
  double com_height = 0.26;
  // support polygons of the stance: both feet, left only, right only
  std::array<SupportPolygon, 3> stance_polygon{};
  double com_shift_gain = 1.0;  // torso shift per unit CoM error (1 / ∂c/∂torso)

  // per-kick plan
  Side kick_side = Side::kRight;
  std::int64_t tick = 0;        // engine tick counter
  ZmpSchedule zmp;
  Eigen::Isometry3d foot_from = Eigen::Isometry3d::Identity();  // kicking sole at phase entry
  Eigen::Isometry3d foot_target = Eigen::Isometry3d::Identity();
  Eigen::Vector3d strike_offset = Eigen::Vector3d::Zero();       // sole frame
  double foot_yaw = 0.0;          // yaw of the kicking foot during swing back and kick [rad]
  double strike_face_normal = 0.0;  // normal of the striking face in the sole frame [rad]
  double torso_yaw = 0.0;         // planned torso yaw (the coupled hip yaw-pitch) [rad]
  Eigen::Vector3d swing_back = Eigen::Vector3d::Zero();          // strike point P0
  // the last swing-back re-planning (PlanKick), reused while ball, direction and face stay
  bool swing_back_cache_valid = false;
  Side swing_back_cache_side = Side::kLeft;
  double swing_back_cache_face = 0.0;
  Eigen::Vector2d swing_back_cache_ball = Eigen::Vector2d::Zero();
  Eigen::Vector2d swing_back_cache_dir = Eigen::Vector2d::Zero();
  Eigen::Vector3d swing_back_cache_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d swing_back_cache_p0_f = Eigen::Vector3d::Zero();  // the same in the frame F
  BezierCurve curve;
  // time scaling of the kick curve: kick_time[i] is the time [s] the kicking leg needs, at
  // kick_speed_fraction of its joints' velocity limits, to go from C(0) to C(i / kTimingSamples).
  static constexpr int kTimingSamples = 40;
  std::array<double, kTimingSamples + 1> kick_time{};
  bool kick_time_scaled = false;  // the kick follows kick_time (else t = k / ticks)
  int replans = 0;
  std::uint32_t last_request_id = 0;
  bool request_done = false;    // the action of last_request_id has run
  KickStatus final_status = KickStatus::kIdle;

  // tick-to-tick state
  Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
  JointArray last_command{};
  bool have_last = false;
  Eigen::Vector3d com_measured = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_measured_prev = Eigen::Vector3d::Zero();
  bool have_com_prev = false;
  bool falling = false;
  int capture_lost_ticks = 0;   // consecutive ticks with the capture point outside (CapturePointLost)
  double capture_omega = 6.0;   // √(g / z_c) [1/s], set at construction
  AbortReason abort_reason = AbortReason::kNone;  // of the current/last kick
  KickDiagnostics diag;

  Impl(const KickEngineConfig& c, const std::string& urdf)
      : config(Prepared(c)),
        model(urdf),
        ik(model),
        preview(PreviewConfig(config, model)),
        arms(config.arms, Limits(model)),
        planner(config.bezier),
        strong_toe_planner(StrongToeBezier(config)),
        machine(config.phases),
        follow(config.joint_follow) {
    limits = Limits(model);
    BuildStance();
    ResetState();
  }

  static BezierPlannerConfig StrongToeBezier(const KickEngineConfig& c) {
    BezierPlannerConfig b = c.bezier;
    b.follow_through_m = c.strong_toe_follow_through_m;
    return b;
  }

  static KickEngineConfig Prepared(KickEngineConfig c) {
    c.preview.dt_s = c.dt_s;
    c.phases.dt_s = c.dt_s;
    c.joint_follow.dt_s = c.dt_s;
    c.Validate();
    return c;
  }

  static std::array<JointLimits, kNumJoints> Limits(const RobotModel& m) {
    std::array<JointLimits, kNumJoints> l{};
    for (int j = 0; j < kNumJoints; ++j) l[static_cast<std::size_t>(j)] = m.limits(j);
    return l;
  }

  // the CoM height of the stand pose sets z_c (unless the config fixes it).
  static PreviewControllerConfig PreviewConfig(const KickEngineConfig& c, const RobotModel& m) {
    PreviewControllerConfig p = c.preview;
    if (c.balance.com_height_from_model) {
      JointArray q{};
      const NaoLegIK leg_ik(m);
      Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
      torso.translation() = Eigen::Vector3d(0.0, 0.0, c.stance.torso_height_m);
      torso.linear() = Eigen::AngleAxisd(c.stance.torso_pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
      Eigen::Isometry3d l = Eigen::Isometry3d::Identity(), r = Eigen::Isometry3d::Identity();
      l.translation() = Eigen::Vector3d(0.0, c.stance.foot_y_m, 0.0);
      r.translation() = Eigen::Vector3d(0.0, -c.stance.foot_y_m, 0.0);
      (void)leg_ik.SolveLegs(torso, l, r, Side::kLeft, &q);
      p.com_height_m = (torso * m.CenterOfMass(q)).z();
    }
    return p;
  }

  Eigen::Vector2d SoleCenter(Side s) const noexcept {
    const FootOutline& f = model.foot_outline(s);
    return (ground_sole[static_cast<std::size_t>(s)] *
            Eigen::Vector3d(f.center_m.x(), f.center_m.y(), 0.0)).head<2>();
  }
  Eigen::Vector2d StanceCenter() const noexcept {
    return 0.5 * (SoleCenter(Side::kLeft) + SoleCenter(Side::kRight));
  }

  void BuildStance() {
    for (Side s : {Side::kLeft, Side::kRight}) {
      Eigen::Isometry3d sole = Eigen::Isometry3d::Identity();
      sole.translation() = Eigen::Vector3d(0.0, SideSign(s) * config.stance.foot_y_m, 0.0);
      ground_sole[static_cast<std::size_t>(s)] = sole;
    }
    stand_torso.setIdentity();
    stand_torso.translation() = Eigen::Vector3d(0.0, 0.0, config.stance.torso_height_m);
    stand_torso.linear() =
        Eigen::AngleAxisd(config.stance.torso_pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
    stand_pose = JointArray{};
    arms.Neutral(&stand_pose);
    // place the torso so that the CoM is over the stance centre; measure ∂c/∂torso on the way.
    const Eigen::Vector2d target = StanceCenter();
    for (int i = 0; i < 20; ++i) {
      (void)ik.SolveLegs(stand_torso, ground_sole[0], ground_sole[1], Side::kLeft, &stand_pose);
      const Eigen::Vector2d c = (stand_torso * model.CenterOfMass(stand_pose)).head<2>();
      stand_torso.translation().head<2>() += target - c;
    }
    (void)ik.SolveLegs(stand_torso, ground_sole[0], ground_sole[1], Side::kLeft, &stand_pose);
    const double c0 = (stand_torso * model.CenterOfMass(stand_pose)).x();
    Eigen::Isometry3d shifted = stand_torso;
    shifted.translation().x() += 0.01;
    JointArray q = stand_pose;
    (void)ik.SolveLegs(shifted, ground_sole[0], ground_sole[1], Side::kLeft, &q);
    const double c1 = (shifted * model.CenterOfMass(q)).x();
    com_shift_gain = 0.01 / std::max(0.1 * 0.01, c1 - c0);
    com_height = preview.config().com_height_m;
    capture_omega = std::sqrt(preview.config().gravity_m_s2 / com_height);
    const FootOutline& l = model.foot_outline(Side::kLeft);
    const FootOutline& r = model.foot_outline(Side::kRight);
    stance_polygon[0] = SupportPolygon::FromFeet(l, ground_sole[0], true, r, ground_sole[1], true);
    stance_polygon[1] = SupportPolygon::FromFeet(l, ground_sole[0], true, r, ground_sole[1], false);
    stance_polygon[2] = SupportPolygon::FromFeet(l, ground_sole[0], false, r, ground_sole[1], true);
  }

  // `keep_last_command`: the next command stays within the rate limits of the last one sent (a
  // host that resets the engine mid-run, e.g. the LCM bridge after a timeout, must not see a
  // jump); otherwise, as at construction, from the stand pose.
  void ResetState(bool keep_last_command = false) noexcept {
    swing_back_cache_valid = false;
    tick = 0;
    torso = stand_torso;
    torso_yaw = 0.0;
    foot_yaw = 0.0;
    if (!keep_last_command || !have_last) {
      // commands start from the stand pose the host is asked to start the robot in (StandPose());
      // a host's holds before the first tick are that pose too, so the first tick is rate-limited
      // against it.
      last_command = stand_pose;
      have_last = true;
    }
    have_com_prev = false;
    falling = false;
    capture_lost_ticks = 0;
    abort_reason = AbortReason::kNone;
    follow.Reset();
    request_done = false;
    final_status = KickStatus::kIdle;
    replans = 0;
    machine.Start(KickAction::kStand, KickChoice{});
    zmp.Constant(StanceCenter());
    (void)preview.Reset(StanceCenter(), StanceCenter());
    foot_target = ground_sole[static_cast<std::size_t>(kick_side)];
    foot_from = foot_target;
    diag = KickDiagnostics{};
  }

  // --- measurement -------------------------------------------------------------------------
  // torso pose from the IMU's roll/pitch, placed so the loaded sole(s) sit where the plan has them.
  void Measure(const RobotState& state, bool double_support, Side support) noexcept {
    RobotModel::LinkPoses poses;
    model.ForwardKinematics(state.joint_angles_rad, &poses);
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = (Eigen::AngleAxisd(torso_yaw, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(state.imu_rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(state.imu_rpy_rad.x(), Eigen::Vector3d::UnitX())).toRotationMatrix();
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    int n = 0;
    for (Side s : {Side::kLeft, Side::kRight}) {
      if (!double_support && s != support) continue;
      const Eigen::Isometry3d& sole_t = poses[static_cast<std::size_t>(model.sole_link(s))];
      offset += ground_sole[static_cast<std::size_t>(s)].translation() - t.linear() * sole_t.translation();
      ++n;
    }
    t.translation() = offset / n;
    com_measured = t * model.CenterOfMass(poses);
    // ZMP from the FSRs (centre of pressure of both feet).
    double total = 0.0;
    Eigen::Vector2d cop = Eigen::Vector2d::Zero();
    for (int i = 0; i < kNumFsr; ++i) {
      const Side s = i < 4 ? Side::kLeft : Side::kRight;
      const double f = std::max(0.0, state.fsr_n[static_cast<std::size_t>(i)]);
      const Eigen::Isometry3d& sole_t = poses[static_cast<std::size_t>(model.sole_link(s))];
      const Eigen::Vector3d p = t * (sole_t * Eigen::Vector3d(kFsrXy[i][0], kFsrXy[i][1], 0.0));
      cop += f * p.head<2>();
      total += f;
    }
    diag.zmp_measured_m = total > kMinFootLoadN ? Eigen::Vector2d(cop / total) : com_measured.head<2>();
  }

  // --- kick planning ------------------------------------------------------------------------
  Eigen::Isometry3d LiftedNeutral() const noexcept {
    Eigen::Isometry3d p = ground_sole[static_cast<std::size_t>(kick_side)];
    p.translation().z() = config.stance.lift_height_m;
    return p;
  }

  // the kicking sole whose strike point is at `strike`, turned by the kick's foot yaw.
  Eigen::Isometry3d SoleAtStrike(const Eigen::Vector3d& strike) const noexcept {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear() = Eigen::AngleAxisd(foot_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    p.translation() = strike - p.linear() * strike_offset;
    return p;
  }

  // The faces of the foot that can hit the ball, as normals in the sole frame: toe (0), outer
  // side (±90°), inner side (∓90°: the cross kick) and heel (180°), ordered by how well they
  // suit the kick direction d: the foot yaw θ that points the normal along d (|θ| at most
  // max_foot_yaw_rad; the coupled hip yaw-pitch turns the torso by about θ/2), with a small
  // preference for the toe. Writes the normals, best first.
  void RankStrikeFaces(const Eigen::Vector2d& d, std::array<double, 4>* normals) const noexcept {
    const double bearing = std::atan2(d.y(), d.x());
    const double out = SideSign(kick_side) * 0.5 * M_PI;
    const std::array<double, 4> normal = {0.0, out, -out, M_PI};
    const std::array<double, 4> penalty = {0.0, 0.05, 0.1, 0.05};
    std::array<double, 4> cost{};
    for (std::size_t i = 0; i < 4; ++i) {
      const double yaw = std::remainder(bearing - normal[i], 2.0 * M_PI);
      cost[i] = std::abs(yaw) + penalty[i] + 10.0 * std::max(0.0, std::abs(yaw) - config.max_foot_yaw_rad);
    }
    std::array<std::size_t, 4> order = {0, 1, 2, 3};
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] < cost[b]; });
    for (std::size_t i = 0; i < 4; ++i) (*normals)[i] = normal[order[i]];
  }

  // Foot yaw that points the chosen face's normal along d, within max_foot_yaw_rad.
  double FootYawFor(const Eigen::Vector2d& d) const noexcept {
    const double yaw = std::remainder(std::atan2(d.y(), d.x()) - strike_face_normal, 2.0 * M_PI);
    return std::clamp(yaw, -config.max_foot_yaw_rad, config.max_foot_yaw_rad);
  }

  // The kick geometry for `request`: foot yaw, strike offset, swing-back point and (optionally)
  // the curve. The planner works in the frame F = the world turned by −θ about z, where the
  // kicking foot is not yawed, so its strike point, swing-back crop and support-foot clearance
  // apply unchanged; the results are turned back by +θ.
  bool PlanKick(const KickRequest& request, bool with_curve) noexcept {
    const Side support = Other(kick_side);
    const Eigen::Vector2d d = (request.target_m - request.ball_m).normalized();
    if (!d.allFinite() || !request.ball_m.allFinite()) return false;  // keep the last plan
    foot_yaw = FootYawFor(d);
    Eigen::Isometry3d to_f = Eigen::Isometry3d::Identity();
    to_f.linear() = Eigen::AngleAxisd(-foot_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix2d back = to_f.linear().topLeftCorner<2, 2>();
    const Eigen::Vector2d ball_f = back * request.ball_m, target_f = back * request.target_m;
    const Eigen::Isometry3d support_f = to_f * ground_sole[static_cast<std::size_t>(support)];
    strike_offset = planner.StrikeOffset(kick_side, back * d);
    const Eigen::Vector3d neutral_f = to_f * LiftedNeutral().translation() + strike_offset;
    // the swing-back point depends only on the ball, the kick direction, the face and the
    // side (the feet stand where the kick started): computed once, then reused every tick
    const bool cached = swing_back_cache_valid && swing_back_cache_side == kick_side &&
                        swing_back_cache_face == strike_face_normal &&
                        (swing_back_cache_ball - request.ball_m).norm() < 1e-4 &&
                        (swing_back_cache_dir - d).norm() < 1e-4;
    Eigen::Vector3d p0_f = swing_back_cache_p0_f;
    if (cached) {
      swing_back = swing_back_cache_point;
    } else {
      p0_f = planner.SwingBackPoint(kick_side, neutral_f, support_f, ball_f, target_f);
      swing_back = to_f.inverse() * p0_f;
      if (!SwingBackClearsBall(request.ball_m, swing_back, kBallTouchM)) {
        // The swing back would push the ball before the kick: the support-foot crop moves its
        // point sideways, towards the ball, and the yaw about the sole origin sweeps the toe
        // (yaw > 0) or heel (yaw < 0) outwards through it (kick_sim, side-back 120–150°: the ball
        // is hit during the swing back, at 7–19° of foot yaw, and leaves along that face's normal).
        // Instead: the candidate nearest (in angle, then radius) to the ideal swing back whose
        // whole path keeps the yawed foot off the ball and the support foot, and that the leg
        // reaches; none → the planned one.
        const Eigen::Vector3d neutral = to_f.inverse() * neutral_f;
        const double base = std::atan2(-d.y(), -d.x());
        const double nominal = config.bezier.swing_back_radius_m;
        const double need = config.bezier.support_margin_m + 0.001;
        Eigen::Isometry3d torso_guess = stand_torso;  // as in Reachable()
        torso_guess.translation().head<2>() += SoleCenter(support) - StanceCenter();
        torso_guess.linear() = Eigen::AngleAxisd(0.5 * foot_yaw, Eigen::Vector3d::UnitZ()) * stand_torso.linear();
        double best_cost = std::numeric_limits<double>::infinity();
        for (int i = kSwingBackRadii; i >= 1; --i) {
          const double radius = 2.0 * nominal * i / kSwingBackRadii;
          for (int j = 0; j < kSwingBackAngles; ++j) {
            const double delta = std::remainder(2.0 * M_PI * j / kSwingBackAngles, 2.0 * M_PI);
            const double cost = std::abs(delta) + 0.2 * std::abs(radius - nominal) / nominal;
            if (cost >= best_cost || std::abs(delta) > kSwingBackMaxTurnRad) continue;
            const Eigen::Vector3d p =
                neutral + radius * Eigen::Vector3d(std::cos(base + delta), std::sin(base + delta), 0.0);
            const Eigen::Vector3d p_f = to_f * p;
            if (planner.FootGap(kick_side, p_f, back * d, support_f) < need) continue;
            if (!SwingBackClearsBall(request.ball_m, p, kBallClearanceM)) continue;
            if (!KickLegReaches(torso_guess, SoleAtStrike(p))) continue;
            best_cost = cost;
            swing_back = p;
            p0_f = p_f;
          }
        }
      }
      swing_back_cache_valid = true;
      swing_back_cache_side = kick_side;
      swing_back_cache_face = strike_face_normal;
      swing_back_cache_ball = request.ball_m;
      swing_back_cache_dir = d;
      swing_back_cache_point = swing_back;
      swing_back_cache_p0_f = p0_f;
    }
    if (!with_curve) return true;
    BezierCurve curve_f;
    // a strong, straight kick with the toe drives further through the ball (the foot lags its
    // command); with the foot yawed 30° it aimed 10° off (kick_sim), so only up to ~9°.
    const BezierPlanner& curve_planner =
        machine.choice().strong && strike_face_normal == 0.0 && std::abs(foot_yaw) <= 0.15 ? strong_toe_planner : planner;
    bool ok = curve_planner.BuildKickCurve(kick_side, p0_f, ball_f, target_f,
                                           machine.choice().num_control_points, support_f, &curve_f);
    if (!ok) {
      // the swing back is blocked (side kicks: the support foot is where the run-up would be):
      // kick from the lifted neutral position instead.
      ok = curve_planner.BuildKickCurve(kick_side, neutral_f, ball_f, target_f,
                                        machine.choice().num_control_points, support_f, &curve_f);
      if (ok) swing_back = to_f.inverse() * neutral_f;
    }
    BezierCurve::ControlPoints points = curve_f.control_points();
    for (int i = 0; i < curve_f.num_control_points(); ++i) {
      points[static_cast<std::size_t>(i)] = to_f.inverse() * points[static_cast<std::size_t>(i)];
    }
    return curve.Set(points, curve_f.num_control_points()) && ok;
  }

  // the kicking foot (its outline, foot_size_m around foot_center_m) keeps `clearance_m` [m]
  // from the ball (a circle of ball_radius_m) at kSwingBackSamples poses of the swing back,
  // Lerp(lifted neutral, SoleAtStrike(strike), SmoothStep(s)) as UpdateFootTarget moves it.
  bool SwingBackClearsBall(const Eigen::Vector2d& ball, const Eigen::Vector3d& strike,
                           double clearance_m) const noexcept {
    const Eigen::Isometry3d from = LiftedNeutral();
    const Eigen::Isometry3d to = SoleAtStrike(strike);
    const Eigen::Vector2d half = 0.5 * config.bezier.foot_size_m;
    const Eigen::Vector2d center(config.bezier.foot_center_m.x(),
                                 SideSign(kick_side) * config.bezier.foot_center_m.y());
    const double clear = config.bezier.ball_radius_m + clearance_m;
    for (int k = 1; k <= kSwingBackSamples; ++k) {
      const Eigen::Isometry3d sole = Lerp(from, to, SmoothStep(static_cast<double>(k) / kSwingBackSamples));
      const Eigen::Vector2d local =
          (sole.linear().transpose() * (Eigen::Vector3d(ball.x(), ball.y(), sole.translation().z()) -
                                        sole.translation())).head<2>() - center;
      const Eigen::Vector2d outside = (local.cwiseAbs() - half).cwiseMax(0.0);
      if (outside.norm() < clear) return false;
    }
    return true;
  }

  // the kicking foot in the air may roll with the leg: its target is tilted about x so that the
  // ankle roll the analytic IK needs (atan2(r_y, r_z), DESIGN §1) stays inside the joint range.
  Eigen::Isometry3d RelaxedKickSole(const Eigen::Isometry3d& torso_pose,
                                    const Eigen::Isometry3d& sole) const noexcept {
    const LegDimensions& d = ik.dimensions();
    const Eigen::Vector3d hip =
        torso_pose * Eigen::Vector3d(0.0, SideSign(kick_side) * d.hip_offset_y_m, -d.hip_offset_z_m);
    const Eigen::Vector3d ankle = sole * Eigen::Vector3d(0.0, 0.0, d.foot_height_m);
    const Eigen::Vector3d r = sole.linear().transpose() * (hip - ankle);
    const double roll = std::atan2(r.y(), r.z());
    const JointLimits& lim = ik.leg_limits(kick_side, 5);
    constexpr double kMarginRad = 0.05;
    const double allowed = std::clamp(roll, lim.lower_rad + kMarginRad, lim.upper_rad - kMarginRad);
    Eigen::Isometry3d out = sole;
    out.linear() = sole.linear() * Eigen::AngleAxisd(allowed - roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
    return out;
  }

  // the kicking leg reaches `sole` from `torso_pose` within 5 mm.
  bool KickLegReaches(const Eigen::Isometry3d& torso_pose, const Eigen::Isometry3d& sole) const noexcept {
    const Eigen::Isometry3d relaxed = RelaxedKickSole(torso_pose, sole);
    std::array<double, 6> q{};
    if (ik.SolveLeg(kick_side, torso_pose, relaxed, &q) == IkStatus::kInvalid) return false;
    const Eigen::Vector3d reached = torso_pose * ik.ForwardLeg(kick_side, q).translation();
    return (reached - relaxed.translation()).norm() < 0.005;
  }

  // the torso over the support foot (turned by half the foot yaw, as the coupled hip yaw-pitch
  // will turn it), for the reachability check of a new kick.
  // Tries the strike faces best first and keeps the first whose kick is collision-free and
  // reachable.
  bool Reachable(const KickRequest& request) noexcept {
    swing_back_cache_valid = false;  // a new kick: the feet may stand elsewhere
    const Side support = Other(kick_side);
    // a ball touching a standing foot cannot be kicked (and is not where a ball can lie).
    for (Side s : {Side::kLeft, Side::kRight}) {
      const bool left = s == Side::kLeft;
      const SupportPolygon foot = SupportPolygon::FromFeet(
          model.foot_outline(Side::kLeft), ground_sole[0], left, model.foot_outline(Side::kRight),
          ground_sole[1], !left);
      if (foot.SignedDistance(request.ball_m) > -config.bezier.ball_radius_m) return false;
    }
    std::array<double, 4> faces{};
    RankStrikeFaces((request.target_m - request.ball_m).normalized(), &faces);
    for (const double face : faces) {
      strike_face_normal = face;
      if (!PlanKick(request, true)) {
        continue;
      }
      Eigen::Isometry3d t = stand_torso;
      t.translation().head<2>() += SoleCenter(support) - StanceCenter();
      t.linear() = Eigen::AngleAxisd(0.5 * foot_yaw, Eigen::Vector3d::UnitZ()) * stand_torso.linear();
      bool reaches = true;
      for (const Eigen::Vector3d& strike : {swing_back, curve.Evaluate(1.0), curve.Evaluate(0.5)}) {
        if (!KickLegReaches(t, SoleAtStrike(strike))) {
          reaches = false;
          break;
        }
      }
      if (reaches) return true;
    }
    return false;
  }

  void StartAction(const KickRequest& request) noexcept {
    KickChoice choice = machine.Choose(request);
    if (request.action != KickAction::kKick) {
      // balance scenarios: the support foot is given, the other one is the "kicking" leg.
      choice.kick_side = request.support_left ? Side::kRight : Side::kLeft;
    }
    kick_side = choice.kick_side;
    machine.Start(request.action, choice);
    replans = 0;
    abort_reason = AbortReason::kNone;
    // the kick phase's length from the curve planned by Reachable() (re-timed when it starts)
    if (request.action == KickAction::kKick) TimeKickCurve();
    const Side support = Other(kick_side);
    const std::int64_t lean_end = tick + machine.PhaseTicks(Phase::kLean);
    zmp.Constant(StanceCenter());
    zmp.Add(tick, lean_end, StanceCenter(), SoleCenter(support));
    if (request.action == KickAction::kKick) {
      AddCenterRamp(lean_end + machine.PhaseTicks(Phase::kLift) + machine.PhaseTicks(Phase::kSwingBack));
    }
    RefillPreview();
    foot_from = ground_sole[static_cast<std::size_t>(kick_side)];
    foot_target = foot_from;
  }

  // after an abort: the ZMP goes back to `goal` (the middle) from where it is now.
  void PlanReturnToCenter() noexcept { PlanReturnTo(StanceCenter()); }
  void PlanReturnTo(const Eigen::Vector2d& goal) noexcept {
    const Eigen::Vector2d now = zmp.At(tick);
    std::int64_t start = tick;
    if (machine.phase() == Phase::kPutDown) start += machine.PhaseTicks(Phase::kPutDown);
    zmp.Constant(now);
    zmp.Add(start, start + machine.PhaseTicks(Phase::kCenter), now, goal);
    RefillPreview();
  }

  void RefillPreview() noexcept {
    // the window holds p_ref(k..k+N).
    for (int i = 0; i <= preview.preview_steps(); ++i) (void)preview.PushReference(zmp.At(tick + i));
  }

  void OnPhaseEntry(const KickRequest& request) noexcept {
    foot_from = foot_target;
    if (machine.phase() == Phase::kKick) {
      // build the curve from the latest ball position (the ball may have moved), starting where
      // the foot is.
      (void)PlanKick(request, true);
      const Eigen::Vector3d start = foot_target * strike_offset;
      BezierCurve::ControlPoints points = curve.control_points();
      points[0] = start;
      (void)curve.Set(points, curve.num_control_points());
      swing_back = start;
      ++replans;
      const int planned = machine.PhaseTicks(Phase::kKick);
      TimeKickCurve();
      if (machine.PhaseTicks(Phase::kKick) != planned) RescheduleCenter();
    }
  }

  // The kick curve's timing. Each joint of the kicking leg moves at most v_j·Δt per tick
  // (Finalize), so a curve followed faster than its joints allow is distorted joint by joint
  // (the knee arrives, the hip lags: the foot rises instead of going forward, and misses the
  // ball). Sampling the curve at t_i = i/K through the leg IK gives the least time per
  // segment, Δτ_i = max_j |q_j(t_{i+1}) − q_j(t_i)| / (η v_j) with η = kick_speed_fraction;
  // when a strong kick's configured points are fewer than ⌈Στ/Δt⌉, its kick phase lasts
  // ⌈Στ/Δt⌉ ticks and follows t(τ) from these samples, so the foot keeps its path and moves as
  // fast as the joints allow.
  void TimeKickCurve() noexcept {
    const Side s = kick_side;
    const double hip_yaw_pitch = last_command[Index(JointId::kLHipYawPitch)];
    std::array<double, 6> previous{}, q{};
    kick_time[0] = 0.0;
    for (int i = 0; i <= kTimingSamples; ++i) {
      const double t = static_cast<double>(i) / kTimingSamples;
      const Eigen::Isometry3d sole = RelaxedKickSole(torso, SoleAtStrike(curve.Evaluate(t)));
      (void)ik.SolveLegWithHipYawPitch(s, torso, sole, hip_yaw_pitch, &q);
      if (i > 0) {
        double dt = 0.0;
        for (int k = 0; k < 6; ++k) {
          const double v = limits[static_cast<std::size_t>(LegJoint(s, k))].velocity_rad_s * config.kick_speed_fraction;
          dt = std::max(dt, std::abs(q[static_cast<std::size_t>(k)] - previous[static_cast<std::size_t>(k)]) / v);
        }
        kick_time[static_cast<std::size_t>(i)] = kick_time[static_cast<std::size_t>(i - 1)] + (std::isfinite(dt) ? dt : 0.0);
      }
      previous = q;
    }
    const double total = kick_time[kTimingSamples];
    const int needed = static_cast<int>(std::ceil(total / config.dt_s - 1e-9));
    // only a strong kick is re-timed. A precise one keeps its points and the uniform t = k /
    // points, which aims better in kick_sim: time-scaled, the 150° side-back kick erred 49°
    // instead of 22°, and with its phase merely stretched the cross kick 15.8° instead of 8.4°.
    if (!machine.choice().strong) {
      kick_time_scaled = false;
      return;
    }
    const int points = config.phases.strong_points;
    kick_time_scaled = needed > points;
    machine.SetKickTicks(std::min(std::max(points, needed), 100));
  }

  // curve parameter t at the fraction `f` of the kick phase's time (inverse of kick_time).
  double KickCurveParameter(double f) const noexcept {
    const double total = kick_time[kTimingSamples];
    if (!kick_time_scaled || !(total > 0.0)) return std::clamp(f, 0.0, 1.0);
    const double tau = std::clamp(f, 0.0, 1.0) * total;
    int i = 0;
    while (i < kTimingSamples - 1 && kick_time[static_cast<std::size_t>(i + 1)] < tau) ++i;
    const double a = kick_time[static_cast<std::size_t>(i)], b = kick_time[static_cast<std::size_t>(i + 1)];
    const double w = b > a ? (tau - a) / (b - a) : 1.0;
    return (static_cast<double>(i) + std::clamp(w, 0.0, 1.0)) / kTimingSamples;
  }

  // the kick phase changed its length: the ZMP's way back to the middle
  // (planned at the start of the kick) moves with it.
  void RescheduleCenter() noexcept {
    zmp.Constant(SoleCenter(Other(kick_side)));
    AddCenterRamp(tick + 1);  // the kick starts next tick
    RefillPreview();
  }

  // the ZMP's ramp from the support foot back to the middle over the center phase, for a kick
  // phase starting at tick `kick_start` (kick, return and put down come before it).
  void AddCenterRamp(std::int64_t kick_start) noexcept {
    std::int64_t center_start = kick_start;
    for (Phase p : {Phase::kKick, Phase::kReturn, Phase::kPutDown}) center_start += machine.PhaseTicks(p);
    zmp.Add(center_start, center_start + machine.PhaseTicks(Phase::kCenter), SoleCenter(Other(kick_side)),
            StanceCenter());
  }

  void UpdateFootTarget(const KickRequest& request) noexcept {
    const double s = machine.progress();
    const Eigen::Isometry3d ground = ground_sole[static_cast<std::size_t>(kick_side)];
    switch (machine.phase()) {
      case Phase::kLift: foot_target = Lerp(foot_from, LiftedNeutral(), SmoothStep(s)); break;
      case Phase::kSwingBack: {
        // the swing-back point follows the latest ball.
        (void)PlanKick(request, false);
        foot_target = Lerp(foot_from, SoleAtStrike(swing_back), SmoothStep(s));
        break;
      }
      case Phase::kKick:
        foot_target = SoleAtStrike(curve.Evaluate(KickCurveParameter(
            static_cast<double>(machine.ticks_in_phase() + 1) / machine.PhaseTicks(Phase::kKick))));
        break;
      case Phase::kReturn: foot_target = Lerp(foot_from, LiftedNeutral(), SmoothStep(s)); break;
      case Phase::kPutDown: foot_target = Lerp(foot_from, ground, SmoothStep(s)); break;
      case Phase::kHold:
        if (machine.action() == KickAction::kLift) foot_target = LiftedNeutral();
        break;
      default: foot_target = ground; break;
    }
  }

  // --- whole body ---------------------------------------------------------------------------
  // torso placed so that the whole-body CoM (arms included) is at `com_target`.
  bool SolveBody(const Eigen::Vector2d& com_target, JointArray* q) noexcept {
    const Side support = Other(kick_side);
    const bool in_air = machine.FootInAir();
    const Side primary = in_air ? support : Side::kLeft;
    Eigen::Isometry3d left = ground_sole[0], right = ground_sole[1];
    IkStatus status = IkStatus::kOk;
    const Eigen::Matrix3d upright = stand_torso.linear();
    for (int i = 0; i < 3; ++i) {
      torso.linear() = Eigen::AngleAxisd(torso_yaw, Eigen::Vector3d::UnitZ()) * upright;
      const Eigen::Isometry3d kick_sole = in_air ? RelaxedKickSole(torso, foot_target) : foot_target;
      (kick_side == Side::kLeft ? left : right) = kick_sole;
      status = ik.SolveLegs(torso, left, right, primary, q);
      const Eigen::Vector2d c = (torso * model.CenterOfMass(*q)).head<2>();
      const Eigen::Vector2d step = com_shift_gain * (com_target - c);
      if (!step.allFinite()) break;
      torso.translation().head<2>() += step.cwiseMax(-0.05).cwiseMin(0.05);
      // the coupled hip yaw-pitch: the support leg fixes it, so the kicking foot's yaw is
      // reached by turning the torso (about half the foot yaw, DESIGN §1's coupling).
      double desired = 0.0;
      if (in_air) {
        std::array<double, 6> leg{};
        for (int k = 0; k < 6; ++k) leg[static_cast<std::size_t>(k)] = (*q)[static_cast<std::size_t>(LegJoint(kick_side, k))];
        const Eigen::Matrix3d reached = torso.linear() * ik.ForwardLeg(kick_side, leg).linear();
        const double want = std::atan2(kick_sole.linear()(1, 0), kick_sole.linear()(0, 0));
        const double have = std::atan2(reached(1, 0), reached(0, 0));
        desired = torso_yaw + 0.5 * std::remainder(want - have, 2.0 * M_PI);
      }
      const double yaw_change = std::isfinite(desired) ? std::abs(std::clamp(desired, -0.6, 0.6) - torso_yaw) : 0.0;
      if (std::isfinite(desired)) torso_yaw = std::clamp(desired, -0.6, 0.6);
      // converged: the CoM is within 1 µm of its target and the yaw settled.
      if (step.norm() < 1e-6 && yaw_change < 1e-6) break;
    }
    torso.linear() = Eigen::AngleAxisd(torso_yaw, Eigen::Vector3d::UnitZ()) * upright;
    status = ik.SolveLegs(torso, left, right, primary, q);
    return status == IkStatus::kOk;
  }

  // protective pose, low stiffness (the engine stays there until Reset()).
  void FallingCommand(JointCommand* cmd) noexcept {
    JointArray q;
    ProtectivePose(&q);
    Finalize(q, cmd);
    cmd->stiffness.fill(0.2);
    cmd->phase = machine.phase();
    cmd->status = KickStatus::kFalling;
    cmd->diag = diag;
  }

  // counts the ticks the capture point lies more than fall_capture_margin_m outside the
  // support polygon (the feet planned on the ground); true after fall_capture_ticks of them.
  bool CapturePointLost(const Eigen::Vector3d& com_velocity) noexcept {
    const SupportPolygon& polygon =
        !machine.FootInAir() ? stance_polygon[0]
                             : stance_polygon[kick_side == Side::kRight ? 1 : 2];
    const Eigen::Vector2d capture = com_measured.head<2>() + com_velocity.head<2>() / capture_omega;
    const bool outside = polygon.SignedDistance(capture) < -config.balance.fall_capture_margin_m;
    capture_lost_ticks = outside ? capture_lost_ticks + 1 : 0;
    return capture_lost_ticks >= config.balance.fall_capture_ticks;
  }

  void ProtectivePose(JointArray* q) const noexcept {
    *q = stand_pose;
    for (Side s : {Side::kLeft, Side::kRight}) {
      (*q)[static_cast<std::size_t>(ArmJoint(s, 0))] = 0.3;   // arms forward-down to catch
      (*q)[static_cast<std::size_t>(ArmJoint(s, 1))] = SideSign(s) * 0.1;
    }
  }

  void Finalize(JointArray q, JointCommand* cmd) noexcept {
    q[Index(JointId::kRHipYawPitch)] = q[Index(JointId::kLHipYawPitch)];
    for (int j = 0; j < kNumJoints; ++j) {
      const JointLimits& lim = limits[static_cast<std::size_t>(j)];
      double v = q[static_cast<std::size_t>(j)];
      if (!std::isfinite(v)) v = last_command[static_cast<std::size_t>(j)];
      v = std::clamp(v, lim.lower_rad, lim.upper_rad);
      if (have_last) {
        const double step = lim.velocity_rad_s * config.dt_s;
        const double prev = last_command[static_cast<std::size_t>(j)];
        v = std::clamp(v, prev - step, prev + step);
      }
      cmd->angles_rad[static_cast<std::size_t>(j)] = v;
    }
    // the coupled joint after rate limiting: both follow the (identically limited) left one.
    cmd->angles_rad[Index(JointId::kRHipYawPitch)] = std::clamp(
        cmd->angles_rad[Index(JointId::kLHipYawPitch)],
        limits[Index(JointId::kRHipYawPitch)].lower_rad, limits[Index(JointId::kRHipYawPitch)].upper_rad);
    last_command = cmd->angles_rad;
    have_last = true;
    follow.Commanded(last_command);
    cmd->abort_reason = abort_reason;
    cmd->fault_joint = follow.failed_joint();
  }

  static bool ValidState(const RobotState& s) noexcept {
    return std::isfinite(s.time_s) && Finite(s.joint_angles_rad) && Finite(s.fsr_n) &&
           s.imu_rpy_rad.allFinite() && s.gyro_rad_s.allFinite();
  }
  static bool ValidRequest(const KickRequest& r) noexcept {
    const auto in_range = [](const Eigen::Vector2d& p) {
      return p.allFinite() && p.cwiseAbs().maxCoeff() <= 20.0;
    };
    const int action = static_cast<int>(r.action), mode = static_cast<int>(r.mode),
              leg = static_cast<int>(r.leg);
    if (action < 0 || action > 3 || mode < 0 || mode > 2 || leg < 0 || leg > 2) return false;
    if (r.action != KickAction::kKick) return true;
    return in_range(r.ball_m) && in_range(r.target_m) && (r.target_m - r.ball_m).norm() > 0.05;
  }

  JointCommand Tick(const RobotState& state, const KickRequest& request) noexcept {
    JointCommand cmd;
    cmd.tick = state.tick;
    cmd.stiffness.fill(1.0);
    if (!ValidState(state)) {
      // hold the last command; the machine does not advance.
      JointArray hold = have_last ? last_command : stand_pose;
      Finalize(hold, &cmd);
      cmd.phase = machine.phase();
      cmd.status = KickStatus::kInvalidInput;
      cmd.diag = diag;
      return cmd;
    }
    ++tick;  // the plan's clock runs with the state machine: held (invalid) ticks do not count
    const bool request_ok = ValidRequest(request);

    // fall detection from the IMU: protective pose, low stiffness, until reset.
    const double tilt = std::max(std::abs(state.imu_rpy_rad.x()), std::abs(state.imu_rpy_rad.y()));
    if (falling || tilt > config.balance.fall_tilt_rad) {
      falling = true;
      FallingCommand(&cmd);
      return cmd;
    }

    // a joint that stopped following its commands: abort, and start nothing until Reset().
    const bool joint_fault = follow.Check(state.joint_angles_rad) >= 0;
    diag.joint_error_rad = follow.max_error_rad();

    KickStatus status = machine.phase() == Phase::kStand ? KickStatus::kIdle : KickStatus::kRunning;
    // requests: start a new action from standing; a stand request (or a bad one) ends a hold.
    if (joint_fault && (machine.phase() == Phase::kStand || machine.aborted())) {
      if (machine.phase() == Phase::kStand) status = KickStatus::kAborted;
    } else if (joint_fault) {
      // both feet down; a leg joint failed: the CoM goes over the other, healthy leg instead of
      // the middle, so the failed leg carries as little weight as possible.
      machine.Abort();
      const int j = follow.failed_joint();
      const bool left_leg = j >= LegJoint(Side::kLeft, 0) && j < LegJoint(Side::kLeft, kNumLegJoints);
      const bool right_leg = j >= LegJoint(Side::kRight, 0) && j < LegJoint(Side::kRight, kNumLegJoints);
      PlanReturnTo(left_leg ? SoleCenter(Side::kRight) : right_leg ? SoleCenter(Side::kLeft) : StanceCenter());
      abort_reason = AbortReason::kJointNotFollowing;
      final_status = KickStatus::kAborted;
      status = KickStatus::kAborted;
    } else if (machine.phase() == Phase::kStand) {
      const bool fresh = !request_done || request.id != last_request_id;
      if (request_ok && fresh && request.action != KickAction::kStand) {
        last_request_id = request.id;
        request_done = true;
        const KickChoice choice = machine.Choose(request);
        kick_side = request.action == KickAction::kKick
                        ? choice.kick_side
                        : (request.support_left ? Side::kRight : Side::kLeft);
        machine.Start(request.action, choice);  // for the reach check's control-point count
        if (request.action == KickAction::kKick && !Reachable(request)) {
          machine.Start(KickAction::kStand, choice);
          final_status = KickStatus::kUnreachable;
        } else {
          StartAction(request);
          final_status = KickStatus::kDone;
          status = KickStatus::kRunning;
        }
      } else if (!request_ok && request.action == KickAction::kKick && fresh) {
        status = KickStatus::kInvalidInput;
      } else if (request_done && request.id == last_request_id) {
        status = final_status;
      }
    } else if (machine.phase() == Phase::kHold && request.action == KickAction::kStand) {
      machine.Abort();
      PlanReturnToCenter();
      final_status = KickStatus::kDone;
    } else if (!request_ok && !machine.aborted() &&
               (machine.phase() == Phase::kLean || machine.phase() == Phase::kLift ||
                machine.phase() == Phase::kSwingBack || machine.phase() == Phase::kHold)) {
      // the ball vanished or went bad before the kick: abort into a safe stance. After the
      // kick (the ball rolling away, perhaps onto the target) the request no longer matters.
      machine.Abort();
      abort_reason = AbortReason::kRequestInvalid;
      PlanReturnToCenter();
      final_status = KickStatus::kAborted;
      status = KickStatus::kAborted;
    }
    const bool plan_ok = request_ok && request.ball_m.allFinite() && request.target_m.allFinite() &&
                         (request.target_m - request.ball_m).norm() > 0.05;
    const KickRequest& plan_request = plan_ok ? request : last_good_request;
    if (plan_ok) last_good_request = request;  // the last request whose ball and target are usable

    // measured CoM (and velocity), in the ground frame.
    const bool double_support = !machine.FootInAir();
    Measure(state, double_support, Other(kick_side));
    const Eigen::Vector3d com_velocity =
        have_com_prev ? Eigen::Vector3d((com_measured - com_measured_prev) / config.dt_s)
                      : Eigen::Vector3d::Zero();
    com_measured_prev = com_measured;
    have_com_prev = true;
    // fall detection from the support polygon: the capture point ξ = c + ċ/ω (ω = √(g/z_c))
    // far outside the polygon of the feet on the ground for several ticks cannot be caught
    // without a step.
    if (CapturePointLost(com_velocity)) {
      falling = true;
      FallingCommand(&cmd);
      return cmd;
    }

    // CoM target of this tick.
    Eigen::Vector2d com_target;
    if (config.balance.preview_enabled) {
      const double kc = config.balance.com_feedback_gain, kv = config.balance.com_velocity_feedback_gain;
      if (kc > 0.0 || kv > 0.0) {
        for (Axis a : {Axis::kX, Axis::kY}) {
          const int i = static_cast<int>(a);
          Eigen::Vector3d x = preview.state(a);
          x(0) += kc * (com_measured(i) - x(0));
          x(1) += kv * (com_velocity(i) - x(1));
          (void)preview.SetState(a, x);
        }
      }
      (void)preview.Step();
      (void)preview.PushReference(zmp.At(tick + 1 + preview.preview_steps()));  // window k+1..k+1+N
      com_target = preview.com();
      diag.zmp_model_m = preview.zmp();
    } else {
      com_target = zmp.At(tick);
      diag.zmp_model_m = com_target;
    }
    diag.zmp_ref_m = zmp.At(tick);
    diag.com_ref_m = com_target;
    diag.com_measured_m = com_measured;
    // CoM stabiliser on top of the preview plan while holding a pose on both feet: the commanded
    // CoM moves against the measured error (c_cmd = c_ref − k_p (c − c_ref) − k_d (ċ − ċ_ref)),
    // so the position-controlled joints push the body back instead of holding a pose that rode
    // along with the push. During the kick's planned motion and on one foot it made back-side
    // kicks fall in kick_sim, so there the preview plan and the arms act alone.
    const bool holding = machine.phase() == Phase::kStand || machine.phase() == Phase::kHold;
    if (config.balance.preview_enabled && holding && !machine.FootInAir()) {
      const Eigen::Vector2d error = com_measured.head<2>() - com_target;
      const Eigen::Vector2d rate = com_velocity.head<2>() - preview.com_velocity();
      const Eigen::Vector2d correction = config.balance.com_error_gain * error +
                                         config.balance.com_rate_gain_s * rate;
      if (correction.allFinite()) com_target -= correction.cwiseMax(-0.03).cwiseMin(0.03);
    }

    UpdateFootTarget(plan_request);
    JointArray q = last_command;
    q[Index(JointId::kHeadYaw)] = 0.0;
    q[Index(JointId::kHeadPitch)] = 0.0;
    // No arm feedback while holding a pose on both feet (as in kStand). SolveBody places the
    // whole-body CoM (arms included) on com_target, so the legs cancel the arms' CoM shift by
    // moving the torso the other way: along the CoM error, a positive feedback. In the lean hold
    // it toppled the robot over the support foot's outer edge after a 55 N inward push (100 N
    // survived without it). The kick's phases keep the arms (their pushes are not affected).
    const bool holding_both = machine.phase() == Phase::kHold && !machine.FootInAir();
    if (config.balance.arms_enabled && machine.phase() != Phase::kStand && !holding_both) {
      (void)arms.Update(com_measured.head<2>() - com_target, &q);
    } else {
      arms.Neutral(&q);
    }
    const bool reached = SolveBody(com_target, &q);
    if (!reached && machine.phase() == Phase::kKick) diag.ik_clamped = true;
    Finalize(q, &cmd);

    diag.kick_foot_m = foot_target.translation();
    diag.support_foot_m = ground_sole[static_cast<std::size_t>(Other(kick_side))].translation();
    diag.swing_back_m = swing_back;
    diag.num_control_points = curve.num_control_points();
    for (int i = 0; i < curve.num_control_points() && i < 4; ++i) diag.control_points_m[i] = curve.control_point(i);
    diag.contact_m = curve.num_control_points() > 0 ? curve.control_point(curve.num_control_points() - 1) : Eigen::Vector3d::Zero();
    diag.replans = replans;

    cmd.phase = machine.phase();
    cmd.phase_progress = machine.progress();
    cmd.kick_left = kick_side == Side::kLeft;
    cmd.strong = machine.choice().strong;
    cmd.diag = diag;

    // advance the machine for the next tick.
    const Phase before = machine.phase();
    if (machine.Next()) {
      if (machine.phase() == Phase::kStand) {
        status = final_status;
      } else {
        OnPhaseEntry(plan_request);
      }
    }
    (void)before;
    cmd.status = status;
    return cmd;
  }

  KickRequest last_good_request;
};

KickEngine::KickEngine(const KickEngineConfig& config, const std::string& urdf_path)
    : impl_(std::make_unique<Impl>(config, urdf_path)) {}

KickEngine::~KickEngine() = default;

JointCommand KickEngine::Tick(const RobotState& state, const KickRequest& request) noexcept {
  return impl_->Tick(state, request);
}

void KickEngine::Reset(bool keep_last_command) noexcept { impl_->ResetState(keep_last_command); }
const JointArray& KickEngine::StandPose() const noexcept { return impl_->stand_pose; }
const Eigen::Isometry3d& KickEngine::StandTorsoPose() const noexcept { return impl_->stand_torso; }
double KickEngine::com_height_m() const noexcept { return impl_->com_height; }
const KickEngineConfig& KickEngine::config() const noexcept { return impl_->config; }
const RobotModel& KickEngine::model() const noexcept { return impl_->model; }

}  // namespace naokick

// KickPlanner's prediction of where the real kicking foot goes (PredictedFootGap): the engine's
// commands from the swing back to the lifted pose after the return, each joint of the kicking leg
// as a torque-limited position servo, the support leg giving under its load, the sole by FK of
// the predicted joints, and its gap to the support foot.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "naokick/convex_polygon.h"
#include "naokick/kick_engine_config.h"
#include "naokick/kick_planner.h"
#include "naokick/output_limiter.h"

namespace naokick {
namespace {

constexpr int kMaxDelayTicks = 10;
// the servos are integrated at this step [s]
constexpr double kServoStepS = 0.001;
// the loads change slowly with the posture: updated every this many ticks (FK of every link)
constexpr int kLoadTicks = 5;
// the whole-body IK settles its torso (yaw, CoM shift) over this many ticks at the lifted pose
constexpr int kSettleSolves = 8;

// The predicted robot: the engine's command pipeline (a copy of its whole-body IK, an output
// limiter), the commands in flight, and the leg joints as they move. Copied to follow two returns.
struct Predicted {
  Predicted(const WholeBodyIK& body, const OutputLimiter& out) : probe(body), limiter(out) {}
  WholeBodyIK probe;
  OutputLimiter limiter;
  JointArray q{};        // the last wanted angles (the IK's warm start)
  JointArray command{};  // the last command
  JointArray actual{};   // where the joints are
  std::array<JointArray, kMaxDelayTicks + 1> in_flight{};
  // the kicking leg's joints (in their order: hip yaw-pitch, hip roll, hip pitch, knee, ankle
  // pitch, ankle roll): gravity torque, velocity and joint-space inertia (the links they move,
  // RobotModel::ChainInertia, plus the armature); how far each support-leg joint gives
  std::array<double, kNumLegJoints> gravity{}, sag{};
  Eigen::Matrix<double, kNumLegJoints, 1> rate = Eigen::Matrix<double, kNumLegJoints, 1>::Zero();
  RobotModel::LegInertia inertia = RobotModel::LegInertia::Identity();
  int tick = 0;
};

}  // namespace

KickPlanner::FootGaps KickPlanner::PredictedFootGap(const KickPlan& plan, const Eigen::Vector2d& com_target,
                                                   const JointArray& start_q) const noexcept {
  const FootTrackingConfig& c = config_.tracking;
  const Side side = plan.choice.kick_side;
  const Side support = Other(side);
  const double dt = config_.dt_s;
  FootGaps gaps;
  if (!(plan.kick_time_s > 0.0) || !com_target.allFinite()) return gaps;
  const RobotModel& model = body_.model();
  const int delay = std::clamp(static_cast<int>(std::lround(c.delay_s / dt)), 0, kMaxDelayTicks);
  const int substeps = std::max(1, static_cast<int>(std::lround(dt / kServoStepS)));
  const double h = dt / substeps;
  std::array<double, kNumLegJoints> torque_max{};
  for (int j = 0; j < kNumLegJoints; ++j) {
    const bool pitch = j == 2 || j == 3 || j == 4;
    torque_max[static_cast<std::size_t>(j)] = pitch ? c.pitch_torque_nm : c.roll_torque_nm;
  }
  const Corners& support_outline = ground_outline_[static_cast<std::size_t>(support)];
  auto at = [](Side s, int j) { return static_cast<std::size_t>(LegJoint(s, j)); };

  // the loads at the predicted pose: the kicking leg's joint-space inertia (the links it moves,
  // their couplings, the armature) and gravity torque per joint, and how far each support-leg
  // joint gives under the weight above it, −(τ_all − τ) / k
  RobotModel::LinkPoses poses;
  auto loads = [&](Predicted* p) noexcept {
    model.ForwardKinematics(p->actual, &poses);
    const Eigen::Isometry3d ground_to_torso = stance_.ground_sole(support) * model.SolePose(support, p->actual).inverse();
    const Eigen::Vector3d g = ground_to_torso.linear().transpose() * Eigen::Vector3d(0.0, 0.0, -9.81);
    std::array<int, kNumLegJoints> chain{};
    for (int j = 0; j < kNumLegJoints; ++j) {
      const std::size_t u = static_cast<std::size_t>(j);
      chain[u] = LegJoint(side, j);
      const RobotModel::AxisLoad kick = model.LoadOnJoint(poses, LegJoint(side, j), g);
      const RobotModel::AxisLoad held = model.LoadOnJoint(poses, LegJoint(support, j), g);
      p->gravity[u] = kick.gravity_torque_nm;
      p->sag[u] = -(held.all_gravity_torque_nm - held.gravity_torque_nm) / c.stiffness_nm_per_rad;
    }
    p->inertia = model.ChainInertia(poses, chain);
    p->inertia.diagonal().array() += c.armature_kg_m2;
    // the hip yaw-pitch motor turns both hips: with the support foot on the ground it also turns
    // the body above the support leg's hip about that leg's axis
    const RobotModel::AxisLoad held = model.LoadOnJoint(poses, LegJoint(support, 0), g);
    p->inertia(0, 0) += held.all_inertia_kg_m2 - held.inertia_kg_m2;
    p->gravity[0] -= held.all_gravity_torque_nm - held.gravity_torque_nm;
  };

  // one tick: the engine's command for the kicking sole at `sole` (the whole-body IK, the
  // limiter's leg in the air), acting `delay` ticks later; the support leg follows it, giving
  // under its load, the kicking leg's joints as servos M q̈ = sat(k (q_c − q)) − b q̇ + τ_g
  auto step = [&](Predicted* p, const Eigen::Isometry3d& sole) noexcept {
    (void)p->probe.Solve(com_target, side, true, sole, &p->q);
    p->limiter.Limit(p->q, &p->command, side);
    p->q = p->command;
    for (int i = 0; i < delay; ++i) p->in_flight[static_cast<std::size_t>(i)] = p->in_flight[static_cast<std::size_t>(i + 1)];
    p->in_flight[static_cast<std::size_t>(delay)] = p->command;
    const JointArray& drive = p->in_flight[0];
    if (p->tick++ % kLoadTicks == 0) loads(p);
    for (int j = 1; j < kNumLegJoints; ++j) p->actual[at(support, j)] = drive[at(support, j)] + p->sag[static_cast<std::size_t>(j)];
    for (int s = 0; s < substeps; ++s) {
      // implicit Euler in the springs and the dampers (stable for any gains), the saturated
      // torques and gravity explicit: (M + h B + h² K) v⁺ = M v + h (f + τ_g), K the springs of
      // the joints not saturated, f their spring force or the saturated torque
      RobotModel::LegInertia a = p->inertia;
      Eigen::Matrix<double, kNumLegJoints, 1> rhs = p->inertia * p->rate;
      for (int j = 0; j < kNumLegJoints; ++j) {
        const std::size_t u = static_cast<std::size_t>(j);
        const std::size_t n = at(side, j);
        const double spring = c.stiffness_nm_per_rad * (drive[n] - p->actual[n]);
        const bool saturated = std::abs(spring) > torque_max[u];
        const double push = saturated ? std::copysign(torque_max[u], spring) : spring;
        a(j, j) += h * c.damping_nm_s_per_rad + (saturated ? 0.0 : h * h * c.stiffness_nm_per_rad);
        rhs(j) += h * (push + p->gravity[u]);
      }
      p->rate = a.llt().solve(rhs);
      for (int j = 0; j < kNumLegJoints; ++j) p->actual[at(side, j)] += h * p->rate(j);
      p->actual[at(support, 0)] = p->actual[at(side, 0)];
    }
    const Corners real = OutlineCorners(side, p->probe.CommandedSole(side, p->actual));
    const Corners commanded = OutlineCorners(side, p->probe.CommandedSole(side, p->command));
    gaps.predicted_m = std::min(gaps.predicted_m, convex::Gap(real.data(), 4, support_outline.data(), 4));
    gaps.commanded_m = std::min(gaps.commanded_m, convex::Gap(commanded.data(), 4, support_outline.data(), 4));
  };

  // a point-to-point move timed as the engine times it (KickEngine's StretchMove: at least the
  // nominal phase, whole ticks)
  auto fly = [&](Predicted* p, FootMove* move, double nominal_s, bool catch_up) noexcept {
    const int nominal = std::max(1, static_cast<int>(std::lround(nominal_s / dt)));
    TimeMove(side, com_target, p->q, catch_up, nominal * dt, move, &p->probe);
    const int n = FitToTicks(nominal, move);
    if (catch_up) (move->rise_m > 0.0 ? gaps.raised_return_ticks : gaps.return_ticks) = n;
    for (int k = 1; k <= n; ++k) step(p, move->At(move->Progress(k * dt)));
  };

  // at rest at the lifted neutral pose, every leg joint given under its load (a few fixed-point
  // steps of q = q_c + τ_g / k)
  Predicted p(body_, OutputLimiter(limits_, dt, 1.0, config_.coordinated_leg_limit));
  p.q = start_q;
  for (int i = 0; i < kSettleSolves; ++i) (void)p.probe.Solve(com_target, side, true, stance_.LiftedNeutral(side), &p.q);
  p.command = p.q;
  p.limiter.Restart(p.q);
  p.in_flight.fill(p.q);
  p.actual = p.q;
  for (int i = 0; i < 3; ++i) {
    loads(&p);
    for (int j = 0; j < kNumLegJoints; ++j) {
      p.actual[at(side, j)] = p.q[at(side, j)] + p.gravity[static_cast<std::size_t>(j)] / c.stiffness_nm_per_rad;
      if (j > 0) p.actual[at(support, j)] = p.q[at(support, j)] + p.sag[static_cast<std::size_t>(j)];
    }
    p.actual[at(support, 0)] = p.actual[at(side, 0)];
  }
  const PhaseDurations& phases = config_.phases.durations;
  FootMove back = SwingBackMove(plan, plan.swing_back, plan.swing_back_position_share);
  fly(&p, &back, phases.swing_back_s, false);
  // the kick phase: the curve at its time law, its end held for the foot's lag (KickPhaseTicks);
  // timed, as the engine times it when the phase begins, for the torso and the hip yaw-pitch the
  // swing back left (the leg's IK, and so the joints' way and the raised path's reach, depend on
  // them: at the foot's yaw limit the hip yaw-pitch is −0.5 rad there, 0 at the stand pose)
  KickPlan kick = plan;
  Time(p.probe.torso(), p.command[static_cast<std::size_t>(Index(JointId::kLHipYawPitch))], &kick);
  const int kick_ticks = KickPhaseTicks(kick);
  for (int k = 1; k <= kick_ticks; ++k) {
    const double f = std::min(1.0, k * dt / kick.kick_time_s);
    step(&p, SoleAtStrike(kick, StrikePoint(kick, CurveParameter(kick, f))));
  }
  // the return to the lifted neutral pose from where the command is, level (the ball kicked
  // away) and raised over the ball (the engine decides when the kick is done), then the lifted
  // pose held for the overshoot
  const int hold = static_cast<int>(std::ceil(c.settle_s / dt - 1e-6));
  Predicted raised = p;
  for (Predicted* r : {&p, &raised}) {
    FootMove home = ReturnMove(kick, kick.return_rotation_share);
    home.from = r->probe.CommandedSole(side, r->q);
    home.rise_m = r == &raised ? config_.bezier.ball_radius_m : 0.0;
    fly(r, &home, phases.return_s, true);
    for (int k = 1; k <= hold; ++k) step(r, stance_.LiftedNeutral(side));
  }
  return gaps;
}

}  // namespace naokick

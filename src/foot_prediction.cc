// Where the real kicking foot goes (FootPrediction, KickPlanner::PredictedFootGap): the engine's
// commands from the swing back to the lifted pose after the return, each joint of the kicking leg
// as a torque-limited position servo, the support leg giving under its load, the sole by FK of
// the predicted joints, and its gap to the support foot.
#include "naokick/foot_prediction.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "naokick/convex_polygon.h"
#include "naokick/kick_engine_config.h"

namespace naokick {
namespace {

// the servos are integrated at this step [s]
constexpr double kServoStepS = 0.001;
// the loads change slowly with the posture: updated every this many ticks (FK of every link)
constexpr int kLoadTicks = 5;
// the whole-body IK settles its torso (yaw, CoM shift) over this many ticks at the lifted pose
constexpr int kSettleSolves = 8;

std::size_t At(Side s, int j) { return static_cast<std::size_t>(LegJoint(s, j)); }

}  // namespace

FootPrediction::FootPrediction(const KickPlanner& planner) noexcept : planner_(planner) {}

// the loads at the predicted pose: the kicking leg's joint-space inertia (the links it moves,
// their couplings, the armature) and gravity torque per joint, and how far each support-leg
// joint gives under the weight above it, −(τ_all − τ) / k
void FootPrediction::Loads(Robot* p) noexcept {
  const FootTrackingConfig& c = planner_.config_.tracking;
  const RobotModel& model = planner_.body_.model();
  model.ForwardKinematics(p->actual, &poses_);
  const Eigen::Isometry3d ground_to_torso =
      planner_.stance_.ground_sole(support_) * model.SolePose(support_, p->actual).inverse();
  const Eigen::Vector3d g = ground_to_torso.linear().transpose() * Eigen::Vector3d(0.0, 0.0, -9.81);
  std::array<int, kNumLegJoints> chain{};
  for (int j = 0; j < kNumLegJoints; ++j) {
    const std::size_t u = static_cast<std::size_t>(j);
    chain[u] = LegJoint(side_, j);
    const RobotModel::AxisLoad kick = model.LoadOnJoint(poses_, LegJoint(side_, j), g);
    const RobotModel::AxisLoad held = model.LoadOnJoint(poses_, LegJoint(support_, j), g);
    p->gravity[u] = kick.gravity_torque_nm;
    p->sag[u] = -(held.all_gravity_torque_nm - held.gravity_torque_nm) / c.stiffness_nm_per_rad;
  }
  p->inertia = model.ChainInertia(poses_, chain);
  p->inertia.diagonal().array() += c.armature_kg_m2;
  // the hip yaw-pitch motor turns both hips: with the support foot on the ground it also turns
  // the body above the support leg's hip about that leg's axis
  const RobotModel::AxisLoad held = model.LoadOnJoint(poses_, LegJoint(support_, 0), g);
  p->inertia(0, 0) += held.all_inertia_kg_m2 - held.inertia_kg_m2;
  p->gravity[0] -= held.all_gravity_torque_nm - held.gravity_torque_nm;
}

// one tick: the engine's command for the kicking sole at `sole` (the whole-body IK, the
// limiter's leg in the air), acting `delay` ticks later; the support leg follows it, giving
// under its load, the kicking leg's joints as servos M q̈ = sat(k (q_c − q)) − b q̇ + τ_g
void FootPrediction::Step(Robot* p, const Eigen::Isometry3d& sole) noexcept {
  const FootTrackingConfig& c = planner_.config_.tracking;
  (void)p->probe.Solve(com_target_, side_, true, sole, &p->q);
  p->limiter.Limit(p->q, &p->command, side_);
  p->q = p->command;
  for (int i = 0; i < delay_; ++i) p->in_flight[static_cast<std::size_t>(i)] = p->in_flight[static_cast<std::size_t>(i + 1)];
  p->in_flight[static_cast<std::size_t>(delay_)] = p->command;
  const JointArray& drive = p->in_flight[0];
  if (p->tick++ % kLoadTicks == 0) Loads(p);
  for (int j = 1; j < kNumLegJoints; ++j) p->actual[At(support_, j)] = drive[At(support_, j)] + p->sag[static_cast<std::size_t>(j)];
  for (int s = 0; s < substeps_; ++s) {
    // implicit Euler in the springs and the dampers (stable for any gains), the saturated
    // torques and gravity explicit: (M + h B + h² K) v⁺ = M v + h (f + τ_g), K the springs of
    // the joints not saturated, f their spring force or the saturated torque
    RobotModel::LegInertia a = p->inertia;
    Eigen::Matrix<double, kNumLegJoints, 1> rhs = p->inertia * p->rate;
    for (int j = 0; j < kNumLegJoints; ++j) {
      const std::size_t u = static_cast<std::size_t>(j);
      const std::size_t n = At(side_, j);
      const double spring = c.stiffness_nm_per_rad * (drive[n] - p->actual[n]);
      const bool saturated = std::abs(spring) > torque_max_[u];
      const double push = saturated ? std::copysign(torque_max_[u], spring) : spring;
      a(j, j) += h_ * c.damping_nm_s_per_rad + (saturated ? 0.0 : h_ * h_ * c.stiffness_nm_per_rad);
      rhs(j) += h_ * (push + p->gravity[u]);
    }
    p->rate = a.llt().solve(rhs);
    for (int j = 0; j < kNumLegJoints; ++j) p->actual[At(side_, j)] += h_ * p->rate(j);
    p->actual[At(support_, 0)] = p->actual[At(side_, 0)];
  }
  const KickPlanner::Corners& support_outline = planner_.ground_outline_[static_cast<std::size_t>(support_)];
  const KickPlanner::Corners real = planner_.OutlineCorners(side_, p->probe.CommandedSole(side_, p->actual));
  const KickPlanner::Corners commanded = planner_.OutlineCorners(side_, p->probe.CommandedSole(side_, p->command));
  gaps_.predicted_m = std::min(gaps_.predicted_m, convex::Gap(real.data(), 4, support_outline.data(), 4));
  gaps_.commanded_m = std::min(gaps_.commanded_m, convex::Gap(commanded.data(), 4, support_outline.data(), 4));
}

// a point-to-point move timed as the engine times it (KickEngine's StretchMove: at least the
// nominal phase, whole ticks)
int FootPrediction::TimeMove(Robot* p, double nominal_s, bool catch_up) noexcept {
  const double dt = planner_.config_.dt_s;
  const int nominal = std::max(1, static_cast<int>(std::lround(nominal_s / dt)));
  planner_.TimeMove(side_, com_target_, p->q, catch_up, nominal * dt, &move_, &p->probe);
  const int n = planner_.FitToTicks(nominal, &move_);
  if (catch_up) (move_.rise_m > 0.0 ? gaps_.raised_return_ticks : gaps_.return_ticks) = n;
  return n;
}

void FootPrediction::Start(const KickPlan& plan, const Eigen::Vector2d& com_target, const JointArray& start_q) noexcept {
  const KickEngineConfig& config = planner_.config_;
  const FootTrackingConfig& c = config.tracking;
  gaps_ = KickPlanner::FootGaps{};
  stage_ = Stage::kDone;
  if (!(plan.kick_time_s > 0.0) || !com_target.allFinite()) return;
  side_ = plan.choice.kick_side;
  support_ = Other(side_);
  com_target_ = com_target;
  const double dt = config.dt_s;
  delay_ = std::clamp(static_cast<int>(std::lround(c.delay_s / dt)), 0, kMaxDelayTicks);
  substeps_ = std::max(1, static_cast<int>(std::lround(dt / kServoStepS)));
  h_ = dt / substeps_;
  for (int j = 0; j < kNumLegJoints; ++j) {
    const bool pitch = j == 2 || j == 3 || j == 4;
    torque_max_[static_cast<std::size_t>(j)] = pitch ? c.pitch_torque_nm : c.roll_torque_nm;
  }
  // at rest at the lifted neutral pose, every leg joint given under its load (a few fixed-point
  // steps of q = q_c + τ_g / k)
  raised_.reset();
  level_.emplace(planner_.body_, OutputLimiter(planner_.limits_, dt, 1.0, config.coordinated_leg_limit));
  Robot& p = *level_;
  p.q = start_q;
  for (int i = 0; i < kSettleSolves; ++i) (void)p.probe.Solve(com_target_, side_, true, planner_.stance_.LiftedNeutral(side_), &p.q);
  p.command = p.q;
  p.limiter.Restart(p.q);
  p.in_flight.fill(p.q);
  p.actual = p.q;
  for (int i = 0; i < 3; ++i) {
    Loads(&p);
    for (int j = 0; j < kNumLegJoints; ++j) {
      p.actual[At(side_, j)] = p.q[At(side_, j)] + p.gravity[static_cast<std::size_t>(j)] / c.stiffness_nm_per_rad;
      if (j > 0) p.actual[At(support_, j)] = p.q[At(support_, j)] + p.sag[static_cast<std::size_t>(j)];
    }
    p.actual[At(support_, 0)] = p.actual[At(side_, 0)];
  }
  kick_ = plan;
  robot_ = &p;
  stage_ = Stage::kSwingBack;
  begun_ = false;
}

void FootPrediction::Begin(Stage stage) noexcept {
  const PhaseDurations& phases = planner_.config_.phases.durations;
  const double dt = planner_.config_.dt_s;
  k_ = 0;
  switch (stage) {
    case Stage::kSwingBack:
      move_ = planner_.SwingBackMove(kick_, kick_.swing_back, kick_.swing_back_position_share);
      stage_ticks_ = TimeMove(robot_, phases.swing_back_s, false);
      break;
    case Stage::kKick:
      // the kick phase: the curve at its time law, its end held for the foot's lag
      // (KickPhaseTicks); timed, as the engine times it when the phase begins, for the torso and
      // the hip yaw-pitch the swing back left (the leg's IK, and so the joints' way and the raised
      // path's reach, depend on them: at the foot's yaw limit the hip yaw-pitch is −0.5 rad
      // there, 0 at the stand pose)
      planner_.Time(robot_->probe.torso(), robot_->command[static_cast<std::size_t>(Index(JointId::kLHipYawPitch))], &kick_);
      stage_ticks_ = planner_.KickPhaseTicks(kick_);
      break;
    case Stage::kReturn:
    case Stage::kRaisedReturn:
      // the return to the lifted neutral pose from where the command is, level (the ball kicked
      // away) and raised over the ball (the engine decides when the kick is done)
      move_ = planner_.ReturnMove(kick_, kick_.return_rotation_share);
      move_.from = robot_->probe.CommandedSole(side_, robot_->q);
      move_.rise_m = stage == Stage::kRaisedReturn ? planner_.config_.bezier.ball_radius_m : 0.0;
      stage_ticks_ = TimeMove(robot_, phases.return_s, true);
      break;
    case Stage::kHold:
    case Stage::kRaisedHold:
      // then the lifted pose held for the overshoot
      stage_ticks_ = static_cast<int>(std::ceil(planner_.config_.tracking.settle_s / dt - 1e-6));
      break;
    case Stage::kDone: stage_ticks_ = 0; break;
  }
  begun_ = true;
}

bool FootPrediction::Advance(int ticks) noexcept {
  const double dt = planner_.config_.dt_s;
  int budget = std::max(1, ticks);
  while (stage_ != Stage::kDone && budget > 0) {
    if (!begun_) {
      Begin(stage_);
      --budget;  // timing a move solves the whole-body IK along it: about a tick's worth
    }
    while (k_ < stage_ticks_ && budget > 0) {
      const int k = ++k_;
      --budget;
      switch (stage_) {
        case Stage::kSwingBack:
        case Stage::kReturn:
        case Stage::kRaisedReturn: Step(robot_, move_.At(move_.Progress(k * dt))); break;
        case Stage::kKick: {
          const double f = std::min(1.0, k * dt / kick_.kick_time_s);
          Step(robot_, KickPlanner::SoleAtStrike(kick_, KickPlanner::StrikePoint(kick_, KickPlanner::CurveParameter(kick_, f))));
          break;
        }
        case Stage::kHold:
        case Stage::kRaisedHold: Step(robot_, planner_.stance_.LiftedNeutral(side_)); break;
        case Stage::kDone: break;
      }
    }
    if (k_ < stage_ticks_) break;
    // the stage is over: the next one
    begun_ = false;
    switch (stage_) {
      case Stage::kSwingBack: stage_ = Stage::kKick; break;
      case Stage::kKick:
        // the raised return starts from the same robot as the level one
        raised_.emplace(*level_);
        stage_ = Stage::kReturn;
        break;
      case Stage::kReturn: stage_ = Stage::kHold; break;
      case Stage::kHold:
        robot_ = &*raised_;
        stage_ = Stage::kRaisedReturn;
        break;
      case Stage::kRaisedReturn: stage_ = Stage::kRaisedHold; break;
      case Stage::kRaisedHold:
      case Stage::kDone: stage_ = Stage::kDone; break;
    }
  }
  return stage_ == Stage::kDone;
}

KickPlanner::FootGaps KickPlanner::PredictedFootGap(const KickPlan& plan, const Eigen::Vector2d& com_target,
                                                   const JointArray& start_q) const noexcept {
  FootPrediction prediction(*this);
  prediction.Start(plan, com_target, start_q);
  while (!prediction.Advance(std::numeric_limits<int>::max())) {
  }
  return prediction.gaps();
}

}  // namespace naokick

#include "naokick/kick_engine.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "naokick/arm_p_controller.h"
#include "naokick/balance_controller.h"
#include "naokick/ball_filter.h"
#include "naokick/easing.h"
#include "naokick/estimator.h"
#include "naokick/foot_prediction.h"
#include "naokick/joint_follow_monitor.h"
#include "naokick/kick_outcome.h"
#include "naokick/kick_planner.h"
#include "naokick/kick_state_machine.h"
#include "naokick/motion_stability.h"
#include "naokick/nao_leg_ik.h"
#include "naokick/output_limiter.h"
#include "naokick/robot_model.h"
#include "naokick/stance.h"
#include "naokick/start_gate.h"
#include "naokick/whole_body_ik.h"

namespace naokick {
namespace {

template <std::size_t N>
bool Finite(const std::array<double, N>& a) noexcept {
  for (double x : a) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

std::array<JointLimits, kNumJoints> Limits(const RobotModel& m) {
  std::array<JointLimits, kNumJoints> l{};
  for (int j = 0; j < kNumJoints; ++j) l[static_cast<std::size_t>(j)] = m.limits(j);
  return l;
}

KickEngineConfig Prepared(KickEngineConfig c) {
  c.preview.dt_s = c.dt_s;
  c.phases.dt_s = c.dt_s;
  c.joint_follow.dt_s = c.dt_s;
  c.gate.dt_s = c.dt_s;
  c.stable.dt_s = c.dt_s;
  c.ball_filter.dt_s = c.dt_s;
  c.Validate();
  return c;
}

// z_c of the preview controller: the CoM height of the stand pose (unless the configuration
// fixes it), so gains, capture point and push bounds use the height the robot really has.
PreviewControllerConfig PreviewConfig(const KickEngineConfig& c, const Stance& stance) {
  PreviewControllerConfig p = c.preview;
  if (c.balance.com_height_from_model) p.com_height_m = stance.com_height_m();
  return p;
}

// [m] the foot's way back from a kick rises over the ball when it passes closer to it than this
// (the foot follows its command ~foot_lag_s late, a few cm at the end of a kick)
constexpr double kReturnBallClearanceM = 0.03;


}  // namespace

// The facade: owns the components and runs one tick through them (README, "Components"):
// Estimator → StartGate → KickStateMachine (phase records) → KickPlanner → BalanceController →
// WholeBodyIK → OutputLimiter; KickOutcomeRecord and MotionStability report on the way.
struct KickEngine::Impl {
  KickEngineConfig config;
  RobotModel model;
  NaoLegIK ik;
  ArmPController arms;
  Stance stance;
  WholeBodyIK body;
  KickPlanner planner;
  BalanceController balance;
  Estimator estimator;
  KickStateMachine machine;
  JointFollowMonitor follow;
  OutputLimiter limiter;
  StartGate gate;
  KickOutcomeRecord outcome;
  MotionStability stability;
  BallFilter ball_filter;
  KickRegionTable regions;  // placement regions' calibration (empty: none)
  KickDistanceModel distance;  // distance control's calibration (empty: none)

  // the current action
  Side kick_side = Side::kRight;
  KickPlan plan;
  KickPlan recheck;  // scratch of the moved ball's check (KickPlanner::Recheck)
  KickRequest checked;  // the ball and target the plan was last checked for
  KickRequest accepted_for;  // the ball and target the kick was accepted for
  KickRefusal moved_refusal = KickRefusal::kNone;  // their check's verdict (kNone: kickable)
  // a new kick's foot prediction, a slice per tick while the kick waits to start
  // (tracking.slice_ticks): the request and the leg and strength it plans for, and the reason the
  // best-ranked face so far failed for (KickPlanner::PlanFaces)
  FootPrediction prediction{planner};
  bool predicting = false;
  KickRequest predicted_for;
  KickChoice predicted_choice;
  KickRefusal predicted_first_reason = KickRefusal::kNone;
  // kAuto's fallback (FallsBack): the strong kick it chose was refused from this ball, so the
  // precise one is planned (in slices: on the next tick, pending); the strong kick's choice and
  // refusal, reported where that fails too
  bool fell_back = false;
  bool fall_back_pending = false;
  KickChoice preferred_choice;
  KickRefusal preferred_refusal = KickRefusal::kNone;
  int moved_out_ticks = 0;  // ticks in a row with a verdict other than kNone
  double put_down_share = 1.0;  // FootMove::rotation_share of an aborted kick's put-down
  std::int64_t tick = 0;  // the plan's clock
  Eigen::Isometry3d foot_from = Eigen::Isometry3d::Identity();  // kicking sole at phase entry
  Eigen::Isometry3d foot_target = Eigen::Isometry3d::Identity();
  FootMove move;                     // the kicking foot's point-to-point move of the phase move_phase
  Phase move_phase = Phase::kStand;  // (kStand: none)
  std::uint32_t last_request_id = 0;
  bool request_done = false;  // the action of last_request_id has run
  KickStatus final_status = KickStatus::kIdle;
  AbortReason abort_reason = AbortReason::kNone;
  KickRefusal refusal = KickRefusal::kNone;  // of the last kick request
  bool falling = false;  // the protective pose is commanded (until the estimator releases the fall)
  KickRequest last_good_request;
  KickDiagnostics diag;
  std::int64_t state_tick = 0;  // RobotState::tick and time_s of this tick
  double state_time_s = 0.0;

  Impl(const KickEngineConfig& c, const std::string& urdf)
      : config(Prepared(c)),
        model(urdf),
        ik(model),
        arms(config.arms, Limits(model)),
        stance(config.stance, model, ik, arms),
        body(config.body, model, ik, stance),
        planner(config, stance, body, Limits(model)),
        balance(config.balance, PreviewConfig(config, stance), arms,
                ArmReaction(config.arms.reaction, model, stance.pose(), stance.torso(),
                            config.preview.gravity_m_s2, config.dt_s),
                LegCounterweight(config.balance.counterweight, model, stance.pose(), stance.torso(), config.dt_s)),
        estimator(config.estimator, config.balance, model, stance, config.dt_s,
                  balance.preview().config().com_height_m, balance.preview().config().gravity_m_s2),
        machine(config.phases),
        follow(config.joint_follow),
        limiter(Limits(model), config.dt_s, config.stiffness_rise_per_s, config.coordinated_leg_limit),
        gate(config.gate),
        stability(config.stable),
        ball_filter(config.ball_filter) {
    planner.SetRegionTable(&regions);  // its aim offsets (empty until one is loaded or set)
    ResetState();
  }

  // `keep_last_command`: the next command stays within the rate limits of the last one sent (a
  // host that resets the engine mid-run, e.g. the LCM bridge after a timeout, must not see a
  // jump); otherwise, as at construction, from the stand pose the host is asked to start in.
  void ResetState(bool keep_last_command = false) noexcept {
    StandStill();
    plan = KickPlan{};
    predicting = false;
    if (!keep_last_command) limiter.Restart(stance.pose());
    estimator.Reset();
    falling = false;
    abort_reason = AbortReason::kNone;
    refusal = KickRefusal::kNone;
    follow.Reset();
    gate.Reset();
    outcome.Reset();
    stability.Reset();
    ball_filter.Reset();
    request_done = false;
    final_status = KickStatus::kIdle;
    diag = KickDiagnostics{};
  }

  // standing with the plan's clock, the torso, the phase, the ZMP and the feet as at the start
  void StandStill() noexcept {
    tick = 0;
    body.Reset();
    machine.Start(KickAction::kStand, KickChoice{});
    balance.Reset(stance.Center());
    foot_target = stance.ground_sole(kick_side);
    foot_from = foot_target;
    move_phase = Phase::kStand;
  }

  // The estimator released a fall (the robot is up again, on both feet): from the protective
  // pose back to standing, rate-limited; the action that was running counts as aborted.
  void Recover() noexcept {
    falling = false;
    StandStill();
    if (final_status == KickStatus::kDone) final_status = KickStatus::kAborted;
    outcome.Standing(state_tick, state_time_s);
  }

  // the ball and target the kick is planned for stay as they are from ball_filter.freeze_swing_back
  // of the swing back until the kick has ended (the foot is about to meet the ball, or on its curve):
  // frozen `ticks` ticks into phase `p` (the swing back's progress (ticks + 1) / N, as
  // KickStateMachine::progress())
  bool FrozenAt(Phase p, int ticks) const noexcept {
    if (p == Phase::kSwingBack) {
      return static_cast<double>(ticks + 1) / machine.PhaseTicks(p) >= config.ball_filter.freeze_swing_back;
    }
    return p == Phase::kKick;
  }
  bool PlanFrozen() const noexcept { return FrozenAt(machine.phase(), machine.ticks_in_phase()); }

  // The plan freezes on the next tick: this is the last tick whose ball the kick curve is built
  // for (the lift's last tick where the swing back freezes on its first).
  bool PlanFreezesNextTick() const noexcept {
    const Phase p = machine.phase();
    if (p != Phase::kLift && p != Phase::kSwingBack) return false;
    const int next = machine.ticks_in_phase() + 1;
    if (next < machine.PhaseTicks(p)) return FrozenAt(p, next);
    return FrozenAt(p == Phase::kLift ? Phase::kSwingBack : Phase::kKick, 0);
  }

  // A kick under way whose ball or target moved (by more than 0.1 mm, the swing back's cache)
  // while the plan still follows it: true where the kick, with its leg, strength and face, can no
  // longer be done (KickPlanner::Recheck; `refusal` then says why) on kMovedOutTicks ticks in a
  // row, or on the last tick before the plan freezes. A ball refused for fewer ticks and back
  // (one stray sample without the ball filter) does not end the kick, unless that is the ball the
  // curve would be built for. The check runs on the ticks whose ball or target moved, once the
  // ball lies more than kFarM from where the kick was accepted or the kick direction turned more
  // than kTurnRad: closer, the kick goes on as before, following the ball (a placement within
  // millimetres of a refusal's edge, the strong -40 deg kick, aborted on a ball estimate 2 mm
  // noisy that it kicked 1.5 deg off).
  bool BallMovedOutOfKick(const KickRequest& request) noexcept {
    constexpr int kMovedOutTicks = 5;
    constexpr double kFarM = 0.02;  // the placement regions' half-size
    constexpr double kTurnRad = 10.0 * M_PI / 180.0;  // the regions' direction claim
    if (machine.action() != KickAction::kKick || request.action != KickAction::kKick || PlanFrozen() ||
        !plan.accepted()) {
      return false;
    }
    const Eigen::Vector2d d0 = accepted_for.target_m - accepted_for.ball_m, d1 = request.target_m - request.ball_m;
    const double turn = std::abs(std::atan2(d0.x() * d1.y() - d0.y() * d1.x(), d0.dot(d1)));
    if ((request.ball_m - accepted_for.ball_m).norm() <= kFarM && !(turn > kTurnRad)) {
      moved_refusal = KickRefusal::kNone;
      moved_out_ticks = 0;
      checked = request;
      return false;
    }
    constexpr double kMovedM = 1e-4;
    if ((request.ball_m - checked.ball_m).norm() > kMovedM || (request.target_m - checked.target_m).norm() > kMovedM) {
      checked = request;
      moved_refusal = planner.Recheck(request, plan, &recheck);
    }
    moved_out_ticks = moved_refusal == KickRefusal::kNone ? 0 : moved_out_ticks + 1;
    if (moved_out_ticks == 0 || (moved_out_ticks < kMovedOutTicks && !PlanFreezesNextTick())) return false;
    refusal = moved_refusal;
    return true;
  }

  // the current phase's ready predicate on this tick's estimate
  bool Ready(const EstimatedState& est) const noexcept {
    switch (machine.record().ready) {
      case ReadyWhen::kTimeUp: return true;
      case ReadyWhen::kComOverSupport:
        // the weight is on the support foot: the capture point inside its sole
        return stance.polygon(Stance::Only(Other(kick_side))).SignedDistance(est.capture_point) >= 0.0;
    }
    return true;
  }

  Eigen::Vector2d ZmpGoalPoint(ZmpGoal goal) const noexcept {
    return goal == ZmpGoal::kSupport ? stance.SoleCenter(Other(kick_side)) : stance.Center();
  }

  // The ZMP reference from the phase records: from tick `start` in phase `first` on, each phase
  // whose goal differs from the one before ramps to its goal over its duration.
  void PlanZmpFrom(Phase first, std::int64_t start, const Eigen::Vector2d& from) noexcept {
    ZmpSchedule& zmp = balance.zmp();
    zmp.Constant(from);
    Eigen::Vector2d at = from;
    std::int64_t k = start;
    for (Phase p = first; p != Phase::kStand && p != Phase::kHold;
         p = KickStateMachine::Successor(machine.action(), p)) {
      const Eigen::Vector2d goal = ZmpGoalPoint(KickStateMachine::Record(p).zmp);
      const std::int64_t end = k + machine.PhaseTicks(p);
      if (goal != at) zmp.Add(k, end, at, goal);
      at = goal;
      k = end;
    }
    if (machine.action() != KickAction::kKick) {
      // a balance action ends in a hold at its last phase's goal
      const Eigen::Vector2d goal = ZmpGoalPoint(KickStateMachine::Record(Phase::kHold).zmp);
      if (goal != at) zmp.Add(k, k + 1, at, goal);
    }
    balance.Refill(tick);
  }

  void StartAction(const KickRequest& request, const KickChoice& choice) noexcept {
    machine.Start(request.action, choice);
    plan.replans = 0;  // a balance action makes no plan: no re-plans of the kick before it
    abort_reason = AbortReason::kNone;
    if (request.action == KickAction::kKick) {
      // the kick phase's length from the curve planned at acceptance (re-timed when it starts)
      planner.Time(body.torso(), limiter.last()[Index(JointId::kLHipYawPitch)], &plan);
      machine.SetKickTicks(planner.KickPhaseTicks(plan));
    }
    PlanZmpFrom(Phase::kLean, tick, stance.Center());
    foot_from = stance.ground_sole(kick_side);
    foot_target = foot_from;
    move_phase = Phase::kStand;
  }

  // after an abort: the ZMP goes to `goal` from where it is now, over the center phase (after
  // put-down when the foot is still coming down).
  void PlanReturnTo(const Eigen::Vector2d& goal) noexcept {
    const Eigen::Vector2d now = balance.zmp().At(tick);
    std::int64_t start = tick;
    if (machine.phase() == Phase::kPutDown) start += machine.PhaseTicks(Phase::kPutDown);
    balance.zmp().Constant(now);
    balance.zmp().Add(start, start + machine.PhaseTicks(Phase::kCenter), now, goal);
    balance.Refill(tick);
  }

  void OnPhaseEntry(const KickRequest& request, const Eigen::Vector2d& com_target) noexcept {
    foot_from = foot_target;
    if (machine.phase() != Phase::kKick) {
      // a move in the air starts where the commanded foot is: the kick's end may lie beyond
      // reach (relaxed by the IK) or ahead of the rate-limited joints (3 cm after a 40 deg
      // side-back kick), and a move from the target would first jump back to it
      if (machine.FootInAir() && machine.phase() != Phase::kLift) foot_from = body.CommandedSole(kick_side, limiter.last());
      StretchMove(com_target);
      return;
    }
    // the curve from the latest ball position (it may have moved), starting where the foot is.
    (void)planner.StartCurve(request, foot_target, &plan);
    const int planned = machine.PhaseTicks(Phase::kKick);
    planner.Time(body.torso(), limiter.last()[Index(JointId::kLHipYawPitch)], &plan);
    machine.SetKickTicks(planner.KickPhaseTicks(plan));
    // the kick phase changed its length: the ZMP's way back to the middle moves with it.
    if (machine.PhaseTicks(Phase::kKick) != planned) PlanZmpFrom(Phase::kKick, tick + 1, stance.SoleCenter(Other(kick_side)));
  }

  // A point-to-point foot move is timed for its joints (KickPlanner::TimeMove): at the nominal
  // phase length the rate limiter bent the path (after a 40 deg side-back kick the return's pitch
  // joints were capped for 0.2 s, the sole swung 5 cm outwards into the ball and the foot came
  // down on it). A longer phase moves the ZMP's later ramps with it.
  void StretchMove(const Eigen::Vector2d& com_target) noexcept {
    if (!StartMove()) return;
    const Phase p = machine.phase();
    const int nominal = machine.PhaseTicks(p);
    // the return starts after the kick, whose end may lie beyond reach: the joints catch up first
    planner.TimeMove(kick_side, com_target, limiter.last(), p == Phase::kReturn, nominal * config.dt_s, &move);
    // at least as long as the prediction the plan passed flew it (KickPlan::predicted_*_ticks)
    const int predicted = p != Phase::kReturn ? 0
                          : move.rise_m > 0.0 ? plan.predicted_raised_return_ticks
                                              : plan.predicted_return_ticks;
    const int needed = planner.FitToTicks(std::max(nominal, predicted), &move);
    if (needed == nominal) return;
    machine.StretchPhase(p, needed);
    PlanZmpFrom(p, tick + 1, balance.zmp().At(tick));
  }

  // The current phase's point-to-point move of the kicking sole from foot_from (FootMotion
  // kToLifted, kOverBall, kToSwingBack, kToGround) at the phase's nominal time law; false for the
  // other motions.
  bool StartMove() noexcept {
    move_phase = machine.phase();
    move.from = foot_from;
    move.rise_m = 0.0;
    // kept for the whole move (a share changed on the way would make the pose jump)
    move.position_share = machine.record().foot == FootMotion::kToSwingBack ? plan.swing_back_position_share : 1.0;
    move.rotation_share = machine.record().foot == FootMotion::kOverBall ? plan.return_rotation_share
                          : machine.record().foot == FootMotion::kToGround && machine.aborted() ? put_down_share
                                                                                                : 1.0;
    move.Nominal(machine.PhaseTicks(machine.phase()) * config.dt_s);
    switch (machine.record().foot) {
      case FootMotion::kToLifted: move.to = stance.LiftedNeutral(kick_side); break;
      case FootMotion::kOverBall:
        // Rises over the ball's path, by the ball's radius at its middle, when the ball (as last
        // seen, rolling on at its filtered velocity) comes within kReturnBallClearanceM of the
        // foot on its level way back at the nominal time law: the curve ends beside
        // the ball at strike height, and the lagging foot overshoots it and rides up (the robot
        // rolls outwards); going straight back, the heel of a side-back kick slid along the slow
        // ball and dragged it sideways, or pulled it under the foot. A ball already away (a kick
        // at full speed) leaves the foot the level way, which its joints make in the nominal time.
        move.to = stance.LiftedNeutral(kick_side);
        move.rise_m = planner.MoveClearsBall(kick_side, move, ball_filter.ball(), ball_filter.velocity_mps(),
                                             kReturnBallClearanceM, FootMove::kSamples)
                          ? 0.0
                          : config.bezier.ball_radius_m;
        break;
      case FootMotion::kToSwingBack: move.to = KickPlanner::SoleAtStrike(plan, plan.swing_back); break;
      case FootMotion::kToGround: move.to = stance.ground_sole(kick_side); break;
      case FootMotion::kGround:
      case FootMotion::kAlongCurve:
      case FootMotion::kHoldPose: return false;
    }
    return true;
  }

  void UpdateFootTarget(const KickRequest& request) noexcept {
    const FootMotion motion = machine.record().foot;
    const double elapsed = static_cast<double>(machine.ticks_in_phase() + 1) * config.dt_s;
    switch (motion) {
      case FootMotion::kGround: foot_target = stance.ground_sole(kick_side); break;
      case FootMotion::kAlongCurve: {
        // the curve is traversed in kick_time_s, then its end is held for the foot's lag
        // (KickPhaseTicks)
        const double f = std::min(1.0, elapsed / std::max(plan.kick_time_s, config.dt_s));
        foot_target = KickPlanner::SoleAtStrike(plan, KickPlanner::StrikePoint(plan, KickPlanner::CurveParameter(plan, f)));
        break;
      }
      case FootMotion::kHoldPose:
        if (machine.FootInAir()) foot_target = stance.LiftedNeutral(kick_side);
        break;
      case FootMotion::kToLifted:
      case FootMotion::kOverBall:
      case FootMotion::kToSwingBack:
      case FootMotion::kToGround:
        // a phase entered by an abort starts its move here, at the nominal time law
        if (move_phase != machine.phase()) (void)StartMove();
        if (motion == FootMotion::kToSwingBack) {
          (void)planner.UpdateSwingBack(request, &plan);  // follows the latest ball
          move.to = KickPlanner::SoleAtStrike(plan, plan.swing_back);
        }
        foot_target = move.At(move.Progress(elapsed));
        break;
    }
  }

  void Emit(JointArray q, JointCommand* cmd) noexcept {
    // the foot in the air keeps its path under the velocity limits; the legs on the ground are
    // limited joint by joint
    limiter.Limit(q, &cmd->angles_rad, machine.FootInAir() ? std::optional<Side>(kick_side) : std::nullopt);
    follow.Commanded(cmd->angles_rad);
    cmd->abort_reason = abort_reason;
    cmd->refusal = refusal;
    cmd->fault_joint = follow.failed_joint();
  }

  // the protective pose at low stiffness (config.falling; until the fall is released or Reset()).
  void FallingCommand(JointCommand* cmd) noexcept {
    JointArray q = stance.pose();
    for (Side s : {Side::kLeft, Side::kRight}) {
      q[static_cast<std::size_t>(ArmJoint(s, 0))] = config.falling.arm_pitch_rad;  // arms forward-down to catch
      q[static_cast<std::size_t>(ArmJoint(s, 1))] = SideSign(s) * config.falling.arm_roll_rad;
    }
    Emit(q, cmd);
    cmd->stiffness.fill(config.falling.stiffness);
    cmd->phase = machine.phase();
    cmd->status = KickStatus::kFalling;
    cmd->diag = diag;
  }

  static bool ValidState(const RobotState& s) noexcept {
    return std::isfinite(s.time_s) && Finite(s.joint_angles_rad) && Finite(s.fsr_n) &&
           s.imu_rpy_rad.allFinite() && s.gyro_rad_s.allFinite();
  }
  // ball and target finite, within config.request.max_abs_m and apart by more than its
  // min_target_distance_m
  bool UsableBallAndTarget(const KickRequest& r) const noexcept {
    const double limit = config.request.max_abs_m;
    const auto in_range = [limit](const Eigen::Vector2d& p) { return p.allFinite() && p.cwiseAbs().maxCoeff() <= limit; };
    return in_range(r.ball_m) && in_range(r.target_m) &&
           (r.target_m - r.ball_m).norm() > config.request.min_target_distance_m;
  }
  bool ValidRequest(const KickRequest& r) const noexcept {
    const int action = static_cast<int>(r.action), mode = static_cast<int>(r.mode), leg = static_cast<int>(r.leg);
    if (action < 0 || action > 3 || mode < 0 || mode > 2 || leg < 0 || leg > 2) return false;
    if (r.action != KickAction::kKick) return true;
    return UsableBallAndTarget(r);
  }

  // A new request in kStand: plan it (a kick may be refused) and start it.
  // leg and strength. With a distance model kAuto kicks precise up to the longest precise kick
  // the model knows in the request's direction; further, strong where the strong kick reaches the
  // request (or further than precise), except where the request lies in a gap between the two
  // ranges nearer (by ratio) to the precise kick's longest. Without one, by
  // config.strong_distance_m.
  KickChoice Choose(const KickRequest& request) const noexcept {
    if (distance.empty()) return machine.Choose(request);
    const Eigen::Vector2d d = request.target_m - request.ball_m;
    const double bearing = std::atan2(d.y(), d.x()), want = d.norm();
    const double precise_longest = distance.LongestDistance(false, bearing);
    const double strong_longest = distance.LongestDistance(true, bearing);
    const double strong_shortest = distance.ShortestDistance(true, bearing);
    constexpr double kNever = std::numeric_limits<double>::infinity();
    if (precise_longest <= 0.0) return strong_longest > 0.0 ? machine.Choose(request, 0.0) : machine.Choose(request);
    if (strong_longest <= precise_longest || want <= precise_longest) return machine.Choose(request, kNever);
    const bool strong = want >= strong_shortest || want / precise_longest > strong_shortest / want;
    return machine.Choose(request, strong ? 0.0 : kNever);
  }

  // Plans the kick for `request` a slice at a time (tracking.slice_ticks): on the first tick its
  // geometry without the foot prediction (KickPlanner::PlanFaces), on the next ones the prediction
  // of that face; where the prediction refuses it, the next face, as Plan() goes on. The plan is
  // for the first tick's ball, leg and strength: a ball that moves meanwhile is followed (or the
  // kick aborted) once the kick is under way, as if it had moved just after the start (starting
  // over on a moved ball, a noisy one 1 cm unfiltered never got planned); a new request id, and
  // the start gate holding the kick (Start: the ball rolls, the robot sways), start over. Where
  // kAuto's strong kick is refused, the precise one is planned the same way (FallsBack). True
  // once `plan` is final (accepted or refused, for predicted_for and predicted_choice); false
  // while the kick waits for it.
  bool PlanSlice(const KickRequest& request, const KickChoice& choice) noexcept {
    if (!predicting || request.id != predicted_for.id) {
      predicted_for = request;
      predicted_choice = choice;
      predicted_first_reason = KickRefusal::kNone;
      fell_back = fall_back_pending = false;
      plan = planner.PlanFaces(request, choice, 0, false, &predicted_first_reason);
    } else if (fall_back_pending) {
      fall_back_pending = false;
      predicted_choice = PreciseInstead(predicted_for, predicted_choice);
      predicted_first_reason = KickRefusal::kNone;
      plan = planner.PlanFaces(predicted_for, predicted_choice, 0, false, &predicted_first_reason);
    } else if (!prediction.Advance(config.tracking.slice_ticks)) {
      return false;
    } else if (planner.FinishPrediction(prediction, &plan)) {
      predicting = false;
      return true;
    } else {
      if (predicted_first_reason == KickRefusal::kNone) predicted_first_reason = KickRefusal::kFeetTooClose;
      plan = planner.PlanFaces(predicted_for, predicted_choice, plan.face_rank + 1, false, &predicted_first_reason);
    }
    if (!plan.accepted() && !fell_back && FallsBack(predicted_for, predicted_choice)) {
      // kAuto's precise kick instead, planned on the next tick (one PlanFaces call a tick)
      fell_back = fall_back_pending = predicting = true;
      return false;
    }
    if (!plan.accepted() && fell_back) ReportPreferred(&predicted_choice);
    predicting = plan.accepted();
    if (predicting) planner.StartPrediction(&plan, &prediction);
    return !predicting;
  }

  // kAuto falls back to the precise kick where the strong kick it chose (the target beyond the
  // precise kick's longest) is refused from the ball: the precise kick's longest is kicked instead
  // (distance_limit kLongest) rather than none. Not the other way round: a strong kick instead of
  // a refused precise one would go several times as far as asked.
  static bool FallsBack(const KickRequest& request, const KickChoice& choice) noexcept {
    return request.action == KickAction::kKick && request.mode == KickMode::kAuto && choice.strong;
  }
  // the precise choice for a request whose strong kick (`refused`, the plan's refusal) was refused;
  // both kept for ReportPreferred
  KickChoice PreciseInstead(const KickRequest& request, const KickChoice& refused) noexcept {
    preferred_choice = refused;
    preferred_refusal = plan.refusal;
    return machine.Choose(request, std::numeric_limits<double>::infinity());
  }
  // where the precise kick is refused too: the strong kick's choice and refusal (the kick the
  // request asked for; the behaviour walks to its placement)
  void ReportPreferred(KickChoice* choice) noexcept {
    plan.refusal = preferred_refusal;
    plan.choice = preferred_choice;
    *choice = preferred_choice;
  }

  KickStatus Accept(const KickRequest& request) noexcept {
    KickChoice choice = Choose(request);
    // balance scenarios: the support foot is given, the other one is the "kicking" leg.
    if (request.action != KickAction::kKick) choice.kick_side = request.support_left ? Side::kRight : Side::kLeft;
    // the ball and target the plan is for
    KickRequest planned = request;
    if (request.action == KickAction::kKick && config.tracking.check && config.tracking.slice_ticks > 0) {
      if (!PlanSlice(request, choice)) {
        outcome.Waiting(request.id, WaitReason::kPlanning);
        return KickStatus::kWaiting;
      }
      planned = predicted_for;
      choice = predicted_choice;
    } else if (request.action == KickAction::kKick) {
      plan = planner.Plan(request, choice);
      if (!plan.accepted() && FallsBack(request, choice)) {
        choice = PreciseInstead(request, choice);
        plan = planner.Plan(request, choice);
        if (!plan.accepted()) ReportPreferred(&choice);
      }
    }
    last_request_id = request.id;
    request_done = true;
    put_down_share = 1.0;
    checked = planned;
    accepted_for = planned;
    moved_refusal = KickRefusal::kNone;
    moved_out_ticks = 0;
    kick_side = choice.kick_side;
    if (request.action == KickAction::kKick) {
      refusal = plan.refusal;
      if (!plan.accepted()) {
        final_status = KickStatus::kUnreachable;
        outcome.Refused(request.id, state_tick, state_time_s);
        return KickStatus::kIdle;
      }
    }
    StartAction(planned, choice);
    final_status = KickStatus::kDone;
    outcome.Started(request.id);
    return KickStatus::kRunning;
  }

  // A fresh action request in kStand: a kick passes the start gate first (waits, or is given
  // up), a balance action starts at once.
  KickStatus Start(const KickRequest& request) noexcept {
    if (request.action == KickAction::kKick) {
      switch (gate.Check(request.id)) {
        case StartGate::Verdict::kWait:
          predicting = false;  // the world moves: plan again once it is still
          outcome.Waiting(request.id, gate.blocking());
          return KickStatus::kWaiting;
        case StartGate::Verdict::kGiveUp:
          predicting = false;
          last_request_id = request.id;
          request_done = true;
          refusal = KickRefusal::kNone;
          final_status = KickStatus::kGaveUp;
          outcome.GaveUp(request.id, gate.blocking(), state_tick, state_time_s);
          return KickStatus::kGaveUp;
        case StartGate::Verdict::kPass: break;
      }
    }
    return Accept(request);
  }

  // Requests and faults that change the action; returns the tick's status.
  KickStatus HandleRequest(const KickRequest& request, bool request_ok, bool joint_fault) noexcept {
    KickStatus status = machine.phase() == Phase::kStand ? KickStatus::kIdle : KickStatus::kRunning;
    if (joint_fault && (machine.phase() == Phase::kStand || machine.aborted())) {
      // a joint stopped following: nothing new starts until Reset() (a request at the gate ends).
      if (machine.phase() == Phase::kStand) {
        status = KickStatus::kAborted;
        outcome.Aborted();
        outcome.Standing(state_tick, state_time_s);
      }
    } else if (joint_fault) {
      // the CoM goes over the other, healthy leg (or the middle for an arm), so the failed leg
      // carries as little weight as possible. (Its put-down keeps the move from the phase's entry:
      // the failed joint is not where it is commanded, and started from the command, a knee gone
      // limp in the swing back let the robot end 3 cm outwards of the healthy sole.)
      machine.Abort();
      const int j = follow.failed_joint();
      const bool left_leg = j >= LegJoint(Side::kLeft, 0) && j < LegJoint(Side::kLeft, kNumLegJoints);
      const bool right_leg = j >= LegJoint(Side::kRight, 0) && j < LegJoint(Side::kRight, kNumLegJoints);
      PlanReturnTo(left_leg ? stance.SoleCenter(Side::kRight) : right_leg ? stance.SoleCenter(Side::kLeft) : stance.Center());
      abort_reason = AbortReason::kJointNotFollowing;
      final_status = KickStatus::kAborted;
      status = KickStatus::kAborted;
      outcome.Aborted();
    } else if (machine.phase() == Phase::kStand) {
      const bool fresh = !request_done || request.id != last_request_id;
      if (request_ok && fresh && request.action != KickAction::kStand) {
        status = Start(request);
      } else if (!request_ok && request.action == KickAction::kKick && fresh) {
        status = KickStatus::kInvalidInput;
      } else if (request_done && request.id == last_request_id) {
        status = final_status;
      }
    } else if (machine.phase() == Phase::kHold && request.action == KickAction::kStand) {
      machine.Abort();
      PlanReturnTo(stance.Center());
      final_status = KickStatus::kDone;
    } else if (request_ok && !machine.aborted() && machine.record().abort_on_bad_request && BallMovedOutOfKick(request)) {
      // before the kick the ball (or target) moved where this kick (its leg, strength and face)
      // can no longer be done: abort into a safe stance instead of kicking the air or the ball
      // off its direction; the refusal says why (the behaviour walks to the ball again)
      status = AbortBeforeKick(AbortReason::kBallMoved);
    } else if (!request_ok && !machine.aborted() && machine.record().abort_on_bad_request) {
      // the ball vanished or went bad before the kick: abort into a safe stance. After the kick
      // (the ball rolling away, perhaps onto the target) the request no longer matters.
      status = AbortBeforeKick(AbortReason::kRequestInvalid);
    }
    return status;
  }

  // Aborts the running action (healthy joints). A foot in the air goes down from where it is
  // commanded now (the move started from the pose at the phase's entry: the foot first jumped back
  // there, rate-limited along no checked path), turning back first where turning in step would
  // pass within the margin of the support foot.
  void AbortMotion() noexcept {
    const bool in_air = machine.FootInAir();
    machine.Abort();
    if (!in_air || machine.record().foot != FootMotion::kToGround) return;
    foot_from = body.CommandedSole(kick_side, limiter.last());
    const double share = planner.PutDownShare(kick_side, foot_from);
    put_down_share = share > 0.0 ? share : 1.0;  // none keeps the margin: in step
  }

  // Aborts the kick before its curve into a safe stance (the CoM back to the middle).
  KickStatus AbortBeforeKick(AbortReason why) noexcept {
    AbortMotion();
    abort_reason = why;
    PlanReturnTo(stance.Center());
    final_status = KickStatus::kAborted;
    outcome.Aborted();
    return KickStatus::kAborted;
  }

  void FillDiagnostics(const EstimatedState& est, const BalanceOutput& out) noexcept {
    diag.zmp_model_m = out.zmp_model;
    diag.zmp_ref_m = out.zmp_ref;
    diag.com_ref_m = out.com_plan;
    diag.com_measured_m = est.com;
    diag.kick_foot_m = foot_target.translation();
    diag.support_foot_m = stance.ground_sole(Other(kick_side)).translation();
    diag.swing_back_m = plan.swing_back;
    diag.num_control_points = plan.curve.num_control_points();
    for (int i = 0; i < plan.curve.num_control_points() && i < 4; ++i) diag.control_points_m[i] = plan.curve.control_point(i);
    diag.contact_m = plan.curve.num_control_points() > 0 ? plan.curve.control_point(plan.curve.num_control_points() - 1)
                                                         : Eigen::Vector3d::Zero();
    diag.replans = plan.replans;
    diag.contact_speed_mps = plan.contact_speed_mps;
    diag.kick_ticks = plan.choice.num_points;
    diag.face_normal_rad = plan.face_normal_rad;
    diag.ball_along_kick_m = plan.ball_along_kick_m;
    diag.aim_offset_rad = plan.aim_offset_rad;
    diag.predicted_feet_gap_m = plan.predicted_gap_m;
  }

  JointCommand Tick(const RobotState& state, const KickRequest& request) noexcept {
    JointCommand cmd;
    cmd.tick = state.tick;
    cmd.stiffness.fill(1.0);
    if (!ValidState(state)) {
      // hold the last command; the machine does not advance; the body is not known to be still.
      Emit(limiter.last(), &cmd);
      cmd.phase = machine.phase();
      cmd.status = KickStatus::kInvalidInput;
      cmd.diag = diag;
      outcome.Fill(&cmd);
      cmd.motion_stable = stability.Update(false, 0.0, 0.0);
      return cmd;
    }
    ++tick;  // the plan's clock runs with the state machine: held (invalid) ticks do not count
    state_tick = static_cast<std::int64_t>(state.tick);
    state_time_s = state.time_s;
    // the gate sees every tick's gyro and the ball of every request in range (any action)
    const bool ball_seen = request.ball_m.allFinite() && request.ball_m.cwiseAbs().maxCoeff() <= config.request.max_abs_m;
    const Eigen::Vector2d seen = ball_seen ? request.ball_m : Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    gate.Observe(state.gyro_rad_s, seen);
    ball_filter.Observe(seen);
    // the request with the ball to plan for (BallFilter: moved only when the ball moved)
    KickRequest perceived = request;
    if (ball_seen) perceived.ball_m = ball_filter.ball();
    const Support support =
        falling ? Support::kBoth : machine.FootInAir() ? Stance::Only(Other(kick_side)) : Support::kBoth;
    const EstimatedState& est = estimator.Update(state, support, body.torso_yaw());
    diag.zmp_measured_m = est.cop;
    if (estimator.falling()) {
      falling = true;
      outcome.Aborted();  // a running or waiting action ends when the robot is up again
      FallingCommand(&cmd);
      outcome.Fill(&cmd);
      cmd.motion_stable = stability.Update(false, 0.0, 0.0);
      return cmd;
    }
    if (falling) Recover();
    const bool joint_fault = follow.Check(state.joint_angles_rad) >= 0;
    diag.joint_error_rad = follow.max_error_rad();
    const bool request_ok = ValidRequest(perceived);
    KickStatus status = HandleRequest(perceived, request_ok, joint_fault);
    if (request_ok && perceived.ball_m.allFinite() && perceived.target_m.allFinite() &&
        (perceived.target_m - perceived.ball_m).norm() > config.request.min_target_distance_m && !PlanFrozen()) {
      last_good_request = perceived;  // the last request whose ball and target are usable
    }
    const KickRequest& plan_request = last_good_request;


    // the phase's record says whether the lifted leg is free (a counterweight: the lift hold)
    const PhaseRecord& record = machine.record();
    const BalancePolicy policy{machine.Holds(record.stabilise), machine.Holds(record.arms), machine.FootInAir(),
                               machine.Holds(record.leg_free), kick_side, body.torso_yaw(),
                               !machine.FootInAir() && follow.failed_joint() < 0};
    const BalanceOutput out = balance.Step(tick, est, policy);
    UpdateFootTarget(plan_request);
    JointArray q = limiter.last();
    q[Index(JointId::kHeadYaw)] = 0.0;
    q[Index(JointId::kHeadPitch)] = 0.0;
    balance.Arms(policy, est, out, &q);
    const bool reached = body.Solve(out.com_target, kick_side, machine.FootInAir(), foot_target, &q);
    if (!reached && machine.phase() == Phase::kKick) diag.ik_clamped = true;
    balance.ReactArms(&q);
    balance.ReactLeg(policy, est, out, &q);
    Emit(q, &cmd);
    FillDiagnostics(est, out);

    cmd.phase = machine.phase();
    cmd.phase_progress = machine.progress();
    cmd.kick_left = kick_side == Side::kLeft;
    cmd.strong = machine.choice().strong;
    cmd.expected_distance_m = plan.expected_distance_m;
    cmd.distance_limit = plan.distance_limit;
    cmd.diag = diag;
    if (machine.Next(Ready(est))) {
      if (machine.phase() == Phase::kStand) {
        status = final_status;
        outcome.Standing(state_tick, state_time_s);
      } else {
        OnPhaseEntry(plan_request, out.com_target);
      }
    }
    cmd.status = status;
    outcome.Fill(&cmd);
    cmd.motion_stable = stability.Update(machine.phase() == Phase::kStand, est.com_velocity.head<2>().norm(),
                                         state.gyro_rad_s.norm());
    return cmd;
  }
};

KickEngine::KickEngine(const KickEngineConfig& config, const std::string& urdf_path)
    : impl_(std::make_unique<Impl>(config, urdf_path)) {}

KickEngine::KickEngine(const KickEngineConfig& config, const std::string& urdf_path,
                       const std::string& region_table_path)
    : impl_(std::make_unique<Impl>(config, urdf_path)) {
  impl_->regions = LoadKickRegionTable(region_table_path);
}

KickPlacement KickEngine::NearestPlacement(const KickRequest& request) const noexcept {
  KickPlacement out;
  KickRequest r = request;
  r.action = KickAction::kKick;
  const KickChoice choice = impl_->Choose(r);
  const Eigen::Vector2d d = r.target_m - r.ball_m;
  out.bearing_rad = std::atan2(d.y(), d.x());
  out.strong = choice.strong;
  out.leg = choice.kick_side;
  out.placement = r.ball_m;
  if (!impl_->planner.NearestAccepted(r, choice, &out.placement)) out.status = PlacementStatus::kNoKick;
  return out;
}

bool KickEngine::Accepts(const KickRequest& request) const noexcept {
  KickRequest r = request;
  r.action = KickAction::kKick;
  if (!impl_->ValidRequest(r)) return false;  // what Tick() answers with kInvalidInput
  return impl_->planner.Plan(r, impl_->Choose(r)).accepted();
}

void KickEngine::SetDistanceModel(const KickDistanceModel& model) noexcept {
  impl_->distance = model;
  impl_->planner.SetDistanceModel(impl_->distance.empty() ? nullptr : &impl_->distance);
}

const KickDistanceModel& KickEngine::distance_model() const noexcept { return impl_->distance; }

void KickEngine::SetRegionTable(const KickRegionTable& table) noexcept { impl_->regions = table; }

KickPlacement KickEngine::Placement(double bearing_rad, KickMode mode, KickLeg leg) const noexcept {
  KickPlacement p = impl_->planner.Placement(bearing_rad, mode, leg, impl_->regions);
  if (p.status == PlacementStatus::kOk) p.duration_s = impl_->machine.KickDuration(p.kick_ticks + impl_->planner.FootLagTicks());
  return p;
}

KickEngine::~KickEngine() = default;

JointCommand KickEngine::Tick(const RobotState& state, const KickRequest& request) noexcept {
  JointCommand cmd = impl_->Tick(state, request);
  impl_->limiter.LimitStiffness(&cmd.stiffness);
  return cmd;
}

void KickEngine::Reset(bool keep_last_command) noexcept { impl_->ResetState(keep_last_command); }
const JointArray& KickEngine::StandPose() const noexcept { return impl_->stance.pose(); }
const Eigen::Isometry3d& KickEngine::StandTorsoPose() const noexcept { return impl_->stance.torso(); }
double KickEngine::com_height_m() const noexcept { return impl_->balance.preview().config().com_height_m; }
const KickEngineConfig& KickEngine::config() const noexcept { return impl_->config; }
const RobotModel& KickEngine::model() const noexcept { return impl_->model; }

}  // namespace naokick

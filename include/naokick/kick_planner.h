#pragma once
/// @file kick_planner.h
/// The geometry and timing of one kick, as data: which leg, which face of the foot meets the
/// ball and how far the foot turns for it, where on the foot the ball is struck, the swing-back
/// point, the Bézier kick curve with its follow-through, and the curve's time law. Planning
/// reads the stance, the model and the IK only: it changes nothing in the engine.

#include <array>
#include <cstdint>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naokick/bezier_curve.h"
#include "naokick/bezier_planner.h"
#include "naokick/easing.h"
#include "naokick/joints.h"
#include "naokick/kick_distance.h"
#include "naokick/kick_request.h"
#include "naokick/kick_placement.h"
#include "naokick/kick_state_machine.h"
#include "naokick/stance.h"
#include "naokick/whole_body_ik.h"

namespace naokick {

struct KickEngineConfig;
class FootPrediction;

/// One kick's plan, in the kick's ground frame [m, rad, s].
struct KickPlan {
  static constexpr int kTimingSamples = 40;

  KickChoice choice;                 ///< leg, strength, control points, kick ticks
  KickRefusal refusal = KickRefusal::kNone;
  double face_normal_rad = 0.0;      ///< striking face's outward normal in the sole frame (0 toe, π heel, ±π/2 sides)
  double foot_yaw_rad = 0.0;         ///< yaw of the kicking foot during swing back and kick
  Eigen::Vector3d strike_offset = Eigen::Vector3d::Zero();  ///< strike point in the sole frame
  double follow_through_m = 0.0;     ///< the curve ends this far past the contact point
  Eigen::Vector3d swing_back = Eigen::Vector3d::Zero();     ///< strike point at the swing-back point (P0)
  /// FootMove::position_share of the swing back: 1 (the foot turns in step with its move), or
  /// KickPlanner::kSwingBackPositionShare where turning in step would take it within the margin
  /// of the support foot (KickPlanner::SwingBackShare); −1 where neither keeps it (Plan() refuses
  /// such a plan; a FootMove treats a share ≤ 0 as 1)
  double swing_back_position_share = 1.0;
  /// FootMove::rotation_share of the return from the curve's end to the lifted neutral pose: 1
  /// (turning in step), or KickPlanner::kReturnRotationShare where that would take the foot within
  /// the margin of the support foot: it turns back first (KickPlanner::ReturnShare)
  double return_rotation_share = 1.0;
  BezierCurve curve;                 ///< strike point's path from P0 through the ball
  /// time_s[i]: time the kicking leg needs at kick_speed_fraction of its joints' velocity limits
  /// from C(0) to C(i / kTimingSamples); followed when `time_scaled`.
  std::array<double, kTimingSamples + 1> time_s{};
  bool time_scaled = false;
  /// Curve parameter t* where the strike point reaches the ball: the first t whose strike
  /// point lies on or past the plane through the contact point c = ball − r·d normal to the
  /// kick direction d (the t closest to it if the curve stops short); set by Time().
  double contact_parameter = 1.0;
  /// How long the strike point takes along the whole curve [s]: the kick phase lasts
  /// ⌈kick_time_s / Δt⌉ ticks (choice.num_points) and reaches the curve's end at kick_time_s.
  double kick_time_s = 0.0;
  /// Distance control (set by Time()): the ball→target distance asked for [m], the foot speed
  /// at contact chosen for it [m/s] (0: not controlled), the rest distance the model expects
  /// for the planned contact speed [m] (0 without a model), and the limit the request ran into.
  double requested_distance_m = 0.0;
  double target_contact_speed_mps = 0.0;
  double expected_distance_m = 0.0;
  DistanceLimit distance_limit = DistanceLimit::kUncontrolled;
  /// How far along d the ball lies from the geometric placement of the plan's leg and foot yaw
  /// [m] (KickPlanner::BallAlongKick): what the distance model scales the launch by. Set by Time().
  double ball_along_kick_m = 0.0;
  /// Planned speed of the strike point along d at t* [m/s]: (C(t*+h) − C(t*−h))·d over the
  /// time the kick phase takes between the two, for its length and time law; on a raised path
  /// (lift_slope > 0), which turns upward at t_l = lift_parameter, the speed it arrives with:
  /// along the last timing step, (C(t_l) − C(t_l − 1/kTimingSamples))·d over its time (the
  /// first step where t_l = 0); h = 0.02.
  /// Set by Time().
  double contact_speed_mps = 0.0;
  /// Rise of the strike point per metre it travels along the kick direction d past the plane
  /// through `lift_from_m` normal to d [m/m]; 0: the curve as planned. Set by Time():
  /// distance.LiftSlope(strong) under distance control (where the leg reaches the raised path), else
  /// 0. StrikePoint() applies it.
  double lift_slope = 0.0;
  /// The rise ends this high [m]: at the curve's end, or lower where the leg reaches only
  /// 3/4, 1/2 or 1/4 of that rise (Time()); 0 without a rise.
  double lift_max_m = 0.0;
  /// Curve parameter where the rise starts: the last timing sample i/kTimingSamples at or
  /// before contact_parameter (at most one sample, 2-5 mm, before the contact plane).
  double lift_parameter = 1.0;
  Eigen::Vector2d lift_from_m = Eigen::Vector2d::Zero();  ///< C(lift_parameter) on the ground [m]
  Eigen::Vector2d lift_dir = Eigen::Vector2d::UnitX();    ///< d, unit
  /// times the plan was made again for a ball or target that had moved (more than 0.1 mm) since
  /// the plan before: swing-back points and the kick curve follow the latest ball. Plan() makes
  /// the first plan, 0 re-plans; UpdateSwingBack() and StartCurve() count one each time they see
  /// a moved ball or target, none for an unmoved one.
  int replans = 0;
  bool have_request = false;                                 ///< ball/target below are set
  Eigen::Vector2d planned_ball = Eigen::Vector2d::Zero();    ///< ball of the last planning step
  Eigen::Vector2d planned_target = Eigen::Vector2d::Zero();  ///< target of the last planning step
  /// The face's turn from the target direction d [rad], counter-clockwise: the face, the contact
  /// point c = ball − r·d_a, the foot yaw and the curve are planned along d_a = R(aim_offset_rad)·d,
  /// so that the ball, which the foot drags towards its motion where the calibration measured a
  /// one-sided bias, leaves along d. Set by Plan() from the region table's entry for the bearing
  /// (KickRegionEntry::aim_offset_rad, the table's leg and speed-controlled kicks only), or from
  /// AimConfig's fixed probe, 0 otherwise; plus the distance model's bias trim for the face
  /// (KickPlanner::BiasTrimFor). Kept for the kick's later planning steps.
  double aim_offset_rad = 0.0;
  /// planned_target − planned_ball turned by aim_offset_rad: the offset the face is planned along [m].
  Eigen::Vector2d AimedOffset() const noexcept {
    return Eigen::Rotation2Dd(aim_offset_rad).toRotationMatrix() * (planned_target - planned_ball);
  }

  // the swing-back point's inputs, so an unchanged ball and direction reuse it
  bool swing_back_valid = false;
  Eigen::Vector2d swing_back_ball = Eigen::Vector2d::Zero();
  Eigen::Vector2d swing_back_dir = Eigen::Vector2d::Zero();
  Eigen::Vector3d swing_back_f = Eigen::Vector3d::Zero();   ///< P0 in the frame turned by −foot yaw
  Eigen::Vector3d swing_back_cached = Eigen::Vector3d::Zero();  ///< P0 as planned for that ball
  double swing_back_share_cached = 1.0;                          ///< its position share

  /// The smallest gap between the kicking foot's outline, as the servos are predicted to move it
  /// from the swing back to after the return, and the support foot's [m]
  /// (KickPlanner::PredictedFootGap; +∞ when not predicted). Set by Plan() with tracking.check.
  double predicted_gap_m = std::numeric_limits<double>::infinity();
  /// The same gap for the commanded joints the prediction drives the servos with (FK of the
  /// engine's commands: the whole-body IK and the output limiter) [m].
  double commanded_gap_m = std::numeric_limits<double>::infinity();
  /// The ticks the prediction timed the level and the raised return for (FootGaps; 0: not
  /// predicted). The engine's return takes at least as long: timed again when it starts, from
  /// the joints of then, it came out up to 3 ticks shorter, and the foot swung in ahead of the
  /// flight the check had passed (a heel kick to −150° from (−0.15, 0.05): 5.5 mm from the
  /// support foot instead of 11.3 mm).
  int predicted_return_ticks = 0;
  int predicted_raised_return_ticks = 0;
  /// The rank of the face Plan() took among the faces it tries, best first (−1: none).
  int face_rank = -1;

  bool accepted() const noexcept { return refusal == KickRefusal::kNone; }
};

class KickPlanner {
 public:
  KickPlanner(const KickEngineConfig& config, const Stance& stance, const WholeBodyIK& body,
              const std::array<JointLimits, kNumJoints>& limits);

  /// A new kick for `request` with leg and strength `choice`: refused if the ball touches a
  /// foot; else the strike faces whose normal the foot yaw turns along the kick direction (to the
  /// best-ranked face's bound: a face that stays further off would send the ball off by about as
  /// much) are tried best first and the first whose curve keeps the gap
  /// to the support foot, whose swing back and return keep it too (turning first or arriving first
  /// where in step would not, KickPlan::swing_back_position_share, return_rotation_share), whose
  /// swing back keeps the foot's outline off the ball's ground disk (at 101 poses; else
  /// kBallInSwingPath), and whose
  /// swing-back point (WholeBodyIK::LegReaches: FK of the IK answer within 5 mm) and curve (at 101
  /// evenly spaced parameters, within 1 mm) the kicking leg reaches (the torso over the support foot,
  /// turned by half the foot yaw) is taken. Faces, yaw, contact and curve are planned along the
  /// kick direction turned by AimOffsetFor() (KickPlan::aim_offset_rad; 0 without an aimed table).
  KickPlan Plan(const KickRequest& request, const KickChoice& choice) const noexcept;

  /// Plan() from the face of rank `first_face` on (KickPlan::face_rank), with the foot
  /// prediction (`predict`) or without it: then the first face that passes every other check is
  /// taken, and the caller predicts it (StartPrediction) and goes on from the next rank where the
  /// prediction refuses it. `first_reason` (in and out) is the reason the best-ranked face so far
  /// failed for (kNone: none failed yet); a refused plan's refusal is it (kOutOfReach if kNone).
  /// Plan(r, c) is PlanFaces(r, c, 0, true) from kNone.
  KickPlan PlanFaces(const KickRequest& request, const KickChoice& choice, int first_face, bool predict,
                     KickRefusal* first_reason) const noexcept;
  /// Starts the foot prediction of a new plan, as PredictionKeepsGap() runs it: `plan` timed from
  /// the stand pose (Time()) and `prediction` started from there with the CoM over the support
  /// sole; the plan's predicted fields reset. Run it with FootPrediction::Advance().
  void StartPrediction(KickPlan* plan, FootPrediction* prediction) const noexcept;
  /// The done `prediction`'s gaps and return ticks into `plan`; true if the predicted gap is at
  /// least tracking.min_gap_m.
  bool FinishPrediction(const FootPrediction& prediction, KickPlan* plan) const noexcept;

  /// Whether the kick `current` can still be done for `request` (its ball or target moved since
  /// the plan): Plan()'s checks for the kept leg, strength and face alone, worked out in
  /// `scratch` (`current` is not changed), except the swing back's ball clearance (the swing back
  /// is under way and follows the ball). kNone: it can; else the reason Plan() would refuse that
  /// face for (kOutOfReach also where the foot yaw cannot turn the face along the new direction,
  /// kInvalidRequest for a non-finite ball or target, or a target on the ball).
  KickRefusal Recheck(const KickRequest& request, const KickPlan& current, KickPlan* scratch) const noexcept;

  /// The swing-back point for the latest ball (reused while ball and direction stay within
  /// 0.1 mm; a moved one counts a re-plan, KickPlan::replans); the face is kept. False (plan
  /// unchanged) for a non-finite request.
  bool UpdateSwingBack(const KickRequest& request, KickPlan* plan) const noexcept;

  /// The kick curve from the latest ball, starting where the strike point of the kicking sole
  /// at `foot_sole` is now (for the latest ball's strike offset); counts a re-plan if the ball
  /// or target moved since the plan before (KickPlan::replans).
  bool StartCurve(const KickRequest& request, const Eigen::Isometry3d& foot_sole, KickPlan* plan) const noexcept;

  /// The distance model Time() controls the kick's speed with (nullptr: none; not owned).
  void SetDistanceModel(const KickDistanceModel* model) noexcept { distance_ = model; }

  /// The further turn of `face` for `request` [rad]: −KickDistanceModel::DirectionBias of the
  /// kick's strength, face and bearing at the speed command it will get (distance.foot_speed_mps,
  /// else FootSpeedFor the requested distance, the ball at the tables' reference) and for where the
  /// ball lies from the face's geometric placement (GeometricPlacement along the unturned target
  /// direction d: u along d, v to its left, the frame tools/calibrate_distance.py fits in) (aim.correct_bias,
  /// a distance model with a table there, the default leg only, a left-leg kick towards b asked as the
  /// mirror image of the right-leg one towards −b; else 0), limited so that the face
  /// needs no more foot yaw than max_foot_yaw_rad (never further past it than unturned). TryFace() adds it to
  /// AimOffsetFor (KickPlan::aim_offset_rad) for a face accepted without it, and keeps the face
  /// without it where the face so turned is refused: the trim neither refuses a kick nor accepts one.
  double BiasTrimFor(const KickRequest& request, double face, const KickChoice& choice) const noexcept;
  /// The region table whose aim offsets Plan() turns the face by (KickRegionEntry::aim_offset_rad);
  /// nullptr (the default): none. Not owned; it must outlive the planner or be reset.
  void SetRegionTable(const KickRegionTable* table) noexcept { regions_ = table; }

  /// The curve's time law for the kicking leg from `torso` with the shared hip yaw-pitch at
  /// `hip_yaw_pitch_rad`: Δτ_i = max_j |q_j(t_{i+1}) − q_j(t_i)| / (η v_j) over the curve
  /// sampled at t_i = i/K through the leg IK, η = kick_speed_fraction. A strong kick lasts
  /// max(kick_strong_s/Δt, ⌈Στ/Δt⌉) ticks (at most KickEngineConfig::max_kick_ticks) and follows τ; a precise one keeps
  /// its points and t = k / points.
  /// With distance control (a model for the strength, or distance.foot_speed_mps > 0) both
  /// strengths follow a speed profile along the curve's arc length s instead: the strike point
  /// accelerates uniformly to the contact speed v_c (v = v_c·√(s/s_a), s_a = s_c − cruise
  /// before contact; on a raised path from where its rise starts), keeps v_c until s_c + v_c·foot_lag + 5 mm, then slows (v = v_c·
  /// max(0.3, √((L − s)/(L − s_d)))); each step lasts max(Δs/v, the joints' Δτ_i). v_c comes
  /// from the model for |target − ball| (KickDistanceModel::FootSpeedFor). Under distance
  /// control the strike point also rises from the contact on (distance.lift_slope, StrikePoint());
  /// the joints' Δτ_i are those of the raised path, the speed profile is along the planned curve;
  /// where the leg does not reach every raised sample (WholeBodyIK::LegReaches) the rise ends
  /// lower (KickPlan::lift_max_m), or the path stays level.
  void Time(const Eigen::Isometry3d& torso, double hip_yaw_pitch_rad, KickPlan* plan) const noexcept;

  /// The strike point at curve parameter `t` [m]: C(t), raised by min(lift_max_m, lift_slope·
  /// max(0, (C(t) − lift_from_m)·d)) (KickPlan::lift_slope; exactly C(t) when it is 0).
  static Eigen::Vector3d StrikePoint(const KickPlan& plan, double t) noexcept;

  /// Curve parameter t at the fraction `f` of the kick phase (the inverse of the time law).
  static double CurveParameter(const KickPlan& plan, double f) noexcept;

  /// Fraction of the kick phase at curve parameter `t` (the time law: t for a precise kick,
  /// time_s(t) / time_s(1) when time-scaled, linear between the samples).
  static double PhaseFraction(const KickPlan& plan, double t) noexcept;

  /// The time law of a point-to-point foot move (FootMove::time_s) such that no leg joint moves
  /// faster than kick_speed_fraction f × its velocity limit v_j: the whole-body IK (a copy of the
  /// engine's, from its torso now, `q` its last command; the CoM target kept) solves the move at
  /// the path samples s_i = i / FootMove::kSamples, and sample interval i lasts
  /// max(T / kSamples, n_{i−1}, n_i, n_{i+1}), T = `nominal_s`, n_i = max_j |q_j(s_i) − q_j(s_{i−1})| / (f v_j)
  /// (a neighbour's rate too: between two samples the rate may peak at a kink of q(s), e.g. where
  /// the torso yaw reaches its bound; n_1 on its own). With `catch_up`, n_1 also takes each joint
  /// from q_j to q_j(s_0): after a kick whose end lay beyond reach, the IK's answer at the move's
  /// start is not the command. In all at most kMaxMoveS (then scaled down uniformly). The IK is a
  /// copy of `from_body` (the planner's, the engine's own, when null): PredictedFootGap passes its
  /// predicted one, whose torso has turned and shifted for the kick by then.
  void TimeMove(Side kick_side, const Eigen::Vector2d& com_target, const JointArray& q, bool catch_up,
                double nominal_s, FootMove* move,
                const WholeBodyIK* from_body = nullptr) const noexcept;
  static constexpr double kMaxMoveS = 1.0;
  /// `move`, timed by TimeMove() for `nominal_ticks` ticks, in whole ticks: at least
  /// nominal_ticks (half a tick more than that is not worth one), its time law scaled to fill
  /// them. Returns the ticks (the engine stretches the phase to them).
  int FitToTicks(int nominal_ticks, FootMove* move) const noexcept;
  /// Ticks the kicking foot's command holds the curve's end for the servos' lag,
  /// ⌈distance.foot_lag_s / Δt⌉: the servos follow the commanded foot about foot_lag_s late, so
  /// when the command reaches the curve's end the real foot is still on its way through the ball
  /// (a heel kick strikes in the phase's last ticks); started at once, the return swept the foot
  /// sideways while its heel was still on the slow ball and dragged it (the ±150° heel kicks erred
  /// ~40° with every link mass +2 % or the faster phase split, instead of ~8°).
  int FootLagTicks() const noexcept;
  /// Ticks of the kick phase of the timed `plan`: the curve's (choice.num_points) and the lag's.
  int KickPhaseTicks(const KickPlan& plan) const noexcept { return plan.choice.num_points + FootLagTicks(); }

  /// The smallest gaps [m] between the kicking foot's outline and the support foot's, for the real
  /// foot as predicted (`predicted_m`) and for the commanded one (`commanded_m`), from the swing
  /// back of the timed `plan` (Time()) to tracking.settle_s after the return; +∞ for an untimed
  /// plan. Tick by tick: the engine's command (a copy of its whole-body IK with the CoM target
  /// `com_target`, an OutputLimiter from `start_q`; the swing back and the return timed as the
  /// engine times them, TimeMove() and FitToTicks(), the return both level and raised over the
  /// ball; the curve at its time law, its end held for FootLagTicks()), acting tracking.delay_s
  /// later and held over its tick; each joint of the kicking leg as the torque-limited servo of
  /// FootTrackingConfig, the leg's joints moving as one body, M q̈ = sat(k (q_c − q)) − b q̇ + τ_g
  /// (implicit Euler in springs and dampers at 1 ms; M the joint-space inertia of the links the
  /// leg moves, RobotModel::ChainInertia, plus the armature, and τ_g from
  /// RobotModel::LoadOnJoint, every 5 ticks: the shank and foot swing with the hip pitch and the
  /// knee together; the hip yaw-pitch also turning the body above the support hip), the support
  /// leg following its command less its give (τ_all − τ)/k, all at rest at the lifted neutral
  /// pose first; the sole where the joints put it (WholeBodyIK::CommandedSole, the support sole on
  /// the ground). The kick phase is timed again where it begins, from the predicted torso and hip
  /// yaw-pitch, as the engine times it (Time()), and the moves from the predicted whole-body IK. At a sharp bend or stop the saturated servos carry the foot past its path (in
  /// kick_sim 12 mm inside the commanded path in a heel kick to 150°, more than the planned 1 cm
  /// margin).
  struct FootGaps {
    double predicted_m = std::numeric_limits<double>::infinity();
    double commanded_m = std::numeric_limits<double>::infinity();
    /// the ticks the level and the raised return took (FitToTicks)
    int return_ticks = 0;
    int raised_return_ticks = 0;
  };
  FootGaps PredictedFootGap(const KickPlan& plan, const Eigen::Vector2d& com_target, const JointArray& start_q) const noexcept;
  /// For a new plan (tracking.check): `plan` timed from the stand pose (Time()) and its
  /// PredictedFootGap() from the stand pose with the CoM over the support sole, kept in
  /// KickPlan::predicted_gap_m and commanded_gap_m; true if the predicted gap is at least
  /// tracking.min_gap_m (or the check is off).
  bool PredictionKeepsGap(KickPlan* plan) const noexcept;
  /// Whether the kicking foot's outline (bezier.foot_size_m about foot_center_m, mirrored for
  /// the left foot) keeps `clearance_m` [m] from the ball (a circle of ball_radius_m, in the
  /// plane) at the poses move.At(k / samples), k = 1..samples, the ball rolling on from `ball` at
  /// `ball_velocity` [m/s] to where it is at the move's time law (FootMove::time_s). False for a
  /// non-finite ball.
  bool MoveClearsBall(Side side, const FootMove& move, const Eigen::Vector2d& ball,
                      const Eigen::Vector2d& ball_velocity, double clearance_m, int samples) const noexcept;

  /// The swing back's FootMove::position_share where the foot, turning in step with its move,
  /// would come within the margin of the support foot: the sole reaches the swing-back point at
  /// 2/3 of the move and turns to the foot yaw over all of it, so it leaves the support foot
  /// before it is fully turned. (Turning in step, the toe or heel of the yawed foot swept
  /// towards the support foot: 66 of 301 sampled plans came within the margin, to 6.95 mm;
  /// kick_planner_geometry_test.)
  static constexpr double kSwingBackPositionShare = 2.0 / 3.0;
  /// The swing back as the engine moves it: from the lifted neutral sole to the sole whose
  /// strike point is at `strike` (the plan's foot yaw), at FootMove::position_share `share`
  /// and the nominal time law (no times: the path only).
  FootMove SwingBackMove(const KickPlan& plan, const Eigen::Vector3d& strike, double share) const noexcept;
  /// Whether `move` keeps bezier.support_margin_m [m] between the kicking and the support sole's
  /// outlines (bezier.foot_size_m about foot_center_m, mirrored for the left foot, projected on the
  /// ground; convex::Gap) at kSwingBackGapSamples + 1 poses, its ends included.
  bool MoveKeepsGap(Side kick_side, const FootMove& move) const noexcept;
  /// The position share of a swing back to `strike` that keeps the margin: 1 if turning in step
  /// does, else kSwingBackPositionShare if that does, else −1 (none).
  double SwingBackShare(const KickPlan& plan, const Eigen::Vector3d& strike) const noexcept;
  /// The return's FootMove::rotation_share where turning in step would come within the margin:
  /// the foot turns back to the neutral yaw by 2/3 of the move, at the far end of it first (the
  /// mirror of the swing back's).
  static constexpr double kReturnRotationShare = 2.0 / 3.0;
  /// The return as planned: from the sole at the curve's end to the lifted neutral sole, at
  /// FootMove::rotation_share `share`, nominal time law (the engine starts it where the command
  /// is after the kick phase, and raises it over a ball still in the way).
  FootMove ReturnMove(const KickPlan& plan, double share) const noexcept;
  /// The rotation share of the return that keeps bezier.support_margin_m to the support sole
  /// (MoveKeepsGap): 1 if turning in step does, else kReturnRotationShare if that does, else −1
  /// (none).
  double ReturnShare(const KickPlan& plan) const noexcept;
  static constexpr int kSwingBackGapSamples = 100;

  /// The rotation share of an aborted kick's put-down from the sole pose `from` (in the air) straight
  /// to its ground pose that keeps bezier.support_margin_m to the support sole (MoveKeepsGap): 1 if
  /// turning in step does, else kReturnRotationShare (turned back first) if that does, else −1
  /// (none; also for a non-finite `from`).
  double PutDownShare(Side kick_side, const Eigen::Isometry3d& from) const noexcept;

  /// Ticks of a kick phase that lasts `kick_time_s`: ⌈kick_time_s / Δt⌉ in [1, max_kick_ticks].
  int TicksFor(double kick_time_s) const noexcept;

  /// The kicking sole whose strike point is at `strike`, turned by the plan's foot yaw.
  static Eigen::Isometry3d SoleAtStrike(const KickPlan& plan, const Eigen::Vector3d& strike) noexcept;

  /// Where the ball should lie for a kick along `bearing_rad` with strength `mode` (kAuto:
  /// precise) and leg `leg` (kAuto: left for bearings in (0, π), else right). The geometric
  /// placement: the striking face the planner ranks best for the direction d, its strike point on
  /// the lifted neutral foot turned by the foot yaw, moved along d by approach_m and the ball
  /// radius (the contact lies approach_m ahead of the neutral strike point, so the foot meets the
  /// ball at speed; KickPlacement::geometric). Where the kick's speed is controlled (a distance
  /// model, or distance.foot_speed_mps > 0: the table was measured at speed commands, and a kick
  /// at full speed aims differently) and the table covers the bearing (RegionFor,
  /// at most kRegionGapRad from a calibrated bearing, measured with the default leg: another leg
  /// gets neither shift nor region) the placement is shifted from there by the
  /// calibrated shift (kick frame), into the region measured in kick_sim. If Plan()
  /// refuses a kick from there, the nearest accepted position on rings of kPlacementStepM up to
  /// kPlacementSearchM around it. The region: the table's polygon (kick frame, from the geometric
  /// placement) in the robot frame, where it holds the disk of kMinRegionHalfM around the placement
  /// and covers kMinRegionAreaM2 (ClaimsRegion: a ball placed within 2 cm lies inside) and the ring
  /// search did not move the placement, else none.
  KickPlacement Placement(double bearing_rad, KickMode mode, KickLeg leg, const KickRegionTable& table) const noexcept;

  /// The geometric placement for a kick along the unit direction `d` with the kicking leg
  /// `side`, the foot turned by `foot_yaw_rad` (Placement()'s for its best face): the strike
  /// point of the lifted neutral foot, turned, moved along d by kPlacementApproachM and the ball
  /// radius [m].
  Eigen::Vector2d GeometricPlacement(Side side, double foot_yaw_rad, const Eigen::Vector2d& d) const noexcept;
  /// u = (b − p_g)·d [m]: how far along the kick direction d the plan's ball b lies from the
  /// geometric placement p_g of its leg and foot yaw. The launch for a speed command depends on it
  /// (KickDistanceTable::LaunchFactor); 0 for a plan without a direction.
  double BallAlongKick(const KickPlan& plan) const noexcept;

  /// The ball position nearest `request.ball_m` (rings of kPlacementStepM up to
  /// kPlacementSearchM, nearest first) from which Plan() accepts the same kick: the same
  /// target offset (direction and distance) and `choice`. False when none is within reach.
  bool NearestAccepted(const KickRequest& request, const KickChoice& choice, Eigen::Vector2d* ball) const noexcept;

  static constexpr double kPlacementApproachM = 0.02;
  static constexpr double kPlacementStepM = 0.005;
  static constexpr double kPlacementSearchM = 0.08;
  static constexpr double kRegionGapRad = 0.27;  // 15.5°: calibrations every 15° or finer

 private:
  friend class FootPrediction;  // the prediction's slices read the planner's model and stance
  bool Geometry(const KickRequest& request, bool with_curve, KickPlan* plan) const noexcept;
  /// Rings of kPlacementStepM around request->ball_m up to kPlacementSearchM, nearest first, the
  /// target moved with the ball: the first position Plan() accepts (request and plan set to it).
  bool SearchRings(const KickChoice& choice, KickRequest* request, KickPlan* plan) const noexcept;
  /// The planning frame F of the plan's face for the request's kick direction `d` (the world
  /// turned by −foot yaw): sets the plan's foot yaw and strike offset as Geometry() does.
  struct FaceFrame {
    Eigen::Isometry3d to_f;
    Eigen::Matrix2d back;  ///< world → F in the plane
    Eigen::Vector2d ball_f, target_f;
  };
  FaceFrame SetFace(const KickRequest& request, const Eigen::Vector2d& d, KickPlan* plan) const noexcept;
  /// The follow-through Geometry() gives the kick curve of `plan`'s face and yaw [m].
  double FollowThrough(const KickPlan& plan) const noexcept;
  /// Whether the leg reaches the end of the kick curve of the plan's face (the contact point
  /// plus the follow-through, where BuildKickCurve ends every curve): a necessary condition of
  /// Plan()'s reach check, without the swing-back search and the curve.
  bool CurveEndReaches(const KickRequest& request, KickPlan* plan) const noexcept;
  /// The ball's disk [m] touches a standing foot's outline.
  bool BallOnFoot(const Eigen::Vector2d& ball) const noexcept;
  /// The foot yaw turns the face with outward normal `face` [rad, sole frame] along the kick
  /// bearing [rad] to within the best face's bound (face_miss_bound_rad_).
  bool FaceTurnsAlong(double face, double bearing) const noexcept;
  /// Plan()'s checks for one face (leg and strength of plan->choice; the swing back's ball
  /// clearance only with `swing_back_ball`): kNone and the plan filled in, or the first check it fails.
  KickRefusal TryFace(const KickRequest& request, double face, bool swing_back_ball, KickPlan* plan,
                      bool predict = true) const noexcept;
  /// TryFace()'s checks at the plan's aim_offset_rad as it is.
  KickRefusal CheckFace(const KickRequest& request, double face, bool swing_back_ball, KickPlan* plan) const noexcept;
  /// Whether the kick's speed is controlled (a distance model, or a fixed distance.foot_speed_mps):
  /// the region table was measured for such kicks only.
  bool SpeedControlled() const noexcept;
  /// The face's turn for a kick along `bearing` [rad] with `choice`'s leg and strength: aim.fixed's,
  /// else the region table's (RegionFor's interpolation; the table's default leg only, and
  /// for speed-controlled kicks only, as Placement() uses the table; else 0).
  double AimOffsetFor(double bearing, const KickChoice& choice) const noexcept;
  /// The unit kick direction turned by AimOffsetFor (NaN for a target on the ball).
  Eigen::Vector2d AimedDirection(const KickRequest& request, const KickChoice& choice) const noexcept;
  void RankFaces(Side side, const Eigen::Vector2d& d, std::array<double, 4>* normals) const noexcept;
  double FootYawFor(double face_normal, const Eigen::Vector2d& d) const noexcept;
  /// Whether the swing back to `strike` at position share `share` keeps the kicking foot's outline
  /// `clearance_m` off the ball's ground disk at `samples` poses (MoveClearsBall).
  bool SwingBackClearsBall(const KickPlan& plan, const Eigen::Vector2d& ball, const Eigen::Vector3d& strike,
                           double share, double clearance_m, int samples) const noexcept;
  /// 1 if `move` with its `share` field (position_share or rotation_share) at 1 keeps the gap
  /// (MoveKeepsGap), else `alternative` if it does with that share, else −1.
  double FirstShareKeepingGap(Side side, FootMove move, double FootMove::*share, double alternative) const noexcept;
  Eigen::Isometry3d TorsoOverSupport(Side support, double foot_yaw) const noexcept;
  /// The foot outline of `side` (BezierPlannerConfig::foot_center_m, foot_size_m) in its sole
  /// frame: centre and half size [m].
  struct FootRect {
    Eigen::Vector2d center, half;
  };
  FootRect OutlineOf(Side side) const noexcept;
  /// That outline's corners on the ground for the sole pose `sole` (z dropped), counter-clockwise.
  using Corners = std::array<Eigen::Vector2d, 4>;
  Corners OutlineCorners(Side side, const Eigen::Isometry3d& sole) const noexcept;

  /// The curve parameter where the strike point reaches the ball (KickPlan::contact_parameter).
  double ContactParameter(const KickPlan& plan) const noexcept;
  /// Sets the plan's contact_speed_mps at its contact_parameter for its curve, time law and
  /// kick_time_s (set before).
  void SetContactSpeed(KickPlan* plan) const noexcept;
  /// The contact speed the time law aims for [m/s] (0: uncontrolled), and the plan's requested
  /// distance and limit.
  double TargetContactSpeed(KickPlan* plan) const noexcept;

  /// How far a face's normal may miss the kick direction at the yaw limit and still be tried [rad]:
  /// the miss of the best-ranked face at most, max(0, (π/4 + Δp − max_foot_yaw_rad)/(1 + w)).
  double face_miss_bound_rad_ = 0.0;
  const KickDistanceModel* distance_ = nullptr;
  const KickRegionTable* regions_ = nullptr;
  const KickEngineConfig& config_;
  const Stance& stance_;
  const WholeBodyIK& body_;
  std::array<JointLimits, kNumJoints> limits_;
  BezierPlanner bezier_;
  /// The swing-back candidates of Geometry()'s re-planning (radius [m], turn off the ideal
  /// direction [rad]), cheapest first (|turn| + 0.2·|radius − nominal|/nominal; ties in the
  /// order radii descending, then turns), built once: the first that passes the checks is the
  /// cheapest, and the search stops there.
  struct SwingBackCandidate {
    double radius_m = 0.0;
    double turn_rad = 0.0;
  };
  static constexpr int kMaxSwingBackCandidates = 7 * 36;
  std::array<SwingBackCandidate, kMaxSwingBackCandidates> swing_back_candidates_{};
  int num_swing_back_candidates_ = 0;
  /// Each standing foot's outline corners (OutlineCorners of its ground sole), built once: the
  /// support foot MoveKeepsGap checks against.
  std::array<Corners, 2> ground_outline_{};
};

}  // namespace naokick

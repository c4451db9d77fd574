#pragma once
/// @file kick_engine_config.h
/// Everything that parameterises a KickEngine, as plain structs with defaults and Validate(),
/// loadable from a YAML file whose keys mirror the field names (see config/default.yaml).

#include <string>
#include <vector>

#include "naokick/kick_distance.h"
#include "naokick/arm_p_controller.h"
#include "naokick/ball_filter.h"
#include "naokick/bezier_planner.h"
#include "naokick/joint_follow_monitor.h"
#include "naokick/leg_counterweight.h"
#include "naokick/kick_state_machine.h"
#include "naokick/motion_stability.h"
#include "naokick/preview_controller.h"
#include "naokick/start_gate.h"

namespace naokick {

/// The standing pose the kick starts from and returns to (ground frame: origin between the
/// feet on the ground, x forward, y left, z up).
struct StanceConfig {
  double torso_height_m = 0.305;   ///< torso origin above the ground, (0.2, 0.333) m
  double foot_y_m = 0.05;          ///< |y| of each sole origin, [0.04, 0.12] m
  double torso_pitch_rad = 0.0;    ///< forward lean of the torso, [-0.3, 0.3] rad
  double lift_height_m = 0.035;    ///< sole height of the lifted neutral foot, (0, 0.1] m
  void Validate() const;
};

/// Balance feedback on top of the preview controller.
struct BalanceConfig {
  bool preview_enabled = true;   ///< false: the CoM follows the ZMP reference open loop (ablation)
  bool arms_enabled = true;      ///< false: arms held at their neutral pose (ablation)
  /// false: no measured state enters the balance (ablation, kick_sim --no-feedback): the preview
  /// runs on its own model state, no stabiliser, arms neutral. Fall detection still reads the sensors.
  bool feedback_enabled = true;
  /// Fraction of the measured CoM error fed back into the preview state each tick, [0, 1].
  double com_feedback_gain = 0.0;
  /// Fraction of the measured CoM velocity error fed back each tick, [0, 1].
  double com_velocity_feedback_gain = 0.0;
  /// CoM stabiliser gains (with preview_enabled, while standing or holding a pose on both feet):
  /// the commanded CoM moves by −com_error_gain·(c − c_ref) − com_rate_gain_s·(ċ − ċ_ref),
  /// clamped to ±stabiliser_max_m; [0, 5] and [0, 1] s. Off by default: in kick_sim a gain of 0.5
  /// (config/stabilizer.yaml) raises the inward push a robot leaning over one foot survives from
  /// 100 N to 120 N; a gain of 2 topples the standing robot with 30 ms delay and sensor noise.
  double com_error_gain = 0.0;
  double com_rate_gain_s = 0.0;
  /// Largest CoM correction of the stabiliser per ground axis [m], [0, 0.1].
  double stabiliser_max_m = 0.03;
  /// Capture-point (DCM) feedback on both feet: the commanded CoM moves by
  /// −capture_point_gain·(ξ̂ − ξ*), ξ = c + ċ/ω, the measured against the preview plan's, clamped
  /// to ±capture_point_max_m per axis; on one foot the offset decays with capture_point_fade_s.
  /// [0, 5], [0, 0.1] m, [0.001, 1] s; gain 0: off. At 0.3 (kick_sim, 20 ms pushes at mid-lean,
  /// tools/push_phases.py) the push towards the kicking foot the lean survives rises from 0.49 to
  /// 0.67 of its capture-point bound; without the dead band 0.7 topples the standing robot after
  /// the kick and 1 the kick itself, and 0.2 rocks the standing robot with a 30 ms servo delay.
  double capture_point_gain = 0.3;
  double capture_point_max_m = 0.03;
  double capture_point_fade_s = 0.1;
  /// Dead band of the capture-point error per axis [m], [0, 0.05]: within it no feedback.
  double capture_point_deadband_m = 0.005;
  /// The lifted leg as a counterweight in the lift hold (LegCounterweight; keys balance.counterweight.*).
  LegCounterweightConfig counterweight;
  /// Torso tilt (from the IMU) above which the robot is falling, (0.1, 1.5] rad.
  double fall_tilt_rad = 0.7;
  /// Fall from the support polygon: the capture point ξ = c + ċ/√(g/z_c) more than this far
  /// outside the polygon of the feet on the ground [m], [0.01, 1] (1: off) ...
  double fall_capture_margin_m = 0.05;
  /// ... for this many consecutive ticks, [1, 50]. In kick_sim (kicks, pushes that the robot
  /// survives, 30 ms delay with noise) the capture point never left the polygon by 3 cm for 3
  /// ticks; in runs that fall this fires 0–0.27 s before the tilt rule.
  double fall_capture_s = 0.04;  ///< [s], [0.005, 0.5]: round(fall_capture_s / dt_s) ticks, at least 1
  /// The CoM height used by the preview controller comes from the model at the stance
  /// (true) or from preview.com_height_m (false).
  bool com_height_from_model = true;
  void Validate() const;
};

/// The state estimator (Estimator): filters for the torso tilt and the CoM, fall release.
struct EstimatorConfig {
  /// Time constant of the complementary filter of the torso's roll and pitch [s], [0, 1]:
  /// θ ← α(θ + ω_gyro·Δt) + (1 − α)·θ_IMU, α = τ/(τ + Δt); 0 takes the IMU's angles as they are.
  double tilt_filter_s = 0.1;
  /// σ of the CoM measured by FK of the joints and the filtered tilt [m], (0, 0.1], and σ of the
  /// CoM acceleration's deviation from the LIPM's ω²(c − p) [m/s²], (0, 100]: they set the
  /// steady-state Kalman gains of the CoM position/velocity filter.
  double com_noise_m = 0.002;
  double com_accel_noise_m_s2 = 2.0;
  /// A detected fall is released once the tilt stays below fall_release_tilt_rad and the
  /// capture point inside the feet for fall_release_s [s], [Δt, 10]; tilt in [0.05, 1.5] rad.
  double fall_release_s = 0.5;
  double fall_release_tilt_rad = 0.2;
  void Validate() const;
};

/// Limits of the whole-body IK (WholeBodyIK::Solve).
struct WholeBodyConfig {
  /// Largest torso yaw [rad], [0, 1.2]: the kicking foot's yaw is reached by turning the torso
  /// (the hip yaw-pitch is shared by both legs).
  double max_torso_yaw_rad = 0.6;
  /// Largest torso shift per axis and iteration towards the CoM target [m], (0, 0.2].
  double max_torso_step_m = 0.05;
  void Validate() const;
};

/// How the planner ranks the kicking foot's faces (toe, outer side, inner side, heel) for a kick
/// direction: cost = |foot yaw| + the face's penalty + over_yaw_weight·max(0, |yaw| −
/// max_foot_yaw_rad), lowest first (the toe has no penalty).
struct FaceChoiceConfig {
  double outer_penalty_rad = 0.05;  ///< outer side (the foot's outward face) [rad], [0, 3.2]
  double inner_penalty_rad = 0.1;   ///< inner side (towards the support foot) [rad], [0, 3.2]
  double heel_penalty_rad = 0.05;   ///< heel [rad], [0, 3.2]
  double over_yaw_weight = 10.0;    ///< per rad of yaw beyond max_foot_yaw_rad, [0, 1000]
  void Validate() const;
};

/// The face's turn from the target direction (KickPlan::aim_offset_rad). A foot that meets the
/// ball moving across the face's normal drags it sideways, and where the support foot blocks the
/// run-up along the kick line (the side kicks to about ±60°) the ball goes several degrees short
/// of the target, on one side. The region table (tools/calibrate_regions.py) measures that bias
/// per bearing and stores the turn that cancels it (KickRegionEntry::aim_offset_rad); with
/// `fixed` every kick is turned by fixed_offset_rad instead (the calibration's probe).
struct AimConfig {
  bool fixed = false;             ///< every kick turned by fixed_offset_rad, not the table's
  double fixed_offset_rad = 0.0;  ///< counter-clockwise [rad], [-0.5, 0.5]
  /// Turn the face, on top of the table's (or the fixed) offset, against the distance model's
  /// measured direction bias for the kick's strength, face and bearing (KickDistanceModel::
  /// DirectionBias; the default leg only, which the model was measured with): by −bias, since the
  /// ball leaves along the face's normal (turned ±3° at the 12 main bearings' placements, the ball
  /// turned 0.8–1.2 times as much).
  bool correct_bias = true;
  void Validate() const;
};

/// The protective pose once a fall is detected: the stand pose with both shoulders pitched to
/// arm_pitch_rad (forward-down, to catch) and rolled outward by arm_roll_rad, every joint at
/// `stiffness` (the engine stays there until the fall is released or Reset()).
struct FallingConfig {
  double arm_pitch_rad = 0.3;  ///< ShoulderPitch of both arms [rad], [-2, 2]
  double arm_roll_rad = 0.1;   ///< ShoulderRoll outward (left +, right −) [rad], [0, 1.3]
  double stiffness = 0.2;      ///< of every joint, [0, 1]
  void Validate() const;
};

/// The requests the engine accepts (others are kInvalidInput); kick_sim and naokick_lola refuse
/// such a --ball/--target on the command line.
struct RequestLimitsConfig {
  double max_abs_m = 20.0;              ///< largest |x| and |y| of the ball and the target [m], (0, 1000]
  double min_target_distance_m = 0.05;  ///< the target lies farther than this from the ball [m], (0, 1]
  void Validate() const;
};

/// How the kicking leg's servos move it, for KickPlanner's check that the real foot, not only its
/// command, keeps clear of the support foot (KickPlanner::PredictedFootGap). The kicking leg's
/// joints together: M q̈ = sat(k (q_c(t − τ) − q), ±τ_max) − b q̇ + τ_g, M the armature on the
/// diagonal plus the joint-space inertia of the links the leg moves (RobotModel::ChainInertia,
/// point masses), τ_g their gravity torque (RobotModel::LoadOnJoint), the command held over each
/// tick. At kick speed the servos saturate: k × 0.1 rad asks 15 N·m of motors that
/// give 8.5, so the joints accelerate at most about τ_max / I ≈ 150 rad/s² and the foot lags its
/// command by up to 5 cm where a joint reverses. The defaults are kick_sim's plant (models/
/// kick_scene.xml), the NAO V6's servos' stall torques (models/nao_facts.yaml); identify k, b and
/// the armature on a real robot from a joint's step response.
struct FootTrackingConfig {
  bool check = true;  ///< refuse a kick whose predicted foot comes within min_gap_m of the support foot (off: not predicted)
  double stiffness_nm_per_rad = 150.0;  ///< servo gain k [N·m/rad], (0, 10000]
  double damping_nm_s_per_rad = 1.084;  ///< joint damping b [N·m·s/rad], [0, 100]
  double armature_kg_m2 = 0.045;        ///< the motor and gears' inertia at the joint [kg·m²], [0, 1]
  double pitch_torque_nm = 8.505;       ///< τ_max of the hip pitch, knee and ankle pitch [N·m], (0, 100]
  double roll_torque_nm = 13.085;       ///< τ_max of the hip yaw-pitch, hip roll and ankle roll [N·m], (0, 100]
  double delay_s = 0.01;                ///< from command to motion τ [s], [0, 0.1]
  /// the lifted pose is held this long after the return for the overshoot [s], [0, 0.5]
  double settle_s = 0.1;
  /// gap the predicted foot outline keeps to the support foot's [m], [-0.01, 0.1]
  double min_gap_m = 0.002;
  /// The engine predicts a new kick's foot at most this many predicted ticks per engine tick
  /// while the kick waits to start (KickStatus::kWaiting, WaitReason::kPlanning), [0, 1000]; 0:
  /// all in the tick that accepts the kick. A prediction is 130–175 predicted ticks (~2 ms on a
  /// desktop core, several times that on the NAO's Atom).
  int slice_ticks = 25;
  void Validate() const;
};

struct KickEngineConfig {
  double dt_s = 0.01;  ///< tick period [s]; copied into the preview and state-machine configs
  /// Largest yaw of the kicking foot [rad], [0, 1.2]: the foot turns so that its toe, side or
  /// heel faces the kick direction (the torso turns by about half of it).
  double max_foot_yaw_rad = 0.8;
  /// Fraction of the joints' velocity limits the kick curve is timed for, (0.1, 1]: the kick
  /// phase lasts at least as long as the kicking leg needs at this speed (the servos lag a
  /// little, so not quite 1).
  double kick_speed_fraction = 0.9;
  /// Follow-through of a strong kick with the toe, the foot yawed at most 0.15 rad [m], [0, 0.2]
  /// (bezier.follow_through_m for the others). The foot lags its command by about 4 cm at kick speed (10 ms actuator delay
  /// plus the servo), so with 3 cm it met the ball while its command had stopped; with 7 cm it
  /// is still driven through it (kick_sim --kick strong: 2.8 → 4.0 m). Other kicks keep the
  /// short follow-through: longer, the ±90° side kicks fell and ±30° kicks erred 10°.
  double strong_toe_follow_through_m = 0.07;
  /// How fast a joint's stiffness may rise [1/s], (0, 1000]: after a fall's protective pose (0.2)
  /// the servos take hold over 0.4 s instead of at once; stiffness may always fall at once.
  double stiffness_rise_per_s = 2.0;
  /// The output limiter scales the step of the leg whose foot is in the air as a whole where one
  /// of its joints would exceed its velocity limit (OutputLimiter::Limit), instead of clamping each
  /// joint on its own, which bends the foot's path; the legs on the ground are clamped per joint.
  bool coordinated_leg_limit = true;
  /// Largest length of the kick phase [ticks], [1, 1000] (a strong kick's time law is cut there).
  int max_kick_ticks = 100;
  StanceConfig stance;
  BalanceConfig balance;
  EstimatorConfig estimator;
  PreviewControllerConfig preview;
  ArmPControllerConfig arms;
  /// The NAO stands with 25 mm between its soles (feet at ±0.05 m), so the kick keeps a 1 cm
  /// gap to the support foot rather than the planner's generic 3 cm, and drives the foot 3 cm
  /// past the contact point.
  BezierPlannerConfig bezier = [] {
    BezierPlannerConfig b;
    b.support_margin_m = 0.01;
    b.follow_through_m = 0.03;
    b.swing_back_along_kick_line = true;
    return b;
  }();
  KickStateMachineConfig phases;
  /// The check that every joint follows its commands (a limp or blocked motor aborts the kick).
  JointFollowConfig joint_follow;
  WholeBodyConfig body;
  FaceChoiceConfig faces;
  AimConfig aim;
  FallingConfig falling;
  RequestLimitsConfig request;
  /// When a kick request may start (StartGate): robot calm, ball still, bounded wait.
  StartGateConfig gate;
  /// When the body counts as still for the camera (JointCommand::motion_stable).
  MotionStabilityConfig stable;
  /// The ball the kick is planned for, from late and noisy positions (BallFilter).
  BallFilterConfig ball_filter;
  KickDistanceConfig distance;
  FootTrackingConfig tracking;
  /// Throws std::invalid_argument naming the first bad field and the accepted range.
  void Validate() const;
};

/// Reads a YAML file (keys as the fields above, nested by struct, e.g. `stance: {torso_height_m:
/// 0.3}`) over the defaults. Throws std::runtime_error naming the file and the bad or unknown key.
KickEngineConfig LoadKickEngineConfig(const std::string& yaml_path);

/// Same from YAML text; `source_name` appears in error messages.
KickEngineConfig ParseKickEngineConfig(const std::string& yaml_text, const std::string& source_name);

namespace internal {
/// One key of the YAML configuration and the field of a KickEngineConfig it sets.
struct ConfigKey {
  enum class Kind { kDouble, kInt, kBool, kDoubles } kind;
  std::string key;  ///< YAML path, e.g. "stance.torso_height_m"
  void* field;      ///< double*, int*, bool* or the first of `count` doubles (kDoubles)
  int count = 1;    ///< kDoubles: the length of the YAML list
};
/// Every key the parser accepts, pointing into `*config` (for tests: compare a file with the
/// defaults key by key without listing the fields a second time).
std::vector<ConfigKey> ConfigKeys(KickEngineConfig* config);
}  // namespace internal

}  // namespace naokick

#pragma once
/// @file run_summary.h
/// The metrics of one kick_sim run and their JSON form (README, "kick_sim", keys stable).
///
/// RunMetrics accumulates per tick what the summary needs from the engine's command and the
/// plant's ground truth: the phase sequence; the true CoM's largest horizontal distance from where
/// it was when the first push (or the kick) began, the same measure whatever the engine does
/// (issue 12); the smallest margins of the true centre of pressure and the true capture point to
/// the edge of the support polygon, over the run and per phase; how often the CoP sits at a toe or
/// heel edge after the put-down; and the older per-reference measures (the CoM's distance from
/// the engine's own reference, the ZMP outside the polygon). RunSummary is the finished record;
/// SummaryToJson() writes it with the keys in the README's order, extras after them.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "naokick/joint_command.h"
#include "naokick/robot_model.h"
#include "plant.h"

namespace naokick::sim {

/// The CoP counts as "at a toe or heel edge" when it is closer than this to the front or back
/// edge of a sole in floor contact (PlantTruth::cop_sole_edge_m) [m] (issue 12: at most 2 % of
/// the ticks after the put-down).
inline constexpr double kSoleEdgeM = 0.007;

/// One stretch of the JointCommand phase sequence: [start_s, end_s) in sim time, with the
/// balance measures of its ticks.
struct PhaseSpan {
  std::string name;
  double start_s = 0.0;
  double end_s = 0.0;
  int ticks = 0;
  /// Ticks with a foot in floor contact (the margins below are over these).
  int contact_ticks = 0;
  /// Smallest PlantTruth::cop_margin_m / capture_margin_m of the span [m]; none without contact.
  std::optional<double> cop_min_margin_m;
  std::optional<double> capture_point_min_margin_m;
  /// Ticks with the CoP within kSoleEdgeM of a sole's toe or heel edge.
  int sole_edge_ticks = 0;
  /// Ticks in which the legs touched each other (PlantTruth::legs_touched).
  int leg_contact_ticks = 0;
};

/// Median, 99th percentile (nearest rank) and maximum of a sample [same unit as the samples].
struct TimingStats {
  double median = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};

/// Statistics of `samples` (copied and sorted; all zero for an empty sample).
TimingStats ComputeTimingStats(std::vector<double> samples);

/// Bearing of a ground vector: atan2(y, x) in degrees, 0° ahead, +90° left (docs/method.md).
double BearingDeg(const Eigen::Vector2d& v) noexcept;

/// An angle difference wrapped into [−180°, 180°].
double WrapDeg180(double deg) noexcept;

/// A push as echoed in the summary, with the capture-point bound at its start.
struct PushEcho {
  Push push;
  /// |F|·duration [N·s].
  double impulse_ns = 0.0;
  /// Capture-point bound J_max = M · d_edge · √(g / z_c) [N·s] (docs/method.md, Balance), with d_edge the
  /// distance from the true CoM to the support-polygon edge along the push at its start; -1 if
  /// the push starts after the run ended.
  double capture_point_bound_ns = -1.0;
  double d_edge_m = 0.0;
};

struct BallSummary {
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d final_m = Eigen::Vector2d::Zero();
  double distance_m = 0.0;
  double launch_speed_mps = 0.0;             ///< peak horizontal speed after the first touch
  double planned_foot_speed_mps = 0.0;       ///< the engine's planned strike-point speed at the ball
  int kick_ticks = 0;                        ///< the engine's kick-phase length [ticks]
  std::string face = "none";                 ///< striking face (toe, inside, outside, heel)
  double requested_distance_m = 0.0;         ///< |target − ball start|
  double expected_distance_m = 0.0;          ///< the engine's distance model for the planned kick (0: none)
  double aim_offset_deg = 0.0;               ///< the face's turn from the target direction (KickPlan::aim_offset_rad) [deg]
  /// the plan's predicted smallest gap of the real foot to the support foot (KickPlan::predicted_gap_m) [m]
  std::optional<double> predicted_feet_gap_m;
  double ball_along_kick_m = 0.0;            ///< the plan's ball offset along the kick from the geometric placement
  std::string distance_limit = "uncontrolled";  ///< none | longest | shortest | uncontrolled
  bool at_rest = true;                       ///< the ball rolled slower than 5 mm/s when the run ended
  std::optional<double> direction_deg;       ///< bearing of final − start (none if it did not move)
  double target_direction_deg = 0.0;         ///< bearing of target − start
  std::optional<double> direction_error_deg; ///< |wrap(direction − target_direction)|
  bool touched = false;
};

/// The start gate as the run saw it (JointCommand::status kWaiting / kGaveUp, wait_reason).
struct GateSummary {
  double waited_s = 0.0;       ///< ticks with status waiting at the gate × tick [s]
  double planning_s = 0.0;     ///< ticks waiting for the foot prediction (WaitReason::kPlanning) × tick [s]
  bool robot_swaying = false;  ///< a waiting tick named the robot's sway
  bool ball_rolling = false;   ///< a waiting tick named the rolling ball
  bool gave_up = false;        ///< the engine gave the kick up at the gate
};

/// The done signal of the last command (JointCommand::kick_id, outcome, end_time_s).
struct DoneSummary {
  std::int64_t kick_id = 0;
  std::string outcome = "none";        ///< KickOutcomeName
  std::optional<double> end_time_s;    ///< none while it had not ended
};

/// Everything kick_sim reports about a run.
struct RunSummary {
  std::string status = "ok";  ///< "ok", "fell", "aborted", "error"
  std::string reason;         ///< why the status is not "ok" (extra key)
  bool fell = false;
  std::string scenario;
  std::string kick_leg;   ///< "left" / "right" (kick), "none" otherwise
  std::string kick_mode;  ///< "precise" / "strong" (kick), "none" otherwise
  std::vector<PhaseSpan> phases;
  std::optional<double> kick_duration_s;  ///< first lean start → last center end
  BallSummary ball;
  /// The true CoM's largest horizontal distance from where it was at com_deviation_from_s [m].
  double com_max_deviation_m = 0.0;
  /// Deprecated (zero by construction: the true ZMP is a contact centre of pressure); see
  /// cop_min_margin_m and capture_point_min_margin_m.
  double zmp_max_outside_support_m = 0.0;
  std::vector<PushEcho> pushes;
  TimingStats engine_tick_us;
  TimingStats mj_step_us;
  std::uint64_t ticks = 0;
  double realtime_factor = 0.0;
  // extras
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double com_height_m = 0.0;       ///< the engine's z_c
  double com_true_height_m = 0.0;  ///< true CoM height at the start
  int delay_ticks = 1;
  /// What com_max_deviation_m is measured from: "push" (the first push's start), "kick" (lean
  /// start), "start" (run start), "none" (the push began after the run ended).
  std::string com_deviation_from = "start";
  std::optional<double> com_deviation_from_s;
  /// Largest |c_true,xy − engine CoM reference| [m] (each mode's own reference: not comparable
  /// across ablations; the measure com_max_deviation_m was before issue 12).
  double com_max_tracking_error_m = 0.0;
  /// Smallest signed margin of the true CoP / true capture point to the support polygon edge over
  /// the ticks with a foot down from com_deviation_from_s on [m] (> 0 inside; the phases carry
  /// the margins of every tick); none if no such tick.
  std::optional<double> cop_min_margin_m;
  std::optional<double> capture_point_min_margin_m;
  /// Ticks after the put-down (from the first tick after the put_down phase to the end) and those
  /// of them with the CoP within kSoleEdgeM of a toe or heel edge (0 and 0 without a put-down).
  int post_kick_ticks = 0;
  int post_kick_edge_ticks = 0;
  /// The true CoM's largest horizontal distance from where it was when the foot began to lift
  /// (first lift tick), until both feet are down again (the first center or stand tick after it)
  /// or the run ends [m]: the sway over the support foot, without the planned lean shift that
  /// com_max_deviation_m of a kick includes; none without a lift.
  std::optional<double> one_foot_com_max_deviation_m;
  /// Ticks in which the legs touched each other (PlantTruth::legs_touched), and the deepest
  /// penetration of those contacts [m] (0 and 0 without one).
  int leg_contact_ticks = 0;
  double leg_contact_max_depth_m = 0.0;
  /// Of those, the ticks with a contact between the two feet (PlantTruth::feet_touched).
  int foot_contact_ticks = 0;
  /// Ticks of the swing back, kick and return in which the kicking foot touched the floor
  /// (PlantTruth::foot_down of the kicking side): the foot scuffing the ground in the air.
  int kick_foot_floor_ticks = 0;
  /// Smallest gap between the soles' outlines (PlantTruth::feet_gap_m) over the swing back,
  /// kick and return [m]; none without those phases.
  std::optional<double> feet_min_gap_m;
  /// How far the real kicking foot was from where the commanded joints put it, over the kick
  /// phase's ticks: both relative to the support sole (the command by FK of JointCommand::angles_rad,
  /// S_support(q)⁻¹ S_kick(q); the real one from the plant's sole frames), the largest distance
  /// [m] and yaw difference [deg]; none without a kick phase or a robot model
  /// (RunMetrics::SetRobotModel). The servos' lag is part of it.
  std::optional<double> kick_foot_max_position_error_m;
  std::optional<double> kick_foot_max_yaw_error_deg;
  // echo of the run's set-up
  bool preview_enabled = true;
  bool feedback_enabled = true;
  bool arms_enabled = true;
  double actuator_kp_scale = 1.0;
  double gyro_noise_rad_s = 0.0;
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();
  // issue 13: the start gate, the done signal, motion_stable, the perceived ball
  GateSummary gate;
  DoneSummary done;
  bool motion_stable_at_end = false;  ///< JointCommand::motion_stable of the last tick
  /// From the end of the last action (done.end_time_s) to the first tick with motion_stable [s];
  /// none if it had not ended or did not become stable within the run.
  std::optional<double> motion_stable_after_end_s;
  std::optional<double> request_at_s;  ///< echo of --request-at
  int ball_latency_ticks = 0;          ///< echo of --ball-latency
  double ball_noise_m = 0.0;           ///< echo of --ball-noise
  Eigen::Vector2d ball_velocity_mps = Eigen::Vector2d::Zero();  ///< echo of --ball-velocity
};

/// Where the CoM deviation is measured from.
struct DeviationAnchor {
  /// The first push's start [s]: the deviation counts from the first tick with
  /// t + half_tick_s > first_push_s (the tick the capture-point bound is taken in).
  std::optional<double> first_push_s;
  /// Without a push: a kick run counts from the first lean tick, any other from its first tick.
  bool kick = false;
  double half_tick_s = 0.005;
};

/// Per-tick accumulation of the metrics that need the whole run.
class RunMetrics {
 public:
  explicit RunMetrics(const DeviationAnchor& anchor = {});

  /// One tick at sim time `t_s`: the command the engine produced from the state at t_s and the
  /// ground truth at t_s. CoM deviation: |c_true,xy − c_true,xy(anchor)| from the anchor tick on;
  /// tracking error: |c_true,xy − diag.com_ref_m|; margins: truth.cop_margin_m and
  /// truth.capture_margin_m while a foot is in floor contact (per phase: every tick; the run's:
  /// from the anchor tick on); ZMP: truth.zmp_outside_m.
  void OnTick(double t_s, const JointCommand& command, const PlantTruth& truth);

  /// The model whose FK of the commanded joints the kicking foot's tracking error is measured
  /// against (RunSummary::kick_foot_max_position_error_m); null: not measured. Not owned.
  void SetRobotModel(const RobotModel* model) noexcept { model_ = model; }
  std::optional<double> kick_foot_max_position_error_m() const noexcept { return kick_foot_position_m_; }
  std::optional<double> kick_foot_max_yaw_error_deg() const noexcept { return kick_foot_yaw_deg_; }

  /// Closes the last phase span at `t_end_s`.
  void Finish(double t_end_s);

  const std::vector<PhaseSpan>& phases() const noexcept { return phases_; }
  /// First lean start → end of the last center span that was followed by another phase.
  std::optional<double> KickDuration() const;
  double com_max_deviation_m() const noexcept { return com_max_deviation_m_; }
  /// "push", "kick", "start", or "none" if the anchor tick never came.
  const char* deviation_from() const noexcept;
  std::optional<double> deviation_from_s() const noexcept { return anchor_s_; }
  double com_max_tracking_error_m() const noexcept { return com_max_tracking_error_m_; }
  double zmp_max_outside_support_m() const noexcept { return zmp_max_outside_m_; }
  std::optional<double> cop_min_margin_m() const noexcept { return cop_min_margin_m_; }
  std::optional<double> capture_point_min_margin_m() const noexcept { return capture_min_margin_m_; }
  int post_kick_ticks() const noexcept { return post_kick_ticks_; }
  int post_kick_edge_ticks() const noexcept { return post_kick_edge_ticks_; }
  std::optional<double> one_foot_com_max_deviation_m() const noexcept { return one_foot_deviation_m_; }
  int leg_contact_ticks() const noexcept { return leg_contact_ticks_; }
  double leg_contact_max_depth_m() const noexcept { return leg_contact_max_depth_m_; }
  int foot_contact_ticks() const noexcept { return foot_contact_ticks_; }
  int kick_foot_floor_ticks() const noexcept { return kick_foot_floor_ticks_; }
  std::optional<double> feet_min_gap_m() const noexcept { return feet_min_gap_m_; }

 private:
  DeviationAnchor anchor_;
  std::vector<PhaseSpan> phases_;
  bool have_phase_ = false;
  Phase phase_ = Phase::kStand;
  std::optional<double> anchor_s_;
  Eigen::Vector2d anchor_com_ = Eigen::Vector2d::Zero();
  double com_max_deviation_m_ = 0.0;
  double com_max_tracking_error_m_ = 0.0;
  double zmp_max_outside_m_ = 0.0;
  std::optional<double> cop_min_margin_m_;
  std::optional<double> capture_min_margin_m_;
  bool put_down_seen_ = false;
  int leg_contact_ticks_ = 0;
  double leg_contact_max_depth_m_ = 0.0;
  int foot_contact_ticks_ = 0;
  int kick_foot_floor_ticks_ = 0;
  std::optional<double> feet_min_gap_m_;
  int post_kick_ticks_ = 0;
  int post_kick_edge_ticks_ = 0;
  enum class OneFoot { kBefore, kOn, kAfter } one_foot_ = OneFoot::kBefore;
  Eigen::Vector2d lift_com_ = Eigen::Vector2d::Zero();
  std::optional<double> one_foot_deviation_m_;
  void KickFootTracking(const JointCommand& command, const PlantTruth& truth);
  const RobotModel* model_ = nullptr;
  std::optional<double> kick_foot_position_m_;
  std::optional<double> kick_foot_yaw_deg_;
};

/// The summary as JSON text (2-space indent, README key order, extras after them).
std::string SummaryToJson(const RunSummary& summary);

}  // namespace naokick::sim

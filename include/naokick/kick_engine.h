#pragma once
/// @file kick_engine.h
/// The facade a robot framework calls every 10 ms: Tick(state, request) → JointCommand.
///
/// A tick runs through one component per job:
///   Estimator (CoM, CoM velocity, CoP, capture point, fall) → StartGate (a kick starts on a calm
///   robot with a still ball, or is given up) and BallFilter (the ball the kick is planned for)
///   → KickStateMachine (phases as records: foot motion, ZMP goal, balance policy, abort
///   successor) → KickPlanner (the kick's geometry and timing as a KickPlan) →
///   BalanceController (ZMP preview control, feedback, stabiliser, arms) → WholeBodyIK (torso
///   for the CoM target, legs by NaoLegIK with the coupled hip yaw-pitch) → OutputLimiter
///   (position and rate limits) → JointCommand, with the done signal (KickOutcomeRecord) and
///   motion_stable (MotionStability).
/// Construction loads the model, solves the stance and the Riccati equation and may throw;
/// Tick() is noexcept, allocation-free and deterministic.
#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naokick/joint_command.h"
#include "naokick/kick_distance.h"
#include "naokick/kick_engine_config.h"
#include "naokick/kick_placement.h"
#include "naokick/kick_request.h"
#include "naokick/robot_state.h"

namespace naokick {

class RobotModel;

class KickEngine {
 public:
  /// @param config validated here (std::invalid_argument on a bad field)
  /// @param urdf_path the robot model (std::runtime_error if missing or invalid)
  KickEngine(const KickEngineConfig& config, const std::string& urdf_path);
  /// The same with the placement regions' calibration (models/kick_regions.yaml; see
  /// Placement()); std::runtime_error if the file is missing or bad.
  KickEngine(const KickEngineConfig& config, const std::string& urdf_path, const std::string& region_table_path);
  ~KickEngine();
  KickEngine(const KickEngine&) = delete;
  KickEngine& operator=(const KickEngine&) = delete;

  /// One control cycle. Real-time safe: noexcept, no heap allocation, no blocking.
  /// The command is always finite, within the joint position limits and within
  /// velocity limit × dt of the previous command.
  JointCommand Tick(const RobotState& state, const KickRequest& request) noexcept;

  /// Back to the stand phase and plan (not real-time: call between kicks or after a lost
  /// connection). With `keep_last_command` (default) the next commands move from the last
  /// command sent, within the rate limits, so a reset never makes a joint jump; without it the
  /// engine is as freshly constructed (its first command is rate-limited against StandPose()).
  void Reset(bool keep_last_command = true) noexcept;

  /// Where the behaviour should put the ball for a kick along `bearing_rad` (atan2 of the kick
  /// direction, robot frame of the stand pose) with strength `mode` (kAuto: precise) and leg
  /// `leg`, and the region around it within which kicks of about 2 m were measured to go within
  /// 10° (empty without a region calibration, and without speed control: the table was measured
  /// at speed commands, so a kick at full speed gets the geometric placement). Allocation-free (median 44 µs, p90 0.33 ms, up to 4.5 ms
  /// where the geometric placement is refused and the search around it runs: over 144
  /// bearing/mode pairs; not for the 10 ms tick), noexcept. A behaviour should cache it per
  /// bearing rather than call it many times per frame.
  KickPlacement Placement(double bearing_rad, KickMode mode = KickMode::kPrecise,
                          KickLeg leg = KickLeg::kAuto) const noexcept;
  /// For a kick request the engine refuses (JointCommand::refusal): the nearest ball position,
  /// within 8 cm, from which it accepts the same kick (the target moved with the ball, the leg and
  /// strength it would choose); status kNoKick when there is none, kOk with the ball itself when
  /// the request is accepted as it is. Not for the 10 ms tick (up to ~5 ms: the same search as
  /// Placement()); noexcept and allocation-free.
  KickPlacement NearestPlacement(const KickRequest& request) const noexcept;
  /// Whether the engine would accept `request` as it stands (a kick with the leg and strength it
  /// would choose: the ball off the feet, the curve and swing back within reach, the gap to the
  /// support foot kept), without NearestPlacement()'s search; false for a request Tick() would
  /// answer with kInvalidInput (ball or target not finite, beyond request.max_abs_m, or within
  /// request.min_target_distance_m of each other; enums out of range). For analysis (naokick_region --room, placement_room.h), not the 10 ms tick (one
  /// plan); noexcept and allocation-free.
  bool Accepts(const KickRequest& request) const noexcept;

  /// Distance control from `model` (models/kick_distance.yaml, KickDistanceModel::Load): each
  /// kick's foot speed at contact is chosen for |target − ball| (an empty model: the fixed
  /// speeds of the configuration). Copies the model; not real-time: call between kicks.
  void SetDistanceModel(const KickDistanceModel& model) noexcept;
  const KickDistanceModel& distance_model() const noexcept;

  /// The placement regions' calibration Placement() uses (LoadKickRegionTable; an empty table:
  /// the geometric placement, no region). Copies the table; not real-time.
  void SetRegionTable(const KickRegionTable& table) noexcept;

  /// The joint angles of the stand pose (what a host should start the robot in).
  const JointArray& StandPose() const noexcept;
  /// Torso pose in the ground frame in the stand pose.
  const Eigen::Isometry3d& StandTorsoPose() const noexcept;
  /// CoM height at the stand pose [m] (the z_c of the preview controller).
  double com_height_m() const noexcept;

  const KickEngineConfig& config() const noexcept;
  const RobotModel& model() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace naokick

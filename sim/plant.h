#pragma once
/// @file plant.h
/// NaoPlant: the MuJoCo NAO of models/kick_scene.xml as the closed-loop plant of a KickEngine.
///
/// One engine tick (10 ms) of the loop:
///   RobotState s = plant.ReadState();          // encoders, IMU, FSRs (+ seeded noise)
///   JointCommand c = engine.Tick(s, request);
///   plant.Apply(c);                             // rate limit, delay line, ctrl and kp
///   PlantStatus st = plant.Step();              // 5 × mj_step (2 ms), pushes, checks
/// The world frame is the kick's ground frame (origin on the ground between the feet, x forward,
/// y left, z up; docs/method.md). Construction loads the scene and may throw; ReadState(), Apply(),
/// Step() and Truth() are noexcept and allocation-free.

#include <array>
#include <chrono>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mujoco_util.h"
#include "naokick/joint_command.h"
#include "naokick/joints.h"
#include "naokick/robot_state.h"
#include "naokick/support_polygon.h"

namespace naokick::sim {

/// A horizontal force on the torso (at the torso body's CoM, MuJoCo xfrc_applied) for
/// t_s ≤ t < t_s + duration_s of simulated time.
struct Push {
  double t_s = 0.0;          ///< start [s], ≥ 0
  double fx_n = 0.0;         ///< force along world x [N], |F| ≤ 500 N
  double fy_n = 0.0;         ///< force along world y [N]
  double duration_s = 0.02;  ///< (0, 1] s
  /// Impulse J = F · duration [N·s], per axis.
  double impulse_x_ns() const noexcept { return fx_n * duration_s; }
  double impulse_y_ns() const noexcept { return fy_n * duration_s; }
};

/// Teleport the ball to (x, y, radius) at rest at simulated time t_s.
struct BallMove {
  double t_s = 0.0;
  Eigen::Vector2d xy_m = Eigen::Vector2d::Zero();
};

struct PlantConfig {
  std::string model_path;  ///< MJCF scene; empty → ModelPath("kick_scene.xml")
  Eigen::Vector2d ball_m = Eigen::Vector2d(0.17, -0.05);  ///< ball centre on the ground, |.| ≤ 10 m
  Eigen::Vector2d target_m = Eigen::Vector2d(2.0, 0.0);   ///< target marker, |.| ≤ 10 m
  double tick_s = 0.01;      ///< engine period, an integer multiple (1..50) of the model timestep
  int delay_ticks = 1;       ///< command of tick k acts during tick k + delay_ticks, [0, 10]
  std::uint32_t noise_seed = 0;   ///< std::mt19937 seed
  double joint_noise_rad = 0.0;   ///< encoder noise σ [rad], [0, 0.1]
  double imu_noise_rad = 0.0;     ///< roll/pitch/yaw noise σ [rad], [0, 0.1]
  double fsr_noise_n = 0.0;       ///< FSR noise σ [N], [0, 20]
  /// Gyro white noise σ per axis [rad/s], [0, 1]; drawn from its own generator (seeded from
  /// noise_seed), so switching it on leaves the other sensors' noise as it was.
  double gyro_noise_rad_s = 0.0;
  /// Constant gyro bias per torso axis [rad/s], each in [-1, 1].
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();
  /// Factor on every position servo's kp (the scene's, e.g. 150 N·m/rad for the legs), [0.2, 5]:
  /// the NAO's effective stiffness is not known well (issue 12). Scales the gain and the matching
  /// bias term of MuJoCo's position actuator (gainprm[0] = f·s·kp, biasprm[1] = −f·s·kp).
  double actuator_kp_scale = 1.0;
  std::vector<Push> pushes;
  std::vector<BallMove> ball_moves;
  /// The ball's velocity at t = 0 [m/s], |.| ≤ 5 m/s per axis: it starts rolling (without
  /// slipping) from ball_m. With a non-zero velocity, ball_start_m() follows the ball until the
  /// first touch (a kick is measured from where the rolling ball was met).
  Eigen::Vector2d ball_velocity_m_s = Eigen::Vector2d::Zero();
  /// Longest run the step-time buffer is sized for [s], (0, 600]; later steps are not timed.
  double max_duration_s = 30.0;

  // ---- plant faults the engine is not told about (issue 7) ----
  /// Relative error of every robot link's mass, [-0.5, 0.5]: m_j ← (1 + e) m_j and the inertia
  /// tensor scaled alike (same geometry, different density). 0: the nominal model.
  double mass_error = 0.0;
  /// Shift of the torso link's CoM in the torso frame (x forward, y left) [m], |x|, |y| ≤ 0.1 (a 1.05 kg torso: ≤ 2 cm of whole-body CoM).
  Eigen::Vector2d com_shift_m = Eigen::Vector2d::Zero();
  /// Joint whose actuator stops following from broken_joint_t_s on (kp = 0, the joint goes
  /// limp apart from its damping); -1: none. Any JointId index except RHipYawPitch, which has no
  /// actuator of its own (it follows LHipYawPitch).
  int broken_joint = -1;
  double broken_joint_t_s = 0.0;  ///< [0, inf) s
  /// Throws std::invalid_argument naming the field, its value and the accepted range.
  void Validate() const;
};

/// A scene the plant cannot run on: a numeric model attribute that is non-finite or out of the
/// range the plant needs (actuator kp, timestep, ball radius, foot sizes, masses, ...). what()
/// names the file and the field ("'scene.xml': actuator 'RKneePitch' kp (gainprm[0]) = nan"),
/// accepted() says what the plant accepts for it.
class SceneError : public std::runtime_error {
 public:
  SceneError(const std::string& what, std::string accepted)
      : std::runtime_error(what), accepted_(std::move(accepted)) {}
  const std::string& accepted() const noexcept { return accepted_; }

 private:
  std::string accepted_;
};

/// Result of one Step().
enum class PlantStatus : int {
  kOk = 0,
  kFell,     ///< torso below 0.2 m or tilted more than 45°: the run is over
  kBlowUp,   ///< MuJoCo raised a warning (e.g. BADQACC and reset the data): the run is invalid
};

/// Ground truth of the simulation at the current state (for the run metrics and the log).
struct PlantTruth {
  double time_s = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();  ///< whole-body CoM (subtree_com of the torso)
  bool floor_contact = false;                       ///< any robot geom presses on the floor
  /// Centre of pressure of all robot–floor contacts: p = Σ fₙᵢ pᵢ / Σ fₙᵢ (valid if floor_contact).
  Eigen::Vector2d zmp_m = Eigen::Vector2d::Zero();
  double floor_force_n = 0.0;                       ///< Σ normal forces robot–floor [N]
  std::array<bool, 2> foot_down{{false, false}};    ///< l_foot / r_foot touch the floor
  std::array<double, 2> foot_force_n{{0.0, 0.0}};   ///< normal force per foot [N]
  /// Convex hull of the bottom faces of the foot boxes in floor contact (projected on z = 0).
  SupportPolygon support;
  /// Distance of zmp_m outside `support` [m]; 0 inside, or if no foot is down. Zero by
  /// construction while the feet carry the robot (zmp_m is a contact centre of pressure);
  /// deprecated, see cop_margin_m.
  double zmp_outside_m = 0.0;
  /// Velocity of the whole-body CoM [m/s] (MuJoCo subtree_linvel of the torso).
  Eigen::Vector3d com_vel_m_s = Eigen::Vector3d::Zero();
  /// Centre of pressure of the foot–floor contacts only, Σ fₙᵢ pᵢ / Σ fₙᵢ over the contacts of
  /// l_foot / r_foot (valid if foot_down[0] || foot_down[1]).
  Eigen::Vector2d cop_m = Eigen::Vector2d::Zero();
  /// Signed distance of cop_m to the edge of `support` [m], > 0 inside; NaN if no foot is down.
  /// Never much below 0 (the contact points lie on the soles), near 0 when a foot tips over an edge.
  double cop_margin_m = std::numeric_limits<double>::quiet_NaN();
  /// Capture point ξ = c + ċ/ω, ω = √(g / c_z), from the true CoM (c_z its height) [m]; NaN if
  /// g ≤ 0 or c_z ≤ 0.
  Eigen::Vector2d capture_point_m = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// Signed distance of capture_point_m to the edge of `support` [m], > 0 inside; NaN if no foot
  /// is down or the capture point is undefined.
  double capture_margin_m = std::numeric_limits<double>::quiet_NaN();
  /// Smallest distance of cop_m to the front or back edge (toe / heel) of a sole in floor contact,
  /// along that sole's x axis: min over the feet down of (half length − |x of cop_m in the sole|)
  /// [m]; NaN if no foot is down.
  double cop_sole_edge_m = std::numeric_limits<double>::quiet_NaN();
  std::array<Eigen::Vector3d, 2> sole_m{{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}};
  std::array<double, 2> sole_yaw_rad{{0.0, 0.0}};  ///< yaw of each sole frame's x axis [rad]
  Eigen::Vector3d ball_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d ball_vel_m_s = Eigen::Vector3d::Zero();  ///< linear velocity of the ball centre [m/s]
  double torso_z_m = 0.0;
  double torso_tilt_rad = 0.0;  ///< angle between the torso z axis and the world z axis
  /// The legs touched each other (a contact between a left-leg and a right-leg collision geom,
  /// the scene's leg-leg bits) in any physics step of the last tick, and the deepest such
  /// penetration over those steps [m] (0 without one).
  bool legs_touched = false;
  double legs_penetration_m = 0.0;
  /// The same for contacts between the two feet (l_foot, r_foot) only.
  bool feet_touched = false;
  /// Gap between the two foot boxes' bottom faces (the soles) projected on z = 0 (convex::Gap)
  /// [m]: the outlines KickPlanner keeps its margin between, at the true poses; ≤ 0 where they
  /// overlap in the plane, at any height (feet_touched says whether the boxes touched).
  double feet_gap_m = std::numeric_limits<double>::infinity();
  /// The joints' true angles (qpos, JointId order, noise-free) [rad].
  JointArray joint_rad{};
};

class NaoPlant {
 public:
  /// Steps of the fall rule (README, "kick_sim"): torso origin below this height [m] …
  static constexpr double kFallHeightM = 0.2;
  /// … or the torso z axis tilted by more than this [rad] (45°).
  static constexpr double kFallTiltRad = 0.7853981633974483;

  /// Loads the scene and puts the robot in the given pose: joints = `joints` (RHipYawPitch is set
  /// to LHipYawPitch), torso free joint = `torso_pose` (ground frame), ball and target from the
  /// config; mj_forward. `velocity_limits_rad_s` are the per-joint rate limits the plant enforces
  /// on the targets (target change per tick ≤ v·tick_s).
  /// Throws std::invalid_argument (config), SceneError (a non-finite or out-of-range number in
  /// the loaded scene: every real-valued mjModel/mjOption array is checked for NaN/Inf, and the
  /// values the plant reads for their ranges) or std::runtime_error (model load, a missing
  /// body/joint/site/sensor, tick_s not a multiple of the timestep).
  NaoPlant(const PlantConfig& config, const JointArray& joints, const Eigen::Isometry3d& torso_pose,
           const JointArray& velocity_limits_rad_s);

  NaoPlant(const NaoPlant&) = delete;
  NaoPlant& operator=(const NaoPlant&) = delete;

  /// The sensors at the current state: encoders (qpos of the 26 joints), IMU roll/pitch/yaw from
  /// imu_quat (R = Rz(yaw) Ry(pitch) Rx(roll)), gyro from imu_gyro (torso axes), the 8 FSR forces,
  /// plus the configured Gaussian noise (gyro: + bias + noise). FSRs: each foot–floor contact's normal force is split over
  /// that foot's 4 FSR sites by bilinear weights over their rectangle (contact point clamped into
  /// it): w_FL = u v, w_FR = u (1−v), w_RL = (1−u) v, w_RR = (1−u)(1−v), with u the front fraction and
  /// v the left fraction. Real-time safe.
  RobotState ReadState() noexcept;

  /// Takes the command of this tick: targets rate-limited to v·tick_s from the previous target
  /// (non-finite entries hold the previous target), stiffness clamped to [0, 1], then queued in
  /// the delay line; the command leaving the line drives ctrl and kp: gainprm[0] = s·kp,
  /// biasprm[1] = −s·kp (kp of the loaded model × actuator_kp_scale). Real-time safe.
  void Apply(const JointCommand& command) noexcept;

  /// Advances one tick (tick_s / timestep mj_steps): pushes via xfrc_applied, ball moves, and after
  /// every mj_step the warning check (kBlowUp), the ball-touch check and the fall rule (kFell).
  /// Ends with mj_forward so that ReadState()/Truth() see one consistent state. Real-time safe.
  PlantStatus Step() noexcept;

  /// Ground truth at the current state (see PlantTruth). Real-time safe.
  PlantTruth Truth() const noexcept;

  double time_s() const noexcept;
  std::uint64_t tick() const noexcept { return tick_; }
  int steps_per_tick() const noexcept { return steps_per_tick_; }
  double timestep_s() const noexcept;
  double robot_mass_kg() const noexcept { return robot_mass_kg_; }

  /// Ball state: touched by any robot geom since the start, time of the first touch, peak
  /// horizontal speed after the first touch [m/s], and where it lay (initial position, or the
  /// last teleport before the first touch; with PlantConfig::ball_velocity_m_s, where the
  /// rolling ball was at the first touch).
  bool ball_touched() const noexcept { return ball_touched_; }
  double first_touch_s() const noexcept { return first_touch_s_; }
  double ball_peak_speed_mps() const noexcept { return ball_peak_speed_; }
  const Eigen::Vector2d& ball_start_m() const noexcept { return ball_start_; }

  /// The configuration as validated (model_path filled in, ball moves sorted).
  const PlantConfig& config() const noexcept { return config_; }

  /// kp of joint k's actuator at full stiffness: the scene's kp × actuator_kp_scale [N·m/rad];
  /// 0 for RHipYawPitch (no actuator of its own).
  double kp(int joint) const noexcept { return kp_[static_cast<std::size_t>(joint)]; }

  /// Impulse actually applied through xfrc_applied so far, Σ F·timestep [N·s] (x, y).
  const Eigen::Vector2d& applied_impulse_ns() const noexcept { return applied_impulse_; }

  /// Wall time of every timed mj_step [µs] (the first max_duration_s of the run).
  const std::vector<float>& step_times_us() const noexcept { return step_us_; }

  /// Which MuJoCo warning and when, after Step() returned kBlowUp: "MuJoCo reported a numerical
  /// blow-up (warning BADQACC ...) at t = 1.234 s". Not real-time safe.
  std::string ErrorMessage() const;

  /// Direct access for tests and tools (changing the model invalidates nothing the plant caches
  /// except the nominal kp, which is read at construction).
  mjModel* model() noexcept { return model_.get(); }
  mjData* data() noexcept { return data_.get(); }
  const mjModel* model() const noexcept { return model_.get(); }
  const mjData* data() const noexcept { return data_.get(); }

 private:
  struct Target {
    JointArray angles_rad{};
    JointArray stiffness{};
  };

  void WriteActuators(const Target& target) noexcept;
  /// One mj_step. `reuse_forward`: qpos, qvel and the mocap poses are those of the last
  /// mj_forward (the one that ends every Step), so its position and velocity stages still hold
  /// and only actuation, acceleration and the constraint solve are recomputed (mj_forwardSkip);
  /// the result is mj_step's up to rounding. Sensors are left to the tick's closing mj_forward.
  void StepOnce(bool reuse_forward) noexcept;
  /// Remembers the state the last mj_forward saw (see StepOnce).
  void RememberForwardState() noexcept;
  bool StateIsThatOfLastForward() const noexcept;
  /// Zeroes the broken joint's actuator gain once the simulated time reaches the break.
  void ApplyBrokenJoint() noexcept;
  bool IsRobotGeom(int geom) const noexcept;
  double NormalForce(int contact) const noexcept;

  PlantConfig config_;
  ModelPtr model_;
  DataPtr data_;
  int steps_per_tick_ = 5;
  std::uint64_t tick_ = 0;
  double robot_mass_kg_ = 0.0;

  // indices, computed once
  std::array<int, kNumJoints> qpos_adr_{};
  std::array<int, kNumJoints> actuator_{};   // actuator of joint k, -1 for RHipYawPitch
  std::array<double, kNumJoints> kp_{};      // kp per joint's actuator: the scene's × actuator_kp_scale
  int torso_body_ = -1;
  int ball_body_ = -1;
  int ball_qpos_ = -1;
  int ball_qvel_ = -1;
  int ball_geom_ = -1;
  int floor_geom_ = -1;
  int target_mocap_ = -1;
  std::array<int, 2> foot_geom_{{-1, -1}};
  std::array<int, 2> sole_site_{{-1, -1}};
  int imu_quat_adr_ = -1;
  int imu_gyro_adr_ = -1;
  double ball_radius_m_ = 0.05;
  // FSR rectangle per foot in the foot body frame: x rear/front, y right/left
  struct FsrRect {
    double x_rear = 0.0, x_front = 0.0, y_right = 0.0, y_left = 0.0;
  };
  std::array<FsrRect, 2> fsr_rect_{};

  // command path
  JointArray velocity_limits_{};
  Target last_target_{};
  std::array<Target, 11> delay_line_{};  // ring of delay_ticks + 1 entries
  int delay_head_ = 0;

  // noise
  std::mt19937 rng_;
  std::mt19937 gyro_rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::normal_distribution<double> gyro_normal_{0.0, 1.0};  // its own: the distribution caches a value

  // per-run observations
  std::size_t ball_moves_done_ = 0;  // config_.ball_moves is sorted by time
  bool ball_touched_ = false;
  double first_touch_s_ = -1.0;
  bool legs_touched_ = false;        // in a step of the last tick (PlantTruth::legs_touched)
  double legs_penetration_m_ = 0.0;  // the deepest of those contacts [m]
  bool feet_touched_ = false;        // a foot-foot contact among them
  double ball_peak_speed_ = 0.0;
  Eigen::Vector2d ball_start_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d applied_impulse_ = Eigen::Vector2d::Zero();
  std::vector<float> step_us_;
  std::vector<mjtNum> forward_state_;  // qpos, qvel, mocap_pos, mocap_quat at the last mj_forward
  int error_warning_ = -1;
  double error_time_s_ = 0.0;
};

}  // namespace naokick::sim

#include "plant.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <mujoco/mjxmacro.h>

#include "naokick/convex_polygon.h"

namespace naokick::sim {
namespace {

constexpr const char* kWarningNames[mjNWARNING] = {"INERTIA", "CONTACTFULL", "CNSTRFULL",
                                                   "VGEOMFULL", "BADQPOS", "BADQVEL",
                                                   "BADQACC", "BADCTRL"};

// FSR site names in the RobotState order (left FL FR RL RR, right FL FR RL RR).
constexpr const char* kFsrSites[kNumFsr] = {"LFsrFL", "LFsrFR", "LFsrRL", "LFsrRR",
                                            "RFsrFL", "RFsrFR", "RFsrRL", "RFsrRR"};

std::string Num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

void Require(bool ok, const std::string& field, double value, const char* range) {
  if (!ok) {
    throw std::invalid_argument("PlantConfig." + field + " = " + Num(value) + " is out of range; accepted: " +
                                range);
  }
}

// the gyro's own noise stream, derived from the run's seed
std::mt19937::result_type GyroSeed(std::uint32_t seed) {
  std::seed_seq seq{seed, 0x67797230u};  // "gyr0"
  std::array<std::mt19937::result_type, 1> out{};
  seq.generate(out.begin(), out.end());
  return out[0];
}

bool InField(const Eigen::Vector2d& p) { return p.allFinite() && p.cwiseAbs().maxCoeff() <= 10.0; }

int RequireId(const mjModel* m, mjtObj type, const char* name, const char* what) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw std::runtime_error(std::string("scene has no ") + what + " '" + name + "'");
  return id;
}

// ---- numeric checks of the loaded scene (issue 7) ----
// A NaN in the MJCF (kp="nan", damping="inf", ...) loads without complaint and only shows up as a
// blow-up in the first mj_step; these checks refuse such a scene at construction instead.

std::string Quoted(const std::string& s) { return "'" + s + "'"; }

// the name of an element, or "#id" if it has none
std::string NameOf(const mjModel* m, mjtObj type, int id) {
  const char* name = mj_id2name(m, type, id);
  return name != nullptr && name[0] != '\0' ? std::string(name) : "#" + std::to_string(id);
}

// the object a model array belongs to, by its name prefix (mjxmacro.h naming)
mjtObj ObjectOfField(const char* field) {
  struct Prefix {
    const char* prefix;
    mjtObj type;
  };
  static constexpr Prefix kPrefixes[] = {
      {"body_", mjOBJ_BODY},       {"jnt_", mjOBJ_JOINT},         {"geom_", mjOBJ_GEOM},
      {"site_", mjOBJ_SITE},       {"cam_", mjOBJ_CAMERA},        {"light_", mjOBJ_LIGHT},
      {"mesh_", mjOBJ_MESH},       {"skin_", mjOBJ_SKIN},         {"hfield_", mjOBJ_HFIELD},
      {"tex_", mjOBJ_TEXTURE},     {"mat_", mjOBJ_MATERIAL},      {"pair_", mjOBJ_PAIR},
      {"eq_", mjOBJ_EQUALITY},     {"tendon_", mjOBJ_TENDON},     {"actuator_", mjOBJ_ACTUATOR},
      {"sensor_", mjOBJ_SENSOR},   {"numeric_", mjOBJ_NUMERIC},   {"tuple_", mjOBJ_TUPLE},
      {"key_", mjOBJ_KEY}};
  for (const Prefix& p : kPrefixes) {
    if (std::strncmp(field, p.prefix, std::strlen(p.prefix)) == 0) return p.type;
  }
  return mjOBJ_UNKNOWN;
}

// "actuator_gainprm of actuator 'RKneePitch' (row 12, column 0)"
std::string ElementName(const mjModel* m, const char* field, int row, int col) {
  std::string text = std::string(field);
  const mjtObj type = ObjectOfField(field);
  const char* name = type != mjOBJ_UNKNOWN ? mj_id2name(m, type, row) : nullptr;
  if (name != nullptr && name[0] != '\0') {
    text += " of " + std::string(mju_type2Str(type)) + " " + Quoted(name);
  } else if (std::strncmp(field, "dof_", 4) == 0 && row < m->nv) {
    text += " of joint " + Quoted(NameOf(m, mjOBJ_JOINT, m->dof_jntid[row]));
  }
  return text + " (row " + std::to_string(row) + ", column " + std::to_string(col) + ")";
}

template <typename T>
void CheckFiniteArray(const mjModel*, const T*, int, int, const char*, const std::string&, const std::string&) {}

template <>
void CheckFiniteArray<mjtNum>(const mjModel* m, const mjtNum* data, int rows, int cols, const char* field,
                              const std::string& path, const std::string& accepted) {
  if (data == nullptr) return;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const mjtNum v = data[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c)];
      if (!std::isfinite(v)) throw SceneError(Quoted(path) + ": " + ElementName(m, field, r, c) + " = " + Num(v), accepted);
    }
  }
}

// every real-valued array of the model and of its mjOption is finite
void RequireFiniteModel(const mjModel* m, const std::string& path) {
  const std::string accepted = "finite numbers in every attribute of the scene (no nan/inf)";
#define X(type, name)                                                                                      \
  if (!std::isfinite(m->opt.name)) {                                                                        \
    throw SceneError(Quoted(path) + ": option " #name " = " + Num(m->opt.name), accepted);                  \
  }
  MJOPTION_FLOATS
#undef X
#define X(name, n)                                                                                         \
  for (int i = 0; i < (n); ++i) {                                                                           \
    if (!std::isfinite(m->opt.name[i])) {                                                                   \
      throw SceneError(Quoted(path) + ": option " #name "[" + std::to_string(i) + "] = " + Num(m->opt.name[i]), \
                       accepted);                                                                           \
    }                                                                                                       \
  }
  MJOPTION_VECTORS
#undef X
  MJMODEL_POINTERS_PREAMBLE(m)
  (void)nq; (void)nv; (void)na; (void)nu; (void)nmocap;
  (void)nuser_body; (void)nuser_jnt; (void)nuser_geom; (void)nuser_site; (void)nuser_cam;
  (void)nuser_tendon; (void)nuser_actuator; (void)nuser_sensor;
  // only the mjtNum arrays: the int, byte, float and char ones cannot hold a NaN that matters here
#define X(type, name, nr, nc) CheckFiniteArray<type>(m, m->name, m->nr, nc, #name, path, accepted);
  MJMODEL_POINTERS
#undef X
}

}  // namespace

void PlantConfig::Validate() const {
  Require(std::isfinite(ball_m.x()) && std::abs(ball_m.x()) <= 10.0, "ball_m.x", ball_m.x(), "[-10, 10] m");
  Require(std::isfinite(ball_m.y()) && std::abs(ball_m.y()) <= 10.0, "ball_m.y", ball_m.y(), "[-10, 10] m");
  Require(std::isfinite(target_m.x()) && std::abs(target_m.x()) <= 10.0, "target_m.x", target_m.x(),
          "[-10, 10] m");
  Require(std::isfinite(target_m.y()) && std::abs(target_m.y()) <= 10.0, "target_m.y", target_m.y(),
          "[-10, 10] m");
  Require(std::isfinite(tick_s) && tick_s > 0.0 && tick_s <= 0.1, "tick_s", tick_s, "(0, 0.1] s");
  Require(delay_ticks >= 0 && delay_ticks <= 10, "delay_ticks", delay_ticks, "0..10");
  Require(std::isfinite(joint_noise_rad) && joint_noise_rad >= 0.0 && joint_noise_rad <= 0.1,
          "joint_noise_rad", joint_noise_rad, "[0, 0.1] rad");
  Require(std::isfinite(imu_noise_rad) && imu_noise_rad >= 0.0 && imu_noise_rad <= 0.1, "imu_noise_rad",
          imu_noise_rad, "[0, 0.1] rad");
  Require(std::isfinite(fsr_noise_n) && fsr_noise_n >= 0.0 && fsr_noise_n <= 20.0, "fsr_noise_n",
          fsr_noise_n, "[0, 20] N");
  Require(std::isfinite(gyro_noise_rad_s) && gyro_noise_rad_s >= 0.0 && gyro_noise_rad_s <= 1.0,
          "gyro_noise_rad_s", gyro_noise_rad_s, "[0, 1] rad/s");
  for (int i = 0; i < 3; ++i) {
    const double b = gyro_bias_rad_s(i);
    Require(std::isfinite(b) && std::abs(b) <= 1.0, std::string("gyro_bias_rad_s.") + "xyz"[i], b, "[-1, 1] rad/s");
  }
  Require(std::isfinite(actuator_kp_scale) && actuator_kp_scale >= 0.2 && actuator_kp_scale <= 5.0,
          "actuator_kp_scale", actuator_kp_scale, "[0.2, 5]");
  Require(std::isfinite(max_duration_s) && max_duration_s > 0.0 && max_duration_s <= 600.0,
          "max_duration_s", max_duration_s, "(0, 600] s");
  for (std::size_t i = 0; i < pushes.size(); ++i) {
    const Push& p = pushes[i];
    const std::string name = "pushes[" + std::to_string(i) + "]";
    Require(std::isfinite(p.t_s) && p.t_s >= 0.0, name + ".t_s", p.t_s, "[0, inf) s");
    const double f = std::hypot(p.fx_n, p.fy_n);
    Require(std::isfinite(p.fx_n) && std::isfinite(p.fy_n) && f <= 500.0, name + ".|f|", f, "[0, 500] N");
    Require(std::isfinite(p.duration_s) && p.duration_s > 0.0 && p.duration_s <= 1.0, name + ".duration_s",
            p.duration_s, "(0, 1] s");
  }
  Require(std::isfinite(mass_error) && std::abs(mass_error) <= 0.5, "mass_error", mass_error, "[-0.5, 0.5]");
  Require(std::isfinite(com_shift_m.x()) && std::abs(com_shift_m.x()) <= 0.1, "com_shift_m.x", com_shift_m.x(),
          "[-0.1, 0.1] m");
  Require(std::isfinite(com_shift_m.y()) && std::abs(com_shift_m.y()) <= 0.1, "com_shift_m.y", com_shift_m.y(),
          "[-0.1, 0.1] m");
  Require(broken_joint >= -1 && broken_joint < kNumJoints && broken_joint != Index(JointId::kRHipYawPitch),
          "broken_joint", broken_joint, "-1 (none) or a JointId index 0..25 except 14 (RHipYawPitch has no actuator)");
  Require(std::isfinite(broken_joint_t_s) && broken_joint_t_s >= 0.0, "broken_joint_t_s", broken_joint_t_s,
          "[0, inf) s");
  Require(ball_velocity_m_s.allFinite() && ball_velocity_m_s.cwiseAbs().maxCoeff() <= 5.0, "ball_velocity_m_s",
          ball_velocity_m_s.cwiseAbs().maxCoeff(), "[-5, 5] m/s per axis");
  for (std::size_t i = 0; i < ball_moves.size(); ++i) {
    const BallMove& b = ball_moves[i];
    const std::string name = "ball_moves[" + std::to_string(i) + "]";
    Require(std::isfinite(b.t_s) && b.t_s >= 0.0, name + ".t_s", b.t_s, "[0, inf) s");
    Require(InField(b.xy_m), name + ".xy_m", b.xy_m.cwiseAbs().maxCoeff(), "[-10, 10] m per axis");
  }
}

NaoPlant::NaoPlant(const PlantConfig& config, const JointArray& joints, const Eigen::Isometry3d& torso_pose,
                   const JointArray& velocity_limits_rad_s)
    : config_(config), rng_(config.noise_seed), gyro_rng_(GyroSeed(config.noise_seed)) {
  config_.Validate();
  if (config_.model_path.empty()) config_.model_path = ModelPath("kick_scene.xml");
  std::stable_sort(config_.ball_moves.begin(), config_.ball_moves.end(),
                   [](const BallMove& a, const BallMove& b) { return a.t_s < b.t_s; });
  model_ = LoadModel(config_.model_path);
  data_ = MakeData(model_.get());
  const mjModel* m = model_.get();
  const std::string& path = config_.model_path;

  if (!(std::isfinite(m->opt.timestep) && m->opt.timestep > 0.0)) {
    throw SceneError(Quoted(path) + ": option timestep = " + Num(m->opt.timestep) + " s",
                     "a timestep > 0 s that divides the " + Num(config_.tick_s) + " s engine tick 1..50 times");
  }
  const double ratio = config_.tick_s / m->opt.timestep;
  steps_per_tick_ = static_cast<int>(std::lround(ratio));
  if (steps_per_tick_ < 1 || steps_per_tick_ > 50 || std::abs(ratio - steps_per_tick_) > 1e-6) {
    throw std::runtime_error("tick " + Num(config_.tick_s) + " s is not 1..50 model timesteps of " +
                             Num(m->opt.timestep) + " s");
  }

  torso_body_ = RequireId(m, mjOBJ_BODY, "torso", "body");
  ball_body_ = RequireId(m, mjOBJ_BODY, "ball", "body");
  const int ball_joint = RequireId(m, mjOBJ_JOINT, "ball_root", "joint");
  if (m->jnt_type[ball_joint] != mjJNT_FREE) throw std::runtime_error("joint 'ball_root' is not free");
  ball_qpos_ = m->jnt_qposadr[ball_joint];
  ball_qvel_ = m->jnt_dofadr[ball_joint];
  ball_geom_ = RequireId(m, mjOBJ_GEOM, "ball", "geom");
  ball_radius_m_ = m->geom_size[3 * ball_geom_];
  if (!(std::isfinite(ball_radius_m_) && ball_radius_m_ > 0.0)) {
    throw SceneError(Quoted(path) + ": geom 'ball' radius (size[0]) = " + Num(ball_radius_m_) + " m",
                     "a sphere 'ball' with a finite radius > 0 m");
  }
  floor_geom_ = RequireId(m, mjOBJ_GEOM, "floor", "geom");
  const int target_body = RequireId(m, mjOBJ_BODY, "target", "body");
  target_mocap_ = m->body_mocapid[target_body];
  if (target_mocap_ < 0) throw std::runtime_error("body 'target' is not a mocap body");
  foot_geom_ = {RequireId(m, mjOBJ_GEOM, "l_foot", "geom"), RequireId(m, mjOBJ_GEOM, "r_foot", "geom")};
  sole_site_ = {RequireId(m, mjOBJ_SITE, "l_sole", "site"), RequireId(m, mjOBJ_SITE, "r_sole", "site")};
  for (int s = 0; s < 2; ++s) {
    const int g = foot_geom_[static_cast<std::size_t>(s)];
    if (m->geom_type[g] != mjGEOM_BOX) {
      throw SceneError(Quoted(path) + ": geom " + Quoted(NameOf(m, mjOBJ_GEOM, g)) + " is not a box",
                       "box feet 'l_foot' and 'r_foot' with finite half sizes > 0 m");
    }
    for (int i = 0; i < 3; ++i) {
      const double h = m->geom_size[3 * g + i];
      if (!(std::isfinite(h) && h > 0.0)) {
        throw SceneError(Quoted(path) + ": geom " + Quoted(NameOf(m, mjOBJ_GEOM, g)) + " size[" +
                             std::to_string(i) + "] = " + Num(h) + " m",
                         "box feet 'l_foot' and 'r_foot' with finite half sizes > 0 m");
      }
    }
  }
  const int root = RequireId(m, mjOBJ_JOINT, "root", "joint");
  if (m->jnt_type[root] != mjJNT_FREE || m->jnt_bodyid[root] != torso_body_ || m->jnt_qposadr[root] != 0) {
    throw std::runtime_error("joint 'root' must be the torso's free joint at qpos[0]");
  }
  const int quat = RequireId(m, mjOBJ_SENSOR, "imu_quat", "sensor");
  const int gyro = RequireId(m, mjOBJ_SENSOR, "imu_gyro", "sensor");
  imu_quat_adr_ = m->sensor_adr[quat];
  imu_gyro_adr_ = m->sensor_adr[gyro];

  for (int k = 0; k < kNumJoints; ++k) {
    const std::string name(kJointNames[static_cast<std::size_t>(k)]);
    const int j = RequireId(m, mjOBJ_JOINT, name.c_str(), "joint");
    if (m->jnt_type[j] != mjJNT_HINGE) throw std::runtime_error("joint '" + name + "' is not a hinge");
    qpos_adr_[static_cast<std::size_t>(k)] = m->jnt_qposadr[j];
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
    if (a < 0 && k != Index(JointId::kRHipYawPitch)) {
      throw std::runtime_error("scene has no actuator '" + name + "'");
    }
    if (a >= 0 && (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != j)) {
      throw std::runtime_error("actuator '" + name + "' does not drive joint '" + name + "'");
    }
    actuator_[static_cast<std::size_t>(k)] = a;
    kp_[static_cast<std::size_t>(k)] = a >= 0 ? m->actuator_gainprm[a * mjNGAIN] : 0.0;
    if (a >= 0 && !(std::isfinite(kp_[static_cast<std::size_t>(k)]) && kp_[static_cast<std::size_t>(k)] > 0.0)) {
      throw SceneError(Quoted(path) + ": actuator " + Quoted(name) + " kp (gainprm[0]) = " +
                           Num(kp_[static_cast<std::size_t>(k)]),
                       "a position actuator per joint with a finite kp > 0 N*m/rad");
    }
    kp_[static_cast<std::size_t>(k)] *= config_.actuator_kp_scale;
    const double v = velocity_limits_rad_s[static_cast<std::size_t>(k)];
    if (!(std::isfinite(v) && v > 0.0)) {
      throw std::invalid_argument("velocity limit of " + name + " = " + Num(v) + "; accepted: (0, inf) rad/s");
    }
  }
  velocity_limits_ = velocity_limits_rad_s;

  // everything else MuJoCo will integrate with: no NaN/Inf anywhere (masses, inertias, damping,
  // armature, gear, ranges, solver parameters, ...)
  RequireFiniteModel(m, path);
  for (int b = 0; b < m->nbody; ++b) {
    if (m->body_rootid[b] == torso_body_ && !(m->body_mass[b] >= 0.0)) {
      throw SceneError(Quoted(path) + ": body " + Quoted(NameOf(m, mjOBJ_BODY, b)) + " mass = " +
                           Num(m->body_mass[b]) + " kg",
                       "robot link masses >= 0 kg");
    }
  }

  // FSR rectangle per foot: mean x of the front / rear pairs, mean y of the left / right pairs,
  // in the foot body frame (the sites are children of l_ankle / r_ankle like the foot geoms).
  for (int s = 0; s < 2; ++s) {
    std::array<Eigen::Vector3d, 4> p;
    for (int i = 0; i < 4; ++i) {
      const int site = RequireId(m, mjOBJ_SITE, kFsrSites[4 * s + i], "site");
      if (m->site_bodyid[site] != m->geom_bodyid[foot_geom_[static_cast<std::size_t>(s)]]) {
        throw std::runtime_error(std::string("site '") + kFsrSites[4 * s + i] + "' is not on the foot body");
      }
      p[static_cast<std::size_t>(i)] = Eigen::Vector3d(m->site_pos + 3 * site);
    }
    FsrRect& r = fsr_rect_[static_cast<std::size_t>(s)];
    r.x_front = 0.5 * (p[0].x() + p[1].x());
    r.x_rear = 0.5 * (p[2].x() + p[3].x());
    r.y_left = 0.5 * (p[0].y() + p[2].y());
    r.y_right = 0.5 * (p[1].y() + p[3].y());
    if (!(r.x_front > r.x_rear && r.y_left > r.y_right)) throw std::runtime_error("FSR sites are not a rectangle");
  }

  // plant faults in the model (the engine's URDF stays nominal): scale every robot link's mass
  // and inertia by (1 + e), move the torso CoM, then let MuJoCo recompute what derives from them
  // (subtree masses, invweight0, dof_M0).
  {
    mjModel* mm = model_.get();
    const double scale = 1.0 + config_.mass_error;
    for (int b = 0; b < mm->nbody; ++b) {
      if (mm->body_rootid[b] != torso_body_) continue;
      mm->body_mass[b] *= scale;
      for (int i = 0; i < 3; ++i) mm->body_inertia[3 * b + i] *= scale;
    }
    mm->body_ipos[3 * torso_body_ + 0] += config_.com_shift_m.x();
    mm->body_ipos[3 * torso_body_ + 1] += config_.com_shift_m.y();
    if (config_.mass_error != 0.0 || !config_.com_shift_m.isZero(0.0)) mj_setConst(mm, data_.get());
  }

  // robot mass: every body under the torso
  for (int b = 0; b < m->nbody; ++b) {
    if (m->body_rootid[b] == torso_body_) robot_mass_kg_ += m->body_mass[b];
  }

  // initial state
  mjData* d = data_.get();
  mj_resetData(m, d);
  JointArray q = joints;
  q[Index(JointId::kRHipYawPitch)] = q[Index(JointId::kLHipYawPitch)];
  for (int k = 0; k < kNumJoints; ++k) {
    if (!std::isfinite(q[static_cast<std::size_t>(k)])) {
      throw std::invalid_argument(std::string("initial joint angle of ") +
                                  std::string(kJointNames[static_cast<std::size_t>(k)]) + " is not finite");
    }
    d->qpos[qpos_adr_[static_cast<std::size_t>(k)]] = q[static_cast<std::size_t>(k)];
  }
  const Eigen::Quaterniond tq(torso_pose.linear());
  if (!torso_pose.translation().allFinite() || !tq.coeffs().allFinite()) {
    throw std::invalid_argument("initial torso pose is not finite");
  }
  for (int i = 0; i < 3; ++i) d->qpos[i] = torso_pose.translation()(i);
  d->qpos[3] = tq.w();
  d->qpos[4] = tq.x();
  d->qpos[5] = tq.y();
  d->qpos[6] = tq.z();
  d->qpos[ball_qpos_ + 0] = config_.ball_m.x();
  d->qpos[ball_qpos_ + 1] = config_.ball_m.y();
  d->qpos[ball_qpos_ + 2] = ball_radius_m_;
  d->qpos[ball_qpos_ + 3] = 1.0;
  d->qpos[ball_qpos_ + 4] = d->qpos[ball_qpos_ + 5] = d->qpos[ball_qpos_ + 6] = 0.0;
  d->mocap_pos[3 * target_mocap_ + 0] = config_.target_m.x();
  d->mocap_pos[3 * target_mocap_ + 1] = config_.target_m.y();
  ball_start_ = config_.ball_m;
  // rolling without slipping: the contact point at rest, v = ω × (r ẑ)
  d->qvel[ball_qvel_ + 0] = config_.ball_velocity_m_s.x();
  d->qvel[ball_qvel_ + 1] = config_.ball_velocity_m_s.y();
  d->qvel[ball_qvel_ + 3] = -config_.ball_velocity_m_s.y() / ball_radius_m_;
  d->qvel[ball_qvel_ + 4] = config_.ball_velocity_m_s.x() / ball_radius_m_;

  last_target_.angles_rad = q;
  last_target_.stiffness.fill(1.0);
  delay_line_.fill(last_target_);
  WriteActuators(last_target_);
  mj_forward(m, d);
  mj_subtreeVel(m, d);
  forward_state_.resize(static_cast<std::size_t>(m->nq + m->nv + 7 * m->nmocap));
  RememberForwardState();
  if (HasWarnings(d)) throw std::runtime_error("MuJoCo warning in the initial state: " + DescribeWarnings(d));

  const double steps = std::ceil(config_.max_duration_s / m->opt.timestep) + 1.0;
  step_us_.reserve(static_cast<std::size_t>(steps));
}

double NaoPlant::time_s() const noexcept { return data_->time; }
double NaoPlant::timestep_s() const noexcept { return model_->opt.timestep; }

bool NaoPlant::IsRobotGeom(int geom) const noexcept {
  return model_->body_rootid[model_->geom_bodyid[geom]] == torso_body_;
}

double NaoPlant::NormalForce(int contact) const noexcept {
  mjtNum f[6];
  mj_contactForce(model_.get(), data_.get(), contact, f);
  return std::isfinite(f[0]) ? std::max(0.0, f[0]) : 0.0;
}

RobotState NaoPlant::ReadState() noexcept {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  RobotState s;
  s.time_s = d->time;
  s.tick = tick_;
  for (int k = 0; k < kNumJoints; ++k) {
    s.joint_angles_rad[static_cast<std::size_t>(k)] = d->qpos[qpos_adr_[static_cast<std::size_t>(k)]];
  }

  // roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll) from the site quaternion (w, x, y, z)
  const double w = d->sensordata[imu_quat_adr_ + 0], x = d->sensordata[imu_quat_adr_ + 1],
               y = d->sensordata[imu_quat_adr_ + 2], z = d->sensordata[imu_quat_adr_ + 3];
  const double sp = std::clamp(2.0 * (w * y - z * x), -1.0, 1.0);
  s.imu_rpy_rad = Eigen::Vector3d(std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y)), std::asin(sp),
                                  std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)));
  s.gyro_rad_s = Eigen::Vector3d(d->sensordata + imu_gyro_adr_);

  // FSRs from the foot–floor contacts
  s.fsr_n.fill(0.0);
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    int foot = -1;
    for (int side = 0; side < 2; ++side) {
      const int g = foot_geom_[static_cast<std::size_t>(side)];
      if ((con.geom1 == g && con.geom2 == floor_geom_) || (con.geom2 == g && con.geom1 == floor_geom_)) foot = side;
    }
    if (foot < 0) continue;
    const double fn = NormalForce(c);
    if (fn <= 0.0) continue;
    const int body = m->geom_bodyid[foot_geom_[static_cast<std::size_t>(foot)]];
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rot(d->xmat + 9 * body);
    const Eigen::Vector3d local = rot.transpose() * (Eigen::Vector3d(con.pos) - Eigen::Vector3d(d->xpos + 3 * body));
    const FsrRect& r = fsr_rect_[static_cast<std::size_t>(foot)];
    const double u = std::clamp((local.x() - r.x_rear) / (r.x_front - r.x_rear), 0.0, 1.0);
    const double v = std::clamp((local.y() - r.y_right) / (r.y_left - r.y_right), 0.0, 1.0);
    double* f = s.fsr_n.data() + 4 * foot;
    f[0] += fn * u * v;
    f[1] += fn * u * (1.0 - v);
    f[2] += fn * (1.0 - u) * v;
    f[3] += fn * (1.0 - u) * (1.0 - v);
  }

  if (config_.joint_noise_rad > 0.0) {
    for (double& q : s.joint_angles_rad) q += config_.joint_noise_rad * normal_(rng_);
  }
  if (config_.imu_noise_rad > 0.0) {
    for (int i = 0; i < 3; ++i) s.imu_rpy_rad(i) += config_.imu_noise_rad * normal_(rng_);
  }
  if (config_.fsr_noise_n > 0.0) {
    for (double& f : s.fsr_n) f = std::max(0.0, f + config_.fsr_noise_n * normal_(rng_));
  }
  s.gyro_rad_s += config_.gyro_bias_rad_s;
  if (config_.gyro_noise_rad_s > 0.0) {
    for (int i = 0; i < 3; ++i) s.gyro_rad_s(i) += config_.gyro_noise_rad_s * gyro_normal_(gyro_rng_);
  }
  return s;
}

void NaoPlant::Apply(const JointCommand& command) noexcept {
  Target t;
  for (int k = 0; k < kNumJoints; ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    const double prev = last_target_.angles_rad[i];
    const double step = velocity_limits_[i] * config_.tick_s;
    const double a = command.angles_rad[i];
    t.angles_rad[i] = std::isfinite(a) ? std::clamp(a, prev - step, prev + step) : prev;
    const double s = command.stiffness[i];
    t.stiffness[i] = std::isfinite(s) ? std::clamp(s, 0.0, 1.0) : last_target_.stiffness[i];
  }
  last_target_ = t;
  // ring of delay_ticks + 1: write the newest, drive with the oldest
  const int n = config_.delay_ticks + 1;
  delay_line_[static_cast<std::size_t>(delay_head_)] = t;
  delay_head_ = (delay_head_ + 1) % n;
  WriteActuators(delay_line_[static_cast<std::size_t>(delay_head_)]);
}

void NaoPlant::WriteActuators(const Target& target) noexcept {
  mjModel* m = model_.get();
  for (int k = 0; k < kNumJoints; ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    const int a = actuator_[i];
    if (a < 0) continue;
    data_->ctrl[a] = target.angles_rad[i];
    const double kp = target.stiffness[i] * kp_[i];
    m->actuator_gainprm[a * mjNGAIN] = kp;
    m->actuator_biasprm[a * mjNBIAS + 1] = -kp;
  }
  ApplyBrokenJoint();
}

void NaoPlant::ApplyBrokenJoint() noexcept {
  const int k = config_.broken_joint;
  if (k < 0 || data_->time + 0.5 * model_->opt.timestep < config_.broken_joint_t_s) return;
  const int a = actuator_[static_cast<std::size_t>(k)];
  if (a < 0) return;
  mjModel* m = model_.get();
  m->actuator_gainprm[a * mjNGAIN] = 0.0;
  m->actuator_biasprm[a * mjNBIAS + 1] = 0.0;
}

void NaoPlant::StepOnce(bool reuse_forward) noexcept {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  // mj_step of MuJoCo 2.2 with the Euler integrator, spelled out so that the first step of a
  // tick can skip the position and velocity stages the closing mj_forward of the previous tick
  // computed for the same qpos and qvel (about 5 % of a tick). Not bit-identical to mj_step:
  // the constraint solver starts from the previous solve's bookkeeping, so the default kick's
  // CSV differs from 0.37 s on in the 9th digit; outcomes agree to 1e-12 (the cross kick's to
  // 1e-7) relative. Sensors are skipped: the closing mj_forward computes them.
  if (m->opt.integrator != mjINT_EULER || mjENABLED(mjENBL_FWDINV)) {
    mj_step(m, d);
    return;
  }
  mj_checkPos(m, d);
  mj_checkVel(m, d);
  mj_forwardSkip(m, d, reuse_forward ? mjSTAGE_VEL : mjSTAGE_NONE, 1);
  mj_checkAcc(m, d);
  mj_Euler(m, d);
}

void NaoPlant::RememberForwardState() noexcept {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  mjtNum* out = forward_state_.data();
  mju_copy(out, d->qpos, m->nq);
  mju_copy(out + m->nq, d->qvel, m->nv);
  mju_copy(out + m->nq + m->nv, d->mocap_pos, 3 * m->nmocap);
  mju_copy(out + m->nq + m->nv + 3 * m->nmocap, d->mocap_quat, 4 * m->nmocap);
}

bool NaoPlant::StateIsThatOfLastForward() const noexcept {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  const mjtNum* s = forward_state_.data();
  const auto same = [](const mjtNum* a, const mjtNum* b, int n) {
    return std::memcmp(a, b, sizeof(mjtNum) * static_cast<std::size_t>(n)) == 0;
  };
  return same(s, d->qpos, m->nq) && same(s + m->nq, d->qvel, m->nv) &&
         same(s + m->nq + m->nv, d->mocap_pos, 3 * m->nmocap) &&
         same(s + m->nq + m->nv + 3 * m->nmocap, d->mocap_quat, 4 * m->nmocap);
}

PlantStatus NaoPlant::Step() noexcept {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const double dt = m->opt.timestep;
  // an event scheduled at t fires in the first step that starts at or after t (half a step of slack
  // absorbs the rounding of the accumulated time).
  const double slack = 0.5 * dt;
  legs_touched_ = false;
  legs_penetration_m_ = 0.0;
  feet_touched_ = false;
  for (int i = 0; i < steps_per_tick_; ++i) {
    const double t = d->time;
    double fx = 0.0, fy = 0.0;
    for (const Push& p : config_.pushes) {
      if (t + slack >= p.t_s && t + slack < p.t_s + p.duration_s) {
        fx += p.fx_n;
        fy += p.fy_n;
      }
    }
    mjtNum* xfrc = d->xfrc_applied + 6 * torso_body_;
    xfrc[0] = fx;
    xfrc[1] = fy;
    xfrc[2] = xfrc[3] = xfrc[4] = xfrc[5] = 0.0;
    applied_impulse_ += Eigen::Vector2d(fx, fy) * dt;

    while (ball_moves_done_ < config_.ball_moves.size() &&
           config_.ball_moves[ball_moves_done_].t_s <= t + slack) {
      const BallMove& b = config_.ball_moves[ball_moves_done_++];
      d->qpos[ball_qpos_ + 0] = b.xy_m.x();
      d->qpos[ball_qpos_ + 1] = b.xy_m.y();
      d->qpos[ball_qpos_ + 2] = ball_radius_m_;
      d->qpos[ball_qpos_ + 3] = 1.0;
      d->qpos[ball_qpos_ + 4] = d->qpos[ball_qpos_ + 5] = d->qpos[ball_qpos_ + 6] = 0.0;
      for (int k = 0; k < 6; ++k) d->qvel[ball_qvel_ + k] = 0.0;
      if (!ball_touched_) ball_start_ = b.xy_m;
    }

    ApplyBrokenJoint();
    const bool reuse_forward = i == 0 && StateIsThatOfLastForward();
    const auto start = std::chrono::steady_clock::now();
    StepOnce(reuse_forward);
    const auto stop = std::chrono::steady_clock::now();
    if (step_us_.size() < step_us_.capacity()) {
      step_us_.push_back(static_cast<float>(std::chrono::duration<double, std::micro>(stop - start).count()));
    }

    for (int w = 0; w < mjNWARNING; ++w) {
      if (d->warning[w].number > 0) {
        error_warning_ = w;
        error_time_s_ = t;
        return PlantStatus::kBlowUp;
      }
    }
    if (!std::isfinite(d->qpos[0]) || !std::isfinite(d->qpos[2])) {
      error_warning_ = mjWARN_BADQPOS;
      error_time_s_ = t;
      return PlantStatus::kBlowUp;
    }

    // the contacts of this step (computed at its start)
    for (int c = 0; c < d->ncon && !ball_touched_; ++c) {
      const mjContact& con = d->contact[c];
      if ((con.geom1 == ball_geom_ && IsRobotGeom(con.geom2)) || (con.geom2 == ball_geom_ && IsRobotGeom(con.geom1))) {
        ball_touched_ = true;
        first_touch_s_ = t;
      }
    }
    // leg-leg contacts: the only contacts between two robot geoms (the explicit pairs are
    // foot-floor, ball-floor and ball-foot)
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      if (!IsRobotGeom(con.geom1) || !IsRobotGeom(con.geom2)) continue;
      legs_touched_ = true;
      legs_penetration_m_ = std::max(legs_penetration_m_, -static_cast<double>(con.dist));
      const bool foot1 = con.geom1 == foot_geom_[0] || con.geom1 == foot_geom_[1];
      const bool foot2 = con.geom2 == foot_geom_[0] || con.geom2 == foot_geom_[1];
      if (foot1 && foot2) feet_touched_ = true;
    }
    if (!ball_touched_ && !config_.ball_velocity_m_s.isZero()) {
      ball_start_ = Eigen::Vector2d(d->qpos[ball_qpos_ + 0], d->qpos[ball_qpos_ + 1]);
    }
    if (ball_touched_) {
      ball_peak_speed_ = std::max(ball_peak_speed_, std::hypot(d->qvel[ball_qvel_], d->qvel[ball_qvel_ + 1]));
    }

    const double z = d->xpos[3 * torso_body_ + 2];
    const double up = std::clamp(d->xmat[9 * torso_body_ + 8], -1.0, 1.0);
    if (z < kFallHeightM || std::acos(up) > kFallTiltRad) {
      ++tick_;
      mj_forward(m, d);
      mj_subtreeVel(m, d);
      return PlantStatus::kFell;
    }
  }
  ++tick_;
  mj_forward(m, d);
  mj_subtreeVel(m, d);  // subtree_linvel (the true CoM velocity) for Truth()
  RememberForwardState();
  if (HasWarnings(d)) {
    for (int w = 0; w < mjNWARNING; ++w) {
      if (d->warning[w].number > 0 && error_warning_ < 0) error_warning_ = w;
    }
    error_time_s_ = d->time;
    return PlantStatus::kBlowUp;
  }
  return PlantStatus::kOk;
}

PlantTruth NaoPlant::Truth() const noexcept {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  PlantTruth t;
  t.time_s = d->time;
  t.com_m = Eigen::Vector3d(d->subtree_com + 3 * torso_body_);
  t.com_vel_m_s = Eigen::Vector3d(d->subtree_linvel + 3 * torso_body_);
  t.torso_z_m = d->xpos[3 * torso_body_ + 2];
  t.torso_tilt_rad = std::acos(std::clamp(d->xmat[9 * torso_body_ + 8], -1.0, 1.0));
  t.ball_m = Eigen::Vector3d(d->xpos + 3 * ball_body_);
  t.ball_vel_m_s = Eigen::Vector3d(d->qvel + ball_qvel_);
  t.legs_touched = legs_touched_;
  t.legs_penetration_m = legs_penetration_m_;
  t.feet_touched = feet_touched_;
  for (int k = 0; k < kNumJoints; ++k) t.joint_rad[static_cast<std::size_t>(k)] = d->qpos[qpos_adr_[static_cast<std::size_t>(k)]];
  for (int s = 0; s < 2; ++s) {
    const std::size_t i = static_cast<std::size_t>(s);
    t.sole_m[i] = Eigen::Vector3d(d->site_xpos + 3 * sole_site_[i]);
    const mjtNum* r = d->site_xmat + 9 * sole_site_[i];  // row-major: x axis = (r[0], r[3], r[6])
    t.sole_yaw_rad[i] = std::atan2(r[3], r[0]);
  }

  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  Eigen::Vector2d foot_moment = Eigen::Vector2d::Zero();
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    int other = -1;
    if (con.geom1 == floor_geom_) other = con.geom2;
    if (con.geom2 == floor_geom_) other = con.geom1;
    if (other < 0 || !IsRobotGeom(other)) continue;
    const double fn = NormalForce(c);
    if (fn <= 0.0) continue;
    t.floor_contact = true;
    t.floor_force_n += fn;
    moment += fn * Eigen::Vector2d(con.pos[0], con.pos[1]);
    for (int s = 0; s < 2; ++s) {
      if (other == foot_geom_[static_cast<std::size_t>(s)]) {
        t.foot_down[static_cast<std::size_t>(s)] = true;
        t.foot_force_n[static_cast<std::size_t>(s)] += fn;
        foot_moment += fn * Eigen::Vector2d(con.pos[0], con.pos[1]);
      }
    }
  }
  if (t.floor_contact) t.zmp_m = moment / t.floor_force_n;
  const double foot_force = t.foot_force_n[0] + t.foot_force_n[1];
  const bool feet_down = t.foot_down[0] || t.foot_down[1];
  if (feet_down) t.cop_m = foot_moment / foot_force;

  // bottom face of each foot box as a "sole" rectangle for SupportPolygon
  std::array<FootOutline, 2> outline;
  std::array<Eigen::Isometry3d, 2> face;
  for (int s = 0; s < 2; ++s) {
    const std::size_t i = static_cast<std::size_t>(s);
    const int g = foot_geom_[i];
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rot(d->geom_xmat + 9 * g);
    face[i].setIdentity();
    face[i].linear() = rot;
    face[i].translation() = Eigen::Vector3d(d->geom_xpos + 3 * g) - rot.col(2) * m->geom_size[3 * g + 2];
    outline[i].center_m = Eigen::Vector2d::Zero();
    outline[i].size_m = Eigen::Vector2d(2.0 * m->geom_size[3 * g], 2.0 * m->geom_size[3 * g + 1]);
  }
  // the bottom faces' corners on the ground, as hulls (counter-clockwise for convex::Gap)
  std::array<std::array<Eigen::Vector2d, 4>, 2> footprint{};
  std::array<int, 2> footprint_n{};
  for (std::size_t i = 0; i < 2; ++i) {
    std::array<Eigen::Vector2d, 4> corners{};
    const Eigen::Vector2d half = 0.5 * outline[i].size_m;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d local((k & 1 ? 1.0 : -1.0) * half.x(), (k & 2 ? 1.0 : -1.0) * half.y(), 0.0);
      corners[static_cast<std::size_t>(k)] = (face[i] * local).head<2>();
    }
    footprint_n[i] = convex::Hull(corners.data(), 4, footprint[i].data(), 4);
  }
  t.feet_gap_m = convex::Gap(footprint[0].data(), footprint_n[0], footprint[1].data(), footprint_n[1]);
  t.support = SupportPolygon::FromFeet(outline[0], face[0], t.foot_down[0], outline[1], face[1], t.foot_down[1]);
  if (t.floor_contact && t.support.size() >= 3) {
    t.zmp_outside_m = std::max(0.0, -t.support.SignedDistance(t.zmp_m));
  }

  // capture point of the true CoM, and the margins of the CoP and the capture point
  const double g = -m->opt.gravity[2];
  if (g > 0.0 && t.com_m.z() > 0.0) {
    t.capture_point_m = t.com_m.head<2>() + t.com_vel_m_s.head<2>() / std::sqrt(g / t.com_m.z());
  }
  if (feet_down && t.support.size() >= 3) {
    t.cop_margin_m = t.support.SignedDistance(t.cop_m);
    if (t.capture_point_m.allFinite()) t.capture_margin_m = t.support.SignedDistance(t.capture_point_m);
    for (int s = 0; s < 2; ++s) {
      const std::size_t i = static_cast<std::size_t>(s);
      if (!t.foot_down[i]) continue;
      const Eigen::Vector3d axis = face[i].linear().col(0);
      const Eigen::Vector2d forward = axis.head<2>().norm() > 1e-9 ? Eigen::Vector2d(axis.head<2>().normalized())
                                                                   : Eigen::Vector2d::UnitX();
      const double x = (t.cop_m - face[i].translation().head<2>()).dot(forward);
      const double edge = m->geom_size[3 * foot_geom_[i]] - std::abs(x);
      t.cop_sole_edge_m = std::isnan(t.cop_sole_edge_m) ? edge : std::min(t.cop_sole_edge_m, edge);
    }
  }
  return t;
}

std::string NaoPlant::ErrorMessage() const {
  const mjData* d = data_.get();
  const std::string name = error_warning_ >= 0 && error_warning_ < mjNWARNING ? kWarningNames[error_warning_] : "?";
  std::string text = "MuJoCo reported a numerical blow-up (warning " + name;
  if (error_warning_ >= 0 && error_warning_ < mjNWARNING) {
    text += " x" + std::to_string(d->warning[error_warning_].number) + ", info " +
            std::to_string(d->warning[error_warning_].lastinfo);
  }
  char buf[64];
  std::snprintf(buf, sizeof(buf), ") at t = %.3f s", error_time_s_);
  return text + buf;
}

}  // namespace naokick::sim

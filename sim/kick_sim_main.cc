// kick_sim: the naokick engine in closed loop with the MuJoCo NAO (DESIGN §4).
//
// Each 10 ms tick: plant sensors → RobotState → KickEngine::Tick → JointCommand → plant
// (rate limit, delay line, actuators) → 5 × mj_step. Headless. Exit status: 0 the robot stayed
// up (and for --scenario kick the ball was kicked), 1 it fell / the kick failed / MuJoCo blew up,
// 2 bad input or a load error (one line on stderr, no result files).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <mujoco/mujoco.h>

#include "naokick/kick_engine.h"
#include "naokick/kick_engine_config.h"
#include "naokick/robot_model.h"
#include "plant.h"
#include "recorder.h"
#include "run_summary.h"

namespace naokick::sim {
namespace {

constexpr double kTickS = 0.01;
constexpr double kGravity = 9.81;
constexpr double kFieldHalfM = 10.0;
constexpr double kMaxForceN = 500.0;
constexpr double kKickCapS = 20.0;          // default kick run: at most this long …
constexpr double kAfterKickS = 2.0;         // … and until this long after the kick ended
constexpr double kBalanceDefaultS = 5.0;    // stand / lean / lift default
constexpr double kMaxDurationS = 600.0;
constexpr double kMinBallMoveM = 0.1;       // a kick must move the ball farther than this

/// Bad input: reported as "kick_sim: <flag>: <problem>; accepted: <accepted>" with exit 2.
class UsageError : public std::runtime_error {
 public:
  UsageError(const std::string& flag, const std::string& problem, const std::string& accepted)
      : std::runtime_error(flag + ": " + problem + "; accepted: " + accepted) {}
};

std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

// urdfdom (console_bridge) prints its parse errors on stderr by itself; the contract allows one
// line there, and the error reaches the user through the exception. Restores fd 2 when destroyed.
class SilencedStderr {
 public:
  SilencedStderr() {
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    if (null >= 0) ::close(null);
  }
  ~SilencedStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
  }
  SilencedStderr(const SilencedStderr&) = delete;
  SilencedStderr& operator=(const SilencedStderr&) = delete;

 private:
  int saved_ = -1;
};

// MuJoCo's default warning handler prints to stdout (which may carry the JSON) and appends to
// MUJOCO_LOG.TXT in the working directory; the plant reads d->warning itself and reports the
// blow-up in one stderr line, so warnings are dropped here.
void IgnoreMujocoWarning(const char*) {}

std::string Quote(const std::string& s) { return "'" + s + "'"; }

// a finite double spanning the whole text
std::optional<double> ToDouble(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

double Number(const std::string& flag, const std::string& text, const std::string& what,
              const std::string& accepted) {
  const std::optional<double> v = ToDouble(text);
  if (!v) throw UsageError(flag, Quote(text) + " is not a finite number (" + what + ")", accepted);
  return *v;
}

std::vector<std::string> Split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t pos = text.find(sep, start);
    parts.push_back(text.substr(start, pos == std::string::npos ? std::string::npos : pos - start));
    if (pos == std::string::npos) break;
    start = pos + 1;
  }
  return parts;
}

std::string Fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

// "X,Y" on the field
Eigen::Vector2d FieldPoint(const std::string& flag, const std::string& text, const std::string& accepted) {
  const std::vector<std::string> xy = Split(text, ',');
  if (xy.size() != 2) throw UsageError(flag, Quote(text) + " is not X,Y", accepted);
  const Eigen::Vector2d p(Number(flag, xy[0], "X", accepted), Number(flag, xy[1], "Y", accepted));
  if (p.cwiseAbs().maxCoeff() > kFieldHalfM) {
    throw UsageError(flag, Quote(text) + " is outside the field", accepted);
  }
  return p;
}

double NonNegativeTime(const std::string& flag, const std::string& text, const std::string& accepted) {
  const double t = Number(flag, text, "time T", accepted);
  if (t < 0.0) throw UsageError(flag, "time " + Quote(text) + " is negative", accepted);
  return t;
}

Push ParsePush(const std::string& text) {
  const std::string flag = "--push";
  const std::string accepted = "T:FX,FY[:DUR] with T >= 0 s, |(FX,FY)| <= 500 N, 0 < DUR <= 1 s";
  const std::vector<std::string> parts = Split(text, ':');
  if (parts.size() != 2 && parts.size() != 3) throw UsageError(flag, Quote(text) + " is not T:FX,FY[:DUR]", accepted);
  Push p;
  p.t_s = NonNegativeTime(flag, parts[0], accepted);
  const std::vector<std::string> f = Split(parts[1], ',');
  if (f.size() != 2) throw UsageError(flag, Quote(text) + " is not T:FX,FY[:DUR]", accepted);
  p.fx_n = Number(flag, f[0], "FX", accepted);
  p.fy_n = Number(flag, f[1], "FY", accepted);
  if (std::hypot(p.fx_n, p.fy_n) > kMaxForceN) {
    throw UsageError(flag, "force |(" + f[0] + "," + f[1] + ")| = " + Fmt(std::hypot(p.fx_n, p.fy_n)) +
                               " N is too large", accepted);
  }
  if (parts.size() == 3) {
    p.duration_s = Number(flag, parts[2], "DUR", accepted);
    if (!(p.duration_s > 0.0 && p.duration_s <= 1.0)) {
      throw UsageError(flag, "duration " + Quote(parts[2]) + " is out of range", accepted);
    }
  }
  return p;
}

BallMove ParseMoveBall(const std::string& text) {
  const std::string flag = "--move-ball";
  const std::string accepted = "T:X,Y with T >= 0 s and |X|, |Y| <= 10 m";
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) throw UsageError(flag, Quote(text) + " is not T:X,Y", accepted);
  BallMove b;
  b.t_s = NonNegativeTime(flag, text.substr(0, colon), accepted);
  b.xy_m = FieldPoint(flag, text.substr(colon + 1), accepted);
  return b;
}

template <typename T>
T Choice(const std::string& flag, const std::string& text,
         const std::vector<std::pair<std::string, T>>& choices) {
  std::string accepted;
  for (const auto& [name, value] : choices) {
    if (name == text) return value;
    accepted += (accepted.empty() ? "" : "|") + name;
  }
  throw UsageError(flag, "unknown value " + Quote(text), accepted);
}

long Integer(const std::string& flag, const std::string& text, long lo, long hi) {
  const std::string accepted = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  errno = 0;
  char* end = nullptr;
  const long v = text.empty() ? 0 : std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || std::isspace(static_cast<unsigned char>(text.front()))) {
    throw UsageError(flag, Quote(text) + " is not an integer", accepted);
  }
  if (v < lo || v > hi) throw UsageError(flag, Quote(text) + " is out of range", accepted);
  return v;
}

double Bounded(const std::string& flag, const std::string& text, double lo, double hi, const std::string& unit) {
  const std::string accepted = "a number in [" + Fmt(lo) + ", " + Fmt(hi) + "] " + unit;
  const double v = Number(flag, text, unit, accepted);
  if (v < lo || v > hi) throw UsageError(flag, Quote(text) + " is out of range", accepted);
  return v;
}

void RequireFile(const std::string& flag, const std::string& path, const std::string& accepted) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw UsageError(flag, Quote(path) + " is not a readable file", accepted);
  std::ifstream in(path);
  if (!in) throw UsageError(flag, Quote(path) + " cannot be opened", accepted);
}

void RequireOutput(const std::string& flag, const std::string& path, bool allow_stdout) {
  const std::string accepted = allow_stdout ? "a file path in an existing directory, or '-' for stdout"
                                            : "a file path in an existing directory";
  if (allow_stdout && path == "-") return;
  if (path.empty()) throw UsageError(flag, "empty path", accepted);
  std::error_code ec;
  const std::filesystem::path p(path);
  if (std::filesystem::is_directory(p, ec)) throw UsageError(flag, Quote(path) + " is a directory", accepted);
  const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir, ec)) {
    throw UsageError(flag, "directory " + Quote(dir.string()) + " does not exist", accepted);
  }
}

struct Options {
  Eigen::Vector2d ball_m = Eigen::Vector2d(0.17, -0.05);
  Eigen::Vector2d target_m = Eigen::Vector2d(2.0, 0.0);
  KickMode mode = KickMode::kAuto;
  KickLeg leg = KickLeg::kAuto;
  KickAction action = KickAction::kKick;
  std::string scenario = "kick";
  bool support_left = true;
  std::vector<Push> pushes;
  std::vector<BallMove> ball_moves;
  bool no_preview = false;
  bool no_arms = false;
  std::optional<double> duration_s;
  std::string json_path;
  std::string log_path;
  std::string record_path;   // --record: mp4 of the run (sim/recorder.h)
  std::string snapshot_dir;  // --snapshots: one PNG per phase
  std::string camera = "side";
  std::string config_path;
  std::string model_path = ModelPath("kick_scene.xml");
  std::string urdf_path = ModelPath("nao.urdf");
  int delay_ticks = 1;
  std::uint32_t noise_seed = 0;
  double joint_noise_rad = 0.0;
  double imu_noise_rad = 0.0;
  double fsr_noise_n = 0.0;
  // plant faults (issue 7)
  double mass_error = 0.0;
  Eigen::Vector2d com_shift_m = Eigen::Vector2d::Zero();
  int broken_joint = -1;
  double broken_joint_t_s = 0.0;
  std::optional<double> ball_vanish_s;
};

// --broken-joint NAME:T — a joint with its own actuator (every one but RHipYawPitch)
std::pair<int, double> ParseBrokenJoint(const std::string& text) {
  const std::string flag = "--broken-joint";
  const std::string accepted = "NAME:T with NAME a NAO joint (e.g. RKneePitch; not RHipYawPitch, which follows "
                               "LHipYawPitch) and T >= 0 s";
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos) throw UsageError(flag, Quote(text) + " is not NAME:T", accepted);
  const std::string name = text.substr(0, colon);
  const int joint = JointIndexByName(name);
  if (joint < 0) throw UsageError(flag, "unknown joint " + Quote(name), accepted);
  if (joint == Index(JointId::kRHipYawPitch)) {
    throw UsageError(flag, "RHipYawPitch has no actuator of its own", accepted);
  }
  return {joint, NonNegativeTime(flag, text.substr(colon + 1), accepted)};
}

// Returns nullopt after printing --help.
std::optional<Options> ParseArgs(int argc, char** argv) {
  CLI::App app{"kick_sim: the naokick kick engine in closed loop with the MuJoCo NAO (DESIGN §4)", "kick_sim"};
  std::string ball = "0.17,-0.05", target = "2,0", kick = "auto", leg = "auto", scenario = "kick",
              support = "left", duration, delay = "1", seed = "0", joint_noise = "0", imu_noise = "0",
              fsr_noise = "0", mass_error = "0", com_shift = "0,0", broken_joint, ball_vanish;
  std::vector<std::string> pushes, moves;
  Options o;
  app.add_option("--ball", ball, "ball centre X,Y on the ground, robot frame [m] (default 0.17,-0.05)");
  app.add_option("--target", target, "where the ball should go X,Y [m] (default 2,0)");
  app.add_option("--kick", kick, "strength auto|precise|strong (default auto: by target distance)");
  app.add_option("--leg", leg, "kicking leg auto|left|right (default auto)");
  app.add_option("--scenario", scenario, "kick|stand|lean|lift (default kick)");
  app.add_option("--support", support, "support foot for lean/lift: left|right (default left)");
  app.add_option("--push", pushes, "T:FX,FY[:DUR] force [N] on the torso from T [s] for DUR [s] (0.02), repeatable")
      ->allow_extra_args(false);
  app.add_option("--move-ball", moves, "T:X,Y teleport the ball (at rest) at time T [s], repeatable")
      ->allow_extra_args(false);
  app.add_flag("--no-preview", o.no_preview, "ablation: CoM reference followed open loop");
  app.add_flag("--no-arms", o.no_arms, "ablation: arms held still");
  app.add_option("--duration", duration, "simulated seconds (default: kick until 2 s after it ends, max 20 s; else 5 s)");
  app.add_option("--json", o.json_path, "run summary JSON to PATH, or '-' for stdout");
  app.add_option("--log", o.log_path, "per-tick CSV log to PATH");
  app.add_option("--record", o.record_path, "render the run to an mp4 video (needs a display: xvfb-run -a kick_sim ...)");
  app.add_option("--snapshots", o.snapshot_dir, "render one PNG per phase into this existing directory");
  app.add_option("--camera", o.camera, "scene camera for --record/--snapshots: side|top (default side)");
  app.add_option("--config", o.config_path, "engine parameters (YAML)");
  app.add_option("--model", o.model_path, "MuJoCo scene (default models/kick_scene.xml)");
  app.add_option("--urdf", o.urdf_path, "robot model for the engine (default models/nao.urdf)");
  app.add_option("--delay-ticks", delay, "command of tick k acts during tick k+N, 0..10 (default 1)");
  app.add_option("--noise-seed", seed, "seed of the sensor noise (default 0)");
  app.add_option("--joint-noise", joint_noise, "encoder noise sigma [rad] (default 0)");
  app.add_option("--imu-noise", imu_noise, "IMU roll/pitch/yaw noise sigma [rad] (default 0)");
  app.add_option("--fsr-noise", fsr_noise, "FSR noise sigma [N] (default 0)");
  app.add_option("--mass-error", mass_error, "plant fault: every link mass (and inertia) x (1 + E), E in [-0.5, 0.5]");
  app.add_option("--com-shift", com_shift, "plant fault: torso CoM shifted by X,Y [m] in the torso frame, |X|,|Y| <= 0.1");
  app.add_option("--broken-joint", broken_joint, "plant fault NAME:T: from time T [s] the joint's actuator stops following (kp 0)");
  app.add_option("--ball-vanish", ball_vanish, "fault T: from time T [s] the ball position in the request is NaN");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    throw UsageError("command line", OneLine(e.what()), "the flags listed by kick_sim --help");
  }

  const std::string field = "X,Y finite with |X|, |Y| <= 10 m";
  o.ball_m = FieldPoint("--ball", ball, field);
  o.target_m = FieldPoint("--target", target, field);
  if ((o.target_m - o.ball_m).norm() < 0.05) {
    throw UsageError("--target", Quote(target) + " is within 0.05 m of the ball " + Quote(ball),
                     "a target at least 0.05 m from the ball");
  }
  o.mode = Choice<KickMode>("--kick", kick, {{"auto", KickMode::kAuto}, {"precise", KickMode::kPrecise},
                                             {"strong", KickMode::kStrong}});
  o.leg = Choice<KickLeg>("--leg", leg, {{"auto", KickLeg::kAuto}, {"left", KickLeg::kLeft}, {"right", KickLeg::kRight}});
  o.action = Choice<KickAction>("--scenario", scenario, {{"kick", KickAction::kKick}, {"stand", KickAction::kStand},
                                                         {"lean", KickAction::kLean}, {"lift", KickAction::kLift}});
  o.scenario = scenario;
  o.support_left = Choice<bool>("--support", support, {{"left", true}, {"right", false}});
  for (const std::string& p : pushes) o.pushes.push_back(ParsePush(p));
  for (const std::string& m : moves) o.ball_moves.push_back(ParseMoveBall(m));
  if (!duration.empty()) {
    const std::string accepted = "seconds in (0, 600]";
    const double d = Number("--duration", duration, "seconds", accepted);
    if (!(d > 0.0 && d <= kMaxDurationS)) throw UsageError("--duration", Quote(duration) + " is out of range", accepted);
    o.duration_s = d;
  }
  o.delay_ticks = static_cast<int>(Integer("--delay-ticks", delay, 0, 10));
  o.noise_seed = static_cast<std::uint32_t>(Integer("--noise-seed", seed, 0, 4294967295L));
  o.joint_noise_rad = Bounded("--joint-noise", joint_noise, 0.0, 0.1, "rad");
  o.imu_noise_rad = Bounded("--imu-noise", imu_noise, 0.0, 0.1, "rad");
  o.fsr_noise_n = Bounded("--fsr-noise", fsr_noise, 0.0, 20.0, "N");
  o.mass_error = Bounded("--mass-error", mass_error, -0.5, 0.5, "(fraction)");
  {
    const std::string accepted = "X,Y finite with |X|, |Y| <= 0.1 m";
    const std::vector<std::string> xy = Split(com_shift, ',');
    if (xy.size() != 2) throw UsageError("--com-shift", Quote(com_shift) + " is not X,Y", accepted);
    o.com_shift_m = Eigen::Vector2d(Number("--com-shift", xy[0], "X", accepted), Number("--com-shift", xy[1], "Y", accepted));
    if (o.com_shift_m.cwiseAbs().maxCoeff() > 0.1) throw UsageError("--com-shift", Quote(com_shift) + " is out of range", accepted);
  }
  if (!broken_joint.empty()) std::tie(o.broken_joint, o.broken_joint_t_s) = ParseBrokenJoint(broken_joint);
  if (!ball_vanish.empty()) o.ball_vanish_s = NonNegativeTime("--ball-vanish", ball_vanish, "T >= 0 s");
  if (!o.config_path.empty()) RequireFile("--config", o.config_path, "a readable YAML engine-parameters file");
  RequireFile("--model", o.model_path, "a readable MuJoCo MJCF scene like models/kick_scene.xml");
  RequireFile("--urdf", o.urdf_path, "a readable NAO URDF like models/nao.urdf");
  if (!o.json_path.empty()) RequireOutput("--json", o.json_path, true);
  if (!o.log_path.empty()) RequireOutput("--log", o.log_path, false);
  if (!o.record_path.empty()) RequireOutput("--record", o.record_path, false);
  std::error_code snapshot_ec;
  if (!o.snapshot_dir.empty() && !std::filesystem::is_directory(o.snapshot_dir, snapshot_ec)) {
    throw UsageError("--snapshots", Quote(o.snapshot_dir) + " is not a directory", "an existing directory");
  }
  Choice<int>("--camera", o.camera, {{"side", 0}, {"top", 1}});
  return o;
}

// --record/--snapshots: the renderer, or the one-line refusal (no display → try Xvfb).
void MakeRecorder(const Options& o, const mjModel* model, std::optional<Recorder>* recorder) {
  if (o.record_path.empty() && o.snapshot_dir.empty()) return;
  const std::string flag = o.record_path.empty() ? "--snapshots" : "--record";
  RecorderConfig rc;
  rc.video_path = o.record_path;
  rc.snapshot_dir = o.snapshot_dir;
  rc.camera = o.camera;
  try {
    recorder->emplace(model, rc);
  } catch (const DisplayError& e) {
    throw UsageError(flag, OneLine(e.what()), "a display; on a headless machine run under Xvfb: xvfb-run -a kick_sim ...");
  } catch (const std::exception& e) {
    throw UsageError(flag, OneLine(e.what()), "a scene camera, a writable output and ffmpeg on PATH");
  }
}

// ---- per-tick CSV -----------------------------------------------------------------------------
class CsvLog {
 public:
  explicit CsvLog(const std::string& path) : path_(path) {
    if (path.empty()) return;
    file_ = std::fopen(path.c_str(), "w");
    if (file_ == nullptr) throw UsageError("--log", Quote(path) + " cannot be written", "a writable file path");
    std::string header = "t,phase,status,com_ref_x,com_ref_y,com_meas_x,com_meas_y,com_true_x,com_true_y,com_true_z,"
                         "zmp_ref_x,zmp_ref_y,zmp_model_x,zmp_model_y,zmp_meas_x,zmp_meas_y,zmp_true_x,zmp_true_y,"
                         "kick_foot_target_x,kick_foot_target_y,kick_foot_target_z,l_sole_x,l_sole_y,l_sole_z,r_sole_x,r_sole_y,r_sole_z,"
                         "ball_x,ball_y,ball_z,swing_back_x,swing_back_y,swing_back_z,contact_x,contact_y,contact_z";
    for (int i = 0; i < 4; ++i) {
      for (const char* a : {"x", "y", "z"}) header += ",cp" + std::to_string(i) + "_" + a;
    }
    header += ",num_control_points";
    for (const std::string_view name : kJointNames) header += "," + std::string(name);
    std::fprintf(file_, "%s\n", header.c_str());
  }
  ~CsvLog() { Close(); }
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  void Row(double t, const JointCommand& c, const PlantTruth& truth) {
    if (file_ == nullptr) return;
    const KickDiagnostics& d = c.diag;
    const std::string_view phase = PhaseName(c.phase), status = StatusName(c.status);
    std::fprintf(file_, "%.3f,%.*s,%.*s", t, static_cast<int>(phase.size()), phase.data(),
                 static_cast<int>(status.size()), status.data());
    V(d.com_ref_m.x()); V(d.com_ref_m.y());
    V(d.com_measured_m.x()); V(d.com_measured_m.y());
    V3(truth.com_m);
    V(d.zmp_ref_m.x()); V(d.zmp_ref_m.y());
    V(d.zmp_model_m.x()); V(d.zmp_model_m.y());
    V(d.zmp_measured_m.x()); V(d.zmp_measured_m.y());
    V(truth.floor_contact ? truth.zmp_m.x() : std::nan(""));
    V(truth.floor_contact ? truth.zmp_m.y() : std::nan(""));
    V3(d.kick_foot_m);
    V3(truth.sole_m[0]);
    V3(truth.sole_m[1]);
    V3(truth.ball_m);
    V3(d.swing_back_m);
    V3(d.contact_m);
    for (const Eigen::Vector3d& cp : d.control_points_m) V3(cp);
    std::fprintf(file_, ",%d", d.num_control_points);
    for (double q : c.angles_rad) V(q);
    std::fputc('\n', file_);
  }

  bool Close() {
    if (file_ == nullptr) return true;
    const bool ok = std::fclose(file_) == 0;
    file_ = nullptr;
    return ok;
  }
  void Remove() {
    Close();
    if (!path_.empty()) std::remove(path_.c_str());
  }

 private:
  void V(double v) { std::fprintf(file_, ",%.9g", v); }
  void V3(const Eigen::Vector3d& v) {
    V(v.x());
    V(v.y());
    V(v.z());
  }
  std::string path_;
  std::FILE* file_ = nullptr;
};

// ---- the run ----------------------------------------------------------------------------------
int Run(const Options& o) {
  KickEngineConfig config;
  if (!o.config_path.empty()) {
    try {
      config = LoadKickEngineConfig(o.config_path);
    } catch (const std::exception& e) {
      throw UsageError("--config", OneLine(e.what()), "a YAML file of KickEngineConfig fields in their ranges");
    }
  }
  if (o.no_preview) config.balance.preview_enabled = false;
  if (o.no_arms) config.balance.arms_enabled = false;
  std::optional<KickEngine> engine;
  try {
    const SilencedStderr quiet;
    engine.emplace(config, o.urdf_path);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--config", OneLine(e.what()), "KickEngineConfig fields in their ranges");
  } catch (const std::exception& e) {
    throw UsageError("--urdf", OneLine(e.what()), "a NAO URDF like models/nao.urdf");
  }

  const double duration_cap = o.duration_s ? *o.duration_s : (o.action == KickAction::kKick ? kKickCapS : kBalanceDefaultS);
  const long max_ticks = std::lround(duration_cap / kTickS);

  PlantConfig pc;
  pc.model_path = o.model_path;
  pc.ball_m = o.ball_m;
  pc.target_m = o.target_m;
  pc.tick_s = kTickS;
  pc.delay_ticks = o.delay_ticks;
  pc.noise_seed = o.noise_seed;
  pc.joint_noise_rad = o.joint_noise_rad;
  pc.imu_noise_rad = o.imu_noise_rad;
  pc.fsr_noise_n = o.fsr_noise_n;
  pc.pushes = o.pushes;
  pc.ball_moves = o.ball_moves;
  pc.max_duration_s = duration_cap + 1.0;
  pc.mass_error = o.mass_error;
  pc.com_shift_m = o.com_shift_m;
  pc.broken_joint = o.broken_joint;
  pc.broken_joint_t_s = o.broken_joint_t_s;
  JointArray vmax{};
  for (int j = 0; j < kNumJoints; ++j) vmax[static_cast<std::size_t>(j)] = engine->model().limits(j).velocity_rad_s;
  std::optional<NaoPlant> plant;
  try {
    plant.emplace(pc, engine->StandPose(), engine->StandTorsoPose(), vmax);
  } catch (const std::exception& e) {
    throw UsageError("--model", OneLine(e.what()), "a MuJoCo scene like models/kick_scene.xml");
  }
  // rendering reads the plant between ticks; it never runs inside engine->Tick
  std::optional<Recorder> recorder;
  MakeRecorder(o, plant->model(), &recorder);

  CsvLog log(o.log_path);
  RunMetrics metrics;
  RunSummary summary;
  summary.scenario = o.scenario;
  summary.delay_ticks = o.delay_ticks;
  summary.com_height_m = engine->com_height_m();
  summary.com_true_height_m = plant->Truth().com_m.z();
  for (const Push& p : o.pushes) {
    PushEcho echo;
    echo.push = p;
    echo.impulse_ns = std::hypot(p.fx_n, p.fy_n) * p.duration_s;
    summary.pushes.push_back(echo);
  }

  KickRequest request;
  request.action = o.action;
  request.target_m = o.target_m;
  request.mode = o.mode;
  request.leg = o.leg;
  request.support_left = o.support_left;
  request.id = 1;

  std::vector<double> tick_us;
  tick_us.reserve(static_cast<std::size_t>(max_ticks) + 1);
  bool kick_started = false, kick_ended = false, aborted = false, fell = false, blew_up = false;
  bool have_choice = false, kick_left = false, strong = false;
  long end_tick = max_ticks;
  long ticks = 0;
  std::string error;
  const double sqrt_g_over_zc = std::sqrt(kGravity / engine->com_height_m());

  const auto wall_start = std::chrono::steady_clock::now();
  for (long k = 0; k < end_tick; ++k) {
    // report times on the tick grid (k · 10 ms): the accumulated mjData::time drifts by ulps
    const double t = static_cast<double>(k) * kTickS;
    const RobotState state = plant->ReadState();
    const PlantTruth truth = plant->Truth();
    request.ball_m = truth.ball_m.head<2>();
    if (o.ball_vanish_s && t + 0.5 * kTickS >= *o.ball_vanish_s) request.ball_m.setConstant(std::nan(""));

    const auto t0 = std::chrono::steady_clock::now();
    const JointCommand cmd = engine->Tick(state, request);
    const auto t1 = std::chrono::steady_clock::now();
    tick_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    ++ticks;

    // capture-point bound of each push at the tick it starts in
    for (PushEcho& p : summary.pushes) {
      if (p.capture_point_bound_ns < 0.0 && t + 0.5 * kTickS > p.push.t_s) {
        const Eigen::Vector2d dir(p.push.fx_n, p.push.fy_n);
        p.d_edge_m = truth.support.DistanceToEdge(truth.com_m.head<2>(), dir);
        p.capture_point_bound_ns = plant->robot_mass_kg() * p.d_edge_m * sqrt_g_over_zc;
      }
    }

    metrics.OnTick(t, cmd, truth);
    log.Row(t, cmd, truth);
    if (recorder) recorder->OnTick(plant->model(), plant->data(), t, PhaseName(cmd.phase));

    if (o.action == KickAction::kKick) {
      if (!kick_started && cmd.status == KickStatus::kUnreachable) {
        log.Remove();
        throw UsageError("--ball", "ball " + Fmt(o.ball_m.x()) + "," + Fmt(o.ball_m.y()) +
                                       " is out of the kicking leg's reach (the engine reported it unreachable)",
                         "a ball within reach of the chosen leg, e.g. the default 0.17,-0.05");
      }
      if (cmd.phase != Phase::kStand && cmd.phase != Phase::kHold) {
        if (!kick_started) {
          kick_started = true;
          have_choice = true;
          kick_left = cmd.kick_left;
          strong = cmd.strong;
        }
      }
      if (cmd.status == KickStatus::kAborted) aborted = true;
      // the engine reports kDone on the last center tick, then the phase is back to kStand
      const bool ended = kick_started && (cmd.phase == Phase::kStand || cmd.status == KickStatus::kDone);
      if (ended && !kick_ended) {
        kick_ended = true;
        if (!o.duration_s) end_tick = std::min(max_ticks, k + 1 + std::lround(kAfterKickS / kTickS));
      }
    }

    plant->Apply(cmd);
    const PlantStatus st = plant->Step();
    if (st == PlantStatus::kBlowUp) {
      blew_up = true;
      error = plant->ErrorMessage();
      break;
    }
    if (st == PlantStatus::kFell) {
      fell = true;
      break;
    }
  }
  const auto wall_stop = std::chrono::steady_clock::now();
  const double t_end = static_cast<double>(ticks) * kTickS;
  metrics.Finish(t_end);

  // ---- summary ----
  const PlantTruth final_truth = plant->Truth();
  summary.fell = fell;
  summary.phases = metrics.phases();
  summary.kick_duration_s = metrics.KickDuration();
  summary.kick_leg = o.action == KickAction::kKick ? (have_choice ? (kick_left ? "left" : "right") : "none") : "none";
  summary.kick_mode = o.action == KickAction::kKick ? (have_choice ? (strong ? "strong" : "precise") : "none") : "none";
  BallSummary& b = summary.ball;
  b.start_m = plant->ball_start_m();
  b.final_m = final_truth.ball_m.head<2>();
  b.distance_m = (b.final_m - b.start_m).norm();
  b.touched = plant->ball_touched();
  b.launch_speed_mps = plant->ball_peak_speed_mps();
  b.target_direction_deg = BearingDeg(o.target_m - b.start_m);
  if (b.distance_m > 1e-3) {
    b.direction_deg = BearingDeg(b.final_m - b.start_m);
    b.direction_error_deg = std::abs(WrapDeg180(*b.direction_deg - b.target_direction_deg));
  }
  summary.com_max_deviation_m = metrics.com_max_deviation_m();
  summary.zmp_max_outside_support_m = metrics.zmp_max_outside_support_m();
  summary.engine_tick_us = ComputeTimingStats(tick_us);
  summary.mj_step_us = ComputeTimingStats(std::vector<double>(plant->step_times_us().begin(), plant->step_times_us().end()));
  summary.ticks = static_cast<std::uint64_t>(ticks);
  summary.sim_time_s = t_end;
  summary.wall_time_s = std::chrono::duration<double>(wall_stop - wall_start).count();
  summary.realtime_factor = summary.wall_time_s > 0.0 ? t_end / summary.wall_time_s : 0.0;

  int exit_code = 0;
  if (blew_up) {
    summary.status = "error";
    summary.reason = error;
    exit_code = 1;
  } else if (fell) {
    summary.status = "fell";
    char buf[96];
    std::snprintf(buf, sizeof(buf), "the robot fell at t = %.2f s", t_end);
    summary.reason = buf;
    exit_code = 1;
  } else if (o.action == KickAction::kKick) {
    if (aborted) {
      summary.reason = "the engine aborted the kick";
    } else if (!kick_started) {
      summary.reason = "the kick never started";
    } else if (!kick_ended) {
      summary.reason = "the kick did not end within the run";
    } else if (!b.touched) {
      summary.reason = "the ball was not touched";
    } else if (b.distance_m <= kMinBallMoveM) {
      summary.reason = "the ball moved only " + Fmt(b.distance_m) + " m";
    }
    if (!summary.reason.empty()) {
      summary.status = "aborted";
      exit_code = 1;
    }
  }

  if (recorder && !recorder->Finish(plant->model(), plant->data())) {
    log.Remove();
    throw UsageError(o.record_path.empty() ? "--snapshots" : "--record", OneLine(recorder->error()),
                     "a writable output and a working ffmpeg");
  }
  if (!log.Close()) {
    log.Remove();
    throw UsageError("--log", Quote(o.log_path) + " could not be written completely", "a writable file path");
  }
  if (!o.json_path.empty()) {
    const std::string text = SummaryToJson(summary);
    if (o.json_path == "-") {
      std::cout << text << std::flush;
    } else {
      std::ofstream out(o.json_path, std::ios::trunc);
      out << text;
      out.close();
      if (!out) {
        std::remove(o.json_path.c_str());
        log.Remove();
        throw UsageError("--json", Quote(o.json_path) + " could not be written", "a writable file path or '-'");
      }
    }
  }
  if (exit_code != 0) std::fprintf(stderr, "kick_sim: %s (status %s)\n", summary.reason.c_str(), summary.status.c_str());
  return exit_code;
}

}  // namespace
}  // namespace naokick::sim

int main(int argc, char** argv) {
  using naokick::sim::UsageError;
  mju_user_warning = naokick::sim::IgnoreMujocoWarning;
  try {
    const std::optional<naokick::sim::Options> options = naokick::sim::ParseArgs(argc, argv);
    if (!options) return 0;
    return naokick::sim::Run(*options);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "kick_sim: %s\n", naokick::sim::OneLine(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kick_sim: internal error: %s\n", naokick::sim::OneLine(e.what()).c_str());
    return 1;
  }
}

// kick_sim: the naokick engine in closed loop with the MuJoCo NAO (README, "kick_sim").
//
// Each tick (the config's dt_s, 10 ms by default): plant sensors → RobotState → KickEngine::Tick →
// JointCommand → plant (rate limit, delay line, actuators) → dt_s / 2 ms mj_steps. Headless.
// Exit status: 0 the robot stayed up (and for --scenario kick the ball was kicked), 1 it fell /
// the kick failed / MuJoCo blew up, 2 bad input or a load error (one line on stderr, no result
// files). `--json -` and `--log -` write to stdout (one of them at a time).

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
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "cli_util.h"
#include "engine_cli.h"
#include <mujoco/mujoco.h>

#include "naokick/kick_engine.h"
#include "naokick/kick_engine_config.h"
#include "naokick/kick_planner.h"
#include "naokick/robot_model.h"
#include "closed_loop.h"
#include "plant.h"
#include "recorder.h"
#include "run_summary.h"
#ifdef NAOKICK_HAVE_LCM
#include "remote_engine.h"
#endif
#ifdef NAOKICK_HAVE_LOLA
#include "lola_server.h"
#endif

namespace naokick::sim {
namespace {

constexpr double kFieldHalfM = 10.0;
constexpr double kMaxForceN = 500.0;
constexpr double kMaxDurationS = 600.0;

/// Bad input: reported as "kick_sim: <flag>: <problem>; accepted: <accepted>" with exit 2.
using naokick::cli::OneLine;
using naokick::cli::SilencedStderr;
using naokick::cli::UsageError;

// MuJoCo's default warning handler prints to stdout (which may carry the JSON) and appends to
// MUJOCO_LOG.TXT in the working directory; the plant reads d->warning itself and reports the
// blow-up in one stderr line, so warnings are dropped here.
void IgnoreMujocoWarning(const char*) {}

std::string Quote(const std::string& s) { return "'" + s + "'"; }
std::string FormatXY(const Eigen::Vector2d& p) {
  std::ostringstream out;
  out << p.x() << "," << p.y();
  return out.str();
}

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
  bool no_feedback = false;
  std::optional<double> duration_s;
  std::string json_path;
  std::string log_path;
  std::string record_path;   // --record: mp4 of the run (sim/recorder.h)
  std::string snapshot_dir;  // --snapshots: one PNG per phase
  std::string camera = "side";
  std::string config_path;
  std::string lcm_url;         // --lcm: the engine is naokick_bridge on this LCM URL
  double lcm_timeout_s = 2.0;  // --lcm-timeout (also --lola's wait for each answer)
  double lcm_period_s = 0.0;   // --lcm-period (0: each state as soon as the last command came)
  std::string lola_path;       // --lola: the plant serves LoLA on this Unix socket to naokick_lola
  std::string model_path = ModelPath("kick_scene.xml");
  std::string urdf_path = ModelPath("nao.urdf");
  std::string distance_path = ModelPath("kick_distance.yaml");  // --distance-model ("none": no distance control)
  bool distance_path_given = false;  // --distance-model on the command line (remote engines take their own)
  std::string regions_path = ModelPath("kick_regions.yaml");  // --regions ("none": the face along the target)
  bool regions_path_given = false;
  int delay_ticks = 1;
  std::uint32_t noise_seed = 0;
  double joint_noise_rad = 0.0;
  double imu_noise_rad = 0.0;
  double fsr_noise_n = 0.0;
  double gyro_noise_rad_s = 0.0;
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();
  double actuator_kp_scale = 1.0;
  // plant faults (issue 7)
  double mass_error = 0.0;
  Eigen::Vector2d com_shift_m = Eigen::Vector2d::Zero();
  int broken_joint = -1;
  double broken_joint_t_s = 0.0;
  std::optional<double> ball_vanish_s;
  bool fixed_ball = false;
  // issue 13: a rolling start, a later request, the perceived ball
  Eigen::Vector2d ball_velocity_m_s = Eigen::Vector2d::Zero();
  std::optional<double> request_at_s;
  int ball_latency_ticks = 0;
  double ball_noise_m = 0.0;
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
  CLI::App app{"kick_sim: the naokick kick engine in closed loop with the MuJoCo NAO (see the README)", "kick_sim"};
  std::string ball = "0.17,-0.05", target = "2,0", kick = "auto", leg = "auto", scenario = "kick",
              support = "left", duration, delay = "1", seed = "0", joint_noise = "0", imu_noise = "0",
              fsr_noise = "0", gyro_noise = "0", gyro_bias = "0,0,0", kp_scale = "1", mass_error = "0", com_shift = "0,0", broken_joint, ball_vanish,
              ball_velocity = "0,0", request_at, ball_latency = "0", ball_noise = "0";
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
  app.add_flag("--no-feedback", o.no_feedback, "ablation: no measured state enters the balance");
  app.add_option("--duration", duration, "simulated seconds (default: kick until 2 s after it ends, max 20 s; else 5 s)");
  app.add_option("--json", o.json_path, "run summary JSON to PATH, or '-' for stdout");
  app.add_option("--log", o.log_path, "per-tick CSV log to PATH, or '-' for stdout (written when the run ends; "
                                     "not together with --json -)");
  app.add_option("--record", o.record_path, "render the run to an mp4 video (needs a display: xvfb-run -a kick_sim ...)");
  app.add_option("--snapshots", o.snapshot_dir, "render one PNG per phase into this existing directory");
  app.add_option("--camera", o.camera, "scene camera for --record/--snapshots: side|top (default side)");
  app.add_option("--config", o.config_path, "engine parameters (YAML)");
  std::string lcm_timeout = "2";
  std::string lcm_period = "0";
  app.add_option("--lcm", o.lcm_url, "the engine runs in naokick_bridge: lock-step over this LCM URL, "
                                     "e.g. udpm://239.255.76.67:7667?ttl=0 (the plant alone runs here)");
  app.add_option("--lcm-timeout", lcm_timeout, "with --lcm/--lola: seconds to wait for a command, (0, 600] (default 2)");
  app.add_option("--lcm-period", lcm_period,
                 "with --lcm: publish each tick's state no sooner than this many seconds after the last, [0, 1] "
                 "(0.01: the robot's cycle; default 0: as soon as the command came)");
  app.add_option("--lola", o.lola_path, "the plant serves LoLA's protocol on this Unix socket, lock-step at the "
                                        "config's dt_s; run naokick_lola --socket PATH (waits 10 s for it)");
  app.add_option("--model", o.model_path, "MuJoCo scene (default models/kick_scene.xml)");
  app.add_option("--urdf", o.urdf_path, "robot model for the engine (default models/nao.urdf)");
  app.add_option("--distance-model", o.distance_path,
                 "distance control from this calibration (tools/calibrate_distance.py; default "
                 "models/kick_distance.yaml; 'none': no distance control, the kick's full speed)");
  app.add_option("--regions", o.regions_path,
                 "the face's aim offsets per bearing from this region calibration (tools/calibrate_regions.py; "
                 "default models/kick_regions.yaml; 'none': the face along the target)");
  app.add_option("--delay-ticks", delay, "command of tick k acts during tick k+N, 0..10 (default 1)");
  app.add_option("--noise-seed", seed, "seed of the sensor noise (default 0)");
  app.add_option("--joint-noise", joint_noise, "encoder noise sigma [rad] (default 0)");
  app.add_option("--imu-noise", imu_noise, "IMU roll/pitch/yaw noise sigma [rad] (default 0)");
  app.add_option("--fsr-noise", fsr_noise, "FSR noise sigma [N] (default 0)");
  app.add_option("--gyro-noise", gyro_noise, "gyro noise sigma per axis [rad/s], [0, 1] (default 0)");
  app.add_option("--gyro-bias", gyro_bias, "gyro bias X,Y,Z per torso axis [rad/s], each in [-1, 1] (default 0,0,0)");
  app.add_option("--actuator-kp-scale", kp_scale, "factor on every servo's kp (scene: 150 N*m/rad legs), [0.2, 5] (default 1)");
  app.add_option("--mass-error", mass_error, "plant fault: every link mass (and inertia) x (1 + E), E in [-0.5, 0.5]");
  app.add_option("--com-shift", com_shift, "plant fault: torso CoM shifted by X,Y [m] in the torso frame, |X|,|Y| <= 0.1");
  app.add_option("--broken-joint", broken_joint, "plant fault NAME:T: from time T [s] the joint's actuator stops following (kp 0)");
  app.add_option("--ball-vanish", ball_vanish, "fault T: from time T [s] the ball position in the request is NaN");
  app.add_flag("--fixed-ball", o.fixed_ball, "the request keeps the --ball position on every tick (a host without "
                                             "ball perception, e.g. naokick_lola --ball); default: the true ball");
  app.add_option("--ball-velocity", ball_velocity, "VX,VY: the ball rolls from --ball with this velocity at t = 0 "
                                                   "[m/s], |VX|, |VY| <= 3 (default 0,0)");
  app.add_option("--request-at", request_at, "T: the scenario's request from time T [s] on, a stand request "
                                             "(same ball) before it, T in [0, 600] (default 0)");
  app.add_option("--ball-latency", ball_latency, "TICKS: the engine sees the ball of TICKS ticks ago, 0..100 (default 0)");
  app.add_option("--ball-noise", ball_noise, "SIGMA: Gaussian noise on each coordinate of the ball the engine sees "
                                             "[m], [0, 0.1], seeded by --noise-seed (default 0)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    throw UsageError("command line", OneLine(e.what()), "the flags listed by kick_sim --help");
  }
  o.distance_path_given = app.count("--distance-model") > 0;
  o.regions_path_given = app.count("--regions") > 0;

  const std::string field = "X,Y finite with |X|, |Y| <= 10 m";
  o.ball_m = FieldPoint("--ball", ball, field);
  o.target_m = FieldPoint("--target", target, field);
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
  o.gyro_noise_rad_s = Bounded("--gyro-noise", gyro_noise, 0.0, 1.0, "rad/s");
  {
    const std::string accepted = "X,Y,Z finite with |X|, |Y|, |Z| <= 1 rad/s";
    const std::vector<std::string> xyz = Split(gyro_bias, ',');
    if (xyz.size() != 3) throw UsageError("--gyro-bias", Quote(gyro_bias) + " is not X,Y,Z", accepted);
    static constexpr const char* kAxis[3] = {"X", "Y", "Z"};
    for (std::size_t i = 0; i < 3; ++i) {
      o.gyro_bias_rad_s(static_cast<Eigen::Index>(i)) = Number("--gyro-bias", xyz[i], kAxis[i], accepted);
    }
    if (o.gyro_bias_rad_s.cwiseAbs().maxCoeff() > 1.0) throw UsageError("--gyro-bias", Quote(gyro_bias) + " is out of range", accepted);
  }
  o.actuator_kp_scale = Bounded("--actuator-kp-scale", kp_scale, 0.2, 5.0, "(factor)");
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
  o.lcm_timeout_s = Bounded("--lcm-timeout", lcm_timeout, 0.001, 600.0, "s");
  o.lcm_period_s = Bounded("--lcm-period", lcm_period, 0.0, 1.0, "s");
  {
    const std::string accepted = "VX,VY finite with |VX|, |VY| <= 3 m/s";
    const std::vector<std::string> v = Split(ball_velocity, ',');
    if (v.size() != 2) throw UsageError("--ball-velocity", Quote(ball_velocity) + " is not VX,VY", accepted);
    o.ball_velocity_m_s = Eigen::Vector2d(Number("--ball-velocity", v[0], "VX", accepted),
                                          Number("--ball-velocity", v[1], "VY", accepted));
    if (o.ball_velocity_m_s.cwiseAbs().maxCoeff() > 3.0) {
      throw UsageError("--ball-velocity", Quote(ball_velocity) + " is out of range", accepted);
    }
  }
  if (!request_at.empty()) o.request_at_s = Bounded("--request-at", request_at, 0.0, kMaxDurationS, "s");
  o.ball_latency_ticks = static_cast<int>(Integer("--ball-latency", ball_latency, 0, 100));
  o.ball_noise_m = Bounded("--ball-noise", ball_noise, 0.0, 0.1, "m");
#ifndef NAOKICK_HAVE_LCM
  if (!o.lcm_url.empty()) {
    throw UsageError("--lcm", "this kick_sim was built without LCM", "a build with NAOKICK_BUILD_LCM=ON");
  }
#endif
#ifndef NAOKICK_HAVE_LOLA
  if (!o.lola_path.empty()) {
    throw UsageError("--lola", "this kick_sim was built without LoLA", "a build with NAOKICK_BUILD_LOLA=ON");
  }
#endif
  if (!o.lola_path.empty() && !o.lcm_url.empty()) {
    throw UsageError("--lola", "cannot be combined with --lcm", "one remote engine: --lcm URL or --lola PATH");
  }
  if (!o.lcm_url.empty() || !o.lola_path.empty()) {
    // the ablations configure the engine, which then runs in another process
    const char* remote = o.lcm_url.empty() ? "naokick_lola (--lola)" : "naokick_bridge (--lcm)";
    const char* engine_flag = o.lcm_url.empty() ? "naokick_lola --config" : "naokick_bridge --config";
    for (const auto& [set, flag, key] : {std::tuple{o.no_preview, "--no-preview", "balance.preview_enabled"},
                                         std::tuple{o.no_arms, "--no-arms", "balance.arms_enabled"},
                                         std::tuple{o.no_feedback, "--no-feedback", "balance.feedback_enabled"}}) {
      if (set) {
        throw UsageError(flag, std::string("configures the engine, which runs in ") + remote,
                         std::string(key) + ": false in the file given to " + engine_flag);
      }
    }
    if (o.distance_path_given) {
      throw UsageError("--distance-model", std::string("configures the engine, which runs in ") + remote,
                       std::string("no --distance-model here; give it to the engine: ") +
                           (o.lcm_url.empty() ? "naokick_lola --distance-model F" : "naokick_bridge --distance-model F"));
    }
    if (o.regions_path_given) {
      throw UsageError("--regions", std::string("configures the engine, which runs in ") + remote,
                       std::string("no --regions here; give it to the engine: ") +
                           (o.lcm_url.empty() ? "naokick_lola --regions F" : "naokick_bridge --regions F"));
    }
  }
  if (!o.config_path.empty()) RequireFile("--config", o.config_path, "a readable YAML engine-parameters file");
  RequireFile("--model", o.model_path, "a readable MuJoCo MJCF scene like models/kick_scene.xml");
  RequireFile("--urdf", o.urdf_path, "a readable NAO URDF like models/nao.urdf");
  if (!o.json_path.empty()) RequireOutput("--json", o.json_path, true);
  if (!o.log_path.empty()) RequireOutput("--log", o.log_path, true);
  if (o.log_path == "-" && o.json_path == "-") {
    throw UsageError("--log", "'-' (stdout) is already taken by --json -",
                     "stdout for one of --json and --log, a file path for the other");
  }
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

#ifdef NAOKICK_HAVE_LCM
// --lcm: the engine is naokick_bridge in another process; each tick publishes the request and the
// state and waits for the command of that tick (bridge/remote_engine.h); with a period, no sooner
// than that after the last tick's (the robot's pace: a passive listener such as lcm-logger, which
// cannot ask again, keeps up; lock-step alone runs about 10 times faster).
class LcmController final : public Controller {
 public:
  LcmController(const std::string& url, double timeout_s, double period_s, const KickRequest& first_request)
      : period_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(period_s))) {
    bridge::RemoteEngineConfig rc;
    rc.url = url;
    rc.timeout_s = timeout_s;
    rc.resend_s = std::min(0.1, timeout_s);
    try {
      remote_.emplace(rc);
    } catch (const std::exception& e) {
      throw UsageError("--lcm", OneLine(e.what()), "an LCM URL such as udpm://239.255.76.67:7667?ttl=0");
    }
    if (remote_->Connect(first_request) != bridge::RemoteStatus::kOk) {
      throw UsageError("--lcm", "no naokick_bridge acknowledged the request on " + Quote(url) + " within " +
                                    Fmt(timeout_s) + " s",
                       "a URL on which naokick_bridge runs (start it first)");
    }
    url_ = url;
    timeout_s_ = timeout_s;
  }
  bool Tick(const RobotState& state, const KickRequest& request, JointCommand* command) noexcept override {
    if (period_.count() > 0) {
      const auto now = std::chrono::steady_clock::now();
      if (next_ > now) std::this_thread::sleep_until(next_);
      next_ = std::max(now, next_) + period_;
    }
    status_ = remote_->Tick(state, request, command);
    tick_ = state.tick;
    return status_ == bridge::RemoteStatus::kOk;
  }
  std::string error() const override {
    if (status_ == bridge::RemoteStatus::kBadReply) {
      return "the command for tick " + std::to_string(tick_) + " carried an out-of-range phase or status";
    }
    return "no NAOKICK_COMMAND for tick " + std::to_string(tick_) + " within " + Fmt(timeout_s_) + " s on " +
           Quote(url_) + " (naokick_bridge stopped?)";
  }

 private:
  std::optional<bridge::RemoteEngine> remote_;
  std::chrono::steady_clock::duration period_;
  std::chrono::steady_clock::time_point next_{};
  bridge::RemoteStatus status_ = bridge::RemoteStatus::kOk;
  std::uint64_t tick_ = 0;
  std::string url_;
  double timeout_s_ = 2.0;
};
#endif

// A file made by mkstemp in the temporary directory, deleted when the object goes (also when a
// UsageError unwinds the run). Empty path: it could not be made.
class TempFile {
 public:
  TempFile() = default;
  static TempFile Make() {
    TempFile t;
    std::error_code ec;
    const std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
    if (ec) return t;
    std::string name = (dir / "kick_sim_log.XXXXXX").string();
    const int fd = ::mkstemp(name.data());
    if (fd < 0) return t;
    ::close(fd);
    t.path_ = name;
    return t;
  }
  TempFile(TempFile&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  TempFile& operator=(TempFile&&) = delete;
  ~TempFile() {
    if (!path_.empty()) std::remove(path_.c_str());
  }
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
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
  // the engine's own request limit (config request.min_target_distance_m), said before it starts
  if ((o.target_m - o.ball_m).norm() < config.request.min_target_distance_m) {
    std::ostringstream what, accepted;
    what << Quote(FormatXY(o.target_m)) << " is within " << config.request.min_target_distance_m
         << " m of the ball " << Quote(FormatXY(o.ball_m));
    accepted << "a target at least " << config.request.min_target_distance_m << " m from the ball";
    throw UsageError("--target", what.str(), accepted.str());
  }
  if (o.no_preview) config.balance.preview_enabled = false;
  if (o.no_arms) config.balance.arms_enabled = false;
  if (o.no_feedback) config.balance.feedback_enabled = false;
  std::optional<KickEngine> engine;
  try {
    const SilencedStderr quiet;
    engine.emplace(config, o.urdf_path);
    if (o.distance_path != "none") engine->SetDistanceModel(naokick::cli::LoadDistanceOption(o.distance_path));
    if (o.regions_path != "none") engine->SetRegionTable(naokick::cli::LoadRegionOption(o.regions_path));
  } catch (const UsageError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw UsageError("--config", OneLine(e.what()), "KickEngineConfig fields in their ranges");
  } catch (const std::exception& e) {
    throw UsageError("--urdf", OneLine(e.what()), "a NAO URDF like models/nao.urdf");
  }

  const double duration_cap = o.duration_s ? *o.duration_s : (o.action == KickAction::kKick ? kKickCapS : kBalanceDefaultS);

  PlantConfig pc;
  pc.model_path = o.model_path;
  pc.ball_m = o.ball_m;
  pc.target_m = o.target_m;
  pc.tick_s = config.dt_s;  // the plant ticks at the engine's period (LoLA: 12 ms)
  pc.delay_ticks = o.delay_ticks;
  pc.noise_seed = o.noise_seed;
  pc.joint_noise_rad = o.joint_noise_rad;
  pc.imu_noise_rad = o.imu_noise_rad;
  pc.fsr_noise_n = o.fsr_noise_n;
  pc.gyro_noise_rad_s = o.gyro_noise_rad_s;
  pc.gyro_bias_rad_s = o.gyro_bias_rad_s;
  pc.actuator_kp_scale = o.actuator_kp_scale;
  pc.pushes = o.pushes;
  pc.ball_moves = o.ball_moves;
  pc.ball_velocity_m_s = o.ball_velocity_m_s;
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
  } catch (const SceneError& e) {
    throw UsageError("--model", OneLine(e.what()), e.accepted());
  } catch (const std::exception& e) {
    // the plant ticks at the config's dt_s: one it cannot step to is the config's fault
    if (std::string(e.what()).rfind("tick ", 0) == 0) {
      throw UsageError("--config", "dt_s: " + OneLine(e.what()), "a dt_s of 1..50 scene timesteps, e.g. 0.01 or 0.012 (LoLA)");
    }
    throw UsageError("--model", OneLine(e.what()), "a MuJoCo scene like models/kick_scene.xml");
  }
  // rendering reads the plant between ticks; it never runs inside engine->Tick
  std::optional<Recorder> recorder;
  MakeRecorder(o, plant->model(), &recorder);

  // --log -: the CSV goes to a temporary file first and reaches stdout only when the run has
  // ended, so a run refused on the way (exit 2) still prints nothing
  const bool log_to_stdout = o.log_path == "-";
  const TempFile spool = log_to_stdout ? TempFile::Make() : TempFile();
  if (log_to_stdout && spool.path().empty()) {
    throw UsageError("--log", "'-': no temporary file for the stdout log could be made",
                     "a writable temporary directory (TMPDIR), or a file path");
  }
  std::optional<CsvLog> log;
  try {
    log.emplace(log_to_stdout ? spool.path() : o.log_path);
  } catch (const std::exception&) {
    throw UsageError("--log", Quote(o.log_path) + " cannot be written", "a writable file path");
  }

  ClosedLoopConfig lc;
  lc.request.action = o.action;
  lc.request.target_m = o.target_m;
  lc.request.mode = o.mode;
  lc.request.leg = o.leg;
  lc.request.support_left = o.support_left;
  lc.request.id = 1;
  lc.scenario = o.scenario;
  lc.duration_s = o.duration_s;
  lc.ball_vanish_s = o.ball_vanish_s;
  lc.fixed_ball = o.fixed_ball;
  lc.delay_ticks = o.delay_ticks;
  lc.robot_model = &engine->model();  // FK of the commands (summary's kick_foot_tracking)
  lc.pushes = o.pushes;
  lc.com_height_m = engine->com_height_m();
  lc.preview_enabled = config.balance.preview_enabled;
  lc.feedback_enabled = config.balance.feedback_enabled;
  lc.arms_enabled = config.balance.arms_enabled;
  lc.tick_s = config.dt_s;
  lc.request_at_s = o.request_at_s;
  lc.ball_latency_ticks = o.ball_latency_ticks;
  lc.ball_noise_m = o.ball_noise_m;
  lc.ball_noise_seed = o.noise_seed;

  // the controller: the engine in this process, or (--lcm) naokick_bridge in another one
  EngineController local(&*engine);
  Controller* controller = &local;
#ifdef NAOKICK_HAVE_LCM
  std::optional<LcmController> remote;
  if (!o.lcm_url.empty()) {
    KickRequest first = lc.request;
    first.ball_m = plant->Truth().ball_m.head<2>();
    remote.emplace(o.lcm_url, o.lcm_timeout_s, o.lcm_period_s, first);
    controller = &*remote;
  }
#endif
#ifdef NAOKICK_HAVE_LOLA
  std::optional<LolaServerController> lola;
  if (!o.lola_path.empty()) {
    try {
      lola.emplace(o.lola_path, 10.0, o.lcm_timeout_s);
    } catch (const std::exception& e) {
      throw UsageError("--lola", OneLine(e.what()), "a free socket path, and naokick_lola --socket PATH started within 10 s");
    }
    controller = &*lola;
  }
#endif

  TickObserver observer;
  if (recorder) {
    // rendering reads the plant between ticks; it never runs inside the controller's Tick
    observer = [&recorder](NaoPlant& p, const JointCommand& cmd, double t) {
      recorder->OnTick(p.model(), p.data(), t, PhaseName(cmd.phase));
    };
  }
  const ClosedLoopResult result = RunClosedLoop(lc, &*plant, controller, &*log, observer);
  if (result.end == LoopEnd::kUnreachable) {
    log->Remove();
    const std::string why = result.refusal == KickRefusal::kNone
                                ? std::string("is refused (the engine gave no reason over this link)")
                                : result.refusal == KickRefusal::kOutOfReach
                                      ? std::string("is out of the kicking leg's reach")
                                      : "is refused: " + std::string(KickRefusalText(result.refusal));
    // where the same kick works (the engine in this process; a remote one may be configured otherwise)
    std::string nearest;
    if (o.lcm_url.empty() && o.lola_path.empty() && result.refusal != KickRefusal::kNone) {
      KickRequest asked = lc.request;
      asked.ball_m = o.ball_m;
      const KickPlacement p = engine->NearestPlacement(asked);
      nearest = p.status == PlacementStatus::kOk
                    ? "; the nearest ball for this kick (target moved with it) is " + Fmt(p.placement.x()) + "," +
                          Fmt(p.placement.y()) + ", " + Fmt(1000.0 * (p.placement - o.ball_m).norm()) + " mm away"
                    : "; no ball within " + Fmt(100.0 * KickPlanner::kPlacementSearchM) + " cm gives this kick";
    }
    throw UsageError("--ball", "ball " + Fmt(o.ball_m.x()) + "," + Fmt(o.ball_m.y()) + " " + why +
                                   " (the engine reported it unreachable)" + nearest,
                     "a ball the chosen leg can kick towards the target, e.g. the default 0.17,-0.05; "
                     "naokick_region --bearing DEG names one for every bearing");
  }
  if (result.end == LoopEnd::kControllerFailed) {
    log->Remove();
    if (!o.lola_path.empty()) throw UsageError("--lola", result.error, "naokick_lola answering every sensor message");
    throw UsageError("--lcm", result.error, "a URL on which naokick_bridge answers (start it first)");
  }
  const RunSummary& summary = result.summary;
  const int exit_code = result.exit_code;

  if (recorder && !recorder->Finish(plant->model(), plant->data())) {
    log->Remove();
    throw UsageError(o.record_path.empty() ? "--snapshots" : "--record", OneLine(recorder->error()),
                     "a writable output and a working ffmpeg");
  }
  if (!log->Close()) {
    log->Remove();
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
        log->Remove();
        throw UsageError("--json", Quote(o.json_path) + " could not be written", "a writable file path or '-'");
      }
    }
  }
  if (log_to_stdout) {
    std::ifstream in(spool.path(), std::ios::binary);
    std::cout << in.rdbuf() << std::flush;
    if (!in || !std::cout) throw UsageError("--log", "the CSV could not be written to stdout", "a writable stdout");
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

#include "closed_loop.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string_view>

namespace naokick::sim {
namespace {

constexpr double kGravity = 9.81;

// the perceived ball's own noise stream, derived from the run's seed (the plant's sensor noise
// streams stay as they were)
std::mt19937::result_type BallNoiseSeed(std::uint32_t seed) {
  std::seed_seq seq{seed, 0x62616c6cu};  // "ball"
  std::array<std::mt19937::result_type, 1> out{};
  seq.generate(out.begin(), out.end());
  return out[0];
}

std::string Fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

// the summary's reason for an engine abort.
std::string AbortText(AbortReason reason, int fault_joint, KickRefusal refusal) {
  switch (reason) {
    case AbortReason::kJointNotFollowing:
      if (fault_joint >= 0 && fault_joint < kNumJoints) {
        return "the engine aborted: joint " +
               std::string(kJointNames[static_cast<std::size_t>(fault_joint)]) +
               " stopped following its commands";
      }
      return "the engine aborted: a joint stopped following its commands";
    case AbortReason::kRequestInvalid:
      return "the engine aborted the kick: the ball or target became invalid";
    case AbortReason::kBallMoved:
      return "the engine aborted the kick: the ball moved where " + std::string(KickRefusalText(refusal)) + " (" +
             std::string(AbortReasonName(reason)) + ")";
    case AbortReason::kNone: break;
  }
  return "the engine aborted the kick";
}

}  // namespace

double ClosedLoopConfig::DurationCap() const noexcept {
  return duration_s ? *duration_s : (request.action == KickAction::kKick ? kKickCapS : kBalanceDefaultS);
}

// ---- per-tick CSV -----------------------------------------------------------------------------
CsvLog::CsvLog(const std::string& path) : path_(path) {
  if (path.empty()) return;
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) throw std::runtime_error("'" + path + "' cannot be written");
  std::string header = "t,phase,status,com_ref_x,com_ref_y,com_meas_x,com_meas_y,com_true_x,com_true_y,com_true_z,"
                       "zmp_ref_x,zmp_ref_y,zmp_model_x,zmp_model_y,zmp_meas_x,zmp_meas_y,zmp_true_x,zmp_true_y,"
                       "kick_foot_target_x,kick_foot_target_y,kick_foot_target_z,l_sole_x,l_sole_y,l_sole_z,r_sole_x,r_sole_y,r_sole_z,l_sole_yaw,r_sole_yaw,"
                       "ball_x,ball_y,ball_z,swing_back_x,swing_back_y,swing_back_z,contact_x,contact_y,contact_z";
  for (int i = 0; i < 4; ++i) {
    for (const char* a : {"x", "y", "z"}) header += ",cp" + std::to_string(i) + "_" + a;
  }
  header += ",num_control_points";
  for (const std::string_view name : kJointNames) header += "," + std::string(name);
  for (const std::string_view name : kJointNames) header += ",true_" + std::string(name);
  header += ",feet_gap";
  std::fprintf(file_, "%s\n", header.c_str());
}

CsvLog::~CsvLog() { Close(); }

void CsvLog::Row(double t, const JointCommand& c, const PlantTruth& truth) {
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
  V(truth.sole_yaw_rad[0]);
  V(truth.sole_yaw_rad[1]);
  V3(truth.ball_m);
  V3(d.swing_back_m);
  V3(d.contact_m);
  for (const Eigen::Vector3d& cp : d.control_points_m) V3(cp);
  std::fprintf(file_, ",%d", d.num_control_points);
  for (double q : c.angles_rad) V(q);
  for (double q : truth.joint_rad) V(q);
  V(truth.feet_gap_m);
  std::fputc('\n', file_);
}

bool CsvLog::Close() {
  if (file_ == nullptr) return true;
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  return ok;
}

void CsvLog::Remove() {
  Close();
  if (!path_.empty()) std::remove(path_.c_str());
}

void CsvLog::V(double v) { std::fprintf(file_, ",%.9g", v); }

void CsvLog::V3(const Eigen::Vector3d& v) {
  V(v.x());
  V(v.y());
  V(v.z());
}

// ---- the loop ---------------------------------------------------------------------------------
ClosedLoopResult RunClosedLoop(const ClosedLoopConfig& config, NaoPlant* plant, Controller* controller,
                               CsvLog* log, const TickObserver& observer) {
  ClosedLoopResult result;
  const double duration_cap = config.DurationCap();
  const double tick_s = config.tick_s;
  const long max_ticks = std::lround(duration_cap / tick_s);
  const bool kick = config.request.action == KickAction::kKick;

  // the CoM deviation counts from the first push's start, else from the kick's (lean) start
  DeviationAnchor anchor;
  anchor.kick = kick;
  anchor.half_tick_s = 0.5 * kTickS;
  for (const Push& p : config.pushes) {
    if (!anchor.first_push_s || p.t_s < *anchor.first_push_s) anchor.first_push_s = p.t_s;
  }
  RunMetrics metrics(anchor);
  metrics.SetRobotModel(config.robot_model);
  RunSummary& summary = result.summary;
  summary.scenario = config.scenario;
  summary.delay_ticks = config.delay_ticks;
  summary.com_height_m = config.com_height_m;
  summary.com_true_height_m = plant->Truth().com_m.z();
  summary.preview_enabled = config.preview_enabled;
  summary.feedback_enabled = config.feedback_enabled;
  summary.arms_enabled = config.arms_enabled;
  summary.actuator_kp_scale = plant->config().actuator_kp_scale;
  summary.gyro_noise_rad_s = plant->config().gyro_noise_rad_s;
  summary.gyro_bias_rad_s = plant->config().gyro_bias_rad_s;
  summary.request_at_s = config.request_at_s;
  summary.ball_latency_ticks = config.ball_latency_ticks;
  summary.ball_noise_m = config.ball_noise_m;
  summary.ball_velocity_mps = plant->config().ball_velocity_m_s;
  for (const Push& p : config.pushes) {
    PushEcho echo;
    echo.push = p;
    echo.impulse_ns = std::hypot(p.fx_n, p.fy_n) * p.duration_s;
    summary.pushes.push_back(echo);
  }

  KickRequest request = config.request;
  KickRequest before = config.request;  // before request_at_s: stand, id 0
  before.action = KickAction::kStand;
  before.id = 0;
  // the perceived ball: the true ball of ball_latency_ticks ago plus noise
  std::vector<Eigen::Vector2d> true_ball;
  true_ball.reserve(static_cast<std::size_t>(max_ticks) + 1);
  std::mt19937 ball_rng(BallNoiseSeed(config.ball_noise_seed));
  std::normal_distribution<double> ball_normal(0.0, 1.0);
  bool gave_up = false;
  std::int64_t last_end_tick = -1;
  double end_seen_s = -1.0;  // grid time of the tick the last action ended (−1: not ended)
  std::vector<double> tick_us;
  tick_us.reserve(static_cast<std::size_t>(max_ticks) + 1);
  bool kick_started = false, kick_ended = false, aborted = false, fell = false, blew_up = false;
  AbortReason abort_reason = AbortReason::kNone;
  KickRefusal abort_refusal = KickRefusal::kNone;  // why a moved ball aborted the kick
  int fault_joint = -1;
  bool have_choice = false, kick_left = false, strong = false, ball_at_rest = true;
  long end_tick = max_ticks;
  long ticks = 0;
  std::string error;
  const double sqrt_g_over_zc = std::sqrt(kGravity / config.com_height_m);
  JointCommand cmd;

  const auto wall_start = std::chrono::steady_clock::now();
  for (long k = 0; k < end_tick; ++k) {
    // report times on the tick grid (k · tick_s): the accumulated mjData::time drifts by ulps
    const double t = static_cast<double>(k) * tick_s;
    const RobotState state = plant->ReadState();
    const PlantTruth truth = plant->Truth();
    const bool requested = !config.request_at_s || t + 0.5 * tick_s >= *config.request_at_s;
    request = requested ? config.request : before;
    true_ball.push_back(truth.ball_m.head<2>());
    const long seen = std::max(0L, k - static_cast<long>(config.ball_latency_ticks));
    request.ball_m = config.fixed_ball ? config.request.ball_m : true_ball[static_cast<std::size_t>(seen)];
    if (config.ball_noise_m > 0.0) {
      const double nx = ball_normal(ball_rng), ny = ball_normal(ball_rng);
      request.ball_m += config.ball_noise_m * Eigen::Vector2d(nx, ny);
    }
    if (config.ball_vanish_s && t + 0.5 * tick_s >= *config.ball_vanish_s) request.ball_m.setConstant(std::nan(""));

    const auto t0 = std::chrono::steady_clock::now();
    const bool ok = controller->Tick(state, request, &cmd);
    const auto t1 = std::chrono::steady_clock::now();
    if (!ok) {
      result.end = LoopEnd::kControllerFailed;
      result.error = controller->error();
      result.exit_code = 2;
      result.ticks = ticks;
      return result;
    }
    tick_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    ++ticks;

    // capture-point bound of each push at the tick it starts in
    for (PushEcho& p : summary.pushes) {
      if (p.capture_point_bound_ns < 0.0 && t + 0.5 * tick_s > p.push.t_s) {
        const Eigen::Vector2d dir(p.push.fx_n, p.push.fy_n);
        p.d_edge_m = truth.support.DistanceToEdge(truth.com_m.head<2>(), dir);
        p.capture_point_bound_ns = plant->robot_mass_kg() * p.d_edge_m * sqrt_g_over_zc;
      }
    }

    metrics.OnTick(t, cmd, truth);
    if (log != nullptr) log->Row(t, cmd, truth);
    if (observer) observer(*plant, cmd, t);
    // the start gate and the done signal (issue 13)
    if (cmd.status == KickStatus::kWaiting && cmd.wait_reason == WaitReason::kPlanning) {
      summary.gate.planning_s += tick_s;
    } else if (cmd.status == KickStatus::kWaiting) {
      summary.gate.waited_s += tick_s;
      const int why = static_cast<int>(cmd.wait_reason);
      if (why & static_cast<int>(WaitReason::kRobotSwaying)) summary.gate.robot_swaying = true;
      if (why & static_cast<int>(WaitReason::kBallRolling)) summary.gate.ball_rolling = true;
    }
    if (cmd.end_tick != last_end_tick) {
      last_end_tick = cmd.end_tick;
      end_seen_s = cmd.end_tick >= 0 ? t : -1.0;
      summary.motion_stable_after_end_s.reset();
    }
    if (end_seen_s >= 0.0 && cmd.motion_stable && !summary.motion_stable_after_end_s) {
      summary.motion_stable_after_end_s = t - end_seen_s;
    }
    summary.done.kick_id = cmd.kick_id;
    summary.done.outcome = std::string(KickOutcomeName(cmd.outcome));
    summary.done.end_time_s = cmd.end_tick >= 0 ? std::optional<double>(cmd.end_time_s) : std::nullopt;
    summary.motion_stable_at_end = cmd.motion_stable;
    if (cmd.status == KickStatus::kAborted && !aborted) {
      aborted = true;
      abort_reason = cmd.abort_reason;
      abort_refusal = cmd.refusal;
      fault_joint = cmd.fault_joint;
    }

    if (kick) {
      if (cmd.phase == Phase::kKick) {
        summary.ball.planned_foot_speed_mps = cmd.diag.contact_speed_mps;
        summary.ball.kick_ticks = cmd.diag.kick_ticks;
        summary.ball.face = StrikeFaceName(StrikeFaceFor(cmd.diag.face_normal_rad, cmd.kick_left));
        summary.ball.expected_distance_m = cmd.expected_distance_m;
        summary.ball.ball_along_kick_m = cmd.diag.ball_along_kick_m;
        summary.ball.aim_offset_deg = cmd.diag.aim_offset_rad * 180.0 / M_PI;
        summary.ball.predicted_feet_gap_m.reset();
        if (std::isfinite(cmd.diag.predicted_feet_gap_m)) summary.ball.predicted_feet_gap_m = cmd.diag.predicted_feet_gap_m;
        summary.ball.distance_limit = DistanceLimitName(cmd.distance_limit);
      }
      if (!kick_started && cmd.status == KickStatus::kUnreachable) {
        result.end = LoopEnd::kUnreachable;
        result.refusal = cmd.refusal;
        result.exit_code = 2;
        result.ticks = ticks;
        return result;
      }
      if (!kick_started && cmd.status == KickStatus::kGaveUp && !gave_up) {
        // the engine gave the kick up at the start gate: the run ends as after a kick
        gave_up = true;
        summary.gate.gave_up = true;
        if (!config.duration_s) end_tick = std::min(max_ticks, k + 1 + std::lround(kAfterKickS / tick_s));
      }
      if (cmd.phase != Phase::kStand && cmd.phase != Phase::kHold) {
        if (!kick_started) {
          kick_started = true;
          have_choice = true;
          kick_left = cmd.kick_left;
          strong = cmd.strong;
        }
      }
      // the engine reports kDone on the last center tick, then the phase is back to kStand
      const bool ended = kick_started && (cmd.phase == Phase::kStand || cmd.status == KickStatus::kDone);
      if (ended && !kick_ended) {
        kick_ended = true;
        if (!config.duration_s) end_tick = std::min(max_ticks, k + 1 + std::lround(kAfterKickS / tick_s));
      }
      // whether the ball still rolls when the run ends (its distance is then not a rest distance)
      ball_at_rest = truth.ball_vel_m_s.head<2>().norm() < kBallRestSpeedMps;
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
  const double t_end = static_cast<double>(ticks) * tick_s;
  metrics.Finish(t_end);
  result.ticks = ticks;

  // ---- summary ----
  const PlantTruth final_truth = plant->Truth();
  summary.fell = fell;
  summary.phases = metrics.phases();
  summary.kick_duration_s = metrics.KickDuration();
  summary.kick_leg = kick ? (have_choice ? (kick_left ? "left" : "right") : "none") : "none";
  summary.kick_mode = kick ? (have_choice ? (strong ? "strong" : "precise") : "none") : "none";
  BallSummary& b = summary.ball;
  b.start_m = plant->ball_start_m();
  b.final_m = final_truth.ball_m.head<2>();
  b.distance_m = (b.final_m - b.start_m).norm();
  b.touched = plant->ball_touched();
  b.launch_speed_mps = plant->ball_peak_speed_mps();
  b.at_rest = ball_at_rest;
  b.requested_distance_m = (config.request.target_m - b.start_m).norm();
  b.target_direction_deg = BearingDeg(config.request.target_m - b.start_m);
  if (b.distance_m > 1e-3) {
    b.direction_deg = BearingDeg(b.final_m - b.start_m);
    b.direction_error_deg = std::abs(WrapDeg180(*b.direction_deg - b.target_direction_deg));
  }
  summary.com_max_deviation_m = metrics.com_max_deviation_m();
  summary.zmp_max_outside_support_m = metrics.zmp_max_outside_support_m();
  summary.com_deviation_from = metrics.deviation_from();
  summary.com_deviation_from_s = metrics.deviation_from_s();
  summary.com_max_tracking_error_m = metrics.com_max_tracking_error_m();
  summary.cop_min_margin_m = metrics.cop_min_margin_m();
  summary.capture_point_min_margin_m = metrics.capture_point_min_margin_m();
  summary.post_kick_ticks = metrics.post_kick_ticks();
  summary.post_kick_edge_ticks = metrics.post_kick_edge_ticks();
  summary.one_foot_com_max_deviation_m = metrics.one_foot_com_max_deviation_m();
  summary.leg_contact_ticks = metrics.leg_contact_ticks();
  summary.leg_contact_max_depth_m = metrics.leg_contact_max_depth_m();
  summary.foot_contact_ticks = metrics.foot_contact_ticks();
  summary.kick_foot_floor_ticks = metrics.kick_foot_floor_ticks();
  summary.feet_min_gap_m = metrics.feet_min_gap_m();
  summary.kick_foot_max_position_error_m = metrics.kick_foot_max_position_error_m();
  summary.kick_foot_max_yaw_error_deg = metrics.kick_foot_max_yaw_error_deg();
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
  } else if (aborted && (kick || abort_reason != AbortReason::kNone)) {
    // the engine gave up (a balance scenario counts only when the engine says why)
    summary.status = "aborted";
    summary.reason = AbortText(abort_reason, fault_joint, abort_refusal);
    exit_code = 1;
  } else if (kick && gave_up) {
    summary.status = "gave_up";
    summary.reason = "the engine gave the kick up at the start gate after " + Fmt(summary.gate.waited_s) + " s (" +
                     std::string(WaitReasonName(cmd.wait_reason)) + ")";
    exit_code = 1;
  } else if (kick) {
    if (!kick_started) {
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
  result.exit_code = exit_code;
  return result;
}

}  // namespace naokick::sim

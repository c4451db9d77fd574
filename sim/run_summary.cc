#include "run_summary.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

namespace naokick::sim {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kRadToDeg = 180.0 / M_PI;

Json Xy(const Eigen::Vector2d& p) { return Json::array({p.x(), p.y()}); }

Json Optional(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

// JSON has no NaN/Inf: a non-finite metric becomes null instead of invalid text.
Json Finite(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace

TimingStats ComputeTimingStats(std::vector<double> samples) {
  TimingStats s;
  if (samples.empty()) return s;
  std::sort(samples.begin(), samples.end());
  const std::size_t n = samples.size();
  s.median = n % 2 == 1 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
  // nearest rank: the smallest value with at least 99 % of the sample at or below it
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(n)));
  s.p99 = samples[std::clamp<std::size_t>(rank, 1, n) - 1];
  s.max = samples.back();
  return s;
}

double BearingDeg(const Eigen::Vector2d& v) noexcept { return std::atan2(v.y(), v.x()) * kRadToDeg; }

double WrapDeg180(double deg) noexcept {
  if (!std::isfinite(deg)) return deg;
  double w = std::fmod(deg + 180.0, 360.0);
  if (w < 0.0) w += 360.0;
  return w - 180.0;
}

namespace {

void KeepMin(std::optional<double>* current, double v) {
  if (std::isfinite(v)) *current = *current ? std::min(**current, v) : v;
}

void KeepMax(std::optional<double>* current, double v) {
  if (std::isfinite(v)) *current = *current ? std::max(**current, v) : v;
}

}  // namespace

RunMetrics::RunMetrics(const DeviationAnchor& anchor) : anchor_(anchor) { phases_.reserve(32); }

const char* RunMetrics::deviation_from() const noexcept {
  if (!anchor_s_) return "none";
  if (anchor_.first_push_s) return "push";
  return anchor_.kick ? "kick" : "start";
}

void RunMetrics::KickFootTracking(const JointCommand& command, const PlantTruth& truth) {
  const Side kick = command.kick_left ? Side::kLeft : Side::kRight;
  const Side support = Other(kick);
  const Eigen::Isometry3d commanded =
      model_->SolePose(support, command.angles_rad).inverse() * model_->SolePose(kick, command.angles_rad);
  const std::size_t k = static_cast<std::size_t>(kick), s = static_cast<std::size_t>(support);
  const double support_yaw = truth.sole_yaw_rad[s];
  const Eigen::Vector3d real =
      Eigen::AngleAxisd(-support_yaw, Eigen::Vector3d::UnitZ()) * (truth.sole_m[k] - truth.sole_m[s]);
  const double position = (real - commanded.translation()).norm();
  const double yaw = std::abs(std::remainder(truth.sole_yaw_rad[k] - support_yaw -
                                                 std::atan2(commanded.linear()(1, 0), commanded.linear()(0, 0)),
                                             2.0 * M_PI)) * 180.0 / M_PI;
  if (!std::isfinite(position) || !std::isfinite(yaw)) return;
  kick_foot_position_m_ = std::max(kick_foot_position_m_.value_or(0.0), position);
  kick_foot_yaw_deg_ = std::max(kick_foot_yaw_deg_.value_or(0.0), yaw);
}

void RunMetrics::OnTick(double t_s, const JointCommand& command, const PlantTruth& truth) {
  if (!have_phase_ || command.phase != phase_) {
    if (have_phase_) phases_.back().end_s = t_s;
    PhaseSpan span;
    span.name = std::string(PhaseName(command.phase));
    span.start_s = span.end_s = t_s;
    phases_.push_back(span);
    phase_ = command.phase;
    have_phase_ = true;
  }
  PhaseSpan& span = phases_.back();
  ++span.ticks;

  // the true CoM from the anchor tick on
  if (!anchor_s_) {
    const bool here = anchor_.first_push_s ? t_s + anchor_.half_tick_s > *anchor_.first_push_s
                                           : (!anchor_.kick || command.phase == Phase::kLean);
    if (here && truth.com_m.allFinite()) {
      anchor_s_ = t_s;
      anchor_com_ = truth.com_m.head<2>();
    }
  }
  if (anchor_s_) {
    const double dev = (truth.com_m.head<2>() - anchor_com_).norm();
    if (std::isfinite(dev)) com_max_deviation_m_ = std::max(com_max_deviation_m_, dev);
  }
  const double track = (truth.com_m.head<2>() - command.diag.com_ref_m).norm();
  if (std::isfinite(track)) com_max_tracking_error_m_ = std::max(com_max_tracking_error_m_, track);

  const bool down = truth.foot_down[0] || truth.foot_down[1];
  const bool edge = down && truth.cop_sole_edge_m < kSoleEdgeM;
  if (down) {
    zmp_max_outside_m_ = std::max(zmp_max_outside_m_, truth.zmp_outside_m);
    ++span.contact_ticks;
    KeepMin(&span.cop_min_margin_m, truth.cop_margin_m);
    KeepMin(&span.capture_point_min_margin_m, truth.capture_margin_m);
    if (anchor_s_) {  // the run's margins over the same ticks as the CoM deviation
      KeepMin(&cop_min_margin_m_, truth.cop_margin_m);
      KeepMin(&capture_min_margin_m_, truth.capture_margin_m);
    }
    if (edge) ++span.sole_edge_ticks;
  }
  if (model_ != nullptr && command.phase == Phase::kKick) KickFootTracking(command, truth);
  if (truth.legs_touched) {
    ++span.leg_contact_ticks;
    ++leg_contact_ticks_;
    leg_contact_max_depth_m_ = std::max(leg_contact_max_depth_m_, truth.legs_penetration_m);
  }
  if (truth.feet_touched) ++foot_contact_ticks_;
  const bool in_air = command.phase == Phase::kSwingBack || command.phase == Phase::kKick || command.phase == Phase::kReturn;
  if (in_air && truth.foot_down[command.kick_left ? 0 : 1]) ++kick_foot_floor_ticks_;
  if (in_air && std::isfinite(truth.feet_gap_m)) KeepMin(&feet_min_gap_m_, truth.feet_gap_m);
  // on one foot: from the first lift tick until a center or stand tick
  if (one_foot_ == OneFoot::kBefore && command.phase == Phase::kLift && truth.com_m.allFinite()) {
    one_foot_ = OneFoot::kOn;
    lift_com_ = truth.com_m.head<2>();
  } else if (one_foot_ == OneFoot::kOn && (command.phase == Phase::kCenter || command.phase == Phase::kStand)) {
    one_foot_ = OneFoot::kAfter;
  }
  if (one_foot_ == OneFoot::kOn) KeepMax(&one_foot_deviation_m_, (truth.com_m.head<2>() - lift_com_).norm());

  if (command.phase == Phase::kPutDown) {
    put_down_seen_ = true;
  } else if (put_down_seen_) {
    ++post_kick_ticks_;
    if (edge) ++post_kick_edge_ticks_;
  }
}

void RunMetrics::Finish(double t_end_s) {
  if (have_phase_) phases_.back().end_s = t_end_s;
}

std::optional<double> RunMetrics::KickDuration() const {
  std::optional<double> start;
  std::optional<double> end;
  for (std::size_t i = 0; i < phases_.size(); ++i) {
    if (!start && phases_[i].name == PhaseName(Phase::kLean)) start = phases_[i].start_s;
    if (start && phases_[i].name == PhaseName(Phase::kCenter) && i + 1 < phases_.size()) {
      end = phases_[i].end_s;
    }
  }
  if (start && end) return *end - *start;
  return std::nullopt;
}

std::string SummaryToJson(const RunSummary& s) {
  Json j;
  j["status"] = s.status;
  j["fell"] = s.fell;
  j["scenario"] = s.scenario;
  j["kick_leg"] = s.kick_leg;
  j["kick_mode"] = s.kick_mode;
  Json phases = Json::array();
  for (const PhaseSpan& p : s.phases) {
    phases.push_back(Json{{"name", p.name},
                          {"start_s", p.start_s},
                          {"end_s", p.end_s},
                          {"ticks", p.ticks},
                          {"contact_ticks", p.contact_ticks},
                          {"cop_min_margin_m", Optional(p.cop_min_margin_m)},
                          {"capture_point_min_margin_m", Optional(p.capture_point_min_margin_m)},
                          {"sole_edge_ticks", p.sole_edge_ticks},
                          {"leg_contact_ticks", p.leg_contact_ticks}});
  }
  j["phases"] = phases;
  j["kick_duration_s"] = Optional(s.kick_duration_s);
  j["ball"] = Json{{"start", Xy(s.ball.start_m)},
                   {"final", Xy(s.ball.final_m)},
                   {"distance_m", Finite(s.ball.distance_m)},
                   {"launch_speed_mps", Finite(s.ball.launch_speed_mps)},
                   {"at_rest", s.ball.at_rest},
                   {"planned_foot_speed_mps", Finite(s.ball.planned_foot_speed_mps)},
                   {"kick_ticks", s.ball.kick_ticks},
                   {"face", s.ball.face},
                   {"requested_distance_m", Finite(s.ball.requested_distance_m)},
                   {"expected_distance_m", Finite(s.ball.expected_distance_m)},
                   {"ball_along_kick_m", Finite(s.ball.ball_along_kick_m)},
                   {"aim_offset_deg", Finite(s.ball.aim_offset_deg)},
                   {"predicted_feet_gap_m", Optional(s.ball.predicted_feet_gap_m)},
                   {"distance_limit", s.ball.distance_limit},
                   {"direction_deg", Optional(s.ball.direction_deg)},
                   {"target_direction_deg", Finite(s.ball.target_direction_deg)},
                   {"direction_error_deg", Optional(s.ball.direction_error_deg)},
                   {"touched", s.ball.touched}};
  j["com_max_deviation_m"] = Finite(s.com_max_deviation_m);
  j["zmp_max_outside_support_m"] = Finite(s.zmp_max_outside_support_m);
  Json pushes = Json::array();
  for (const PushEcho& p : s.pushes) {
    pushes.push_back(Json{{"t_s", p.push.t_s},
                          {"fx_n", p.push.fx_n},
                          {"fy_n", p.push.fy_n},
                          {"duration_s", p.push.duration_s},
                          {"impulse_ns", p.impulse_ns},
                          {"impulse_x_ns", p.push.impulse_x_ns()},
                          {"impulse_y_ns", p.push.impulse_y_ns()},
                          {"capture_point_bound_ns", p.capture_point_bound_ns >= 0.0
                                                         ? Json(p.capture_point_bound_ns)
                                                         : Json(nullptr)},
                          {"d_edge_m", p.d_edge_m}});
  }
  j["pushes"] = pushes;
  j["engine_tick_us"] = Json{{"median", s.engine_tick_us.median},
                             {"p99", s.engine_tick_us.p99},
                             {"max", s.engine_tick_us.max}};
  j["mj_step_us"] = Json{{"median", s.mj_step_us.median}, {"p99", s.mj_step_us.p99}, {"max", s.mj_step_us.max}};
  j["ticks"] = s.ticks;
  j["realtime_factor"] = Finite(s.realtime_factor);
  // extras
  if (!s.reason.empty()) j["reason"] = s.reason;
  j["sim_time_s"] = s.sim_time_s;
  j["wall_time_s"] = s.wall_time_s;
  j["com_height_m"] = s.com_height_m;
  j["com_true_height_m"] = s.com_true_height_m;
  j["delay_ticks"] = s.delay_ticks;
  j["com_deviation_from"] = s.com_deviation_from;
  j["com_deviation_from_s"] = Optional(s.com_deviation_from_s);
  j["com_max_tracking_error_m"] = Finite(s.com_max_tracking_error_m);
  j["cop_min_margin_m"] = Optional(s.cop_min_margin_m);
  j["capture_point_min_margin_m"] = Optional(s.capture_point_min_margin_m);
  j["post_kick_ticks"] = s.post_kick_ticks;
  j["post_kick_edge_ticks"] = s.post_kick_edge_ticks;
  j["one_foot_com_max_deviation_m"] = Optional(s.one_foot_com_max_deviation_m);
  j["leg_contact_ticks"] = s.leg_contact_ticks;
  j["leg_contact_max_depth_m"] = Finite(s.leg_contact_max_depth_m);
  j["foot_contact_ticks"] = s.foot_contact_ticks;
  j["kick_foot_floor_ticks"] = s.kick_foot_floor_ticks;
  j["feet_min_gap_m"] = Optional(s.feet_min_gap_m);
  j["kick_foot_tracking"] = Json{{"max_position_error_m", Optional(s.kick_foot_max_position_error_m)},
                                 {"max_yaw_error_deg", Optional(s.kick_foot_max_yaw_error_deg)}};
  j["ablations"] = Json{{"preview_enabled", s.preview_enabled},
                        {"feedback_enabled", s.feedback_enabled},
                        {"arms_enabled", s.arms_enabled}};
  j["actuator_kp_scale"] = s.actuator_kp_scale;
  j["gyro_noise_rad_s"] = s.gyro_noise_rad_s;
  j["gyro_bias_rad_s"] = Json::array({s.gyro_bias_rad_s.x(), s.gyro_bias_rad_s.y(), s.gyro_bias_rad_s.z()});
  Json reasons = Json::array();
  if (s.gate.robot_swaying) reasons.push_back("robot_swaying");
  if (s.gate.ball_rolling) reasons.push_back("ball_rolling");
  j["gate"] = Json{{"waited_s", s.gate.waited_s}, {"planning_s", s.gate.planning_s}, {"reasons", reasons}, {"gave_up", s.gate.gave_up}};
  j["done"] = Json{{"kick_id", s.done.kick_id}, {"outcome", s.done.outcome}, {"end_time_s", Optional(s.done.end_time_s)}};
  j["motion_stable_at_end"] = s.motion_stable_at_end;
  j["motion_stable_after_end_s"] = Optional(s.motion_stable_after_end_s);
  j["request_at_s"] = Optional(s.request_at_s);
  j["ball_latency_ticks"] = s.ball_latency_ticks;
  j["ball_noise_m"] = s.ball_noise_m;
  j["ball_velocity_mps"] = Xy(s.ball_velocity_mps);
  return j.dump(2) + "\n";
}

}  // namespace naokick::sim

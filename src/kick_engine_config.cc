#include "naokick/kick_engine_config.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

#include "config_check.h"

namespace naokick {

using detail::In;
using detail::Require;

namespace {

// a component's config validated with the engine's tick period (the engine copies dt_s into it)
template <typename Config>
void ValidateAtTick(Config c, double dt_s) {
  c.dt_s = dt_s;
  c.Validate();
}

using internal::ConfigKey;
using Field = ConfigKey;
using FieldTable = std::map<std::string, Field>;

void AddDouble(FieldTable* t, const std::string& key, double* p) { (*t)[key] = {Field::Kind::kDouble, key, p}; }
void AddInt(FieldTable* t, const std::string& key, int* p) { (*t)[key] = {Field::Kind::kInt, key, p}; }
void AddBool(FieldTable* t, const std::string& key, bool* p) { (*t)[key] = {Field::Kind::kBool, key, p}; }
void AddDoubles(FieldTable* t, const std::string& key, double* p, int n) {
  (*t)[key] = {Field::Kind::kDoubles, key, p, n};
}

FieldTable Fields(KickEngineConfig* c) {
  FieldTable t;
  AddDouble(&t, "dt_s", &c->dt_s);
  AddDouble(&t, "max_foot_yaw_rad", &c->max_foot_yaw_rad);
  AddDouble(&t, "kick_speed_fraction", &c->kick_speed_fraction);
  AddDouble(&t, "strong_toe_follow_through_m", &c->strong_toe_follow_through_m);
  AddInt(&t, "max_kick_ticks", &c->max_kick_ticks);
  AddDouble(&t, "stiffness_rise_per_s", &c->stiffness_rise_per_s);
  AddBool(&t, "coordinated_leg_limit", &c->coordinated_leg_limit);
  AddDouble(&t, "distance.foot_speed_mps", &c->distance.foot_speed_mps);
  AddDouble(&t, "distance.foot_lag_s", &c->distance.foot_lag_s);
  AddBool(&t, "tracking.check", &c->tracking.check);
  AddDouble(&t, "tracking.stiffness_nm_per_rad", &c->tracking.stiffness_nm_per_rad);
  AddDouble(&t, "tracking.damping_nm_s_per_rad", &c->tracking.damping_nm_s_per_rad);
  AddDouble(&t, "tracking.armature_kg_m2", &c->tracking.armature_kg_m2);
  AddDouble(&t, "tracking.pitch_torque_nm", &c->tracking.pitch_torque_nm);
  AddDouble(&t, "tracking.roll_torque_nm", &c->tracking.roll_torque_nm);
  AddDouble(&t, "tracking.delay_s", &c->tracking.delay_s);
  AddDouble(&t, "tracking.settle_s", &c->tracking.settle_s);
  AddDouble(&t, "tracking.min_gap_m", &c->tracking.min_gap_m);
  AddInt(&t, "tracking.slice_ticks", &c->tracking.slice_ticks);
  AddBool(&t, "aim.fixed", &c->aim.fixed);
  AddDouble(&t, "aim.fixed_offset_rad", &c->aim.fixed_offset_rad);
  AddBool(&t, "aim.correct_bias", &c->aim.correct_bias);
  AddDouble(&t, "distance.cruise_before_contact_m", &c->distance.cruise_before_contact_m);
  AddDouble(&t, "distance.lift_slope", &c->distance.lift_slope);
  AddDouble(&t, "distance.strong_lift_slope", &c->distance.strong_lift_slope);
  AddDouble(&t, "stance.torso_height_m", &c->stance.torso_height_m);
  AddDouble(&t, "stance.foot_y_m", &c->stance.foot_y_m);
  AddDouble(&t, "stance.torso_pitch_rad", &c->stance.torso_pitch_rad);
  AddDouble(&t, "stance.lift_height_m", &c->stance.lift_height_m);
  AddBool(&t, "balance.preview_enabled", &c->balance.preview_enabled);
  AddBool(&t, "balance.arms_enabled", &c->balance.arms_enabled);
  AddDouble(&t, "balance.com_feedback_gain", &c->balance.com_feedback_gain);
  AddDouble(&t, "balance.com_velocity_feedback_gain", &c->balance.com_velocity_feedback_gain);
  AddDouble(&t, "balance.fall_tilt_rad", &c->balance.fall_tilt_rad);
  AddDouble(&t, "balance.fall_capture_margin_m", &c->balance.fall_capture_margin_m);
  AddDouble(&t, "balance.fall_capture_s", &c->balance.fall_capture_s);
  AddDouble(&t, "balance.com_error_gain", &c->balance.com_error_gain);
  AddDouble(&t, "balance.com_rate_gain_s", &c->balance.com_rate_gain_s);
  AddDouble(&t, "balance.stabiliser_max_m", &c->balance.stabiliser_max_m);
  AddDouble(&t, "balance.capture_point_gain", &c->balance.capture_point_gain);
  AddDouble(&t, "balance.capture_point_max_m", &c->balance.capture_point_max_m);
  AddDouble(&t, "balance.capture_point_fade_s", &c->balance.capture_point_fade_s);
  AddDouble(&t, "balance.capture_point_deadband_m", &c->balance.capture_point_deadband_m);
  AddDouble(&t, "balance.counterweight.zmp_gain", &c->balance.counterweight.zmp_gain);
  AddDouble(&t, "balance.counterweight.com_gain", &c->balance.counterweight.com_gain);
  AddDouble(&t, "balance.counterweight.filter_s", &c->balance.counterweight.filter_s);
  AddDouble(&t, "balance.counterweight.max_offset_rad", &c->balance.counterweight.max_offset_rad);
  AddDouble(&t, "balance.counterweight.max_speed_rad_s", &c->balance.counterweight.max_speed_rad_s);
  AddBool(&t, "balance.com_height_from_model", &c->balance.com_height_from_model);
  AddBool(&t, "balance.feedback_enabled", &c->balance.feedback_enabled);
  AddDouble(&t, "estimator.tilt_filter_s", &c->estimator.tilt_filter_s);
  AddDouble(&t, "estimator.com_noise_m", &c->estimator.com_noise_m);
  AddDouble(&t, "estimator.com_accel_noise_m_s2", &c->estimator.com_accel_noise_m_s2);
  AddDouble(&t, "estimator.fall_release_s", &c->estimator.fall_release_s);
  AddDouble(&t, "estimator.fall_release_tilt_rad", &c->estimator.fall_release_tilt_rad);
  AddDouble(&t, "preview.com_height_m", &c->preview.com_height_m);
  AddDouble(&t, "preview.q", &c->preview.q);
  AddDouble(&t, "preview.r", &c->preview.r);
  AddDouble(&t, "preview.horizon_s", &c->preview.horizon_s);
  AddDouble(&t, "preview.gravity_m_s2", &c->preview.gravity_m_s2);
  AddBool(&t, "preview.integral", &c->preview.integral);
  AddInt(&t, "preview.max_iterations", &c->preview.max_iterations);
  AddDouble(&t, "preview.tolerance", &c->preview.tolerance);
  AddDouble(&t, "phases.durations.lean_s", &c->phases.durations.lean_s);
  AddDouble(&t, "phases.durations.lift_s", &c->phases.durations.lift_s);
  AddDouble(&t, "phases.durations.swing_back_s", &c->phases.durations.swing_back_s);
  AddDouble(&t, "phases.durations.return_s", &c->phases.durations.return_s);
  AddDouble(&t, "phases.durations.put_down_s", &c->phases.durations.put_down_s);
  AddDouble(&t, "phases.durations.center_s", &c->phases.durations.center_s);
  AddDouble(&t, "phases.durations.kick_precise_s", &c->phases.durations.kick_precise_s);
  AddDouble(&t, "phases.durations.kick_strong_s", &c->phases.durations.kick_strong_s);
  AddInt(&t, "phases.precise_control_points", &c->phases.precise_control_points);
  AddInt(&t, "phases.strong_control_points", &c->phases.strong_control_points);
  AddDouble(&t, "phases.strong_distance_m", &c->phases.strong_distance_m);
  AddDouble(&t, "phases.central_band_m", &c->phases.central_band_m);
  AddDouble(&t, "phases.cross_kick_bearing_rad", &c->phases.cross_kick_bearing_rad);
  AddDouble(&t, "phases.cross_kick_max_abs_y_m", &c->phases.cross_kick_max_abs_y_m);
  AddDouble(&t, "arms.kp_pitch_rad_per_m", &c->arms.kp_pitch_rad_per_m);
  AddDouble(&t, "arms.kp_roll_rad_per_m", &c->arms.kp_roll_rad_per_m);
  AddDouble(&t, "arms.max_offset_rad", &c->arms.max_offset_rad);
  AddDouble(&t, "arms.reaction.zmp_gain", &c->arms.reaction.zmp_gain);
  AddDouble(&t, "arms.reaction.return_hz", &c->arms.reaction.return_hz);
  AddDouble(&t, "arms.reaction.pitch_return_hz", &c->arms.reaction.pitch_return_hz);
  AddDouble(&t, "arms.reaction.damping_ratio", &c->arms.reaction.damping_ratio);
  AddDouble(&t, "arms.reaction.max_speed_rad_s", &c->arms.reaction.max_speed_rad_s);
  AddDouble(&t, "arms.reaction.max_offset_rad", &c->arms.reaction.max_offset_rad);
  AddBool(&t, "arms.reaction.ik_compensation_pitch", &c->arms.reaction.ik_compensation_pitch);
  AddBool(&t, "arms.reaction.ik_compensation_roll", &c->arms.reaction.ik_compensation_roll);
  AddDouble(&t, "arms.reaction.ik_lag_s", &c->arms.reaction.ik_lag_s);
  AddDoubles(&t, "arms.neutral_left", c->arms.neutral_left.data(), static_cast<int>(c->arms.neutral_left.size()));
  AddDouble(&t, "bezier.ball_radius_m", &c->bezier.ball_radius_m);
  AddDoubles(&t, "bezier.foot_center_m", c->bezier.foot_center_m.data(), 2);
  AddDoubles(&t, "bezier.foot_size_m", c->bezier.foot_size_m.data(), 2);
  AddDouble(&t, "bezier.swing_back_radius_m", &c->bezier.swing_back_radius_m);
  AddDouble(&t, "bezier.support_margin_m", &c->bezier.support_margin_m);
  AddDouble(&t, "bezier.strike_height_m", &c->bezier.strike_height_m);
  AddDouble(&t, "bezier.follow_through_m", &c->bezier.follow_through_m);
  AddDouble(&t, "bezier.four_point_ratio", &c->bezier.four_point_ratio);
  AddDouble(&t, "bezier.strike_face_height_m", &c->bezier.strike_face_height_m);
  AddBool(&t, "bezier.swing_back_along_kick_line", &c->bezier.swing_back_along_kick_line);
  AddBool(&t, "joint_follow.enabled", &c->joint_follow.enabled);
  AddDouble(&t, "joint_follow.leg_error_limit_rad", &c->joint_follow.leg_error_limit_rad);
  AddDouble(&t, "joint_follow.error_limit_rad", &c->joint_follow.error_limit_rad);
  AddDouble(&t, "joint_follow.report_after_s", &c->joint_follow.report_after_s);
  AddDouble(&t, "joint_follow.history_s", &c->joint_follow.history_s);
  AddDouble(&t, "joint_follow.min_speed_rad_s", &c->joint_follow.min_speed_rad_s);
  AddDouble(&t, "body.max_torso_yaw_rad", &c->body.max_torso_yaw_rad);
  AddDouble(&t, "body.max_torso_step_m", &c->body.max_torso_step_m);
  AddDouble(&t, "faces.outer_penalty_rad", &c->faces.outer_penalty_rad);
  AddDouble(&t, "faces.inner_penalty_rad", &c->faces.inner_penalty_rad);
  AddDouble(&t, "faces.heel_penalty_rad", &c->faces.heel_penalty_rad);
  AddDouble(&t, "faces.over_yaw_weight", &c->faces.over_yaw_weight);
  AddDouble(&t, "falling.arm_pitch_rad", &c->falling.arm_pitch_rad);
  AddDouble(&t, "falling.arm_roll_rad", &c->falling.arm_roll_rad);
  AddDouble(&t, "falling.stiffness", &c->falling.stiffness);
  AddDouble(&t, "request.max_abs_m", &c->request.max_abs_m);
  AddDouble(&t, "request.min_target_distance_m", &c->request.min_target_distance_m);
  AddBool(&t, "gate.enabled", &c->gate.enabled);
  AddDouble(&t, "gate.calm_gyro_rad_s", &c->gate.calm_gyro_rad_s);
  AddDouble(&t, "gate.calm_s", &c->gate.calm_s);
  AddDouble(&t, "gate.ball_window_s", &c->gate.ball_window_s);
  AddDouble(&t, "gate.ball_still_m_s", &c->gate.ball_still_m_s);
  AddDouble(&t, "gate.max_wait_s", &c->gate.max_wait_s);
  AddBool(&t, "ball_filter.enabled", &c->ball_filter.enabled);
  AddDouble(&t, "ball_filter.window_s", &c->ball_filter.window_s);
  AddDouble(&t, "ball_filter.replan_sigmas", &c->ball_filter.replan_sigmas);
  AddDouble(&t, "ball_filter.move_sigmas", &c->ball_filter.move_sigmas);
  AddDouble(&t, "ball_filter.freeze_swing_back", &c->ball_filter.freeze_swing_back);
  AddDouble(&t, "stable.settle_s", &c->stable.settle_s);
  AddDouble(&t, "stable.com_speed_m_s", &c->stable.com_speed_m_s);
  AddDouble(&t, "stable.gyro_rad_s", &c->stable.gyro_rad_s);
  return t;
}

// the configuration nests three levels deep (phases.durations.lean_s); anything deeper, such as
// a self-referencing alias, is refused before it can recurse without end.
constexpr int kMaxDepth = 4;

void Apply(const YAML::Node& node, const std::string& prefix, const FieldTable& fields,
           const std::string& source, int depth = 0) {
  if (depth > kMaxDepth) {
    throw std::runtime_error("config '" + source + "': '" + prefix +
                             "' nests deeper than the configuration does (see config/default.yaml)");
  }
  if (!node.IsMap()) {
    throw std::runtime_error("config '" + source + "': '" + (prefix.empty() ? "<top>" : prefix) +
                             "' must be a mapping of keys to values");
  }
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) {
      throw std::runtime_error("config '" + source + "': a key under '" +
                               (prefix.empty() ? "<top>" : prefix) + "' is not a plain name");
    }
    const std::string key = prefix.empty() ? kv.first.as<std::string>()
                                           : prefix + "." + kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      Apply(kv.second, key, fields, source, depth + 1);
      continue;
    }
    const auto it = fields.find(key);
    if (it == fields.end()) {
      throw std::runtime_error("config '" + source + "': unknown key '" + key +
                               "' (see config/default.yaml for the accepted keys)");
    }
    const Field& f = it->second;
    const auto wrong_kind = [&] {
      const std::string kind = f.kind == Field::Kind::kDouble ? "a number"
                               : f.kind == Field::Kind::kInt  ? "an integer"
                               : f.kind == Field::Kind::kBool ? "true or false"
                                                              : "a list of " + std::to_string(f.count) + " numbers";
      return std::runtime_error("config '" + source + "': key '" + key + "' must be " + kind);
    };
    try {
      switch (f.kind) {
        case Field::Kind::kDouble: *static_cast<double*>(f.field) = kv.second.as<double>(); break;
        case Field::Kind::kInt: *static_cast<int*>(f.field) = kv.second.as<int>(); break;
        case Field::Kind::kBool: *static_cast<bool*>(f.field) = kv.second.as<bool>(); break;
        case Field::Kind::kDoubles:
          if (!kv.second.IsSequence() || kv.second.size() != static_cast<std::size_t>(f.count)) throw wrong_kind();
          for (int i = 0; i < f.count; ++i) {
            static_cast<double*>(f.field)[i] = kv.second[static_cast<std::size_t>(i)].as<double>();
          }
          break;
      }
    } catch (const YAML::Exception&) {
      throw wrong_kind();
    }
  }
}

}  // namespace

void StanceConfig::Validate() const {
  Require(In(torso_height_m, 0.2, 0.333), "stance.torso_height_m", torso_height_m, "[0.2, 0.333] m");
  Require(In(foot_y_m, 0.04, 0.12), "stance.foot_y_m", foot_y_m, "[0.04, 0.12] m");
  Require(In(torso_pitch_rad, -0.3, 0.3), "stance.torso_pitch_rad", torso_pitch_rad, "[-0.3, 0.3] rad");
  Require(In(lift_height_m, 1e-3, 0.1), "stance.lift_height_m", lift_height_m, "[0.001, 0.1] m");
}

void BalanceConfig::Validate() const {
  Require(In(com_feedback_gain, 0.0, 1.0), "balance.com_feedback_gain", com_feedback_gain, "[0, 1]");
  Require(In(com_velocity_feedback_gain, 0.0, 1.0), "balance.com_velocity_feedback_gain",
          com_velocity_feedback_gain, "[0, 1]");
  Require(In(fall_tilt_rad, 0.1, 1.5), "balance.fall_tilt_rad", fall_tilt_rad, "[0.1, 1.5] rad");
  Require(In(fall_capture_margin_m, 0.01, 1.0), "balance.fall_capture_margin_m", fall_capture_margin_m,
          "[0.01, 1] m");
  Require(In(fall_capture_s, 0.005, 0.5), "balance.fall_capture_s", fall_capture_s, "[0.005, 0.5] s");
  Require(In(com_error_gain, 0.0, 5.0), "balance.com_error_gain", com_error_gain, "[0, 5]");
  Require(In(com_rate_gain_s, 0.0, 1.0), "balance.com_rate_gain_s", com_rate_gain_s, "[0, 1] s");
  Require(In(stabiliser_max_m, 0.0, 0.1), "balance.stabiliser_max_m", stabiliser_max_m, "[0, 0.1] m");
  Require(In(capture_point_gain, 0.0, 5.0), "balance.capture_point_gain", capture_point_gain, "[0, 5]");
  Require(In(capture_point_max_m, 0.0, 0.1), "balance.capture_point_max_m", capture_point_max_m, "[0, 0.1] m");
  Require(In(capture_point_fade_s, 0.001, 1.0), "balance.capture_point_fade_s", capture_point_fade_s, "[0.001, 1] s");
  Require(In(capture_point_deadband_m, 0.0, 0.05), "balance.capture_point_deadband_m", capture_point_deadband_m,
          "[0, 0.05] m");
  counterweight.Validate();
}

void WholeBodyConfig::Validate() const {
  Require(In(max_torso_yaw_rad, 0.0, 1.2), "body.max_torso_yaw_rad", max_torso_yaw_rad, "[0, 1.2] rad");
  Require(In(max_torso_step_m, 0.0, 0.2) && max_torso_step_m > 0.0, "body.max_torso_step_m", max_torso_step_m,
          "(0, 0.2] m");
}

void FaceChoiceConfig::Validate() const {
  Require(In(outer_penalty_rad, 0.0, 3.2), "faces.outer_penalty_rad", outer_penalty_rad, "[0, 3.2] rad");
  Require(In(inner_penalty_rad, 0.0, 3.2), "faces.inner_penalty_rad", inner_penalty_rad, "[0, 3.2] rad");
  Require(In(heel_penalty_rad, 0.0, 3.2), "faces.heel_penalty_rad", heel_penalty_rad, "[0, 3.2] rad");
  Require(In(over_yaw_weight, 0.0, 1000.0), "faces.over_yaw_weight", over_yaw_weight, "[0, 1000]");
}

void FallingConfig::Validate() const {
  Require(In(arm_pitch_rad, -2.0, 2.0), "falling.arm_pitch_rad", arm_pitch_rad, "[-2, 2] rad");
  Require(In(arm_roll_rad, 0.0, 1.3), "falling.arm_roll_rad", arm_roll_rad, "[0, 1.3] rad");
  Require(In(stiffness, 0.0, 1.0), "falling.stiffness", stiffness, "[0, 1]");
}

void RequestLimitsConfig::Validate() const {
  Require(In(max_abs_m, 0.0, 1000.0) && max_abs_m > 0.0, "request.max_abs_m", max_abs_m, "(0, 1000] m");
  Require(In(min_target_distance_m, 0.0, 1.0) && min_target_distance_m > 0.0, "request.min_target_distance_m",
          min_target_distance_m, "(0, 1] m");
}

void EstimatorConfig::Validate() const {
  Require(In(tilt_filter_s, 0.0, 1.0), "estimator.tilt_filter_s", tilt_filter_s, "[0, 1] s");
  Require(In(com_noise_m, 1e-6, 0.1), "estimator.com_noise_m", com_noise_m, "[1e-6, 0.1] m");
  Require(In(com_accel_noise_m_s2, 1e-6, 100.0), "estimator.com_accel_noise_m_s2", com_accel_noise_m_s2,
          "[1e-6, 100] m/s^2");
  Require(In(fall_release_s, 0.0, 10.0), "estimator.fall_release_s", fall_release_s, "[0, 10] s");
  Require(In(fall_release_tilt_rad, 0.05, 1.5), "estimator.fall_release_tilt_rad", fall_release_tilt_rad,
          "[0.05, 1.5] rad");
}

void AimConfig::Validate() const {
  Require(In(fixed_offset_rad, -0.5, 0.5), "aim.fixed_offset_rad", fixed_offset_rad, "[-0.5, 0.5] rad");
}

void FootTrackingConfig::Validate() const {
  Require(In(stiffness_nm_per_rad, 0.0, 10000.0) && stiffness_nm_per_rad > 0.0, "tracking.stiffness_nm_per_rad",
          stiffness_nm_per_rad, "(0, 10000] N m/rad");
  Require(In(damping_nm_s_per_rad, 0.0, 100.0), "tracking.damping_nm_s_per_rad", damping_nm_s_per_rad, "[0, 100] N m s/rad");
  Require(In(armature_kg_m2, 0.0, 1.0), "tracking.armature_kg_m2", armature_kg_m2, "[0, 1] kg m^2");
  Require(In(pitch_torque_nm, 0.0, 100.0) && pitch_torque_nm > 0.0, "tracking.pitch_torque_nm", pitch_torque_nm, "(0, 100] N m");
  Require(In(roll_torque_nm, 0.0, 100.0) && roll_torque_nm > 0.0, "tracking.roll_torque_nm", roll_torque_nm, "(0, 100] N m");
  Require(In(delay_s, 0.0, 0.1), "tracking.delay_s", delay_s, "[0, 0.1] s");
  Require(In(settle_s, 0.0, 0.5), "tracking.settle_s", settle_s, "[0, 0.5] s");
  Require(In(min_gap_m, -0.01, 0.1), "tracking.min_gap_m", min_gap_m, "[-0.01, 0.1] m");
  Require(slice_ticks >= 0 && slice_ticks <= 1000, "tracking.slice_ticks", slice_ticks, "[0, 1000] ticks");
}

void KickEngineConfig::Validate() const {
  Require(In(dt_s, 1e-3, 0.1), "dt_s", dt_s, "[0.001, 0.1] s");
  Require(In(max_foot_yaw_rad, 0.0, 1.2), "max_foot_yaw_rad", max_foot_yaw_rad, "[0, 1.2] rad");
  Require(In(kick_speed_fraction, 0.1, 1.0) && kick_speed_fraction > 0.1, "kick_speed_fraction",
          kick_speed_fraction, "(0.1, 1]");
  Require(In(strong_toe_follow_through_m, 0.0, 0.2), "strong_toe_follow_through_m",
          strong_toe_follow_through_m, "[0, 0.2] m");
  Require(In(stiffness_rise_per_s, 0.0, 1000.0) && stiffness_rise_per_s > 0.0, "stiffness_rise_per_s",
          stiffness_rise_per_s, "(0, 1000] 1/s");
  if (max_kick_ticks < 1 || max_kick_ticks > 1000) {
    throw std::invalid_argument("max_kick_ticks = " + std::to_string(max_kick_ticks) + " is out of range [1, 1000]");
  }
  stance.Validate();
  aim.Validate();
  balance.Validate();
  estimator.Validate();
  ValidateAtTick(preview, dt_s);
  arms.Validate();
  bezier.Validate();
  ValidateAtTick(phases, dt_s);
  ValidateAtTick(joint_follow, dt_s);
  body.Validate();
  faces.Validate();
  falling.Validate();
  request.Validate();
  ValidateAtTick(gate, dt_s);
  ValidateAtTick(stable, dt_s);
  ValidateAtTick(ball_filter, dt_s);
  distance.Validate();
  tracking.Validate();
}

KickEngineConfig ParseKickEngineConfig(const std::string& yaml_text, const std::string& source) {
  KickEngineConfig config;
  const FieldTable fields = Fields(&config);
  if (yaml_text.find('\0') != std::string::npos) {
    throw std::runtime_error("config '" + source + "': contains a NUL byte; accepted: YAML text");
  }
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("config '" + source + "': not valid YAML (" + e.msg + ", line " +
                             std::to_string(e.mark.line + 1) + ")");
  }
  try {
    if (!root.IsNull()) Apply(root, "", fields, source);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("config '" + source + "': " + e.msg);
  }
  try {
    config.Validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("config '" + source + "': " + e.what());
  }
  return config;
}

namespace internal {
std::vector<ConfigKey> ConfigKeys(KickEngineConfig* config) {
  std::vector<ConfigKey> keys;
  for (const auto& kv : Fields(config)) keys.push_back(kv.second);
  return keys;
}
}  // namespace internal

KickEngineConfig LoadKickEngineConfig(const std::string& yaml_path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(yaml_path, ec)) {
    throw std::runtime_error("config '" + yaml_path + "': not a readable file; accepted: a YAML file");
  }
  std::ifstream in(yaml_path, std::ios::binary);
  if (!in) throw std::runtime_error("config '" + yaml_path + "': cannot open the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseKickEngineConfig(buffer.str(), yaml_path);
}

}  // namespace naokick

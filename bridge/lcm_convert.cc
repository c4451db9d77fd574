#include "lcm_convert.h"

#include <chrono>
#include <cmath>

namespace naokick::bridge {
namespace {

static_assert(kNumJoints == 26, "lcm/*.lcm hard-codes 26 joints");
static_assert(kNumFsr == 8, "lcm/robot_state_t.lcm hard-codes 8 FSRs");

template <std::size_t N>
bool AllFinite(const double (&v)[N]) noexcept {
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

void Put(const Eigen::Vector2d& v, double (&out)[2]) noexcept {
  out[0] = v.x();
  out[1] = v.y();
}
void Put(const Eigen::Vector3d& v, double (&out)[3]) noexcept {
  out[0] = v.x();
  out[1] = v.y();
  out[2] = v.z();
}
Eigen::Vector2d Get(const double (&v)[2]) noexcept { return Eigen::Vector2d(v[0], v[1]); }
Eigen::Vector3d Get(const double (&v)[3]) noexcept { return Eigen::Vector3d(v[0], v[1], v[2]); }

}  // namespace

std::int64_t WallClockUs() noexcept {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

void ToLcm(const RobotState& in, std::int64_t utime_us, naokick_lcm::robot_state_t* out) noexcept {
  out->utime = utime_us;
  out->time_s = in.time_s;
  out->tick = static_cast<std::int64_t>(in.tick);
  for (int j = 0; j < kNumJoints; ++j) out->joint_angles_rad[j] = in.joint_angles_rad[static_cast<std::size_t>(j)];
  Put(in.imu_rpy_rad, out->imu_rpy_rad);
  Put(in.gyro_rad_s, out->gyro_rad_s);
  for (int i = 0; i < kNumFsr; ++i) out->fsr_n[i] = in.fsr_n[static_cast<std::size_t>(i)];
}

bool FromLcm(const naokick_lcm::robot_state_t& in, RobotState* out) noexcept {
  out->time_s = in.time_s;
  out->tick = in.tick < 0 ? 0 : static_cast<std::uint64_t>(in.tick);
  for (int j = 0; j < kNumJoints; ++j) out->joint_angles_rad[static_cast<std::size_t>(j)] = in.joint_angles_rad[j];
  out->imu_rpy_rad = Get(in.imu_rpy_rad);
  out->gyro_rad_s = Get(in.gyro_rad_s);
  for (int i = 0; i < kNumFsr; ++i) out->fsr_n[static_cast<std::size_t>(i)] = in.fsr_n[i];
  return in.tick >= 0;
}

bool IsFinite(const naokick_lcm::robot_state_t& in) noexcept {
  return std::isfinite(in.time_s) && AllFinite(in.joint_angles_rad) && AllFinite(in.imu_rpy_rad) &&
         AllFinite(in.gyro_rad_s) && AllFinite(in.fsr_n);
}

void ToLcm(const KickRequest& in, std::int64_t utime_us, naokick_lcm::kick_request_t* out) noexcept {
  out->utime = utime_us;
  out->id = static_cast<std::int64_t>(in.id);
  out->action = static_cast<std::int8_t>(in.action);
  Put(in.ball_m, out->ball_m);
  Put(in.target_m, out->target_m);
  out->mode = static_cast<std::int8_t>(in.mode);
  out->leg = static_cast<std::int8_t>(in.leg);
  out->support_left = in.support_left ? 1 : 0;
}

bool FromLcm(const naokick_lcm::kick_request_t& in, KickRequest* out) noexcept {
  using R = naokick_lcm::kick_request_t;
  if (in.action < R::ACTION_STAND || in.action > R::ACTION_LIFT) return false;
  if (in.mode < R::MODE_AUTO || in.mode > R::MODE_STRONG) return false;
  if (in.leg < R::LEG_AUTO || in.leg > R::LEG_RIGHT) return false;
  if (in.id < 0 || in.id > static_cast<std::int64_t>(UINT32_MAX)) return false;
  out->action = static_cast<KickAction>(in.action);
  out->ball_m = Get(in.ball_m);
  out->target_m = Get(in.target_m);
  out->mode = static_cast<KickMode>(in.mode);
  out->leg = static_cast<KickLeg>(in.leg);
  out->support_left = in.support_left != 0;
  out->id = static_cast<std::uint32_t>(in.id);
  return true;
}

bool IsFinite(const naokick_lcm::kick_request_t& in) noexcept {
  return AllFinite(in.ball_m) && AllFinite(in.target_m);
}

// the start gate's and the done signal's six fields, the same in joint_command_t and kick_status_t
template <typename Message>
void PutDoneSignal(const JointCommand& in, Message* out) noexcept {
  out->wait_reason = static_cast<std::int8_t>(in.wait_reason);
  out->kick_id = static_cast<std::int64_t>(in.kick_id);
  out->outcome = static_cast<std::int8_t>(in.outcome);
  out->end_tick = in.end_tick;
  out->end_time_s = in.end_time_s;
  out->motion_stable = in.motion_stable ? 1 : 0;
}

void ToLcm(const JointCommand& in, double time_s, std::int64_t utime_us,
           naokick_lcm::joint_command_t* out) noexcept {
  out->utime = utime_us;
  out->time_s = time_s;
  out->tick = static_cast<std::int64_t>(in.tick);
  for (int j = 0; j < kNumJoints; ++j) {
    out->angles_rad[j] = in.angles_rad[static_cast<std::size_t>(j)];
    out->stiffness[j] = in.stiffness[static_cast<std::size_t>(j)];
  }
  out->phase = static_cast<std::int8_t>(in.phase);
  out->status = static_cast<std::int8_t>(in.status);
  out->kick_left = in.kick_left ? 1 : 0;
  out->strong = in.strong ? 1 : 0;
  out->phase_progress = in.phase_progress;
  out->abort_reason = static_cast<std::int8_t>(in.abort_reason);
  out->refusal = static_cast<std::int8_t>(in.refusal);
  out->fault_joint = static_cast<std::int8_t>(in.fault_joint);
  PutDoneSignal(in, out);
  out->expected_distance_m = in.expected_distance_m;
  out->distance_limit = static_cast<std::int8_t>(in.distance_limit);
  const KickDiagnostics& d = in.diag;
  naokick_lcm::kick_diagnostics_t& o = out->diag;
  Put(d.zmp_ref_m, o.zmp_ref_m);
  Put(d.zmp_model_m, o.zmp_model_m);
  Put(d.zmp_measured_m, o.zmp_measured_m);
  Put(d.com_ref_m, o.com_ref_m);
  Put(d.com_measured_m, o.com_measured_m);
  Put(d.kick_foot_m, o.kick_foot_m);
  Put(d.support_foot_m, o.support_foot_m);
  Put(d.swing_back_m, o.swing_back_m);
  Put(d.contact_m, o.contact_m);
  o.num_control_points = d.num_control_points;
  for (int i = 0; i < 4; ++i) Put(d.control_points_m[i], o.control_points_m[i]);
  o.ik_clamped = d.ik_clamped ? 1 : 0;
  o.replans = d.replans;
  o.joint_error_rad = d.joint_error_rad;
  o.contact_speed_mps = d.contact_speed_mps;
  o.kick_ticks = d.kick_ticks;
  o.face_normal_rad = d.face_normal_rad;
  o.ball_along_kick_m = d.ball_along_kick_m;
  o.predicted_feet_gap_m = d.predicted_feet_gap_m;
}

void SetDoneSignal(const JointCommand& in, naokick_lcm::kick_status_t* out) noexcept { PutDoneSignal(in, out); }

bool FromLcm(const naokick_lcm::joint_command_t& in, JointCommand* out) noexcept {
  using C = naokick_lcm::joint_command_t;
  if (in.phase < C::PHASE_STAND || in.phase > C::PHASE_HOLD) return false;
  if (in.status < C::STATUS_IDLE || in.status > C::STATUS_GAVE_UP) return false;
  if (in.abort_reason < C::ABORT_NONE || in.abort_reason > C::ABORT_BALL_MOVED) return false;
  if (in.refusal < C::REFUSAL_NONE || in.refusal > C::REFUSAL_BALL_IN_SWING_PATH) return false;
  if (in.fault_joint < -1 || in.fault_joint >= kNumJoints) return false;
  if (in.wait_reason < C::WAIT_NONE || in.wait_reason > C::WAIT_PLANNING) return false;
  if (in.outcome < C::OUTCOME_NONE || in.outcome > C::OUTCOME_GAVE_UP) return false;
  if (in.kick_id < 0 || in.kick_id > static_cast<std::int64_t>(UINT32_MAX)) return false;
  if (in.end_tick < -1) return false;
  if (in.distance_limit < C::DISTANCE_NONE || in.distance_limit > C::DISTANCE_UNCONTROLLED) return false;
  out->tick = in.tick < 0 ? 0 : static_cast<std::uint64_t>(in.tick);
  for (int j = 0; j < kNumJoints; ++j) {
    out->angles_rad[static_cast<std::size_t>(j)] = in.angles_rad[j];
    out->stiffness[static_cast<std::size_t>(j)] = in.stiffness[j];
  }
  out->phase = static_cast<Phase>(in.phase);
  out->status = static_cast<KickStatus>(in.status);
  out->kick_left = in.kick_left != 0;
  out->strong = in.strong != 0;
  out->phase_progress = in.phase_progress;
  out->abort_reason = static_cast<AbortReason>(in.abort_reason);
  out->refusal = static_cast<KickRefusal>(in.refusal);
  out->fault_joint = in.fault_joint;
  out->wait_reason = static_cast<WaitReason>(in.wait_reason);
  out->kick_id = static_cast<std::uint32_t>(in.kick_id);
  out->outcome = static_cast<KickOutcome>(in.outcome);
  out->end_tick = in.end_tick;
  out->end_time_s = in.end_time_s;
  out->motion_stable = in.motion_stable != 0;
  out->expected_distance_m = in.expected_distance_m;
  out->distance_limit = static_cast<DistanceLimit>(in.distance_limit);
  const naokick_lcm::kick_diagnostics_t& d = in.diag;
  KickDiagnostics& o = out->diag;
  o.zmp_ref_m = Get(d.zmp_ref_m);
  o.zmp_model_m = Get(d.zmp_model_m);
  o.zmp_measured_m = Get(d.zmp_measured_m);
  o.com_ref_m = Get(d.com_ref_m);
  o.com_measured_m = Get(d.com_measured_m);
  o.kick_foot_m = Get(d.kick_foot_m);
  o.support_foot_m = Get(d.support_foot_m);
  o.swing_back_m = Get(d.swing_back_m);
  o.contact_m = Get(d.contact_m);
  o.num_control_points = d.num_control_points;
  for (int i = 0; i < 4; ++i) o.control_points_m[i] = Get(d.control_points_m[i]);
  o.ik_clamped = d.ik_clamped != 0;
  o.replans = d.replans;
  o.joint_error_rad = d.joint_error_rad;
  o.contact_speed_mps = d.contact_speed_mps;
  o.kick_ticks = d.kick_ticks;
  o.face_normal_rad = d.face_normal_rad;
  o.ball_along_kick_m = d.ball_along_kick_m;
  o.predicted_feet_gap_m = d.predicted_feet_gap_m;
  return true;
}

}  // namespace naokick::bridge

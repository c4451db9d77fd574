#include "lola_convert.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace naokick::lola {
namespace {

using Rgb = std::array<float, 3>;

// Chest colour per KickStatus (kick_phase.h order); white = not the engine's command.
constexpr std::array<Rgb, 9> kStatusColors = {{
    {0.0f, 1.0f, 0.0f},  // idle: green
    {0.0f, 0.0f, 1.0f},  // running: blue
    {0.0f, 1.0f, 1.0f},  // done: cyan
    {1.0f, 0.0f, 1.0f},  // unreachable: magenta
    {1.0f, 1.0f, 0.0f},  // invalid_input: yellow
    {1.0f, 0.5f, 0.0f},  // aborted: orange
    {1.0f, 0.0f, 0.0f},  // falling: red
    {0.5f, 0.5f, 1.0f},  // waiting (start gate): light blue
    {0.5f, 0.0f, 1.0f},  // gave_up (start gate): violet
}};
constexpr Rgb kWhite = {1.0f, 1.0f, 1.0f};
constexpr Rgb kPreciseColor = {0.0f, 0.0f, 1.0f};
constexpr Rgb kStrongColor = {1.0f, 0.0f, 0.0f};

template <std::size_t N>
int LitCount(const std::array<float, N>& leds) {
  return static_cast<int>(std::count_if(leds.begin(), leds.end(), [](float v) { return v >= 0.5f; }));
}

template <std::size_t N>
void Light(int count, std::array<float, N>* leds) {
  for (std::size_t i = 0; i < N; ++i) (*leds)[i] = static_cast<int>(i) < count ? 1.0f : 0.0f;
}

void CopyString(const char* text, std::array<char, kMaxConfigString>* out) {
  std::strncpy(out->data(), text, out->size() - 1);
  (*out)[out->size() - 1] = '\0';
}

}  // namespace

RobotState ToRobotState(const LolaSensorFrame& f, double time_s, std::uint64_t tick) noexcept {
  RobotState s;
  s.time_s = time_s;
  s.tick = tick;
  s.joint_angles_rad = ToNaokickJoints(f.position);
  s.imu_rpy_rad = Eigen::Vector3d(f.angles[0], f.angles[1], 0.0);
  s.gyro_rad_s = Eigen::Vector3d(f.gyroscope[0], f.gyroscope[1], f.gyroscope[2]);
  for (int i = 0; i < kNumFsr; ++i) {
    s.fsr_n[static_cast<std::size_t>(i)] = static_cast<double>(f.fsr[static_cast<std::size_t>(i)]) * kStandardGravity;
  }
  return s;
}

LolaSensorFrame ToSensorFrame(const RobotState& state, const JointArray& stiffness) noexcept {
  LolaSensorFrame f;
  f.position = ToLolaJoints(state.joint_angles_rad);
  f.stiffness = ToLolaJoints(stiffness);
  f.temperature.fill(30.0f);
  const double roll = state.imu_rpy_rad.x(), pitch = state.imu_rpy_rad.y();
  f.angles = {static_cast<float>(roll), static_cast<float>(pitch)};
  for (int i = 0; i < 3; ++i) f.gyroscope[static_cast<std::size_t>(i)] = static_cast<float>(state.gyro_rad_s[i]);
  // the specific force g·(−sin p, sin r cos p, cos r cos p) in torso axes, sign inverted as B-Human's
  // NaoProvider inverts LoLA's accelerometer back (not used by the engine)
  f.accelerometer = {static_cast<float>(kStandardGravity * std::sin(pitch)),
                     static_cast<float>(-kStandardGravity * std::sin(roll) * std::cos(pitch)),
                     static_cast<float>(-kStandardGravity * std::cos(roll) * std::cos(pitch))};
  for (int i = 0; i < kNumFsr; ++i) {
    f.fsr[static_cast<std::size_t>(i)] = static_cast<float>(state.fsr_n[static_cast<std::size_t>(i)] / kStandardGravity);
  }
  f.sonar = {2.55f, 2.55f};
  f.battery = {1.0f, 0.0f, 0.0f, 30.0f};
  CopyString("SIMULATEDNAO00000000", &f.robot_config[0]);
  CopyString("6.0.0", &f.robot_config[1]);
  CopyString("SIMULATEDHEAD0000000", &f.robot_config[2]);
  CopyString("6.0.0", &f.robot_config[3]);
  return f;
}

void ShowNotRunning(LolaActuatorFrame* frame) noexcept {
  frame->chest = kWhite;
  frame->l_ear.fill(0.0f);
  frame->r_ear.fill(0.0f);
  frame->l_foot.fill(0.0f);
  frame->r_foot.fill(0.0f);
}

LolaActuatorFrame ToActuatorFrame(const JointCommand& c) noexcept {
  LolaActuatorFrame f;
  f.position = ToLolaJoints(c.angles_rad);
  f.stiffness = ToLolaJoints(c.stiffness);
  const int status = static_cast<int>(c.status);
  f.chest = status >= 0 && status < static_cast<int>(kStatusColors.size()) ? kStatusColors[static_cast<std::size_t>(status)]
                                                                          : kWhite;
  Light(static_cast<int>(c.phase), &f.l_ear);
  const double progress = std::isfinite(c.phase_progress) ? std::clamp(c.phase_progress, 0.0, 1.0) : 0.0;
  Light(static_cast<int>(std::lround(10.0 * progress)), &f.r_ear);
  // the leg of the current/last kick; none before the first kick (phase never left stand/hold)
  const Rgb& leg = c.strong ? kStrongColor : kPreciseColor;
  if (c.kick_left) {
    f.l_foot = leg;
  } else {
    f.r_foot = leg;
  }
  return f;
}

bool FromActuatorFrame(const LolaActuatorFrame& f, JointCommand* c) noexcept {
  c->angles_rad = ToNaokickJoints(f.position);
  c->stiffness = ToNaokickJoints(f.stiffness);
  int status = -1;
  for (std::size_t i = 0; i < kStatusColors.size(); ++i) {
    if (f.chest == kStatusColors[i]) status = static_cast<int>(i);
  }
  const int phase = LitCount(f.l_ear);
  if (status < 0 || phase >= kNumPhases) return false;
  c->status = static_cast<KickStatus>(status);
  c->phase = static_cast<Phase>(phase);
  c->phase_progress = LitCount(f.r_ear) / 10.0;
  const bool left = LitCount(f.l_foot) > 0;
  const Rgb& foot = left ? f.l_foot : f.r_foot;
  c->kick_left = left;
  c->strong = foot == kStrongColor;
  return true;
}

}  // namespace naokick::lola

// libFuzzer target: KickEngine::Tick with arbitrary state and request bytes (issue 7).
//
// The input is a sequence of frames; each frame sets a state and a request and ticks the engine
// 1..64 times (at most 320 ticks per input). The measured joints follow the last command (perfect tracking, noise or raw bytes),
// so an input can drive a kick through all its phases while the IMU, FSRs, time, ball, target and
// the request's enums take any value, NaN and Inf included. Every command must satisfy
// fuzz::CheckCommand (finite, in limits, rate-limited); a crash, a sanitizer report or an escaped
// exception (Tick is noexcept: std::terminate) is a finding.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "fuzz_checks.h"
#include "naokick/kick_engine.h"
#include "naokick/robot_model.h"

namespace {

using naokick::fuzz::ByteReader;

naokick::KickEngine& Engine() {
  static const std::unique_ptr<naokick::KickEngine> engine = std::make_unique<naokick::KickEngine>(
      naokick::KickEngineConfig{}, std::string(NAOKICK_MODEL_DIR) + "/nao.urdf");
  return *engine;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  naokick::KickEngine& engine = Engine();
  engine.Reset(/*keep_last_command=*/false);  // each input: a fresh engine
  const double dt = engine.config().dt_s;
  ByteReader in(data, size);

  naokick::JointCommand previous;
  bool have_previous = false;
  std::uint64_t host_tick = 0;
  // at most kMaxTicks per input: a whole kick (~220 ticks) plus an abort, and the instrumented
  // engine still runs several inputs per second
  constexpr std::uint64_t kMaxTicks = 320;
  int frames = 0;
  while (!in.empty() && frames++ < 64 && host_tick < kMaxTicks) {
    const std::uint8_t header = in.U8();
    const int repeat = 1 + (header & 63);

    naokick::RobotState state;
    const std::uint8_t joint_mode = in.U8() % 4;  // 0 follow, 1 follow + noise, 2 raw, 3 stand pose
    naokick::JointArray noise{};
    if (joint_mode == 1 || joint_mode == 2) {
      for (double& n : noise) n = joint_mode == 1 ? in.Around(0.0, 0.05) : in.Value(0.0, 3.0);
    }
    const Eigen::Vector3d rpy(in.Value(0.0, 0.3), in.Value(0.0, 0.3), in.Value(0.0, 3.2));
    const Eigen::Vector3d gyro(in.Value(0.0, 2.0), in.Value(0.0, 2.0), in.Value(0.0, 2.0));
    naokick::FsrArray fsr{};
    const bool fsr_raw = in.U8() < 32;
    for (double& f : fsr) f = fsr_raw ? in.Value(10.0, 30.0) : 13.0;
    const bool time_raw = in.U8() < 8;
    const double raw_time = time_raw ? in.RawDouble() : 0.0;

    naokick::KickRequest request;
    const std::uint8_t action = in.U8();
    request.action = static_cast<naokick::KickAction>(action < 250 ? action % 4 : static_cast<int>(in.U32()));
    request.ball_m = Eigen::Vector2d(in.Value(0.17, 0.4), in.Value(-0.05, 0.4));
    request.target_m = Eigen::Vector2d(in.Value(2.0, 6.0), in.Value(0.0, 6.0));
    const std::uint8_t mode = in.U8(), leg = in.U8();
    request.mode = static_cast<naokick::KickMode>(mode < 250 ? mode % 3 : static_cast<int>(in.U32()));
    request.leg = static_cast<naokick::KickLeg>(leg < 250 ? leg % 3 : static_cast<int>(in.U32()));
    request.support_left = (in.U8() & 1) != 0;
    request.id = in.U8();

    for (int r = 0; r < repeat && host_tick < kMaxTicks; ++r) {
      const naokick::JointArray& base = joint_mode == 3 || !have_previous ? engine.StandPose() : previous.angles_rad;
      for (std::size_t j = 0; j < base.size(); ++j) {
        state.joint_angles_rad[j] = joint_mode == 2 ? noise[j] : base[j] + noise[j];
      }
      state.imu_rpy_rad = rpy;
      state.gyro_rad_s = gyro;
      state.fsr_n = fsr;
      state.tick = host_tick;
      state.time_s = time_raw ? raw_time : static_cast<double>(host_tick) * dt;
      const naokick::JointCommand cmd = engine.Tick(state, request);
      naokick::fuzz::CheckCommand(engine.model(), dt, have_previous ? &previous : nullptr, cmd, host_tick);
      previous = cmd;
      have_previous = true;
      ++host_tick;
    }
  }
  return 0;
}

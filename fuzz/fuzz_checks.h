#pragma once
/// @file fuzz_checks.h
/// What every fuzz target asserts about a JointCommand (issue 7): finite, inside the joint position
/// limits, within velocity limit × dt of the previous command, stiffness in [0, 1], valid enums,
/// finite diagnostics. A violation prints what and where and aborts, so libFuzzer keeps the input.
/// Also a small byte reader that turns the fuzzer's bytes into engine inputs.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "naokick/joint_command.h"
#include "naokick/joints.h"
#include "naokick/robot_model.h"

namespace naokick::fuzz {

[[noreturn]] inline void Fail(const char* what, int joint, double value, double bound) {
  std::fprintf(stderr, "fuzz check failed: %s (joint %d, value %.17g, bound %.17g)\n", what, joint, value, bound);
  std::fflush(stderr);
  std::abort();
}

inline void CheckFinite(const char* what, const Eigen::Ref<const Eigen::VectorXd>& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i))) Fail(what, static_cast<int>(i), v(i), 0.0);
  }
}

/// Asserts the command contract of KickEngine::Tick. `previous` is null for the first command
/// after construction or Reset (no rate bound then).
inline void CheckCommand(const RobotModel& model, double dt_s, const JointCommand* previous,
                         const JointCommand& c, std::uint64_t expected_tick) {
  // bounds are compared with a tolerance of a few ulps of the clamp arithmetic
  constexpr double kTol = 1e-9;
  for (int j = 0; j < kNumJoints; ++j) {
    const std::size_t i = static_cast<std::size_t>(j);
    const double q = c.angles_rad[i];
    const JointLimits& l = model.limits(j);
    if (!std::isfinite(q)) Fail("angle not finite", j, q, 0.0);
    if (q < l.lower_rad - kTol) Fail("angle below the lower limit", j, q, l.lower_rad);
    if (q > l.upper_rad + kTol) Fail("angle above the upper limit", j, q, l.upper_rad);
    if (previous != nullptr) {
      const double step = l.velocity_rad_s * dt_s;
      const double dq = std::abs(q - previous->angles_rad[i]);
      if (dq > step + kTol) Fail("angle changed faster than the velocity limit", j, dq, step);
    }
    const double s = c.stiffness[i];
    if (!(std::isfinite(s) && s >= 0.0 && s <= 1.0)) Fail("stiffness outside [0, 1]", j, s, 1.0);
  }
  const int phase = static_cast<int>(c.phase), status = static_cast<int>(c.status);
  if (phase < 0 || phase >= kNumPhases) Fail("phase out of range", -1, phase, kNumPhases);
  if (status < 0 || status > static_cast<int>(KickStatus::kGaveUp)) {
    Fail("status out of range", -1, status, static_cast<int>(KickStatus::kGaveUp));
  }
  const int wait = static_cast<int>(c.wait_reason), outcome = static_cast<int>(c.outcome);
  if (wait < 0 || wait > static_cast<int>(WaitReason::kPlanning)) Fail("wait_reason out of range", -1, wait, 4);
  if (outcome < 0 || outcome > static_cast<int>(KickOutcome::kGaveUp)) Fail("outcome out of range", -1, outcome, 6);
  if (c.end_tick < -1) Fail("end_tick below -1", -1, static_cast<double>(c.end_tick), -1.0);
  if (!std::isfinite(c.end_time_s)) Fail("end_time_s not finite", -1, c.end_time_s, 0.0);
  if (c.tick != expected_tick) Fail("tick not echoed", -1, static_cast<double>(c.tick), static_cast<double>(expected_tick));
  if (!std::isfinite(c.phase_progress)) Fail("phase_progress not finite", -1, c.phase_progress, 0.0);
  const KickDiagnostics& d = c.diag;
  CheckFinite("diag.zmp_ref_m", d.zmp_ref_m);
  CheckFinite("diag.zmp_model_m", d.zmp_model_m);
  CheckFinite("diag.zmp_measured_m", d.zmp_measured_m);
  CheckFinite("diag.com_ref_m", d.com_ref_m);
  CheckFinite("diag.com_measured_m", d.com_measured_m);
  CheckFinite("diag.kick_foot_m", d.kick_foot_m);
  CheckFinite("diag.support_foot_m", d.support_foot_m);
  CheckFinite("diag.swing_back_m", d.swing_back_m);
  CheckFinite("diag.contact_m", d.contact_m);
  for (const Eigen::Vector3d& p : d.control_points_m) CheckFinite("diag.control_points_m", p);
}

/// Reads the fuzzer's bytes front to back; past the end every read returns zeros.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) noexcept : data_(data), size_(size) {}
  bool empty() const noexcept { return size_ == 0; }
  std::uint8_t U8() noexcept {
    if (size_ == 0) return 0;
    --size_;
    return *data_++;
  }
  std::uint32_t U32() noexcept {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | U8();
    return v;
  }
  /// Any double, NaN/Inf/denormals included (8 raw bytes).
  double RawDouble() noexcept {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = (bits << 8) | U8();
    double v;
    std::memcpy(&v, &bits, sizeof(v));
    return v;
  }
  /// center + span · u with u in [-1, 1] on a 16-bit grid.
  double Around(double center, double span) noexcept {
    const double u = (static_cast<double>((U8() << 8) | U8()) - 32767.5) / 32767.5;
    return center + span * u;
  }
  /// Mostly Around(center, span); one selector byte in 16 gives a raw double instead.
  double Value(double center, double span) noexcept { return U8() < 16 ? RawDouble() : Around(center, span); }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
};

}  // namespace naokick::fuzz

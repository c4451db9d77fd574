#pragma once
/// @file output_limiter.h
/// The last stage of a tick: every joint target within its position limits and within
/// velocity limit × Δt of the previous command, the coupled hip yaw-pitch equal on both legs,
/// never a NaN. Allocation-free; the one place that remembers what was sent.

#include <array>
#include <optional>

#include "naokick/joints.h"
#include "naokick/robot_model.h"

namespace naokick {

class OutputLimiter {
 public:
  /// @param limits joint limits (position [rad], velocity [rad/s]) in JointId order
  /// @param dt_s control period Δt [s]
  /// @param stiffness_rise_per_s how fast a joint's stiffness may rise [1/s] (it may fall at once)
  /// @param coordinate_legs scale each leg's step as a whole (see Limit)
  OutputLimiter(const std::array<JointLimits, kNumJoints>& limits, double dt_s, double stiffness_rise_per_s,
                bool coordinate_legs = false) noexcept
      : limits_(limits), dt_s_(dt_s), stiffness_rise_per_s_(stiffness_rise_per_s), coordinate_legs_(coordinate_legs) {
    last_stiffness_.fill(1.0);
  }

  /// The next command from the wanted angles `q`: RHipYawPitch := LHipYawPitch; a non-finite
  /// angle keeps the last command's; then q_j ∈ [lower_j, upper_j] ∩ [last_j − v_j Δt,
  /// last_j + v_j Δt]; the coupled joint follows the limited left one. Remembered as the last.
  ///
  /// With coordinate_legs and a `free_leg` (the leg whose foot is in the air), that leg's step
  /// is scaled as a whole instead: Δq_k ← s Δq_k for its six joints with
  /// s = min(1, min_k v_k Δt / |Δq_k|), so the step keeps its direction in joint space and the
  /// foot its path where one joint (the knee, in a fast kick) would pass its limit, at the cost of
  /// lagging; clamping that joint alone moves the others on and bends the path (in kick_sim the
  /// kicking sole pitched toe-down by 0.19 rad and scuffed the floor). The shared hip yaw-pitch
  /// moves by min(s, its own share). The legs on the ground are limited joint by joint.
  void Limit(JointArray q, JointArray* out, std::optional<Side> free_leg = std::nullopt) noexcept;

  /// Stiffness in [0, 1] (NaN: the last one), rising by at most stiffness_rise_per_s × Δt per
  /// tick and falling at once: after a fall's low stiffness the servos take hold gradually. The
  /// first command's stiffness is limited against 1 (the host starts the robot stiff).
  void LimitStiffness(JointArray* stiffness) noexcept;

  /// Sets the command the next one is rate-limited against (e.g. the stand pose at start).
  void Restart(const JointArray& last) noexcept { last_ = last; }
  const JointArray& last() const noexcept { return last_; }
  const JointLimits& limits(int joint) const noexcept { return limits_[static_cast<std::size_t>(joint)]; }

 private:
  std::array<JointLimits, kNumJoints> limits_;
  double dt_s_;
  double stiffness_rise_per_s_;
  bool coordinate_legs_ = false;
  JointArray last_{};
  JointArray last_stiffness_{};
};

}  // namespace naokick

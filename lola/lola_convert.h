#pragma once
/// @file lola_convert.h
/// LoLA frames ↔ naokick's RobotState and JointCommand (units, joint order, the status LEDs).
///
/// Sensor side: joint order through lola_joint_map.h; Angles (AngleX, AngleY) are the torso's
/// roll and pitch [rad] and LoLA gives no yaw (0); the gyroscope goes through as it is (torso
/// axes, rad/s); FSRs arrive in kg and the engine wants N (× 9.80665).
///
/// Actuator side: targets and stiffness through the joint map, and what the engine is doing on
/// the LEDs — useful on the field, and how kick_sim --lola learns the phase for its summary:
///   - LEar: the phase, as the number of lit LEDs (0 stand … 8 hold, kick_phase.h);
///   - REar: progress within the phase, lit LEDs = round(10 · progress);
///   - Chest: the status (idle green, running blue, done cyan, unreachable magenta,
///     invalid_input yellow, aborted orange, falling red, waiting at the start gate light blue,
///     gave up at the start gate violet; white before the engine runs);
///   - LFoot or RFoot: the kicking leg of the current/last kick (blue precise, red strong).
/// All functions are noexcept and allocation-free.

#include <array>
#include <cstdint>

#include "lola_frames.h"
#include "naokick/joint_command.h"
#include "naokick/robot_state.h"

namespace naokick::lola {

/// The measured state of one sensor frame at `time_s` [s], host tick `tick`.
RobotState ToRobotState(const LolaSensorFrame& frame, double time_s, std::uint64_t tick) noexcept;

/// A sensor frame as LoLA would send it for `state` (the simulated NAO): joints, IMU, FSRs
/// converted back, `stiffness` the joints' current stiffness [0..1], the accelerometer from the
/// gravity direction of roll and pitch, the rest at plausible constants (battery full, 30 °C).
LolaSensorFrame ToSensorFrame(const RobotState& state, const JointArray& stiffness) noexcept;

/// Targets and stiffness of `command` (RHipYawPitch dropped) and the status LEDs.
LolaActuatorFrame ToActuatorFrame(const JointCommand& command) noexcept;
/// Chest white, everything else off: not the engine's command (start ramp, shutdown).
void ShowNotRunning(LolaActuatorFrame* frame) noexcept;

/// Targets, stiffness (RHipYawPitch = LHipYawPitch) and what the LEDs tell of `frame`: phase,
/// progress, status, kicking leg and strength. Returns false if the LEDs show no engine state
/// (white chest, or a pattern ToActuatorFrame never makes); targets and stiffness are set anyway.
bool FromActuatorFrame(const LolaActuatorFrame& frame, JointCommand* command) noexcept;

}  // namespace naokick::lola

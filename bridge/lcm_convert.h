#pragma once
/// @file lcm_convert.h
/// Conversions between naokick's structs and the LCM messages of lcm/*.lcm (package naokick_lcm),
/// and encoding into caller-owned fixed buffers. Doubles travel as IEEE-754 doubles (LCM encodes
/// them big-endian, bit for bit), so a state or command survives a round trip exactly.
/// Every function here is noexcept and allocation-free (real-time safe).

#include <array>
#include <cstddef>
#include <cstdint>

#include <naokick_lcm/joint_command_t.hpp>
#include <naokick_lcm/kick_request_t.hpp>
#include <naokick_lcm/kick_status_t.hpp>
#include <naokick_lcm/robot_state_t.hpp>

#include "naokick/joint_command.h"
#include "naokick/kick_request.h"
#include "naokick/robot_state.h"

namespace naokick::bridge {

/// Channels (issue 5): state and request in, command and status out.
inline constexpr const char* kStateChannel = "NAOKICK_STATE";
inline constexpr const char* kRequestChannel = "NAOKICK_REQUEST";
inline constexpr const char* kCommandChannel = "NAOKICK_COMMAND";
inline constexpr const char* kStatusChannel = "NAOKICK_STATUS";

/// Large enough for any encoded naokick_lcm message except a kick_status_t with a text longer
/// than kMaxStatusTextBytes (fingerprint included) [bytes].
inline constexpr std::size_t kMaxMessageBytes = 2048;
/// Longest kick_status_t.error_text the bridge sends [bytes].
inline constexpr std::size_t kMaxStatusTextBytes = 200;
using MessageBuffer = std::array<std::uint8_t, kMaxMessageBytes>;

/// Wall clock [µs since the Unix epoch], the time base of LCM's ReceiveBuffer::recv_utime.
std::int64_t WallClockUs() noexcept;

/// RobotState → robot_state_t (utime = `utime_us`). Negative ticks cannot occur (uint64 → int64
/// keeps the bit pattern; ticks ≥ 2^63 are out of scope).
void ToLcm(const RobotState& in, std::int64_t utime_us, naokick_lcm::robot_state_t* out) noexcept;
/// robot_state_t → RobotState. Returns false (and leaves `out` filled as far as it goes) if the
/// tick is negative. Non-finite values are copied as they are: the caller decides.
bool FromLcm(const naokick_lcm::robot_state_t& in, RobotState* out) noexcept;
/// True if every double of the state is finite.
bool IsFinite(const naokick_lcm::robot_state_t& in) noexcept;

void ToLcm(const KickRequest& in, std::int64_t utime_us, naokick_lcm::kick_request_t* out) noexcept;
/// Returns false if an enum is out of range or the id is outside [0, 2^32); `out` is then left
/// unchanged. Non-finite positions are copied: the engine answers them with kInvalidInput.
bool FromLcm(const naokick_lcm::kick_request_t& in, KickRequest* out) noexcept;
/// True if ball and target are finite.
bool IsFinite(const naokick_lcm::kick_request_t& in) noexcept;

/// JointCommand → joint_command_t (diagnostics included; time_s is the answered state's time).
void ToLcm(const JointCommand& in, double time_s, std::int64_t utime_us,
           naokick_lcm::joint_command_t* out) noexcept;
/// Returns false if phase, status, abort reason, fault joint, wait reason, outcome, kick id or
/// end tick is out of range; `out` is then left unchanged.
bool FromLcm(const naokick_lcm::joint_command_t& in, JointCommand* out) noexcept;

/// The start gate and the done signal of `in` into a status message (wait_reason, kick_id,
/// outcome, end_tick, end_time_s, motion_stable).
void SetDoneSignal(const JointCommand& in, naokick_lcm::kick_status_t* out) noexcept;

/// Encodes `msg` into `buffer`; returns the number of bytes, or -1 if it does not fit.
template <typename Message>
int EncodeInto(const Message& msg, MessageBuffer* buffer) noexcept {
  const int size = msg.getEncodedSize();
  if (size < 0 || static_cast<std::size_t>(size) > buffer->size()) return -1;
  return msg.encode(buffer->data(), 0, size) == size ? size : -1;
}

/// Decodes exactly `size` bytes into `msg`: false on a fingerprint mismatch, a truncated buffer
/// or trailing bytes.
template <typename Message>
bool DecodeExact(const void* data, std::uint32_t size, Message* msg) noexcept {
  if (data == nullptr || size > 0x7fffffffU) return false;
  const int n = static_cast<int>(size);
  return msg->decode(data, 0, n) == n;
}

}  // namespace naokick::bridge

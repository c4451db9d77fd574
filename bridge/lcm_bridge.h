#pragma once
/// @file lcm_bridge.h
/// LcmBridge: a KickEngine behind LCM (issue 5). Each NAOKICK_STATE message triggers exactly
/// one KickEngine::Tick and one NAOKICK_COMMAND with the same tick counter, followed by one
/// NAOKICK_STATUS; the latest valid NAOKICK_REQUEST is used from the next tick on.
///
/// Input rules (the status' error_code names the reason):
/// - a state with the tick of the last one is a retransmission: the last command is sent again,
///   the engine is not ticked;
/// - a state older than the last one (reordered, stale): a hold command for that tick (the last
///   targets and stiffness, phase hold, status invalid_input), the engine is not ticked;
/// - a state with NaN/Inf: the engine ticks on it and answers with its own safe hold
///   (KickStatus::kInvalidInput), the status says which;
/// - a request with NaN/Inf is passed on (the engine holds, as in-process) and reported once;
///   one with an action, mode, leg or id out of range is refused (the previous one stays);
/// - ticks skipped (lost states): the engine ticks on the newest, the status reports the gap;
/// - no state for longer than state_timeout_s (OnIdle): one hold command for the last tick and
///   a status; the next state starts a new session (engine Reset(), any tick accepted);
/// - a message that fails to decode (fingerprint mismatch, truncation, trailing bytes) is
///   counted, reported on `log` at most once per decode_log_period_s, and dropped.
/// A request is acknowledged with a status (request_id) when its id changes or when it arrives
/// outside a session (before the first state or after a timeout): hosts wait for it to start.
///
/// The class does no socket I/O of its own: On*() take raw message bytes (as an lcm::LCM
/// subscription delivers them) and results are published on the given lcm::LCM, so tests drive it
/// with memq://. On*() are noexcept and allocation-free after the first message of each kind
/// (test/lcm_bridge_alloc_test.cc counts operator new and malloc): the decoded types have
/// fixed-size arrays only, messages are encoded into fixed buffers, and the status text is
/// assigned into capacity reserved at construction. (memq:// itself copies each message it
/// delivers with malloc; that is the transport's cost.)

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "lcm_convert.h"
#include "naokick/kick_engine.h"

namespace naokick::bridge {

struct LcmBridgeConfig {
  /// No state for longer than this → hold command + status [s], (0, 10].
  double state_timeout_s = 0.1;
  /// Undecodable messages are reported at most once per this period [s], (0, 3600].
  double decode_log_period_s = 1.0;
  /// Latency samples kept (state received → command published) [1], [1, 10^8].
  std::size_t max_latency_samples = 1000000;
  /// Throws std::invalid_argument naming the field, its value and the accepted range.
  void Validate() const;
};

/// What the bridge has seen since construction.
struct BridgeCounters {
  std::uint64_t states = 0;        ///< state messages decoded
  std::uint64_t ticks = 0;         ///< engine ticks (= commands from the engine)
  std::uint64_t retransmits = 0;   ///< states with the last tick: last command sent again
  std::uint64_t stale = 0;         ///< states older than the last one: hold
  std::uint64_t non_finite = 0;    ///< states with NaN/Inf
  std::uint64_t gaps = 0;          ///< states that skipped ticks
  std::uint64_t timeouts = 0;      ///< state timeouts (hold commands from OnIdle)
  std::uint64_t requests = 0;      ///< valid requests
  std::uint64_t bad_requests = 0;  ///< requests refused (action/mode/leg/id out of range)
  std::uint64_t non_finite_requests = 0;  ///< requests with NaN/Inf (passed on to the engine)
  std::uint64_t undecodable = 0;   ///< messages dropped because they did not decode
  std::uint64_t decode_reports = 0;  ///< lines written about undecodable messages
  std::uint64_t publish_errors = 0;  ///< lcm publish() failures
};

/// Median and 99th percentile of a latency sample [µs].
struct LatencyStats {
  std::size_t count = 0;
  double median_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
};

class LcmBridge {
 public:
  /// `lcm` and `engine` must outlive the bridge. `log` receives the undecodable-message reports
  /// (nullptr: none). Throws std::invalid_argument for a bad config.
  LcmBridge(lcm::LCM* lcm, KickEngine* engine, const LcmBridgeConfig& config, std::FILE* log = stderr);

  LcmBridge(const LcmBridge&) = delete;
  LcmBridge& operator=(const LcmBridge&) = delete;

  /// Subscribes OnState/OnRequest to NAOKICK_STATE and NAOKICK_REQUEST on the LCM instance.
  void Subscribe();

  /// One NAOKICK_STATE message: `recv_utime_us` is when it was received (LCM's recv_utime, wall
  /// clock µs), the start of the measured latency.
  void OnState(const void* data, std::uint32_t size, std::int64_t recv_utime_us) noexcept;
  /// One NAOKICK_REQUEST message.
  void OnRequest(const void* data, std::uint32_t size, std::int64_t recv_utime_us) noexcept;
  /// Watchdog and deferred reports; call at least every few ms with the wall clock [µs].
  void OnIdle(std::int64_t now_utime_us) noexcept;

  const BridgeCounters& counters() const noexcept { return counters_; }
  /// Latency of each engine tick: recv_utime → command published [µs].
  const std::vector<double>& latencies_us() const noexcept { return latency_us_; }
  /// Encoded size of the last command published [bytes] (0 before the first).
  int last_command_bytes() const noexcept { return last_command_size_; }
  /// Sorts a copy of the samples (not real-time safe).
  LatencyStats ComputeLatencyStats() const;

 private:
  void HandleState(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void HandleRequest(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void PublishCommand(std::int16_t error, std::int64_t recv_utime_us) noexcept;
  void PublishHold(std::int64_t tick, double time_s, std::int16_t error) noexcept;
  void PublishStatus(std::int16_t error) noexcept;
  void Undecodable(const char* channel, const char* type, std::int64_t now_utime_us) noexcept;
  void Publish(const std::string& channel, const MessageBuffer& buffer, int size) noexcept;

  lcm::LCM* lcm_;
  KickEngine* engine_;
  LcmBridgeConfig config_;
  std::FILE* log_;
  std::string state_channel_ = kStateChannel, request_channel_ = kRequestChannel;
  std::string command_channel_ = kCommandChannel, status_channel_ = kStatusChannel;

  // decoded inputs and the engine's view
  naokick_lcm::robot_state_t state_msg_{};
  naokick_lcm::kick_request_t request_msg_{};
  RobotState state_{};
  KickRequest request_{};
  bool have_request_ = false;
  bool request_non_finite_ = false;

  // session: between the first state and a timeout
  bool in_session_ = false;
  bool have_command_ = false;
  std::int64_t last_tick_ = -1;
  double last_time_s_ = 0.0;
  std::int64_t last_state_utime_us_ = 0;

  // outputs
  JointCommand command_{};
  naokick_lcm::joint_command_t command_msg_{};
  naokick_lcm::kick_status_t status_msg_{};
  std::vector<std::string> error_texts_;  // by error code, built at construction
  MessageBuffer command_buffer_{};
  int last_command_size_ = 0;
  MessageBuffer out_buffer_{};

  // undecodable reports
  std::int64_t last_report_utime_us_ = 0;
  bool reported_once_ = false;
  std::uint64_t unreported_ = 0;
  const char* unreported_what_ = "";

  BridgeCounters counters_;
  std::vector<double> latency_us_;
};

}  // namespace naokick::bridge

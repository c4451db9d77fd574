#pragma once
/// @file remote_engine.h
/// RemoteEngine: the host side of the LCM bridge (kick_sim --lcm). Tick() publishes the request
/// (NAOKICK_REQUEST) and the state (NAOKICK_STATE), then waits for the NAOKICK_COMMAND with the
/// same tick; lock-step, so a run through naokick_bridge gives what the in-process engine gives.
/// A lost datagram is covered by sending request + state again every resend_s (the bridge
/// answers a repeated tick with the command it already computed); after timeout_s: kTimeout.

#include <cstdint>
#include <memory>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include "lcm_convert.h"
#include "naokick/joint_command.h"
#include "naokick/kick_request.h"
#include "naokick/robot_state.h"

namespace naokick::bridge {

struct RemoteEngineConfig {
  std::string url;          ///< LCM provider URL, e.g. udpm://239.255.76.67:7667?ttl=0 or memq://
  double timeout_s = 2.0;   ///< no answer for this long → kTimeout [s], (0, 600]
  double resend_s = 0.1;    ///< send request + state again after this long without answer [s], (0, timeout_s]
  /// Throws std::invalid_argument naming the field, its value and the accepted range.
  void Validate() const;
};

enum class RemoteStatus : int {
  kOk = 0,
  kTimeout,   ///< no matching answer within timeout_s
  kBadReply,  ///< a command with the matching tick carried an out-of-range phase/status
};

class RemoteEngine {
 public:
  /// Opens the LCM URL and subscribes to NAOKICK_COMMAND and NAOKICK_STATUS. Throws
  /// std::invalid_argument (config) or std::runtime_error (the URL cannot be opened).
  explicit RemoteEngine(const RemoteEngineConfig& config);
  /// Uses an existing LCM instance (tests: memq://), which must outlive this object.
  RemoteEngine(const RemoteEngineConfig& config, lcm::LCM* lcm);

  RemoteEngine(const RemoteEngine&) = delete;
  RemoteEngine& operator=(const RemoteEngine&) = delete;

  /// Sends `request` every resend_s until the bridge acknowledges its id on NAOKICK_STATUS.
  /// Returns kTimeout after timeout_s.
  RemoteStatus Connect(const KickRequest& request) noexcept;

  /// One lock-step tick: publish request, publish state, wait for the command of state.tick.
  RemoteStatus Tick(const RobotState& state, const KickRequest& request, JointCommand* command) noexcept;

  /// Runs pending LCM callbacks for up to `wait_ms` (for tests that drive a bridge on memq://).
  void Pump(int wait_ms) noexcept;

  /// Wall time of the last Tick(), request published → matching command decoded [µs].
  double last_round_trip_us() const noexcept { return last_round_trip_us_; }
  std::uint64_t resends() const noexcept { return resends_; }
  std::uint64_t ignored_commands() const noexcept { return ignored_commands_; }

 private:
  void Init();
  void HandleCommand(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void HandleStatus(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  bool SendAll() noexcept;
  RemoteStatus WaitFor(bool (RemoteEngine::*done)() const) noexcept;
  bool HaveCommand() const noexcept { return have_command_; }
  bool HaveAck() const noexcept { return have_ack_; }

  RemoteEngineConfig config_;
  lcm::LCM* lcm_ = nullptr;
  std::unique_ptr<lcm::LCM> own_lcm_;
  std::string state_channel_ = kStateChannel, request_channel_ = kRequestChannel;
  std::string command_channel_ = kCommandChannel, status_channel_ = kStatusChannel;

  naokick_lcm::robot_state_t state_msg_{};
  naokick_lcm::kick_request_t request_msg_{};
  naokick_lcm::joint_command_t command_msg_{};
  naokick_lcm::kick_status_t status_msg_{};
  MessageBuffer state_buffer_{}, request_buffer_{};
  int state_size_ = 0, request_size_ = 0;
  bool send_state_ = false;

  std::int64_t wanted_tick_ = -1;
  std::int64_t wanted_request_id_ = -1;
  bool have_command_ = false;
  bool have_ack_ = false;
  bool bad_reply_ = false;
  JointCommand* out_ = nullptr;
  double last_round_trip_us_ = 0.0;
  std::uint64_t resends_ = 0;
  std::uint64_t ignored_commands_ = 0;
};

}  // namespace naokick::bridge

#include "remote_engine.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace naokick::bridge {
namespace {

std::string Num(double v) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

using Clock = std::chrono::steady_clock;

}  // namespace

void RemoteEngineConfig::Validate() const {
  if (url.empty()) throw std::invalid_argument("RemoteEngineConfig.url is empty; accepted: an LCM URL such as udpm://239.255.76.67:7667?ttl=0");
  if (!(timeout_s > 0.0 && timeout_s <= 600.0)) {
    throw std::invalid_argument("RemoteEngineConfig.timeout_s = " + Num(timeout_s) + " s; accepted: (0, 600] s");
  }
  if (!(resend_s > 0.0 && resend_s <= timeout_s)) {
    throw std::invalid_argument("RemoteEngineConfig.resend_s = " + Num(resend_s) + " s; accepted: (0, timeout_s] s");
  }
}

RemoteEngine::RemoteEngine(const RemoteEngineConfig& config) : config_(config) {
  config_.Validate();
  own_lcm_ = std::make_unique<lcm::LCM>(config_.url);
  if (!own_lcm_->good()) throw std::runtime_error("cannot open LCM URL '" + config_.url + "'");
  lcm_ = own_lcm_.get();
  Init();
}

RemoteEngine::RemoteEngine(const RemoteEngineConfig& config, lcm::LCM* lcm) : config_(config), lcm_(lcm) {
  config_.Validate();
  if (lcm_ == nullptr || !lcm_->good()) throw std::runtime_error("RemoteEngine: LCM instance is not usable");
  Init();
}

void RemoteEngine::Init() {
  lcm_->subscribe(command_channel_, &RemoteEngine::HandleCommand, this);
  lcm_->subscribe(status_channel_, &RemoteEngine::HandleStatus, this);
}

void RemoteEngine::HandleCommand(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  if (have_command_ || out_ == nullptr || !DecodeExact(rbuf->data, rbuf->data_size, &command_msg_) ||
      command_msg_.tick != wanted_tick_) {
    ++ignored_commands_;
    return;
  }
  if (!FromLcm(command_msg_, out_)) bad_reply_ = true;
  have_command_ = true;
}

void RemoteEngine::HandleStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  if (!DecodeExact(rbuf->data, rbuf->data_size, &status_msg_)) return;
  if (wanted_request_id_ >= 0 && status_msg_.request_id == wanted_request_id_) have_ack_ = true;
}

bool RemoteEngine::SendAll() noexcept {
  bool ok = request_size_ > 0 &&
            lcm_->publish(request_channel_, request_buffer_.data(), static_cast<unsigned int>(request_size_)) == 0;
  if (send_state_) {
    ok = ok && state_size_ > 0 &&
         lcm_->publish(state_channel_, state_buffer_.data(), static_cast<unsigned int>(state_size_)) == 0;
  }
  return ok;
}

RemoteStatus RemoteEngine::WaitFor(bool (RemoteEngine::*done)() const) noexcept {
  const Clock::time_point start = Clock::now();
  const Clock::duration timeout = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config_.timeout_s));
  const Clock::duration resend = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config_.resend_s));
  Clock::time_point next_send = start;
  bool first = true;
  for (;;) {
    const Clock::time_point now = Clock::now();
    if (now >= next_send) {
      if (!first) ++resends_;
      first = false;
      SendAll();
      next_send = now + resend;
    }
    if ((this->*done)()) return bad_reply_ ? RemoteStatus::kBadReply : RemoteStatus::kOk;
    if (now - start >= timeout) return RemoteStatus::kTimeout;
    const Clock::time_point wake = std::min(next_send, start + timeout);
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(wake - Clock::now()).count();
    // handleTimeout returns after the first message; 0 ms would only poll
    lcm_->handleTimeout(static_cast<int>(std::max<long long>(1, static_cast<long long>(ms))));
  }
}

RemoteStatus RemoteEngine::Connect(const KickRequest& request) noexcept {
  ToLcm(request, WallClockUs(), &request_msg_);
  request_size_ = EncodeInto(request_msg_, &request_buffer_);
  wanted_request_id_ = request_msg_.id;
  have_ack_ = false;
  send_state_ = false;
  return WaitFor(&RemoteEngine::HaveAck);
}

RemoteStatus RemoteEngine::Tick(const RobotState& state, const KickRequest& request, JointCommand* command) noexcept {
  const Clock::time_point t0 = Clock::now();
  const std::int64_t utime = WallClockUs();
  ToLcm(request, utime, &request_msg_);
  request_size_ = EncodeInto(request_msg_, &request_buffer_);
  ToLcm(state, utime, &state_msg_);
  state_size_ = EncodeInto(state_msg_, &state_buffer_);
  send_state_ = true;
  wanted_tick_ = state_msg_.tick;
  have_command_ = false;
  bad_reply_ = false;
  out_ = command;
  const RemoteStatus status = WaitFor(&RemoteEngine::HaveCommand);
  out_ = nullptr;
  last_round_trip_us_ = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  return status;
}

void RemoteEngine::Pump(int wait_ms) noexcept { lcm_->handleTimeout(wait_ms); }

}  // namespace naokick::bridge

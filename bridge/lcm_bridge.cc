#include "lcm_bridge.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace naokick::bridge {
namespace {

using Status = naokick_lcm::kick_status_t;

// lcm-cpp's subscription wrapper builds a std::string of the channel name for every message it
// dispatches (lcm-cpp-impl.hpp, LCMMHUntypedSubscription): names that fit libstdc++'s 15-character
// short-string buffer keep that allocation-free (test/lcm_bridge_alloc_test.cc).
constexpr std::size_t kShortStringChars = 15;
static_assert(std::char_traits<char>::length(kStateChannel) <= kShortStringChars &&
                  std::char_traits<char>::length(kRequestChannel) <= kShortStringChars &&
                  std::char_traits<char>::length(kCommandChannel) <= kShortStringChars &&
                  std::char_traits<char>::length(kStatusChannel) <= kShortStringChars,
              "LCM channel names longer than 15 characters allocate on every dispatched message");

std::string Num(double v) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

}  // namespace

void LcmBridgeConfig::Validate() const {
  if (!(state_timeout_s > 0.0 && state_timeout_s <= 10.0)) {
    throw std::invalid_argument("LcmBridgeConfig.state_timeout_s = " + Num(state_timeout_s) + " s; accepted: (0, 10] s");
  }
  if (!(decode_log_period_s > 0.0 && decode_log_period_s <= 3600.0)) {
    throw std::invalid_argument("LcmBridgeConfig.decode_log_period_s = " + Num(decode_log_period_s) +
                                " s; accepted: (0, 3600] s");
  }
  if (max_latency_samples < 1 || max_latency_samples > 100000000) {
    throw std::invalid_argument("LcmBridgeConfig.max_latency_samples = " + std::to_string(max_latency_samples) +
                                "; accepted: [1, 1e8]");
  }
}

LcmBridge::LcmBridge(lcm::LCM* lcm, KickEngine* engine, const LcmBridgeConfig& config, std::FILE* log)
    : lcm_(lcm), engine_(engine), config_(config), log_(log) {
  config_.Validate();
  if (lcm_ == nullptr || engine_ == nullptr) throw std::invalid_argument("LcmBridge: lcm and engine must not be null");
  error_texts_.resize(static_cast<std::size_t>(Status::ERROR_BAD_REQUEST) + 1);
  error_texts_[Status::ERROR_NONE] = "";
  error_texts_[Status::ERROR_STALE_STATE] = "state older than the last one (reordered or stale): holding";
  error_texts_[Status::ERROR_STATE_TIMEOUT] =
      "no state for " + Num(config_.state_timeout_s) + " s: holding; the next state starts a new session";
  error_texts_[Status::ERROR_NON_FINITE_STATE] = "state carries NaN/Inf: the engine holds";
  error_texts_[Status::ERROR_NON_FINITE_REQUEST] = "request carries NaN/Inf: passed on, the engine holds";
  error_texts_[Status::ERROR_BAD_REQUEST] = "request refused (action, mode, leg or id out of range): the previous one stays";
  error_texts_[Status::ERROR_UNDECODABLE] = "a message failed to decode and was dropped";
  error_texts_[Status::ERROR_TICK_GAP] = "ticks were skipped (states lost): ticked on the newest state";
  status_msg_.error_text.reserve(kMaxStatusTextBytes);
  latency_us_.reserve(config_.max_latency_samples);
  // the hold pose before any command: the engine's stand pose at full stiffness
  command_.angles_rad = engine_->StandPose();
  command_.stiffness.fill(1.0);
  command_.phase = Phase::kHold;
  command_.status = KickStatus::kInvalidInput;
}

void LcmBridge::Subscribe() {
  lcm_->subscribe(state_channel_, &LcmBridge::HandleState, this);
  lcm_->subscribe(request_channel_, &LcmBridge::HandleRequest, this);
}

void LcmBridge::HandleState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  OnState(rbuf->data, rbuf->data_size, rbuf->recv_utime);
}

void LcmBridge::HandleRequest(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  OnRequest(rbuf->data, rbuf->data_size, rbuf->recv_utime);
}

void LcmBridge::OnState(const void* data, std::uint32_t size, std::int64_t recv_utime_us) noexcept {
  if (!DecodeExact(data, size, &state_msg_)) {
    Undecodable(kStateChannel, "robot_state_t", recv_utime_us);
    return;
  }
  ++counters_.states;
  last_state_utime_us_ = recv_utime_us;
  const std::int64_t tick = state_msg_.tick;
  if (tick < 0) {
    ++counters_.stale;
    PublishHold(tick, state_msg_.time_s, Status::ERROR_STALE_STATE);
    return;
  }
  if (!in_session_) {
    // a new session: the engine starts from standing, any tick is accepted
    if (have_command_) engine_->Reset();
    in_session_ = true;
    last_tick_ = -1;
  } else if (tick == last_tick_) {
    ++counters_.retransmits;
    Publish(command_channel_, command_buffer_, last_command_size_);
    return;
  } else if (tick < last_tick_) {
    ++counters_.stale;
    PublishHold(tick, state_msg_.time_s, Status::ERROR_STALE_STATE);
    return;
  }
  std::int16_t error = Status::ERROR_NONE;
  if (last_tick_ >= 0 && tick > last_tick_ + 1) {
    ++counters_.gaps;
    error = Status::ERROR_TICK_GAP;
  }
  if (!IsFinite(state_msg_)) {
    ++counters_.non_finite;
    error = Status::ERROR_NON_FINITE_STATE;
  }
  FromLcm(state_msg_, &state_);
  last_tick_ = tick;
  last_time_s_ = std::isfinite(state_msg_.time_s) ? state_msg_.time_s : last_time_s_;
  command_ = engine_->Tick(state_, request_);
  command_.tick = static_cast<std::uint64_t>(tick);
  ++counters_.ticks;
  PublishCommand(error, recv_utime_us);
}

void LcmBridge::OnRequest(const void* data, std::uint32_t size, std::int64_t recv_utime_us) noexcept {
  if (!DecodeExact(data, size, &request_msg_)) {
    Undecodable(kRequestChannel, "kick_request_t", recv_utime_us);
    return;
  }
  const std::uint32_t old_id = request_.id;
  if (!FromLcm(request_msg_, &request_)) {
    ++counters_.bad_requests;
    PublishStatus(Status::ERROR_BAD_REQUEST);
    return;
  }
  ++counters_.requests;
  const bool first = !have_request_;
  have_request_ = true;
  if (!IsFinite(request_msg_)) {
    // passed on: the engine holds on a non-finite request (KickStatus::kInvalidInput), as in-process
    ++counters_.non_finite_requests;
    if (!request_non_finite_) PublishStatus(Status::ERROR_NON_FINITE_REQUEST);
    request_non_finite_ = true;
    return;
  }
  request_non_finite_ = false;
  if (first || !in_session_ || request_.id != old_id) PublishStatus(Status::ERROR_NONE);
}

void LcmBridge::OnIdle(std::int64_t now_utime_us) noexcept {
  if (in_session_ && static_cast<double>(now_utime_us - last_state_utime_us_) > config_.state_timeout_s * 1e6) {
    ++counters_.timeouts;
    in_session_ = false;
    PublishHold(last_tick_, last_time_s_, Status::ERROR_STATE_TIMEOUT);
  }
  if (unreported_ > 0 &&
      static_cast<double>(now_utime_us - last_report_utime_us_) >= config_.decode_log_period_s * 1e6) {
    Undecodable(nullptr, nullptr, now_utime_us);
  }
}

void LcmBridge::PublishCommand(std::int16_t error, std::int64_t recv_utime_us) noexcept {
  ToLcm(command_, state_msg_.time_s, WallClockUs(), &command_msg_);
  const int size = EncodeInto(command_msg_, &command_buffer_);
  if (size > 0) {
    last_command_size_ = size;
    have_command_ = true;
  }
  Publish(command_channel_, command_buffer_, size);
  if (latency_us_.size() < latency_us_.capacity()) {
    latency_us_.push_back(static_cast<double>(WallClockUs() - recv_utime_us));
  }
  PublishStatus(error);
}

void LcmBridge::PublishHold(std::int64_t tick, double time_s, std::int16_t error) noexcept {
  // the last targets and stiffness (the stand pose before the first command), phase hold
  JointCommand hold = command_;
  hold.tick = tick < 0 ? 0 : static_cast<std::uint64_t>(tick);
  hold.phase = Phase::kHold;
  hold.status = KickStatus::kInvalidInput;
  hold.phase_progress = 0.0;
  ToLcm(hold, std::isfinite(time_s) ? time_s : last_time_s_, WallClockUs(), &command_msg_);
  command_msg_.tick = tick;  // echo even a negative tick, so the sender can match it
  MessageBuffer buffer;
  Publish(command_channel_, buffer, EncodeInto(command_msg_, &buffer));
  PublishStatus(error);
}

void LcmBridge::PublishStatus(std::int16_t error) noexcept {
  status_msg_.utime = WallClockUs();
  status_msg_.tick = have_command_ ? last_tick_ : -1;
  status_msg_.request_id = have_request_ ? static_cast<std::int64_t>(request_.id) : -1;
  status_msg_.phase = static_cast<std::int8_t>(command_.phase);
  status_msg_.status = static_cast<std::int8_t>(command_.status);
  status_msg_.kick_left = command_.kick_left ? 1 : 0;
  status_msg_.phase_progress = command_.phase_progress;
  status_msg_.error_code = error;
  status_msg_.error_text = error_texts_[static_cast<std::size_t>(error)];  // fits the reserved capacity
  status_msg_.dropped_messages = static_cast<std::int64_t>(counters_.undecodable);
  SetDoneSignal(command_, &status_msg_);
  Publish(status_channel_, out_buffer_, EncodeInto(status_msg_, &out_buffer_));
}

void LcmBridge::Undecodable(const char* channel, const char* type, std::int64_t now_utime_us) noexcept {
  if (channel != nullptr) {
    ++counters_.undecodable;
    ++unreported_;
    unreported_what_ = channel;
    (void)type;
  }
  if (unreported_ == 0) return;
  if (reported_once_ && static_cast<double>(now_utime_us - last_report_utime_us_) < config_.decode_log_period_s * 1e6) {
    return;  // reported by OnIdle once the period has passed
  }
  if (log_ != nullptr) {
    std::fprintf(log_,
                 "naokick_bridge: dropped %llu undecodable message(s) (last on %s: fingerprint mismatch, "
                 "truncated or trailing bytes); %llu in total\n",
                 static_cast<unsigned long long>(unreported_), unreported_what_,
                 static_cast<unsigned long long>(counters_.undecodable));
    std::fflush(log_);
  }
  ++counters_.decode_reports;
  reported_once_ = true;
  last_report_utime_us_ = now_utime_us;
  unreported_ = 0;
  PublishStatus(Status::ERROR_UNDECODABLE);
}

void LcmBridge::Publish(const std::string& channel, const MessageBuffer& buffer, int size) noexcept {
  if (size <= 0 || lcm_->publish(channel, buffer.data(), static_cast<unsigned int>(size)) != 0) {
    ++counters_.publish_errors;
  }
}

LatencyStats LcmBridge::ComputeLatencyStats() const {
  LatencyStats s;
  s.count = latency_us_.size();
  if (s.count == 0) return s;
  std::vector<double> v = latency_us_;
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {
    const std::size_t i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
    return v[std::min(i, v.size() - 1)];
  };
  s.median_us = at(0.5);
  s.p99_us = at(0.99);
  s.max_us = v.back();
  return s;
}

}  // namespace naokick::bridge

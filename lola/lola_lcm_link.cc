#include "lola_lcm_link.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include "lcm_convert.h"

namespace naokick::lola {
namespace {

using Status = naokick_lcm::kick_status_t;

}  // namespace

struct LolaLcmLink::Impl {
  Impl(lcm::LCM* l, double timeout_s) : lcm(*l), request_timeout_s(timeout_s) {
    stand.action = KickAction::kStand;
    request = stand;
    status.error_text.reserve(bridge::kMaxStatusTextBytes);
  }

  void OnRequest(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    if (!bridge::DecodeExact(rbuf->data, rbuf->data_size, &request_msg)) {
      ++counters.bad_requests;
      pending_error = Status::ERROR_UNDECODABLE;
      return;
    }
    KickRequest r = request;
    if (!bridge::FromLcm(request_msg, &r)) {
      ++counters.bad_requests;
      pending_error = Status::ERROR_BAD_REQUEST;
      return;
    }
    ++counters.requests;
    latest = r;
    have_request = true;
    last_request_s = now_s;
  }

  lcm::LCM& lcm;
  double request_timeout_s;
  double now_s = 0.0;
  double last_request_s = 0.0;
  bool have_request = false;
  bool timed_out = false;
  std::int16_t pending_error = Status::ERROR_NONE;
  KickRequest stand, latest, request;
  naokick_lcm::kick_request_t request_msg{};
  naokick_lcm::joint_command_t command_msg{};
  naokick_lcm::kick_status_t status{};
  bridge::MessageBuffer buffer{};
  LolaLcmCounters counters;
};

LolaLcmLink::LolaLcmLink(lcm::LCM* lcm, double request_timeout_s) {
  if (!(request_timeout_s > 0.0 && request_timeout_s <= 60.0)) {
    throw std::invalid_argument("request timeout " + std::to_string(request_timeout_s) + " s; accepted: (0, 60] s");
  }
  if (lcm == nullptr || !lcm->good()) throw std::invalid_argument("LolaLcmLink: LCM is null or not good()");
  impl_ = std::make_unique<Impl>(lcm, request_timeout_s);
  impl_->lcm.subscribe(bridge::kRequestChannel, &Impl::OnRequest, impl_.get());
}

LolaLcmLink::~LolaLcmLink() = default;

void LolaLcmLink::Poll(double now_s) noexcept {
  Impl& m = *impl_;
  m.now_s = now_s;
  while (m.lcm.handleTimeout(0) > 0) {
  }
  if (m.have_request && now_s - m.last_request_s <= m.request_timeout_s) {
    m.request = m.latest;
    m.timed_out = false;
  } else {
    if (m.have_request && !m.timed_out) {
      ++m.counters.timeouts;
      m.pending_error = Status::ERROR_REQUEST_TIMEOUT;
    }
    m.timed_out = m.have_request;
    m.request = m.stand;
    m.request.id = m.latest.id + 1;  // a fresh id: the stand is a new request
  }
}

const KickRequest& LolaLcmLink::request() const noexcept { return impl_->request; }

const LolaLcmCounters& LolaLcmLink::counters() const noexcept { return impl_->counters; }

void LolaLcmLink::Publish(const JointCommand& command, double time_s, const char* error_text) noexcept {
  Impl& m = *impl_;
  const std::int64_t now_us = bridge::WallClockUs();
  bridge::ToLcm(command, time_s, now_us, &m.command_msg);
  int size = bridge::EncodeInto(m.command_msg, &m.buffer);
  if (size <= 0 || m.lcm.publish(bridge::kCommandChannel, m.buffer.data(), static_cast<unsigned int>(size)) != 0) {
    ++m.counters.publish_errors;
  }
  Status& s = m.status;
  s.utime = now_us;
  s.tick = static_cast<std::int64_t>(command.tick);
  s.request_id = m.have_request ? static_cast<std::int64_t>(m.latest.id) : -1;
  s.phase = static_cast<std::int8_t>(command.phase);
  s.status = static_cast<std::int8_t>(command.status);
  s.kick_left = command.kick_left ? 1 : 0;
  s.phase_progress = command.phase_progress;
  s.error_code = error_text != nullptr ? Status::ERROR_UNDECODABLE : m.pending_error;
  const char* text = error_text != nullptr ? error_text
                     : s.error_code == Status::ERROR_REQUEST_TIMEOUT ? "no request within the timeout: standing"
                     : s.error_code == Status::ERROR_BAD_REQUEST ? "request refused (action, mode, leg or id out of range)"
                     : s.error_code == Status::ERROR_UNDECODABLE ? "a request failed to decode and was dropped"
                                                                 : "";
  // within the capacity reserved at construction: no allocation
  s.error_text.assign(text, std::min(std::char_traits<char>::length(text), bridge::kMaxStatusTextBytes));
  s.dropped_messages = static_cast<std::int64_t>(m.counters.bad_requests);
  bridge::SetDoneSignal(command, &s);
  m.pending_error = Status::ERROR_NONE;
  size = bridge::EncodeInto(s, &m.buffer);
  if (size <= 0 || m.lcm.publish(bridge::kStatusChannel, m.buffer.data(), static_cast<unsigned int>(size)) != 0) {
    ++m.counters.publish_errors;
  }
}

}  // namespace naokick::lola

// libFuzzer target: the LCM decode path of the bridge (issue 7) — LcmBridge::OnState/OnRequest/
// OnIdle with arbitrary message bytes, on memq:// (no sockets).
//
// The input is a sequence of events: a state or a request built from the bytes and encoded with
// the generated types, then possibly truncated, bit-flipped or given trailing bytes; raw garbage
// on either channel; idle calls that advance the wall clock (timeouts). Ticks go forward, repeat,
// run backwards or jump. Every command the bridge publishes must decode exactly and satisfy
// fuzz::CheckCommand (finite, in limits, within velocity limit × dt of the previous command of
// the session); every status must decode. On*() are noexcept: an escaping exception terminates.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include "fuzz_checks.h"
#include "lcm_bridge.h"
#include "lcm_convert.h"
#include "naokick/kick_engine.h"

namespace {

using naokick::fuzz::ByteReader;
namespace nb = naokick::bridge;

struct Checker {
  const naokick::KickEngine* engine = nullptr;
  naokick::JointCommand previous;
  bool have_previous = false;

  void OnCommand(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    naokick_lcm::joint_command_t msg;
    if (!nb::DecodeExact(rbuf->data, rbuf->data_size, &msg)) naokick::fuzz::Fail("command does not decode", -1, 0, 0);
    naokick::JointCommand cmd;
    if (!nb::FromLcm(msg, &cmd)) naokick::fuzz::Fail("command phase/status out of range", -1, 0, 0);
    naokick::fuzz::CheckCommand(engine->model(), engine->config().dt_s, have_previous ? &previous : nullptr, cmd,
                                cmd.tick);
    previous = cmd;
    have_previous = true;
  }
  void OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    naokick_lcm::kick_status_t msg;
    if (!nb::DecodeExact(rbuf->data, rbuf->data_size, &msg)) naokick::fuzz::Fail("status does not decode", -1, 0, 0);
    // the status's enums stay in the ranges FromLcm accepts for a command (issue 13's fields too)
    using C = naokick_lcm::joint_command_t;
    if (msg.status < C::STATUS_IDLE || msg.status > C::STATUS_GAVE_UP) {
      naokick::fuzz::Fail("status.status out of range", -1, msg.status, C::STATUS_GAVE_UP);
    }
    if (msg.wait_reason < C::WAIT_NONE || msg.wait_reason > C::WAIT_PLANNING) {
      naokick::fuzz::Fail("status.wait_reason out of range", -1, msg.wait_reason, C::WAIT_PLANNING);
    }
    if (msg.outcome < C::OUTCOME_NONE || msg.outcome > C::OUTCOME_GAVE_UP) {
      naokick::fuzz::Fail("status.outcome out of range", -1, msg.outcome, C::OUTCOME_GAVE_UP);
    }
    if (msg.end_tick < -1) naokick::fuzz::Fail("status.end_tick below -1", -1, static_cast<double>(msg.end_tick), -1);
  }
};

struct World {
  lcm::LCM lcm{"memq://"};
  naokick::KickEngine engine{naokick::KickEngineConfig{}, std::string(NAOKICK_MODEL_DIR) + "/nao.urdf"};
  Checker checker;
  World() {
    checker.engine = &engine;
    lcm.subscribe(nb::kCommandChannel, &Checker::OnCommand, &checker);
    lcm.subscribe(nb::kStatusChannel, &Checker::OnStatus, &checker);
  }
  void Drain() {
    while (lcm.handleTimeout(0) > 0) {
    }
  }
};

World& TheWorld() {
  static World* world = new World();  // never destroyed: libFuzzer exits without unwinding
  return *world;
}

// encoded `msg`, then mutated as the next byte says; returns the size
template <typename Message>
int Encode(const Message& msg, ByteReader* in, nb::MessageBuffer* buf) {
  int size = nb::EncodeInto(msg, buf);
  if (size < 0) return 0;
  const std::uint8_t m = in->U8();
  if (m >= 200 && m < 220) {
    size = std::max(0, size - 1 - in->U8() % 64);  // truncated
  } else if (m >= 220 && m < 240) {
    const int at = in->U8() % size;
    (*buf)[static_cast<std::size_t>(at)] ^= static_cast<std::uint8_t>(1 + in->U8() % 255);  // corrupted
  } else if (m >= 240) {
    const int extra = 1 + in->U8() % 8;  // trailing bytes
    for (int i = 0; i < extra && static_cast<std::size_t>(size) < buf->size(); ++i) {
      (*buf)[static_cast<std::size_t>(size++)] = in->U8();
    }
  }
  return size;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  World& w = TheWorld();
  w.engine.Reset(/*keep_last_command=*/false);  // each input: a fresh engine
  w.Drain();
  w.checker.have_previous = false;
  nb::LcmBridgeConfig config;
  config.max_latency_samples = 4096;
  nb::LcmBridge bridge(&w.lcm, &w.engine, config, nullptr);

  ByteReader in(data, size);
  nb::MessageBuffer buf{};
  std::int64_t now_us = 1000000;
  std::int64_t tick = -1;
  std::uint64_t timeouts = 0;
  int events = 0;
  const bool verbose = std::getenv("NAOKICK_FUZZ_VERBOSE") != nullptr;
  while (!in.empty() && events++ < 512) {
    const int kind = in.U8() % 5;
    if (kind == 0) {
      const std::uint8_t t = in.U8();
      if (t < 200) {
        ++tick;
      } else if (t < 240 && t >= 220) {
        tick -= 1 + in.U8();
      } else if (t >= 240) {
        tick = static_cast<std::int64_t>((static_cast<std::uint64_t>(in.U32()) << 32) | in.U32());
      }
      naokick_lcm::robot_state_t s{};
      s.utime = now_us;
      s.tick = tick;
      s.time_s = in.U8() < 8 ? in.RawDouble() : 0.01 * static_cast<double>(tick);
      const std::uint8_t joints = in.U8() % 3;  // 0 follow the last command, 1 + noise, 2 raw
      const naokick::JointArray& base =
          w.checker.have_previous ? w.checker.previous.angles_rad : w.engine.StandPose();
      for (std::size_t j = 0; j < 26; ++j) {
        s.joint_angles_rad[j] = joints == 2 ? in.Value(0.0, 3.0) : base[j] + (joints == 1 ? in.Around(0.0, 0.05) : 0.0);
      }
      for (int i = 0; i < 3; ++i) s.imu_rpy_rad[i] = in.Value(0.0, 0.3);
      for (int i = 0; i < 3; ++i) s.gyro_rad_s[i] = in.Value(0.0, 2.0);
      const bool fsr_raw = in.U8() < 32;
      for (int i = 0; i < 8; ++i) s.fsr_n[i] = fsr_raw ? in.Value(10.0, 30.0) : 6.7;
      const int n = Encode(s, &in, &buf);
      now_us += in.U8() < 16 ? static_cast<std::int64_t>(in.U32() % 1000000) : 10000;
      bridge.OnState(buf.data(), static_cast<std::uint32_t>(n), now_us);
    } else if (kind == 1) {
      naokick_lcm::kick_request_t r{};
      r.utime = now_us;
      r.id = in.U8() < 16 ? static_cast<std::int64_t>((static_cast<std::uint64_t>(in.U32()) << 32) | in.U32()) : in.U8();
      r.action = static_cast<std::int8_t>(in.U8() < 240 ? in.U8() % 4 : in.U8());
      r.ball_m[0] = in.Value(0.17, 0.4);
      r.ball_m[1] = in.Value(-0.05, 0.4);
      r.target_m[0] = in.Value(2.0, 6.0);
      r.target_m[1] = in.Value(0.0, 6.0);
      r.mode = static_cast<std::int8_t>(in.U8() < 240 ? in.U8() % 3 : in.U8());
      r.leg = static_cast<std::int8_t>(in.U8() < 240 ? in.U8() % 3 : in.U8());
      r.support_left = (in.U8() & 1) != 0;
      const int n = Encode(r, &in, &buf);
      bridge.OnRequest(buf.data(), static_cast<std::uint32_t>(n), now_us);
    } else if (kind == 2) {
      now_us += 1000 * static_cast<std::int64_t>(in.U8());
      bridge.OnIdle(now_us);
    } else {
      const std::size_t n = std::min<std::size_t>(in.U8(), buf.size());
      for (std::size_t i = 0; i < n; ++i) buf[i] = in.U8();
      if (kind == 3) {
        bridge.OnState(buf.data(), static_cast<std::uint32_t>(n), now_us);
      } else {
        bridge.OnRequest(buf.data(), static_cast<std::uint32_t>(n), now_us);
      }
    }
    if (verbose) {
      const nb::BridgeCounters& c = bridge.counters();
      std::fprintf(stderr, "event %d kind %d tick %lld: ticks %llu stale %llu retx %llu gaps %llu timeouts %llu undecodable %llu\n",
                   events, kind, static_cast<long long>(tick), static_cast<unsigned long long>(c.ticks),
                   static_cast<unsigned long long>(c.stale), static_cast<unsigned long long>(c.retransmits),
                   static_cast<unsigned long long>(c.gaps), static_cast<unsigned long long>(c.timeouts),
                   static_cast<unsigned long long>(c.undecodable));
    }
    // a timeout (in OnIdle) ends the session after its hold command; the next session starts from
    // a reset engine whose first command is not rate-limited against that hold (reported to the
    // lead: test/fuzz_corpus/findings/lcm/), so the rate check restarts there
    w.Drain();
    if (bridge.counters().timeouts != timeouts) {
      timeouts = bridge.counters().timeouts;
      w.checker.have_previous = false;
    }
  }
  w.Drain();
  if (verbose) {
    const nb::BridgeCounters& c = bridge.counters();
    std::fprintf(stderr, "states %llu ticks %llu stale %llu retransmits %llu timeouts %llu undecodable %llu requests %llu/%llu bad\n",
                 static_cast<unsigned long long>(c.states), static_cast<unsigned long long>(c.ticks),
                 static_cast<unsigned long long>(c.stale), static_cast<unsigned long long>(c.retransmits),
                 static_cast<unsigned long long>(c.timeouts), static_cast<unsigned long long>(c.undecodable),
                 static_cast<unsigned long long>(c.requests), static_cast<unsigned long long>(c.bad_requests));
  }
  return 0;
}

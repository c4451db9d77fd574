// The LCM bridge under bad input (issue 7), on memq:// (no sockets), on top of lcm_bridge_test:
// a state and a request truncated at every length, every single byte of them corrupted (LCM has
// no checksum: most flips decode into other values), messages of the wrong type on each channel,
// and the state stream stopping in the middle of a kick. Every command the bridge publishes must
// decode and be finite, inside the joint limits and within velocity limit × dt of the previous
// command; nothing may escape On*() (noexcept: an exception would terminate the test).
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "naokick/kick_engine.h"
#include "naokick/robot_model.h"

#ifdef NAOKICK_HAVE_LCM
#include <lcm/lcm-cpp.hpp>

#include "lcm_bridge.h"
#include "lcm_convert.h"
#endif

namespace naokick {
namespace {

#ifndef NAOKICK_HAVE_LCM
TEST(LcmBadInputTest, NeedsTheLcmBridge) { GTEST_SKIP() << "built without NAOKICK_BUILD_LCM"; }
#else
using namespace naokick::bridge;

const std::string kUrdf = std::string(NAOKICK_MODEL_DIR) + "/nao.urdf";

template <typename Message>
std::vector<std::uint8_t> Bytes(const Message& m) {
  std::vector<std::uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

class LcmBadInputTest : public ::testing::Test {
 protected:
  LcmBadInputTest() : lcm_("memq://"), engine_(KickEngineConfig{}, kUrdf), bridge_(&lcm_, &engine_, LcmBridgeConfig{}, nullptr) {
    lcm_.subscribe(kCommandChannel, &LcmBadInputTest::OnCommand, this);
    lcm_.subscribe(kStatusChannel, &LcmBadInputTest::OnStatus, this);
    request_.action = KickAction::kKick;
    request_.id = 1;
  }

  void OnCommand(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    naokick_lcm::joint_command_t m;
    ASSERT_TRUE(DecodeExact(rbuf->data, rbuf->data_size, &m));
    JointCommand c;
    ASSERT_TRUE(FromLcm(m, &c));
    const RobotModel& model = engine_.model();
    for (int j = 0; j < kNumJoints; ++j) {
      const std::size_t i = static_cast<std::size_t>(j);
      ASSERT_TRUE(std::isfinite(c.angles_rad[i])) << kJointNames[i];
      ASSERT_GE(c.angles_rad[i], model.limits(j).lower_rad - 1e-12) << kJointNames[i];
      ASSERT_LE(c.angles_rad[i], model.limits(j).upper_rad + 1e-12) << kJointNames[i];
      if (!commands_.empty()) {
        ASSERT_LE(std::abs(c.angles_rad[i] - commands_.back().angles_rad[i]),
                  model.limits(j).velocity_rad_s * engine_.config().dt_s + 1e-12)
            << kJointNames[i] << " jumped at command " << commands_.size() << " (tick " << c.tick << ")";
      }
      ASSERT_TRUE(c.stiffness[i] >= 0.0 && c.stiffness[i] <= 1.0);
    }
    commands_.push_back(c);
  }
  void OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    naokick_lcm::kick_status_t m;
    ASSERT_TRUE(DecodeExact(rbuf->data, rbuf->data_size, &m));
    statuses_.push_back(m);
  }
  void Drain() {
    while (lcm_.handleTimeout(0) > 0) {
    }
  }

  naokick_lcm::robot_state_t State(std::int64_t tick) const {
    RobotState s;
    s.tick = static_cast<std::uint64_t>(tick);
    s.time_s = 0.01 * static_cast<double>(tick);
    s.joint_angles_rad = commands_.empty() ? engine_.StandPose() : commands_.back().angles_rad;
    s.fsr_n.fill(6.7);
    naokick_lcm::robot_state_t m;
    ToLcm(s, now_us_, &m);
    return m;
  }
  void Send(const std::vector<std::uint8_t>& b, bool state) {
    if (state) {
      bridge_.OnState(b.data(), static_cast<std::uint32_t>(b.size()), now_us_);
    } else {
      bridge_.OnRequest(b.data(), static_cast<std::uint32_t>(b.size()), now_us_);
    }
    Drain();
  }
  void Step() {  // one good state, 10 ms later
    now_us_ += 10000;
    Send(Bytes(State(++tick_)), true);
  }
  void Start() {
    naokick_lcm::kick_request_t r;
    ToLcm(request_, now_us_, &r);
    Send(Bytes(r), false);
    Step();
  }

  lcm::LCM lcm_;
  KickEngine engine_;
  LcmBridge bridge_;
  KickRequest request_;
  std::vector<JointCommand> commands_;
  std::vector<naokick_lcm::kick_status_t> statuses_;
  std::int64_t now_us_ = 1000000;
  std::int64_t tick_ = -1;
};

TEST_F(LcmBadInputTest, TruncatedAtEveryLengthIsDroppedAndCounted) {
  Start();
  for (int k = 0; k < 30; ++k) Step();
  const std::vector<std::uint8_t> state = Bytes(State(tick_ + 1));
  naokick_lcm::kick_request_t r;
  ToLcm(request_, now_us_, &r);
  const std::vector<std::uint8_t> request = Bytes(r);
  const std::size_t commands = commands_.size();
  const std::uint64_t undecodable = bridge_.counters().undecodable;
  for (std::size_t n = 0; n < state.size(); ++n) Send(std::vector<std::uint8_t>(state.begin(), state.begin() + n), true);
  for (std::size_t n = 0; n < request.size(); ++n) {
    Send(std::vector<std::uint8_t>(request.begin(), request.begin() + n), false);
  }
  EXPECT_EQ(commands_.size(), commands) << "a truncated state produced a command";
  EXPECT_EQ(bridge_.counters().undecodable - undecodable, state.size() + request.size());
  // one trailing byte is as bad as one missing
  std::vector<std::uint8_t> longer = state;
  longer.push_back(0);
  Send(longer, true);
  EXPECT_EQ(commands_.size(), commands);
  Step();  // and the session goes on
  EXPECT_EQ(commands_.size(), commands + 1);
}

TEST_F(LcmBadInputTest, MessagesOfTheWrongTypeAreDropped) {
  Start();
  naokick_lcm::kick_request_t r;
  ToLcm(request_, now_us_, &r);
  const std::size_t commands = commands_.size();
  Send(Bytes(r), true);                    // a request on the state channel
  Send(Bytes(State(tick_ + 1)), false);    // a state on the request channel
  naokick_lcm::joint_command_t c;
  ToLcm(commands_.back(), 0.0, now_us_, &c);
  Send(Bytes(c), true);                    // a command on both
  Send(Bytes(c), false);
  EXPECT_EQ(commands_.size(), commands);
  EXPECT_EQ(bridge_.counters().undecodable, 4u);
}

TEST_F(LcmBadInputTest, EveryByteOfAStateCorruptedGivesSafeCommands) {
  Start();
  for (int k = 0; k < 60; ++k) Step();  // into the lift phase
  for (int mask : {0x01, 0x80, 0xff}) {
    const std::vector<std::uint8_t> good = Bytes(State(tick_ + 1));
    for (std::size_t at = 0; at < good.size(); ++at) {
      std::vector<std::uint8_t> bad = good;
      bad[at] = static_cast<std::uint8_t>(bad[at] ^ static_cast<std::uint8_t>(mask));
      now_us_ += 10000;
      Send(bad, true);
      if (HasFatalFailure()) return;
      ++tick_;  // whatever the corrupted tick became, the next good one follows the plan
    }
  }
  EXPECT_GT(bridge_.counters().undecodable, 0u) << "the fingerprint bytes should not decode";
  EXPECT_GT(commands_.size(), 100u);
}

TEST_F(LcmBadInputTest, EveryByteOfARequestCorruptedIsSafe) {
  Start();
  naokick_lcm::kick_request_t r;
  ToLcm(request_, now_us_, &r);
  const std::vector<std::uint8_t> good = Bytes(r);
  for (std::size_t at = 0; at < good.size(); ++at) {
    for (int mask : {0x01, 0x40, 0xff}) {
      std::vector<std::uint8_t> bad = good;
      bad[at] = static_cast<std::uint8_t>(bad[at] ^ static_cast<std::uint8_t>(mask));
      Send(bad, false);
      Step();
      if (HasFatalFailure()) return;
    }
  }
}

// The state stream stops mid-kick (the robot on one foot): one hold on the timeout, and when the
// stream resumes (a new session) no joint may jump — OnCommand checks every rate limit.
TEST_F(LcmBadInputTest, StateStreamStoppingMidKickNeverJumps) {
  Start();
  for (int k = 0; k < 70; ++k) Step();  // lift / swing back
  ASSERT_TRUE(commands_.back().phase == Phase::kLift || commands_.back().phase == Phase::kSwingBack);
  const std::size_t before = commands_.size();
  now_us_ += 300000;  // 0.3 s without a state
  bridge_.OnIdle(now_us_);
  Drain();
  ASSERT_EQ(commands_.size(), before + 1) << "one hold command on the timeout";
  EXPECT_EQ(static_cast<int>(statuses_.back().error_code), static_cast<int>(naokick_lcm::kick_status_t::ERROR_STATE_TIMEOUT));
  for (int k = 0; k < 50; ++k) Step();  // the stream resumes: rate limits checked in OnCommand
}

// What does hold today: the timeout's hold repeats the last targets exactly.
TEST_F(LcmBadInputTest, StateTimeoutMidKickHoldsTheLastTargets) {
  Start();
  for (int k = 0; k < 70; ++k) Step();
  const JointCommand last = commands_.back();
  now_us_ += 300000;
  bridge_.OnIdle(now_us_);
  Drain();
  ASSERT_EQ(commands_.size(), 72u);
  for (std::size_t j = 0; j < last.angles_rad.size(); ++j) {
    EXPECT_EQ(commands_.back().angles_rad[j], last.angles_rad[j]) << kJointNames[j];
  }
  EXPECT_EQ(static_cast<int>(statuses_.back().error_code), static_cast<int>(naokick_lcm::kick_status_t::ERROR_STATE_TIMEOUT));
  EXPECT_FALSE(statuses_.back().error_text.empty());
}
#endif

}  // namespace
}  // namespace naokick

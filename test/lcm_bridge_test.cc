// LCM bridge tests on memq:// (in-process, no sockets): encode/decode round trips of every
// naokick_lcm type, and LcmBridge's answers to good, retransmitted, stale, reordered, gapped, NaN,
// undecodable and timed-out input, checked against a second KickEngine ticked directly.
#include <gtest/gtest.h>

#ifdef NAOKICK_HAVE_LCM

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>
#include <naokick_lcm/kick_diagnostics_t.hpp>

#include "lcm_bridge.h"
#include "lcm_convert.h"
#include "naokick/kick_engine.h"
#include "remote_engine.h"

namespace naokick::bridge {
namespace {

const std::string kUrdf = std::string(NAOKICK_MODEL_DIR) + "/nao.urdf";

double Bits(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  return u(rng);
}

template <typename M>
std::vector<std::uint8_t> Encode(const M& m) {
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
  EXPECT_EQ(m.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return buf;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

RobotState RandomState(std::mt19937& rng, std::uint64_t tick) {
  RobotState s;
  s.time_s = 0.01 * static_cast<double>(tick) + 1e-13 * Bits(rng);
  s.tick = tick;
  for (double& q : s.joint_angles_rad) q = Bits(rng);
  s.imu_rpy_rad = Eigen::Vector3d(Bits(rng), Bits(rng), Bits(rng));
  s.gyro_rad_s = Eigen::Vector3d(Bits(rng), Bits(rng), Bits(rng));
  for (double& f : s.fsr_n) f = 10.0 + Bits(rng);
  return s;
}

TEST(LcmConvertTest, RobotStateRoundTripIsBitExact) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const RobotState in = RandomState(rng, static_cast<std::uint64_t>(trial) * 977U);
    naokick_lcm::robot_state_t msg;
    ToLcm(in, 123456789, &msg);
    const std::vector<std::uint8_t> bytes = Encode(msg);
    naokick_lcm::robot_state_t back;
    ASSERT_TRUE(DecodeExact(bytes.data(), static_cast<std::uint32_t>(bytes.size()), &back));
    RobotState out;
    ASSERT_TRUE(FromLcm(back, &out));
    EXPECT_EQ(back.utime, 123456789);
    EXPECT_EQ(out.tick, in.tick);
    EXPECT_TRUE(SameBits(out.time_s, in.time_s));
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_TRUE(SameBits(out.joint_angles_rad[static_cast<std::size_t>(j)], in.joint_angles_rad[static_cast<std::size_t>(j)]));
    }
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(SameBits(out.imu_rpy_rad[i], in.imu_rpy_rad[i]));
      EXPECT_TRUE(SameBits(out.gyro_rad_s[i], in.gyro_rad_s[i]));
    }
    for (int i = 0; i < kNumFsr; ++i) EXPECT_TRUE(SameBits(out.fsr_n[static_cast<std::size_t>(i)], in.fsr_n[static_cast<std::size_t>(i)]));
  }
}

TEST(LcmConvertTest, KickRequestRoundTripAndRefusals) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 200; ++trial) {
    KickRequest in;
    in.action = static_cast<KickAction>(trial % 4);
    in.mode = static_cast<KickMode>(trial % 3);
    in.leg = static_cast<KickLeg>((trial / 3) % 3);
    in.support_left = trial % 2 == 0;
    in.id = trial == 0 ? UINT32_MAX : static_cast<std::uint32_t>(trial * 7919);
    in.ball_m = Eigen::Vector2d(Bits(rng), Bits(rng));
    in.target_m = Eigen::Vector2d(Bits(rng), Bits(rng));
    naokick_lcm::kick_request_t msg;
    ToLcm(in, 5, &msg);
    const std::vector<std::uint8_t> bytes = Encode(msg);
    naokick_lcm::kick_request_t back;
    ASSERT_TRUE(DecodeExact(bytes.data(), static_cast<std::uint32_t>(bytes.size()), &back));
    KickRequest out;
    ASSERT_TRUE(FromLcm(back, &out));
    EXPECT_EQ(out.action, in.action);
    EXPECT_EQ(out.mode, in.mode);
    EXPECT_EQ(out.leg, in.leg);
    EXPECT_EQ(out.support_left, in.support_left);
    EXPECT_EQ(out.id, in.id);
    for (int i = 0; i < 2; ++i) {
      EXPECT_TRUE(SameBits(out.ball_m[i], in.ball_m[i]));
      EXPECT_TRUE(SameBits(out.target_m[i], in.target_m[i]));
    }
  }
  naokick_lcm::kick_request_t bad;
  ToLcm(KickRequest{}, 0, &bad);
  KickRequest out;
  out.id = 42;
  naokick_lcm::kick_request_t b = bad;
  b.action = 4;
  EXPECT_FALSE(FromLcm(b, &out));
  b = bad;
  b.mode = -1;
  EXPECT_FALSE(FromLcm(b, &out));
  b = bad;
  b.leg = 3;
  EXPECT_FALSE(FromLcm(b, &out));
  b = bad;
  b.id = static_cast<std::int64_t>(UINT32_MAX) + 1;
  EXPECT_FALSE(FromLcm(b, &out));
  EXPECT_EQ(out.id, 42U);  // left unchanged
  b = bad;
  b.ball_m[1] = std::nan("");
  EXPECT_FALSE(IsFinite(b));
  EXPECT_TRUE(FromLcm(b, &out));  // passed on: the engine answers NaN itself
}

TEST(LcmConvertTest, JointCommandRoundTripWithDiagnosticsFitsOneDatagram) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 100; ++trial) {
    JointCommand in;
    in.tick = static_cast<std::uint64_t>(trial) * 100003U;
    for (double& q : in.angles_rad) q = Bits(rng);
    for (double& s : in.stiffness) s = 0.5 + 0.1 * Bits(rng);
    in.phase = static_cast<Phase>(trial % kNumPhases);
    in.status = static_cast<KickStatus>(trial % 9);
    in.kick_left = trial % 2 == 1;
    in.strong = trial % 3 == 1;
    in.phase_progress = std::abs(Bits(rng)) / 3.0;
    in.abort_reason = static_cast<AbortReason>(trial % 4);
    in.refusal = static_cast<KickRefusal>(trial % 6);
    in.fault_joint = trial % (kNumJoints + 1) - 1;
    in.wait_reason = static_cast<WaitReason>(trial % 4);
    in.kick_id = static_cast<std::uint32_t>(trial) * 42949672U;
    in.outcome = static_cast<KickOutcome>(trial % 7);
    in.end_tick = trial % 5 == 0 ? -1 : static_cast<std::int64_t>(trial) * 1000003;
    in.end_time_s = Bits(rng);
    in.motion_stable = trial % 3 == 2;
    KickDiagnostics& d = in.diag;
    d.zmp_ref_m = Eigen::Vector2d(Bits(rng), Bits(rng));
    d.zmp_model_m = Eigen::Vector2d(Bits(rng), Bits(rng));
    d.zmp_measured_m = Eigen::Vector2d(Bits(rng), Bits(rng));
    d.com_ref_m = Eigen::Vector2d(Bits(rng), Bits(rng));
    d.com_measured_m = Eigen::Vector3d(Bits(rng), Bits(rng), Bits(rng));
    d.kick_foot_m = Eigen::Vector3d(Bits(rng), Bits(rng), Bits(rng));
    d.support_foot_m = Eigen::Vector3d(Bits(rng), Bits(rng), Bits(rng));
    d.swing_back_m = Eigen::Vector3d(Bits(rng), Bits(rng), Bits(rng));
    d.contact_m = Eigen::Vector3d(Bits(rng), Bits(rng), Bits(rng));
    d.num_control_points = trial % 5;
    for (Eigen::Vector3d& cp : d.control_points_m) cp = Eigen::Vector3d(Bits(rng), Bits(rng), Bits(rng));
    d.ik_clamped = trial % 4 == 0;
    d.replans = trial;
    d.joint_error_rad = Bits(rng);
    naokick_lcm::joint_command_t msg;
    ToLcm(in, 0.25, 77, &msg);
    const std::vector<std::uint8_t> bytes = Encode(msg);
    // one UDP datagram, unfragmented by LCM: payload + channel + LCM's 8-byte short header
    // stays below a 1500-byte Ethernet MTU minus IP/UDP headers (28 bytes)
    EXPECT_LT(bytes.size() + std::strlen(kCommandChannel) + 1 + 8, 1472U);
    naokick_lcm::joint_command_t back;
    ASSERT_TRUE(DecodeExact(bytes.data(), static_cast<std::uint32_t>(bytes.size()), &back));
    JointCommand out;
    ASSERT_TRUE(FromLcm(back, &out));
    EXPECT_EQ(back.time_s, 0.25);
    EXPECT_EQ(out.tick, in.tick);
    EXPECT_EQ(out.phase, in.phase);
    EXPECT_EQ(out.status, in.status);
    EXPECT_EQ(out.kick_left, in.kick_left);
    EXPECT_EQ(out.strong, in.strong);
    EXPECT_EQ(out.abort_reason, in.abort_reason);
    EXPECT_EQ(out.refusal, in.refusal);
    EXPECT_EQ(out.fault_joint, in.fault_joint);
    EXPECT_TRUE(SameBits(out.phase_progress, in.phase_progress));
    EXPECT_EQ(out.wait_reason, in.wait_reason);
    EXPECT_EQ(out.kick_id, in.kick_id);
    EXPECT_EQ(out.outcome, in.outcome);
    EXPECT_EQ(out.end_tick, in.end_tick);
    EXPECT_TRUE(SameBits(out.end_time_s, in.end_time_s));
    EXPECT_EQ(out.motion_stable, in.motion_stable);
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_TRUE(SameBits(out.angles_rad[static_cast<std::size_t>(j)], in.angles_rad[static_cast<std::size_t>(j)]));
      EXPECT_TRUE(SameBits(out.stiffness[static_cast<std::size_t>(j)], in.stiffness[static_cast<std::size_t>(j)]));
    }
    const KickDiagnostics& o = out.diag;
    EXPECT_EQ(o.zmp_ref_m, d.zmp_ref_m);
    EXPECT_EQ(o.zmp_model_m, d.zmp_model_m);
    EXPECT_EQ(o.zmp_measured_m, d.zmp_measured_m);
    EXPECT_EQ(o.com_ref_m, d.com_ref_m);
    EXPECT_EQ(o.com_measured_m, d.com_measured_m);
    EXPECT_EQ(o.kick_foot_m, d.kick_foot_m);
    EXPECT_EQ(o.support_foot_m, d.support_foot_m);
    EXPECT_EQ(o.swing_back_m, d.swing_back_m);
    EXPECT_EQ(o.contact_m, d.contact_m);
    EXPECT_EQ(o.num_control_points, d.num_control_points);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(o.control_points_m[i], d.control_points_m[i]);
    EXPECT_EQ(o.ik_clamped, d.ik_clamped);
    EXPECT_EQ(o.replans, d.replans);
    EXPECT_TRUE(SameBits(o.joint_error_rad, d.joint_error_rad));
  }
  naokick_lcm::joint_command_t msg;
  ToLcm(JointCommand{}, 0.0, 0, &msg);
  JointCommand out;
  msg.phase = 9;
  EXPECT_FALSE(FromLcm(msg, &out));
  msg.phase = 0;
  msg.status = 9;  // one past STATUS_GAVE_UP
  EXPECT_FALSE(FromLcm(msg, &out));
  msg.status = naokick_lcm::joint_command_t::STATUS_GAVE_UP;
  EXPECT_TRUE(FromLcm(msg, &out));
  EXPECT_EQ(out.status, KickStatus::kGaveUp);
  msg.status = 0;
  msg.abort_reason = 4;  // one past ABORT_BALL_MOVED
  EXPECT_FALSE(FromLcm(msg, &out));
  msg.abort_reason = 0;
  msg.refusal = 6;  // one past REFUSAL_BALL_IN_SWING_PATH
  EXPECT_FALSE(FromLcm(msg, &out));
  msg.refusal = -1;
  EXPECT_FALSE(FromLcm(msg, &out));
  msg.refusal = naokick_lcm::joint_command_t::REFUSAL_BALL_IN_SWING_PATH;
  EXPECT_TRUE(FromLcm(msg, &out));
  EXPECT_EQ(out.refusal, KickRefusal::kBallInSwingPath);
  msg.refusal = 0;
  msg.fault_joint = 26;
  EXPECT_FALSE(FromLcm(msg, &out));
  msg.fault_joint = -2;
  EXPECT_FALSE(FromLcm(msg, &out));
  msg.fault_joint = -1;
  EXPECT_TRUE(FromLcm(msg, &out));
  // the start gate and the done signal: the same ranges as the enums
  msg.wait_reason = 5;
  EXPECT_FALSE(FromLcm(msg, &out));
  msg.wait_reason = naokick_lcm::joint_command_t::WAIT_PLANNING;
  EXPECT_TRUE(FromLcm(msg, &out));
  EXPECT_EQ(out.wait_reason, WaitReason::kPlanning);
  msg.wait_reason = -1;
  EXPECT_FALSE(FromLcm(msg, &out));
  msg.wait_reason = naokick_lcm::joint_command_t::WAIT_SWAYING_AND_ROLLING;
  EXPECT_TRUE(FromLcm(msg, &out));
  EXPECT_EQ(out.wait_reason, WaitReason::kSwayingAndRolling);
  msg.outcome = 7;
  EXPECT_FALSE(FromLcm(msg, &out));
  msg.outcome = -1;
  EXPECT_FALSE(FromLcm(msg, &out));
  msg.outcome = naokick_lcm::joint_command_t::OUTCOME_GAVE_UP;
  EXPECT_TRUE(FromLcm(msg, &out));
  EXPECT_EQ(out.outcome, KickOutcome::kGaveUp);
  msg.kick_id = -1;
  EXPECT_FALSE(FromLcm(msg, &out));
  msg.kick_id = static_cast<std::int64_t>(UINT32_MAX) + 1;
  EXPECT_FALSE(FromLcm(msg, &out));
  msg.kick_id = UINT32_MAX;
  msg.end_tick = -2;
  EXPECT_FALSE(FromLcm(msg, &out));
  msg.end_tick = -1;
  EXPECT_TRUE(FromLcm(msg, &out));
  // the enums' last values and the LCM constants agree
  EXPECT_EQ(static_cast<int>(KickStatus::kGaveUp), +naokick_lcm::joint_command_t::STATUS_GAVE_UP);
  EXPECT_EQ(static_cast<int>(KickStatus::kWaiting), +naokick_lcm::joint_command_t::STATUS_WAITING);
  EXPECT_EQ(static_cast<int>(WaitReason::kSwayingAndRolling), +naokick_lcm::joint_command_t::WAIT_SWAYING_AND_ROLLING);
  EXPECT_EQ(static_cast<int>(WaitReason::kPlanning), +naokick_lcm::joint_command_t::WAIT_PLANNING);
  EXPECT_EQ(static_cast<int>(KickOutcome::kGaveUp), +naokick_lcm::joint_command_t::OUTCOME_GAVE_UP);
  EXPECT_EQ(static_cast<int>(KickOutcome::kFinished), +naokick_lcm::joint_command_t::OUTCOME_FINISHED);
}

TEST(LcmConvertTest, KickStatusRoundTripAndDecodeRejectsBadBytes) {
  naokick_lcm::kick_status_t in;
  in.utime = 9;
  in.tick = 12345;
  in.request_id = 7;
  in.phase = 4;
  in.status = 1;
  in.kick_left = 1;
  in.phase_progress = 0.375;
  in.error_code = naokick_lcm::kick_status_t::ERROR_TICK_GAP;
  in.error_text = "ticks were skipped";
  in.dropped_messages = 3;
  in.wait_reason = naokick_lcm::joint_command_t::WAIT_BALL_ROLLING;
  in.kick_id = 4000000000LL;
  in.outcome = naokick_lcm::joint_command_t::OUTCOME_FINISHED;
  in.end_tick = 987654321;
  in.end_time_s = 12.34;
  in.motion_stable = 1;
  std::vector<std::uint8_t> bytes = Encode(in);
  naokick_lcm::kick_status_t out;
  ASSERT_TRUE(DecodeExact(bytes.data(), static_cast<std::uint32_t>(bytes.size()), &out));
  EXPECT_EQ(out.tick, in.tick);
  EXPECT_EQ(out.request_id, in.request_id);
  EXPECT_EQ(out.phase, in.phase);
  EXPECT_EQ(out.status, in.status);
  EXPECT_EQ(out.kick_left, in.kick_left);
  EXPECT_EQ(out.phase_progress, in.phase_progress);
  EXPECT_EQ(out.error_code, in.error_code);
  EXPECT_EQ(out.error_text, in.error_text);
  EXPECT_EQ(out.dropped_messages, in.dropped_messages);
  EXPECT_EQ(out.wait_reason, in.wait_reason);
  EXPECT_EQ(out.kick_id, in.kick_id);
  EXPECT_EQ(out.outcome, in.outcome);
  EXPECT_EQ(out.end_tick, in.end_tick);
  EXPECT_EQ(out.end_time_s, in.end_time_s);
  EXPECT_EQ(out.motion_stable, in.motion_stable);
  MessageBuffer fixed;
  EXPECT_EQ(EncodeInto(in, &fixed), static_cast<int>(bytes.size()));
  EXPECT_EQ(std::memcmp(fixed.data(), bytes.data(), bytes.size()), 0);
  // truncated, trailing bytes, another type's fingerprint
  EXPECT_FALSE(DecodeExact(bytes.data(), static_cast<std::uint32_t>(bytes.size() - 1), &out));
  bytes.push_back(0);
  EXPECT_FALSE(DecodeExact(bytes.data(), static_cast<std::uint32_t>(bytes.size()), &out));
  naokick_lcm::robot_state_t state{};
  const std::vector<std::uint8_t> other = Encode(state);
  EXPECT_FALSE(DecodeExact(other.data(), static_cast<std::uint32_t>(other.size()), &out));
  EXPECT_FALSE(DecodeExact(nullptr, 0, &out));
}

// ---- the bridge on memq:// ---------------------------------------------------------------------
struct Outputs {
  std::vector<naokick_lcm::joint_command_t> commands;
  std::vector<naokick_lcm::kick_status_t> statuses;
  void OnCommand(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    naokick_lcm::joint_command_t m;
    ASSERT_TRUE(DecodeExact(rbuf->data, rbuf->data_size, &m));
    commands.push_back(m);
  }
  void OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    naokick_lcm::kick_status_t m;
    ASSERT_TRUE(DecodeExact(rbuf->data, rbuf->data_size, &m));
    statuses.push_back(m);
  }
};

class LcmBridgeTest : public ::testing::Test {
 protected:
  LcmBridgeTest()
      : lcm_("memq://"),
        engine_(KickEngineConfig{}, kUrdf),
        reference_(KickEngineConfig{}, kUrdf),
        log_(std::tmpfile()),
        bridge_(&lcm_, &engine_, LcmBridgeConfig{}, log_) {
    lcm_.subscribe(kCommandChannel, &Outputs::OnCommand, &out_);
    lcm_.subscribe(kStatusChannel, &Outputs::OnStatus, &out_);
    request_.action = KickAction::kKick;
    request_.id = 3;
  }
  ~LcmBridgeTest() override {
    if (log_ != nullptr) std::fclose(log_);
  }

  void Drain() {
    while (lcm_.handleTimeout(0) > 0) {
    }
  }
  RobotState Standing(std::uint64_t tick) const {
    RobotState s;
    s.tick = tick;
    s.time_s = 0.01 * static_cast<double>(tick);
    s.joint_angles_rad = engine_.StandPose();
    s.fsr_n.fill(5.5 * 9.81 / 8.0);
    return s;
  }
  void SendState(const RobotState& s, std::int64_t recv_us) {
    naokick_lcm::robot_state_t m;
    ToLcm(s, recv_us, &m);
    const std::vector<std::uint8_t> bytes = Encode(m);
    bridge_.OnState(bytes.data(), static_cast<std::uint32_t>(bytes.size()), recv_us);
    Drain();
  }
  void SendRequest(const KickRequest& r) {
    naokick_lcm::kick_request_t m;
    ToLcm(r, 0, &m);
    const std::vector<std::uint8_t> bytes = Encode(m);
    bridge_.OnRequest(bytes.data(), static_cast<std::uint32_t>(bytes.size()), 0);
    Drain();
  }
  static void ExpectSame(const naokick_lcm::joint_command_t& got, const JointCommand& want) {
    JointCommand g;
    ASSERT_TRUE(FromLcm(got, &g));
    EXPECT_EQ(g.tick, want.tick);
    EXPECT_EQ(g.phase, want.phase);
    EXPECT_EQ(g.status, want.status);
    for (std::size_t j = 0; j < g.angles_rad.size(); ++j) {
      EXPECT_TRUE(SameBits(g.angles_rad[j], want.angles_rad[j])) << "joint " << j;
      EXPECT_TRUE(SameBits(g.stiffness[j], want.stiffness[j])) << "joint " << j;
    }
    EXPECT_EQ(g.diag.com_ref_m, want.diag.com_ref_m);
    EXPECT_EQ(g.diag.kick_foot_m, want.diag.kick_foot_m);
  }

  lcm::LCM lcm_;
  KickEngine engine_;
  KickEngine reference_;
  std::FILE* log_;
  LcmBridge bridge_;
  Outputs out_;
  KickRequest request_;
};

TEST_F(LcmBridgeTest, EachStateGivesOneCommandEqualToTheEngineTickedDirectly) {
  SendRequest(request_);
  ASSERT_EQ(out_.statuses.size(), 1U);  // the request is acknowledged with its id
  EXPECT_EQ(out_.statuses[0].request_id, 3);
  EXPECT_EQ(out_.statuses[0].tick, -1);
  for (std::uint64_t k = 0; k < 150; ++k) {
    const RobotState s = Standing(k);
    SendState(s, 1000000 + static_cast<std::int64_t>(k) * 10000);
    ASSERT_EQ(out_.commands.size(), k + 1);
    ExpectSame(out_.commands.back(), reference_.Tick(s, request_));
  }
  EXPECT_EQ(bridge_.counters().ticks, 150U);
  EXPECT_EQ(out_.statuses.size(), 151U);  // one per command after the acknowledgement
  EXPECT_EQ(out_.statuses.back().error_code, +naokick_lcm::kick_status_t::ERROR_NONE);
  EXPECT_EQ(out_.statuses.back().tick, 149);
  // the engine is kicking by now (the reference says which phase), and the status tells it
  EXPECT_EQ(out_.statuses.back().phase, out_.commands.back().phase);
  EXPECT_EQ(bridge_.latencies_us().size(), 150U);
  EXPECT_GT(bridge_.last_command_bytes(), 0);
}

// The done signal and the start gate reach NAOKICK_STATUS and NAOKICK_COMMAND as the engine gives
// them: a request held by a swaying robot is waiting (wait reason in the status), then the kick
// runs and finishes, with its id, end tick and end time, and motion_stable once it has settled.
TEST_F(LcmBridgeTest, StatusCarriesTheStartGateAndTheDoneSignal) {
  SendRequest(request_);
  JointArray q = engine_.StandPose();
  bool saw_waiting = false, saw_planning = false, saw_running = false;
  std::uint64_t k = 0;
  for (; k < 800; ++k) {
    RobotState s = Standing(k);
    s.joint_angles_rad = q;
    if (k < 20) s.gyro_rad_s = Eigen::Vector3d(0.0, 0.5, 0.0);  // swaying for the first 0.2 s
    SendState(s, 1000000 + static_cast<std::int64_t>(k) * 10000);
    const JointCommand want = reference_.Tick(s, request_);
    const naokick_lcm::kick_status_t& st = out_.statuses.back();
    JointCommand got;
    ASSERT_TRUE(FromLcm(out_.commands.back(), &got));
    EXPECT_EQ(got.wait_reason, want.wait_reason);
    EXPECT_EQ(got.kick_id, want.kick_id);
    EXPECT_EQ(got.outcome, want.outcome);
    EXPECT_EQ(got.end_tick, want.end_tick);
    EXPECT_EQ(got.motion_stable, want.motion_stable);
    EXPECT_EQ(st.status, static_cast<int>(want.status));
    EXPECT_EQ(st.wait_reason, static_cast<int>(want.wait_reason));
    EXPECT_EQ(st.kick_id, static_cast<std::int64_t>(want.kick_id));
    EXPECT_EQ(st.outcome, static_cast<int>(want.outcome));
    EXPECT_EQ(st.end_tick, want.end_tick);
    EXPECT_EQ(st.end_time_s, want.end_time_s);
    EXPECT_EQ(st.motion_stable != 0, want.motion_stable);
    if (st.status == +naokick_lcm::joint_command_t::STATUS_WAITING) {
      // swaying for the first 0.2 s, then the kick's plan (its foot predicted, a slice a tick)
      if (st.wait_reason == +naokick_lcm::joint_command_t::WAIT_PLANNING) {
        saw_planning = true;
      } else {
        saw_waiting = true;
        EXPECT_EQ(st.wait_reason, +naokick_lcm::joint_command_t::WAIT_ROBOT_SWAYING) << k;
        EXPECT_FALSE(saw_planning) << "planned once the robot is calm: " << k;
      }
      EXPECT_EQ(st.outcome, +naokick_lcm::joint_command_t::OUTCOME_WAITING);
    }
    if (st.outcome == +naokick_lcm::joint_command_t::OUTCOME_RUNNING) saw_running = true;
    q = want.angles_rad;
    if (st.outcome == +naokick_lcm::joint_command_t::OUTCOME_FINISHED && st.motion_stable) break;
  }
  EXPECT_TRUE(saw_waiting);
  EXPECT_TRUE(saw_planning);
  EXPECT_TRUE(saw_running);
  const naokick_lcm::kick_status_t& last = out_.statuses.back();
  EXPECT_EQ(last.kick_id, 3);
  EXPECT_EQ(last.outcome, +naokick_lcm::joint_command_t::OUTCOME_FINISHED);
  EXPECT_GT(last.end_tick, 20);
  EXPECT_LT(last.end_tick, static_cast<std::int64_t>(k));
  EXPECT_DOUBLE_EQ(last.end_time_s, 0.01 * static_cast<double>(last.end_tick));
  EXPECT_EQ(last.motion_stable, 1);
}

TEST_F(LcmBridgeTest, RetransmittedStateRepeatsTheCommandWithoutTicking) {
  SendRequest(request_);
  SendState(Standing(0), 0);
  SendState(Standing(1), 10000);
  const naokick_lcm::joint_command_t first = out_.commands.back();
  SendState(Standing(1), 20000);
  ASSERT_EQ(out_.commands.size(), 3U);
  EXPECT_EQ(Encode(out_.commands.back()), Encode(first));
  EXPECT_EQ(bridge_.counters().ticks, 2U);
  EXPECT_EQ(bridge_.counters().retransmits, 1U);
}

TEST_F(LcmBridgeTest, StaleAndReorderedStatesGetAHoldAndDoNotTickTheEngine) {
  SendRequest(request_);
  for (std::uint64_t k : {0, 1, 2}) {
    const RobotState s = Standing(k);
    SendState(s, static_cast<std::int64_t>(k) * 10000);
    reference_.Tick(s, request_);
  }
  const naokick_lcm::joint_command_t last = out_.commands.back();
  // 4 arrives before 3 (reordered): 4 ticks (gap reported), 3 is stale
  const RobotState s4 = Standing(4);
  SendState(s4, 40000);
  EXPECT_EQ(out_.statuses.back().error_code, +naokick_lcm::kick_status_t::ERROR_TICK_GAP);
  ExpectSame(out_.commands.back(), reference_.Tick(s4, request_));
  const naokick_lcm::joint_command_t after4 = out_.commands.back();
  SendState(Standing(3), 41000);
  ASSERT_EQ(out_.commands.size(), 5U);
  const naokick_lcm::joint_command_t& hold = out_.commands.back();
  EXPECT_EQ(hold.tick, 3);
  EXPECT_EQ(hold.phase, +naokick_lcm::joint_command_t::PHASE_HOLD);
  EXPECT_EQ(hold.status, +naokick_lcm::joint_command_t::STATUS_INVALID_INPUT);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_EQ(hold.angles_rad[j], after4.angles_rad[j]);  // the last targets are held
    EXPECT_EQ(hold.stiffness[j], after4.stiffness[j]);
  }
  EXPECT_EQ(out_.statuses.back().error_code, +naokick_lcm::kick_status_t::ERROR_STALE_STATE);
  EXPECT_FALSE(out_.statuses.back().error_text.empty());
  EXPECT_EQ(bridge_.counters().stale, 1U);
  EXPECT_EQ(bridge_.counters().gaps, 1U);
  EXPECT_EQ(bridge_.counters().ticks, 4U);
  (void)last;
  // the engine was not ticked by the stale state: tick 5 still equals the reference
  const RobotState s5 = Standing(5);
  SendState(s5, 50000);
  ExpectSame(out_.commands.back(), reference_.Tick(s5, request_));
}

TEST_F(LcmBridgeTest, NonFiniteStateIsAnsweredByTheEnginesHoldAndReported) {
  SendRequest(request_);
  SendState(Standing(0), 0);
  reference_.Tick(Standing(0), request_);
  for (int field = 0; field < 4; ++field) {
    RobotState s = Standing(static_cast<std::uint64_t>(field) + 1);
    const double bad = field % 2 == 0 ? std::nan("") : std::numeric_limits<double>::infinity();
    if (field == 0) s.joint_angles_rad[5] = bad;
    if (field == 1) s.imu_rpy_rad.y() = bad;
    if (field == 2) s.gyro_rad_s.z() = bad;
    if (field == 3) s.fsr_n[7] = bad;
    SendState(s, 10000 * (field + 1));
    const naokick_lcm::joint_command_t& c = out_.commands.back();
    EXPECT_EQ(c.status, +naokick_lcm::joint_command_t::STATUS_INVALID_INPUT) << "field " << field;
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_TRUE(std::isfinite(c.angles_rad[j]));
      EXPECT_TRUE(std::isfinite(c.stiffness[j]));
    }
    EXPECT_EQ(out_.statuses.back().error_code, +naokick_lcm::kick_status_t::ERROR_NON_FINITE_STATE);
    ExpectSame(c, reference_.Tick(s, request_));
  }
  EXPECT_EQ(bridge_.counters().non_finite, 4U);
}

TEST_F(LcmBridgeTest, UndecodableInputIsCountedReportedAtMostOncePerSecondAndDropped) {
  bridge_.Subscribe();
  SendRequest(request_);
  SendState(Standing(0), 0);
  const std::size_t commands = out_.commands.size();
  naokick_lcm::robot_state_t m;
  ToLcm(Standing(1), 0, &m);
  std::vector<std::uint8_t> good = Encode(m);
  std::vector<std::uint8_t> truncated(good.begin(), good.end() - 5);
  naokick_lcm::kick_request_t wrong_type;
  ToLcm(request_, 0, &wrong_type);
  const std::vector<std::uint8_t> mismatch = Encode(wrong_type);
  std::vector<std::uint8_t> garbage(37, 0xA5);
  // through the LCM subscription (memq), and directly with controlled receive times
  lcm_.publish(kStateChannel, truncated.data(), static_cast<unsigned int>(truncated.size()));
  lcm_.publish(kStateChannel, mismatch.data(), static_cast<unsigned int>(mismatch.size()));
  lcm_.publish(kRequestChannel, garbage.data(), static_cast<unsigned int>(garbage.size()));
  lcm_.publish(kRequestChannel, good.data(), static_cast<unsigned int>(good.size()));  // a state on the request channel
  Drain();
  EXPECT_EQ(bridge_.counters().undecodable, 4U);
  EXPECT_EQ(out_.commands.size(), commands);  // no command for any of them
  const std::int64_t t0 = WallClockUs() + 10000000;
  for (int i = 0; i < 50; ++i) bridge_.OnState(garbage.data(), 37, t0 + i * 10000);  // 0.5 s of garbage
  EXPECT_EQ(bridge_.counters().undecodable, 54U);
  const std::uint64_t reports = bridge_.counters().decode_reports;
  EXPECT_LE(reports, 2U);  // the first drop at once, then nothing within the second
  bridge_.OnIdle(t0 + 1100000);  // also the state timeout: one hold command
  Drain();
  EXPECT_EQ(bridge_.counters().decode_reports, reports + 1);
  bridge_.OnIdle(t0 + 1200000);
  Drain();
  EXPECT_EQ(bridge_.counters().decode_reports, reports + 1);  // nothing new to report
  EXPECT_EQ(out_.statuses.back().dropped_messages, static_cast<std::int64_t>(bridge_.counters().undecodable));
  // the bridge still works
  SendState(Standing(1), t0 + 1300000);
  EXPECT_EQ(out_.commands.size(), commands + 2);  // the timeout's hold, then tick 1
  EXPECT_EQ(out_.commands.back().tick, 1);
  std::rewind(log_);
  int lines = 0;
  for (int c = std::fgetc(log_); c != EOF; c = std::fgetc(log_)) lines += c == '\n';
  EXPECT_EQ(static_cast<std::uint64_t>(lines), bridge_.counters().decode_reports);
}

TEST_F(LcmBridgeTest, StateTimeoutHoldsOnceAndTheNextStateStartsANewSession) {
  SendRequest(request_);
  for (std::uint64_t k = 0; k < 120; ++k) SendState(Standing(k), static_cast<std::int64_t>(k) * 10000);
  const naokick_lcm::joint_command_t last = out_.commands.back();
  const std::size_t n = out_.commands.size();
  bridge_.OnIdle(119 * 10000 + 50000);  // within the 0.1 s timeout
  Drain();
  EXPECT_EQ(out_.commands.size(), n);
  bridge_.OnIdle(119 * 10000 + 150000);
  Drain();
  ASSERT_EQ(out_.commands.size(), n + 1);
  EXPECT_EQ(out_.commands.back().tick, 119);
  EXPECT_EQ(out_.commands.back().phase, +naokick_lcm::joint_command_t::PHASE_HOLD);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(out_.commands.back().angles_rad[j], last.angles_rad[j]);
  EXPECT_EQ(out_.statuses.back().error_code, +naokick_lcm::kick_status_t::ERROR_STATE_TIMEOUT);
  bridge_.OnIdle(119 * 10000 + 500000);
  Drain();
  EXPECT_EQ(out_.commands.size(), n + 1);  // one hold per outage
  EXPECT_EQ(bridge_.counters().timeouts, 1U);
  // a new host starts again at tick 0: accepted, the engine reset; its first command moves from
  // the last hold within the rate limits (KickEngine::Reset keeps the last command: no jump)
  const naokick_lcm::joint_command_t hold = out_.commands.back();
  SendState(Standing(0), 5000000);
  JointCommand g;
  ASSERT_TRUE(FromLcm(out_.commands.back(), &g));
  EXPECT_EQ(g.tick, 0U);
  EXPECT_NE(g.phase, Phase::kHold);
  for (int j = 0; j < kNumJoints; ++j) {
    const double step = reference_.model().limits(j).velocity_rad_s * reference_.config().dt_s;
    EXPECT_LE(std::abs(g.angles_rad[static_cast<std::size_t>(j)] - hold.angles_rad[j]), step + 1e-12) << j;
  }
}

TEST_F(LcmBridgeTest, BadRequestIsRefusedAndNanRequestIsPassedOn) {
  SendRequest(request_);
  naokick_lcm::kick_request_t m;
  ToLcm(request_, 0, &m);
  m.action = 9;
  const std::vector<std::uint8_t> bytes = Encode(m);
  bridge_.OnRequest(bytes.data(), static_cast<std::uint32_t>(bytes.size()), 0);
  Drain();
  EXPECT_EQ(out_.statuses.back().error_code, +naokick_lcm::kick_status_t::ERROR_BAD_REQUEST);
  EXPECT_EQ(bridge_.counters().bad_requests, 1U);
  SendState(Standing(0), 0);
  ExpectSame(out_.commands.back(), reference_.Tick(Standing(0), request_));  // the old request stays
  KickRequest nan_request = request_;
  nan_request.ball_m.x() = std::nan("");
  SendRequest(nan_request);
  EXPECT_EQ(out_.statuses.back().error_code, +naokick_lcm::kick_status_t::ERROR_NON_FINITE_REQUEST);
  SendState(Standing(1), 10000);
  const JointCommand want = reference_.Tick(Standing(1), nan_request);
  EXPECT_NE(want.status, KickStatus::kRunning);  // the engine refuses the NaN ball its own way
  ExpectSame(out_.commands.back(), want);
}

TEST(LcmBridgeConfigTest, RefusesBadFields) {
  LcmBridgeConfig c;
  c.state_timeout_s = 0.0;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = LcmBridgeConfig{};
  c.decode_log_period_s = std::nan("");
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = LcmBridgeConfig{};
  c.max_latency_samples = 0;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  RemoteEngineConfig r;
  EXPECT_THROW(r.Validate(), std::invalid_argument);  // empty URL
  r.url = "memq://";
  r.resend_s = 3.0;
  EXPECT_THROW(r.Validate(), std::invalid_argument);
}

// RemoteEngine and LcmBridge on one memq:// instance: the lock-step path end to end.
TEST(RemoteEngineTest, LockStepThroughTheBridgeEqualsTheEngine) {
  lcm::LCM lcm("memq://");
  KickEngine engine(KickEngineConfig{}, kUrdf), reference(KickEngineConfig{}, kUrdf);
  LcmBridge bridge(&lcm, &engine, LcmBridgeConfig{}, nullptr);
  bridge.Subscribe();
  RemoteEngineConfig rc;
  rc.url = "memq://";
  rc.timeout_s = 0.5;
  // no resend on a lossless link as long as each answer comes within resend_s: the tick that
  // accepts the kick plans it and predicts its foot (about 2 ms; under the sanitizers, which
  // run this test too, over 50 ms)
  rc.resend_s = 0.5;
  RemoteEngine remote(rc, &lcm);
  KickRequest request;
  request.action = KickAction::kKick;
  request.id = 1;
  ASSERT_EQ(remote.Connect(request), RemoteStatus::kOk);
  for (std::uint64_t k = 0; k < 100; ++k) {
    RobotState s;
    s.tick = k;
    s.time_s = 0.01 * static_cast<double>(k);
    s.joint_angles_rad = engine.StandPose();
    s.fsr_n.fill(6.0);
    JointCommand got;
    ASSERT_EQ(remote.Tick(s, request, &got), RemoteStatus::kOk);
    const JointCommand want = reference.Tick(s, request);
    EXPECT_EQ(got.tick, k);
    EXPECT_EQ(got.phase, want.phase);
    for (std::size_t j = 0; j < got.angles_rad.size(); ++j) ASSERT_TRUE(SameBits(got.angles_rad[j], want.angles_rad[j]));
  }
  EXPECT_EQ(remote.resends(), 0U);
}

TEST(RemoteEngineTest, NoBridgeTimesOut) {
  lcm::LCM lcm("memq://");
  RemoteEngineConfig rc;
  rc.url = "memq://";
  rc.timeout_s = 0.2;
  rc.resend_s = 0.05;
  RemoteEngine remote(rc, &lcm);
  RobotState s;
  JointCommand c;
  EXPECT_EQ(remote.Connect(KickRequest{}), RemoteStatus::kTimeout);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(remote.Tick(s, KickRequest{}, &c), RemoteStatus::kTimeout);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(waited, 0.2);
  EXPECT_LT(waited, 1.0);
  EXPECT_GE(remote.resends(), 2U);
}

}  // namespace
}  // namespace naokick::bridge

#else  // built without LCM

TEST(LcmBridgeTest, SkippedWithoutLcm) { GTEST_SKIP() << "naokick was configured with NAOKICK_BUILD_LCM=OFF"; }

#endif

// JointFollowMonitor: healthy joints that lag by the actuator delay or close a large gap at
// their motors' speed are not reported; a joint that stays put, or drifts away from its
// commands, is, after exactly `ticks` ticks; the report latches until Reset().
#include "naokick/joint_follow_monitor.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

namespace naokick {
namespace {

constexpr int kKnee = static_cast<int>(JointId::kRKneePitch);
constexpr int kShoulder = static_cast<int>(JointId::kLShoulderPitch);

JointArray Filled(double v) {
  JointArray a{};
  a.fill(v);
  return a;
}

TEST(JointFollowMonitor, DelayedTrackingIsHealthy) {
  JointFollowMonitor m(JointFollowConfig{});  // history 5 ticks
  // every joint follows ramps of up to 3 rad/s through a 30 ms delay and a servo lag
  // (first order, half the gap per tick), with 2 mrad encoder noise: never reported.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> rate(-3.0, 3.0);
  std::normal_distribution<double> noise(0.0, 0.002);
  JointArray cmd = Filled(0.3), servo = cmd;
  std::array<JointArray, 3> delayed = {cmd, cmd, cmd};
  double worst = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const JointArray& applied = delayed[static_cast<std::size_t>(k % 3)];
    JointArray measured{};
    for (int j = 0; j < kNumJoints; ++j) {
      const std::size_t i = static_cast<std::size_t>(j);
      servo[i] += 0.5 * (applied[i] - servo[i]);
      measured[i] = servo[i] + noise(rng);
    }
    EXPECT_EQ(m.Check(measured), -1) << "tick " << k;
    worst = std::max(worst, m.max_error_rad());
    const double r = rate(rng);
    for (double& v : cmd) v = std::clamp(v + r * 0.01, -1.0, 1.0);
    m.Commanded(cmd);
    delayed[static_cast<std::size_t>(k % 3)] = cmd;
  }
  EXPECT_GT(worst, 0.004);  // the lag and the noise are seen...
  EXPECT_LT(worst, 0.1);    // ...and stay below the leg limit
}

TEST(JointFollowMonitor, SlowButClosingJointIsHealthy) {
  JointFollowMonitor m(JointFollowConfig{});
  // a 1 rad step on the shoulder, closed at 2.5 rad/s (a saturated arm motor): 40 ticks with an
  // error above the limit, but always moving towards the command.
  JointArray cmd = Filled(0.0), q = Filled(0.0);
  cmd[kShoulder] = 1.0;
  for (int k = 0; k < 60; ++k) {
    EXPECT_EQ(m.Check(q), -1) << "tick " << k;
    m.Commanded(cmd);
    q[kShoulder] = std::min(1.0, q[kShoulder] + 0.025);
  }
}

TEST(JointFollowMonitor, StuckJointIsReportedAfterTicks) {
  JointFollowConfig c;
  c.report_after_s = 0.07;
  JointFollowMonitor m(c);
  JointArray cmd = Filled(0.5), q = Filled(0.5);
  m.Commanded(cmd);
  ASSERT_EQ(m.Check(q), -1);
  cmd[kKnee] = 0.5 + c.leg_error_limit_rad + 0.05;  // the knee is told to move and does not
  int reported_at = -1;
  for (int k = 0; k < 20 && reported_at < 0; ++k) {
    m.Commanded(cmd);
    if (m.Check(q) == kKnee) reported_at = k;
  }
  // the first 5 commands (history_s 0.05 s) still include the old one the knee sits on; 7 ticks then
  EXPECT_EQ(reported_at, 5 - 1 + 7 - 1);
  EXPECT_EQ(m.failed_joint(), kKnee);
  // latched: the knee following again does not clear it, Reset does.
  q = cmd;
  m.Commanded(cmd);
  EXPECT_EQ(m.Check(q), kKnee);
  m.Reset();
  EXPECT_EQ(m.failed_joint(), -1);
  m.Commanded(cmd);
  EXPECT_EQ(m.Check(q), -1);
}

TEST(JointFollowMonitor, LimpJointDriftingAwayIsReported) {
  JointFollowMonitor m(JointFollowConfig{});
  JointArray cmd = Filled(0.8), q = Filled(0.8);
  int reported_at = -1;
  for (int k = 0; k < 100 && reported_at < 0; ++k) {
    m.Commanded(cmd);
    q[kKnee] += 0.01;  // buckles at 1 rad/s under load, away from the command
    if (m.Check(q) >= 0) reported_at = k;
  }
  EXPECT_EQ(m.failed_joint(), kKnee);
  // 0.1 rad exceeded after 11 ticks, then 5 counted ticks
  EXPECT_GE(reported_at, 10);
  EXPECT_LE(reported_at, 16);
}

TEST(JointFollowMonitor, ArmLimitIsLooserThanLegLimit) {
  JointFollowMonitor m(JointFollowConfig{});
  JointArray cmd = Filled(0.2), q = Filled(0.2);
  q[kShoulder] = 0.2 + 0.2;  // 0.2 rad off and not moving: below the 0.3 rad arm limit
  for (int k = 0; k < 50; ++k) {
    m.Commanded(cmd);
    EXPECT_EQ(m.Check(q), -1);
  }
  q[kKnee] = 0.2 + 0.2;  // the same on a knee: above the 0.1 rad leg limit
  int reported = -1;
  for (int k = 0; k < 50 && reported < 0; ++k) {
    m.Commanded(cmd);
    reported = m.Check(q);
  }
  EXPECT_EQ(reported, kKnee);
  EXPECT_NEAR(m.max_leg_error_rad(), 0.2, 1e-12);
}

TEST(JointFollowMonitor, DisabledOrNonFiniteNeverReports) {
  JointFollowConfig c;
  c.enabled = false;
  JointFollowMonitor off(c);
  JointFollowMonitor on(JointFollowConfig{});
  JointArray cmd = Filled(0.0), q = Filled(1.0);
  q[kKnee] = std::nan("");
  for (int k = 0; k < 50; ++k) {
    off.Commanded(cmd);
    EXPECT_EQ(off.Check(q), -1);
  }
  JointArray only_nan = cmd;
  only_nan[kKnee] = std::nan("");
  for (int k = 0; k < 50; ++k) {
    on.Commanded(cmd);
    EXPECT_EQ(on.Check(only_nan), -1);
  }
  // nothing commanded yet: nothing to compare against
  JointFollowMonitor fresh(JointFollowConfig{});
  EXPECT_EQ(fresh.Check(q), -1);
}

TEST(JointFollowMonitor, ConfigValidationNamesTheField) {
  const auto message = [](JointFollowConfig c) {
    try {
      JointFollowMonitor m(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  JointFollowConfig c;
  c.leg_error_limit_rad = 0.0;
  EXPECT_NE(message(c).find("leg_error_limit_rad"), std::string::npos);
  c = {};
  c.error_limit_rad = std::nan("");
  EXPECT_NE(message(c).find("error_limit_rad = nan"), std::string::npos);
  c = {};
  c.report_after_s = 0.0;
  EXPECT_NE(message(c).find("report_after_s = 0 is out of range [dt_s, 100 dt_s] = [0.01, 1] s"), std::string::npos);
  c = {};
  c.history_s = 0.17;
  EXPECT_NE(message(c).find("history_s = 0.17 is out of range [dt_s, 16 dt_s] = [0.01, 0.16] s"), std::string::npos);
  c = {};
  c.min_speed_rad_s = -1.0;
  EXPECT_NE(message(c).find("min_speed_rad_s"), std::string::npos);
  c = {};
  c.dt_s = 0.0;
  EXPECT_NE(message(c).find("dt_s"), std::string::npos);
}

}  // namespace
}  // namespace naokick

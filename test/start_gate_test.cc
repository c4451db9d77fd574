// StartGate: a kick starts once the robot is calm and the ball still, and is given up after a
// bounded wait; the ball's speed is a least-squares slope that 1 cm of position noise does not
// keep above its threshold.
#include "naokick/start_gate.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace naokick {
namespace {

const Eigen::Vector3d kStill = Eigen::Vector3d::Zero();
const Eigen::Vector2d kBall(0.17, -0.05);

TEST(StartGateTest, CalmRobotAndRestingBallPassAtTheFirstTick) {
  StartGate gate{StartGateConfig{}};
  gate.Observe(kStill, kBall);
  EXPECT_EQ(gate.blocking(), WaitReason::kNone);
  EXPECT_EQ(gate.Check(1), StartGate::Verdict::kPass);
  EXPECT_EQ(gate.waited_s(), 0.0);
}

TEST(StartGateTest, SwayingRobotWaitsUntilCalmForCalmS) {
  StartGateConfig c;
  StartGate gate{c};
  const int calm_ticks = static_cast<int>(std::lround(c.calm_s / c.dt_s));
  for (int k = 0; k < 50; ++k) {
    gate.Observe(Eigen::Vector3d(0.0, 0.3, 0.0), kBall);  // swaying: 0.3 rad/s about y
    EXPECT_EQ(gate.Check(1), StartGate::Verdict::kWait);
    EXPECT_EQ(gate.blocking(), WaitReason::kRobotSwaying);
  }
  // below the threshold it must stay calm_s before the kick may start
  for (int k = 0; k < calm_ticks - 1; ++k) {
    gate.Observe(Eigen::Vector3d(0.1, 0.0, 0.0), kBall);
    EXPECT_EQ(gate.Check(1), StartGate::Verdict::kWait) << k;
  }
  gate.Observe(Eigen::Vector3d(0.1, 0.0, 0.0), kBall);
  EXPECT_EQ(gate.Check(1), StartGate::Verdict::kPass);
  EXPECT_NEAR(gate.waited_s(), (50 + calm_ticks - 1) * c.dt_s, 1e-12);
  // a non-finite gyro is not calm
  gate.Observe(Eigen::Vector3d(std::nan(""), 0.0, 0.0), kBall);
  EXPECT_EQ(gate.blocking(), WaitReason::kRobotSwaying);
}

TEST(StartGateTest, RollingBallWaitsAndPassesOnceItStops) {
  StartGateConfig c;
  StartGate gate{c};
  const int window = static_cast<int>(std::lround(c.ball_window_s / c.dt_s));
  const double lag = 0.13 * 0.5 * c.ball_window_s;  // the window's mean speed leads by this [m/s]
  Eigen::Vector2d ball(0.40, -0.05);
  double v = 0.2;  // rolling towards the robot, 0.13 m/s^2 carpet
  int k = 0, passed = -1;
  for (; passed < 0; ++k) {
    ASSERT_LT(k, 400);
    gate.Observe(kStill, ball);
    // asked from the second tick on (on the first, one position is no evidence of motion)
    const StartGate::Verdict verdict = k == 0 ? StartGate::Verdict::kWait : gate.Check(2);
    if (verdict == StartGate::Verdict::kPass) passed = k;
    if (k >= 1 && v + lag > c.ball_still_m_s + 1e-3) {
      EXPECT_EQ(verdict, StartGate::Verdict::kWait) << "tick " << k << " speed " << v;
      EXPECT_EQ(gate.blocking(), WaitReason::kBallRolling);
    }
    if (k >= window && v > 0.0) {
      // the slope is the mean speed over the window: it lags by half the window
      EXPECT_NEAR(gate.ball_speed_m_s(), v + lag, 1e-3) << k;
    }
    ball.x() -= std::max(v, 0.0) * c.dt_s;
    v -= 0.13 * c.dt_s;
  }
  // it passes when the window's mean speed falls below 0.05 m/s: the ball then has less than
  // (0.05 m/s)^2 / (2 * 0.13 m/s^2) = 1 cm left to roll; at the latest a window after it stopped
  const int stopped = static_cast<int>(std::ceil(0.2 / 0.13 / c.dt_s));
  EXPECT_GT(passed, stopped - window);
  EXPECT_LE(passed, stopped + window);
  EXPECT_LT(gate.ball_speed_m_s(), c.ball_still_m_s);
}

TEST(StartGateTest, OneCentimetreOfNoiseDoesNotHoldAStillBall) {
  // a still ball seen with sigma = 1 cm per coordinate: over 200 seeds, the slope over the
  // 30-tick window reads below 0.05 m/s on most ticks, so a request passes within a few ticks
  // once the window is full; a ball rolling at 0.2 m/s is never let through.
  StartGateConfig c;
  const int window = static_cast<int>(std::lround(c.ball_window_s / c.dt_s));
  int still_ticks = 0, ticks = 0, worst_wait = 0;
  for (unsigned seed = 1; seed <= 200; ++seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.01);
    StartGate gate{c};
    for (int k = 0; k < window; ++k) gate.Observe(kStill, kBall + Eigen::Vector2d(noise(rng), noise(rng)));
    int wait = 0;
    while (true) {
      gate.Observe(kStill, kBall + Eigen::Vector2d(noise(rng), noise(rng)));
      if (gate.Check(seed) == StartGate::Verdict::kPass) break;
      ++wait;
      ASSERT_LT(wait, 100) << "seed " << seed;
    }
    worst_wait = std::max(worst_wait, wait);
    for (int k = 0; k < 300; ++k) {
      gate.Observe(kStill, kBall + Eigen::Vector2d(noise(rng), noise(rng)));
      ++ticks;
      if (gate.blocking() == WaitReason::kNone) ++still_ticks;
    }
  }
  const double still_fraction = static_cast<double>(still_ticks) / ticks;
  std::printf("still ball, 1 cm noise: read still on %.1f %% of %d ticks, longest wait %d ticks\n",
              100.0 * still_fraction, ticks, worst_wait);
  RecordProperty("still_fraction", std::to_string(still_fraction));
  EXPECT_GT(still_fraction, 0.9);  // 1 - exp(-(0.05/0.021)^2 / 2) = 0.94 for white noise
  // the slopes of overlapping windows are correlated, so a noisy reading lasts a few ticks; the
  // bound is one window (measured: 13 ticks at worst over the 200 seeds)
  EXPECT_LE(worst_wait, window);
  for (unsigned seed = 1; seed <= 50; ++seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.01);
    StartGate gate{c};
    Eigen::Vector2d ball(0.5, 0.0);
    for (int k = 0; k < 200; ++k) {
      gate.Observe(kStill, ball + Eigen::Vector2d(noise(rng), noise(rng)));
      ball.x() -= 0.2 * c.dt_s;
      if (k >= window) {
        ASSERT_EQ(gate.blocking(), WaitReason::kBallRolling) << "seed " << seed << " tick " << k;
      }
    }
  }
}

TEST(StartGateTest, GivesUpAfterMaxWaitAndStartsAFreshWaitForANewRequest) {
  StartGateConfig c;
  c.max_wait_s = 0.5;
  StartGate gate{c};
  const Eigen::Vector3d sway(0.5, 0.0, 0.0);
  const int max_ticks = static_cast<int>(std::lround(c.max_wait_s / c.dt_s));
  for (int k = 0; k < max_ticks; ++k) {
    gate.Observe(sway, kBall);
    ASSERT_EQ(gate.Check(7), StartGate::Verdict::kWait) << k;
  }
  gate.Observe(sway, kBall);
  EXPECT_EQ(gate.Check(7), StartGate::Verdict::kGiveUp);
  EXPECT_NEAR(gate.waited_s(), c.max_wait_s, 1e-12);
  // another id waits afresh; so does the same id after a tick without a check
  gate.Observe(sway, kBall);
  EXPECT_EQ(gate.Check(8), StartGate::Verdict::kWait);
  EXPECT_NEAR(gate.waited_s(), c.dt_s, 1e-12);
  gate.Observe(sway, kBall);
  gate.Observe(sway, kBall);
  EXPECT_EQ(gate.Check(8), StartGate::Verdict::kWait);
  EXPECT_NEAR(gate.waited_s(), c.dt_s, 1e-12);
  // max_wait_s 0: a blocked request is given up at once
  c.max_wait_s = 0.0;
  StartGate impatient{c};
  impatient.Observe(sway, kBall);
  EXPECT_EQ(impatient.Check(1), StartGate::Verdict::kGiveUp);
}

TEST(StartGateTest, JudgesOnTheTicksSeenSinceReset) {
  StartGate gate{StartGateConfig{}};
  for (int k = 0; k < 100; ++k) gate.Observe(Eigen::Vector3d(1.0, 0.0, 0.0), kBall + Eigen::Vector2d(0.003 * k, 0.0));
  EXPECT_EQ(gate.blocking(), WaitReason::kSwayingAndRolling);
  gate.Reset();
  gate.Observe(kStill, kBall);
  EXPECT_EQ(gate.blocking(), WaitReason::kNone);
  // a tick without a ball keeps the window of positions it has; a ball of one tick is no evidence
  gate.Observe(kStill, Eigen::Vector2d(std::nan(""), 0.0));
  EXPECT_EQ(gate.blocking(), WaitReason::kNone);
  gate.Observe(kStill, kBall + Eigen::Vector2d(0.01, 0.0));  // 1 cm in 2 ticks: 0.5 m/s
  EXPECT_NEAR(gate.ball_speed_m_s(), 0.5, 1e-9);
  EXPECT_EQ(gate.blocking(), WaitReason::kBallRolling);
}

TEST(StartGateTest, DisabledPassesEverything) {
  StartGateConfig c;
  c.enabled = false;
  StartGate gate{c};
  gate.Observe(Eigen::Vector3d(3.0, 0.0, 0.0), kBall);
  gate.Observe(Eigen::Vector3d(3.0, 0.0, 0.0), kBall + Eigen::Vector2d(0.1, 0.0));
  EXPECT_EQ(gate.blocking(), WaitReason::kNone);
  EXPECT_EQ(gate.Check(1), StartGate::Verdict::kPass);
}

TEST(StartGateTest, ValidateNamesTheFieldAndTheRange) {
  const auto message = [](StartGateConfig c) {
    try {
      c.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  StartGateConfig c;
  EXPECT_EQ(message(c), "");
  c.calm_gyro_rad_s = 0.0;
  EXPECT_EQ(message(c), "gate.calm_gyro_rad_s = 0 is out of range; accepted: (0, 10] rad/s");
  c = StartGateConfig{};
  c.calm_s = -1.0;
  EXPECT_EQ(message(c), "gate.calm_s = -1 is out of range; accepted: [0, 2] s");
  c = StartGateConfig{};
  c.ball_window_s = 0.01;
  EXPECT_EQ(message(c), "gate.ball_window_s = 0.01 is out of range; accepted: [2 dt_s, 200 dt_s] = [0.02, 2] s");
  c = StartGateConfig{};
  c.ball_still_m_s = std::nan("");
  EXPECT_EQ(message(c), "gate.ball_still_m_s = nan is out of range; accepted: (0, 2] m/s");
  c = StartGateConfig{};
  c.max_wait_s = 31.0;
  EXPECT_EQ(message(c), "gate.max_wait_s = 31 is out of range; accepted: [0, 30] s");
  EXPECT_THROW(StartGate{c}, std::invalid_argument);
}

}  // namespace
}  // namespace naokick

// BallFilter: the planned ball is the ball as it was for a clean ball (still, moved, rolling),
// and moves only when a noisy ball moved more than its noise explains.
#include "naokick/ball_filter.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace naokick {
namespace {

const Eigen::Vector2d kBall(0.17, -0.05);

TEST(BallFilterTest, CleanBallIsPlannedForExactly) {
  BallFilter f{BallFilterConfig{}};
  EXPECT_FALSE(f.ball().allFinite()) << "nothing seen yet";
  for (int k = 0; k < 100; ++k) {
    f.Observe(kBall);
    ASSERT_EQ(f.ball(), kBall) << "bit for bit, tick " << k;
  }
  // a teleport (kick_sim --move-ball) is taken the tick it is seen
  const Eigen::Vector2d moved(0.19, -0.06);
  f.Observe(moved);
  EXPECT_EQ(f.ball(), moved);
  EXPECT_EQ(f.moves(), 1);
  // a tick without a ball keeps it
  f.Observe(Eigen::Vector2d(std::nan(""), 0.0));
  EXPECT_EQ(f.ball(), moved);
}

TEST(BallFilterTest, CleanRollingBallIsFollowed) {
  BallFilter f{BallFilterConfig{}};
  Eigen::Vector2d ball(0.30, -0.05);
  double v = 0.05;  // [m/s], decelerating at 0.13 m/s^2 towards the robot
  for (int k = 0; k < 35; ++k) {
    f.Observe(ball);
    if (k >= 3) {
      EXPECT_LT((f.ball() - ball).norm(), 5e-4) << "tick " << k;  // the line, not the lagging mean
    }
    if (k >= 20) {
      // [m/s] the line's slope: the mean velocity of the window (0.2 s), i.e. of 0.1 s ago
      EXPECT_NEAR(f.velocity_mps().x(), -(v + 0.13 * 0.1), 0.003) << "tick " << k;
      EXPECT_NEAR(f.velocity_mps().y(), 0.0, 1e-9);
    }
    ball.x() -= v * 0.01;
    v -= 0.13 * 0.01;
  }
  // a still ball has none
  BallFilter still{BallFilterConfig{}};
  for (int k = 0; k < 30; ++k) still.Observe(kBall);
  EXPECT_EQ(still.velocity_mps(), Eigen::Vector2d::Zero());
}

TEST(BallFilterTest, NoisyStillBallMovesThePlannedBallRarelyAndKeepsItClose) {
  BallFilterConfig c;
  int total_moves = 0;
  double worst = 0.0, sum_sq = 0.0, raw_sq = 0.0;
  int counted = 0;
  const int seeds = 100, ticks = 200;
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.01);
    BallFilter f{c};
    for (int k = 0; k < ticks; ++k) {
      const Eigen::Vector2d z = kBall + Eigen::Vector2d(noise(rng), noise(rng));
      f.Observe(z);
      if (k >= 20) {  // once the window is full
        raw_sq += (z - kBall).squaredNorm();
        const double e = (f.ball() - kBall).norm();
        worst = std::max(worst, e);
        sum_sq += e * e;
        ++counted;
      }
    }
    total_moves += static_cast<int>(f.moves());
    EXPECT_NEAR(f.noise_m(), 0.01, 0.004) << "seed " << seed;
  }
  const double moves_per_second = total_moves / (seeds * ticks * c.dt_s);
  const double rms = std::sqrt(sum_sq / counted), raw_rms = std::sqrt(raw_sq / counted);
  std::printf("still ball, 1 cm noise: the planned ball moved %.2f times per second (unfiltered: 100), "
              "%.1f mm rms (unfiltered %.1f mm) and at most %.1f mm from the ball once the window is full\n",
              moves_per_second, 1000.0 * rms, 1000.0 * raw_rms, 1000.0 * worst);
  RecordProperty("moves_per_second", std::to_string(moves_per_second));
  EXPECT_LT(moves_per_second, 5.0);
  // a 20-position mean has a standard error of 2.2 mm per coordinate (3.2 mm in the plane), and
  // the planned ball stays within 3 of them of the mean
  EXPECT_LT(rms, 0.005);
  EXPECT_GT(raw_rms, 0.013);
  EXPECT_LT(worst, 7.0 * 0.01 / std::sqrt(20.0));
}

TEST(BallFilterTest, NoisyOutlierIsIgnoredAndAConfirmedMoveIsTaken) {
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.005);
  BallFilter f{BallFilterConfig{}};
  for (int k = 0; k < 30; ++k) f.Observe(kBall + Eigen::Vector2d(noise(rng), noise(rng)));
  const Eigen::Vector2d before = f.ball();
  f.Observe(kBall + Eigen::Vector2d(0.2, 0.0));  // one far position: an outlier
  EXPECT_EQ(f.ball(), before);
  f.Observe(kBall + Eigen::Vector2d(noise(rng), noise(rng)));
  EXPECT_LT((f.ball() - kBall).norm(), 0.01);
  // the ball moved 10 cm: taken on the second position that says so
  const Eigen::Vector2d moved = kBall + Eigen::Vector2d(0.0, 0.1);
  f.Observe(moved + Eigen::Vector2d(noise(rng), noise(rng)));
  EXPECT_LT((f.ball() - kBall).norm(), 0.01);
  f.Observe(moved + Eigen::Vector2d(noise(rng), noise(rng)));
  EXPECT_LT((f.ball() - moved).norm(), 0.01);
}

TEST(BallFilterTest, DisabledGivesTheLatestPosition) {
  BallFilterConfig c;
  c.enabled = false;
  BallFilter f{c};
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (int k = 0; k < 10; ++k) {
    const Eigen::Vector2d z = kBall + Eigen::Vector2d(noise(rng), noise(rng));
    f.Observe(z);
    EXPECT_EQ(f.ball(), z);
  }
}

TEST(BallFilterTest, ValidateNamesTheFieldAndTheRange) {
  const auto message = [](BallFilterConfig c) {
    try {
      c.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  BallFilterConfig c;
  EXPECT_EQ(message(c), "");
  c.window_s = 2.0;
  EXPECT_EQ(message(c), "ball_filter.window_s = 2 is out of range; accepted: [dt_s, 100 dt_s] = [0.01, 1] s");
  c = BallFilterConfig{};
  c.replan_sigmas = 0.5;
  EXPECT_EQ(message(c), "ball_filter.replan_sigmas = 0.5 is out of range; accepted: [1, 10]");
  c = BallFilterConfig{};
  c.move_sigmas = 11.0;
  EXPECT_EQ(message(c), "ball_filter.move_sigmas = 11 is out of range; accepted: [1, 10]");
  c = BallFilterConfig{};
  c.freeze_swing_back = std::nan("");
  EXPECT_EQ(message(c), "ball_filter.freeze_swing_back = nan is out of range; accepted: [0, 1]");
  EXPECT_THROW(BallFilter{c}, std::invalid_argument);
}

}  // namespace
}  // namespace naokick

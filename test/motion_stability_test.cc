// MotionStability: motion_stable only in the stand phase, after settle_s of a still CoM and gyro.
#include "naokick/motion_stability.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace naokick {
namespace {

TEST(MotionStabilityTest, StableOnlyAfterSettleSStandingStill) {
  MotionStabilityConfig c;
  MotionStability m{c};
  const int settle = static_cast<int>(std::lround(c.settle_s / c.dt_s));
  EXPECT_FALSE(m.stable());
  for (int k = 0; k < settle - 1; ++k) EXPECT_FALSE(m.Update(true, 0.0, 0.0)) << k;
  EXPECT_TRUE(m.Update(true, 0.0, 0.0));
  // a swinging phase, a fast CoM, a turning torso or a non-finite value: not stable, and the
  // settling time starts again
  EXPECT_FALSE(m.Update(false, 0.0, 0.0));
  for (int k = 0; k < settle; ++k) m.Update(true, 0.0, 0.0);
  EXPECT_TRUE(m.stable());
  EXPECT_FALSE(m.Update(true, c.com_speed_m_s, 0.0));
  for (int k = 0; k < settle; ++k) m.Update(true, 0.0, 0.0);
  EXPECT_FALSE(m.Update(true, 0.0, c.gyro_rad_s));
  EXPECT_FALSE(m.Update(true, std::nan(""), 0.0));
  EXPECT_FALSE(m.Update(true, 0.0, std::nan("")));
  m.Reset();
  EXPECT_FALSE(m.stable());
}

TEST(MotionStabilityTest, ZeroSettleIsStableOnTheFirstStillTick) {
  MotionStabilityConfig c;
  c.settle_s = 0.0;
  MotionStability m{c};
  EXPECT_FALSE(m.stable());
  EXPECT_TRUE(m.Update(true, 0.0, 0.0));
  EXPECT_FALSE(m.Update(false, 0.0, 0.0));
}

TEST(MotionStabilityTest, ValidateNamesTheFieldAndTheRange) {
  const auto message = [](MotionStabilityConfig c) {
    try {
      c.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  MotionStabilityConfig c;
  EXPECT_EQ(message(c), "");
  c.settle_s = 6.0;
  EXPECT_EQ(message(c), "stable.settle_s = 6 is out of range; accepted: [0, 5] s");
  c = MotionStabilityConfig{};
  c.com_speed_m_s = 0.0;
  EXPECT_EQ(message(c), "stable.com_speed_m_s = 0 is out of range; accepted: (0, 1] m/s");
  c = MotionStabilityConfig{};
  c.gyro_rad_s = std::nan("");
  EXPECT_EQ(message(c), "stable.gyro_rad_s = nan is out of range; accepted: (0, 10] rad/s");
  EXPECT_THROW(MotionStability{c}, std::invalid_argument);
}

}  // namespace
}  // namespace naokick

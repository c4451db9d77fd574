#include "naokick/leg_counterweight.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "naokick/robot_model.h"

namespace naokick {
namespace {

constexpr double kDt = 0.01;

class LegCounterweightTest : public ::testing::Test {
 protected:
  RobotModel model_{std::string(NAOKICK_MODEL_DIR) + "/nao.urdf"};
  JointArray pose_{};  // all zero: legs straight, what matters is the leg's mass below the hip
  LegCounterweight Make(LegCounterweightConfig c = {}) {
    return LegCounterweight(c, model_, pose_, Eigen::Isometry3d::Identity(), kDt);
  }
};

// s = dc_y/dtheta: + HipRoll moves either leg to +y (the NAO's roll axes point forward), by about
// the leg's mass times its CoM's distance below the hip over the whole mass
TEST_F(LegCounterweightTest, LeverIsTheLegsShareOfTheCom) {
  const LegCounterweight w = Make();
  for (Side s : {Side::kLeft, Side::kRight}) {
    EXPECT_GT(w.lever(s), 0.015);
    EXPECT_LT(w.lever(s), 0.035);
    std::printf("lever %s: %.4f m/rad\n", s == Side::kLeft ? "left" : "right", w.lever(s));
  }
  EXPECT_NEAR(w.lever(Side::kLeft), w.lever(Side::kRight), 1e-6);
  // the CoM really moves by s per rad
  JointArray q = pose_;
  const Eigen::Vector3d c0 = model_.CenterOfMass(q);
  q[static_cast<std::size_t>(LegJoint(Side::kRight, 1))] += 0.1;
  EXPECT_NEAR(model_.CenterOfMass(q).y() - c0.y(), 0.1 * w.lever(Side::kRight), 3e-4);
}

// the leg moves the CoM against the errors, by the configured fraction, after the filter and
// within the rate limit; without drive it returns to zero
TEST_F(LegCounterweightTest, MovesTheComAgainstTheErrorAndReturns) {
  LegCounterweightConfig c;
  c.zmp_gain = 0.1;
  c.com_gain = 0.2;
  c.filter_s = 0.0;
  c.max_speed_rad_s = 10.0;
  LegCounterweight w = Make(c);
  const double s = w.lever(Side::kRight);
  // CoP 2 cm to -y of the model's ZMP, CoM 1 mm to -y: the leg goes to +y
  const double theta = w.Step(Side::kRight, Eigen::Vector2d(0.0, -0.02), Eigen::Vector2d(0.0, -0.001), 0.0, true);
  EXPECT_NEAR(theta, (0.1 * 0.02 + 0.2 * 0.001) / s, 1e-9);
  JointArray q{};
  w.Apply(Side::kRight, &q);
  EXPECT_NEAR(q[static_cast<std::size_t>(LegJoint(Side::kRight, 1))], theta, 1e-12);
  EXPECT_EQ(q[static_cast<std::size_t>(LegJoint(Side::kLeft, 1))], 0.0);
  // along the torso's lateral axis: turned by 90 deg, its lateral axis is -x, so a +x error is to its right
  LegCounterweight turned = Make(c);
  EXPECT_NEAR(turned.Step(Side::kRight, Eigen::Vector2d(0.02, 0.0), Eigen::Vector2d::Zero(), M_PI / 2, true),
              0.1 * 0.02 / s, 1e-9);
  // no drive: back to zero at the rate limit
  const double step = 10.0 * kDt;
  const double before = w.offset();
  EXPECT_NEAR(w.Step(Side::kRight, Eigen::Vector2d(0.0, -0.02), Eigen::Vector2d::Zero(), 0.0, false),
              std::max(0.0, before - step), 1e-12);
  for (int i = 0; i < 100; ++i) (void)w.Step(Side::kRight, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.0, false);
  EXPECT_EQ(w.offset(), 0.0);
  // non-finite input: treated as no drive
  EXPECT_EQ(w.Step(Side::kRight, Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0.0), Eigen::Vector2d::Zero(),
                   0.0, true), 0.0);
}

TEST_F(LegCounterweightTest, RateLimitFilterAndClamp) {
  LegCounterweightConfig c;
  c.zmp_gain = 1.0;
  c.com_gain = 0.0;
  c.filter_s = 0.0;
  c.max_speed_rad_s = 2.0;
  c.max_offset_rad = 0.1;
  LegCounterweight w = Make(c);
  const Eigen::Vector2d big(0.0, -0.05);  // asks for ~2 rad
  EXPECT_NEAR(w.Step(Side::kLeft, big, Eigen::Vector2d::Zero(), 0.0, true), 0.02, 1e-12);
  for (int i = 0; i < 20; ++i) (void)w.Step(Side::kLeft, big, Eigen::Vector2d::Zero(), 0.0, true);
  EXPECT_NEAR(w.offset(), 0.1, 1e-12);
  c.filter_s = 0.04;  // first-order low-pass: a fifth of the way in the first tick
  c.max_speed_rad_s = 10.0;
  c.max_offset_rad = 0.5;
  LegCounterweight f = Make(c);
  const double goal = 0.001 / f.lever(Side::kLeft);
  EXPECT_NEAR(f.Step(Side::kLeft, Eigen::Vector2d(0.0, -0.001), Eigen::Vector2d::Zero(), 0.0, true), goal * 0.2, 1e-9);
  w.Reset();
  EXPECT_EQ(w.offset(), 0.0);
}

TEST_F(LegCounterweightTest, RefusesBadConfig) {
  auto message = [this](LegCounterweightConfig c) {
    try {
      (void)Make(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  LegCounterweightConfig c;
  c.zmp_gain = -0.1;
  EXPECT_NE(message(c).find("balance.counterweight.zmp_gain"), std::string::npos);
  c = {};
  c.com_gain = 1.0;
  EXPECT_NE(message(c).find("balance.counterweight.com_gain"), std::string::npos);
  c = {};
  c.filter_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(c).find("balance.counterweight.filter_s"), std::string::npos);
  c = {};
  c.max_offset_rad = 0.8;
  EXPECT_NE(message(c).find("balance.counterweight.max_offset_rad"), std::string::npos);
  c = {};
  c.max_speed_rad_s = 0.0;
  EXPECT_NE(message(c).find("balance.counterweight.max_speed_rad_s"), std::string::npos);
  EXPECT_EQ(message(LegCounterweightConfig{}), "");
}

}  // namespace
}  // namespace naokick

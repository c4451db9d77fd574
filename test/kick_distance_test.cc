// KickDistanceModel: the YAML it reads (and the one-line errors for bad files), the ball stage
// D = (κ·v_b)²/(2a) against the closed form, the table's interpolation, the inverse
// FootSpeedFor round trip over random distances, and the limits it reports; StrikeFaceFor.
#include "naokick/kick_distance.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace naokick {
namespace {

const char* kModel = R"(
provenance: {tool: test}
ball: {rolling_deceleration_m_s2: 0.13}
precise:
  toe:
    foot_speed_mps: [0.2, 0.4, 0.8]
    launch_speed_mps: [0.25, 0.5, 1.2]
    roll_fraction: 0.9
  outside:
    foot_speed_mps: [0.3, 0.6]
    launch_speed_mps: [0.4, 0.8]
    roll_fraction: 0.85
strong:
  toe:
    foot_speed_mps: [0.5, 0.9]
    launch_speed_mps: [0.7, 1.5]
    roll_fraction: 1.0
)";

std::string ErrorOf(const std::string& yaml) {
  try {
    (void)KickDistanceModel::Parse(yaml, "m.yaml");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(KickDistanceModelTest, RestDistanceIsTheRollingBallsClosedForm) {
  const KickDistanceModel m = KickDistanceModel::Parse(kModel, "m.yaml");
  EXPECT_DOUBLE_EQ(m.rolling_deceleration_m_s2(), 0.13);
  for (double v : {0.1, 0.5, 1.3}) {
    EXPECT_NEAR(m.RestDistance(v, false, StrikeFace::kToe), (0.9 * v) * (0.9 * v) / 0.26, 1e-12);
    EXPECT_NEAR(m.RestDistance(v, true, StrikeFace::kToe), v * v / 0.26, 1e-12);
  }
}

TEST(KickDistanceModelTest, LaunchSpeedInterpolatesAndClampsToTheTable) {
  const KickDistanceModel m = KickDistanceModel::Parse(kModel, "m.yaml");
  EXPECT_NEAR(m.LaunchSpeed(0.3, false, StrikeFace::kToe), 0.375, 1e-12);
  EXPECT_NEAR(m.LaunchSpeed(0.6, false, StrikeFace::kToe), 0.85, 1e-12);
  EXPECT_DOUBLE_EQ(m.LaunchSpeed(0.05, false, StrikeFace::kToe), 0.25);
  EXPECT_DOUBLE_EQ(m.LaunchSpeed(3.0, false, StrikeFace::kToe), 1.2);
  EXPECT_FALSE(m.has(false, StrikeFace::kHeel));
  EXPECT_DOUBLE_EQ(m.LaunchSpeed(0.5, false, StrikeFace::kHeel), 0.0);
}

TEST(KickDistanceModelTest, FootSpeedForInvertsDistanceWithinTheRange) {
  const KickDistanceModel m = KickDistanceModel::Parse(kModel, "m.yaml");
  std::mt19937 rng(5);
  for (const StrikeFace face : {StrikeFace::kToe, StrikeFace::kOutside}) {
    const double lo = m.MinDistance(false, face), hi = m.MaxDistance(false, face);
    ASSERT_LT(lo, hi);
    std::uniform_real_distribution<double> d(lo, hi);
    for (int i = 0; i < 200; ++i) {
      const double want = d(rng);
      DistanceLimit limit = DistanceLimit::kUncontrolled;
      const double v = m.FootSpeedFor(want, false, face, &limit);
      EXPECT_EQ(limit, DistanceLimit::kNone);
      EXPECT_NEAR(m.Distance(v, false, face), want, 1e-9 * (1.0 + want));
    }
  }
}

TEST(KickDistanceModelTest, OutOfRangeDistancesGiveTheNearestEndAndSaySo) {
  const KickDistanceModel m = KickDistanceModel::Parse(kModel, "m.yaml");
  DistanceLimit limit = DistanceLimit::kNone;
  EXPECT_DOUBLE_EQ(m.FootSpeedFor(100.0, false, StrikeFace::kToe, &limit), 0.8);
  EXPECT_EQ(limit, DistanceLimit::kLongest);
  EXPECT_DOUBLE_EQ(m.FootSpeedFor(0.01, false, StrikeFace::kToe, &limit), 0.2);
  EXPECT_EQ(limit, DistanceLimit::kShortest);
  EXPECT_DOUBLE_EQ(m.FootSpeedFor(1.0, false, StrikeFace::kHeel, &limit), 0.0);
  EXPECT_EQ(limit, DistanceLimit::kUncontrolled);
  EXPECT_DOUBLE_EQ(m.FootSpeedFor(std::nan(""), false, StrikeFace::kToe, &limit), 0.0);
  EXPECT_EQ(limit, DistanceLimit::kUncontrolled);
  EXPECT_NEAR(m.LongestDistance(false), m.MaxDistance(false, StrikeFace::kToe), 1e-12);
}

TEST(KickDistanceModelTest, AnEmptyModelControlsNothing) {
  const KickDistanceModel m;
  EXPECT_TRUE(m.empty());
  EXPECT_DOUBLE_EQ(m.LongestDistance(false), 0.0);
  EXPECT_FALSE(KickDistanceModel::Parse(kModel, "m.yaml").empty());
}

TEST(KickDistanceModelTest, BadFilesAreRefusedWithOneLineNamingTheKey) {
  const std::string ball = "ball: {rolling_deceleration_m_s2: 0.13}\n";
  struct Case {
    std::string yaml, names;
  };
  const Case cases[] = {
      {"ball: {rolling_deceleration_m_s2: -1}\n", "ball.rolling_deceleration_m_s2"},
      {"precise: {}\n", "ball"},
      {ball + "precise: {toe: {foot_speed_mps: [0.2, 0.1], launch_speed_mps: [0.1, 0.2], roll_fraction: 1}}\n",
       "precise.toe.foot_speed_mps"},
      {ball + "precise: {toe: {foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.3, 0.2], roll_fraction: 1}}\n",
       "precise.toe.launch_speed_mps"},
      {ball + "precise: {toe: {foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.3], roll_fraction: 1}}\n",
       "differ in length"},
      {ball + "precise: {toe: {foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.1, 0.2], roll_fraction: 9}}\n",
       "precise.toe.roll_fraction"},
      {ball + "precise: {tip: {foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.1, 0.2], roll_fraction: 1}}\n",
       "precise.tip"},
      {ball + "precise: {toe: {foot_speed_mps: [0.1, .nan], launch_speed_mps: [0.1, 0.2], roll_fraction: 1}}\n",
       "precise.toe.foot_speed_mps[1]"},
      {ball + "fast: {}\n", "fast"},
      {"[1, 2]\n", "not a YAML map"},
  };
  for (const Case& c : cases) {
    const std::string e = ErrorOf(c.yaml);
    EXPECT_NE(e.find(c.names), std::string::npos) << c.yaml << " -> " << e;
    EXPECT_NE(e.find("m.yaml"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  EXPECT_THROW((void)KickDistanceModel::Load("/nonexistent/kick_distance.yaml"), std::runtime_error);
}

TEST(KickDistanceModelTest, StrikeFaceForNamesTheFaceNearestTheNormal) {
  EXPECT_EQ(StrikeFaceFor(0.1, true), StrikeFace::kToe);
  EXPECT_EQ(StrikeFaceFor(-0.1, false), StrikeFace::kToe);
  EXPECT_EQ(StrikeFaceFor(M_PI, true), StrikeFace::kHeel);
  EXPECT_EQ(StrikeFaceFor(-3.0, false), StrikeFace::kHeel);
  EXPECT_EQ(StrikeFaceFor(M_PI / 2, true), StrikeFace::kOutside);   // left foot's left side
  EXPECT_EQ(StrikeFaceFor(M_PI / 2, false), StrikeFace::kInside);   // right foot's left side
  EXPECT_EQ(StrikeFaceFor(-M_PI / 2, true), StrikeFace::kInside);
  EXPECT_EQ(StrikeFaceFor(-M_PI / 2, false), StrikeFace::kOutside);
}

TEST(KickDistanceConfigTest, ValidateNamesTheField) {
  KickDistanceConfig c;
  EXPECT_NO_THROW(c.Validate());
  c.foot_speed_mps = 0.01;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = KickDistanceConfig{};
  c.foot_lag_s = 1.0;
  try {
    c.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("distance.foot_lag_s"), std::string::npos);
  }
  // the toe's rise: 0 (level) or [1, 4], a slope below 1 would still press the ball down
  for (const double slope : {0.5, 4.5, -1.0, std::nan("")}) {
    c = KickDistanceConfig{};
    c.lift_slope = slope;
    try {
      c.Validate();
      FAIL() << slope;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("distance.lift_slope"), std::string::npos);
    }
  }
  c = KickDistanceConfig{};
  c.lift_slope = 0.0;
  EXPECT_NO_THROW(c.Validate());
}

}  // namespace
}  // namespace naokick

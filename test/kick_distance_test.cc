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

// the first table of a strength and face (the bearing-free ones of kModel)
const KickDistanceTable& TableOf(const KickDistanceModel& m, bool strong, StrikeFace face) {
  for (int i = 0; i < m.size(); ++i) {
    if (m.table(i).strong == strong && m.table(i).face == face) return m.table(i);
  }
  ADD_FAILURE() << "no table";
  return m.table(0);
}

TEST(KickDistanceModelTest, RestDistanceIsTheRollingBallsClosedForm) {
  const KickDistanceModel m = KickDistanceModel::Parse(kModel, "m.yaml");
  EXPECT_DOUBLE_EQ(m.rolling_deceleration_m_s2(), 0.13);
  EXPECT_EQ(m.size(), 3);
  for (double v : {0.1, 0.5, 1.3}) {
    EXPECT_NEAR(m.RestDistance(TableOf(m, false, StrikeFace::kToe), v), (0.9 * v) * (0.9 * v) / 0.26, 1e-12);
    EXPECT_NEAR(m.RestDistance(TableOf(m, true, StrikeFace::kToe), v), v * v / 0.26, 1e-12);
  }
}

TEST(KickDistanceModelTest, LaunchSpeedInterpolatesAndClampsToTheTable) {
  const KickDistanceModel m = KickDistanceModel::Parse(kModel, "m.yaml");
  const KickDistanceTable& toe = TableOf(m, false, StrikeFace::kToe);
  EXPECT_NEAR(KickDistanceModel::LaunchSpeed(toe, 0.3), 0.375, 1e-12);
  EXPECT_NEAR(KickDistanceModel::LaunchSpeed(toe, 0.6), 0.85, 1e-12);
  EXPECT_DOUBLE_EQ(KickDistanceModel::LaunchSpeed(toe, 0.05), 0.25);
  EXPECT_DOUBLE_EQ(KickDistanceModel::LaunchSpeed(toe, 3.0), 1.2);
  // a bearing-free table holds for every direction; no heel table at all
  for (const double b : {0.0, 1.0, -3.0}) {
    EXPECT_TRUE(m.has(false, StrikeFace::kToe, b));
    EXPECT_FALSE(m.has(false, StrikeFace::kHeel, b));
    EXPECT_DOUBLE_EQ(m.Distance(0.5, false, StrikeFace::kHeel, b), 0.0);
  }
}

TEST(KickDistanceModelTest, FootSpeedForInvertsDistanceWithinTheRange) {
  const KickDistanceModel m = KickDistanceModel::Parse(kModel, "m.yaml");
  std::mt19937 rng(5);
  for (const StrikeFace face : {StrikeFace::kToe, StrikeFace::kOutside}) {
    const double lo = m.MinDistance(false, face, 0.0), hi = m.MaxDistance(false, face, 0.0);
    ASSERT_LT(lo, hi);
    std::uniform_real_distribution<double> d(lo, hi);
    for (int i = 0; i < 200; ++i) {
      const double want = d(rng);
      DistanceLimit limit = DistanceLimit::kUncontrolled;
      const double v = m.FootSpeedFor(want, false, face, 0.0, &limit);
      EXPECT_EQ(limit, DistanceLimit::kNone);
      EXPECT_NEAR(m.Distance(v, false, face, 0.0), want, 1e-9 * (1.0 + want));
    }
  }
}

TEST(KickDistanceModelTest, OutOfRangeDistancesGiveTheNearestEndAndSaySo) {
  const KickDistanceModel m = KickDistanceModel::Parse(kModel, "m.yaml");
  DistanceLimit limit = DistanceLimit::kNone;
  EXPECT_DOUBLE_EQ(m.FootSpeedFor(100.0, false, StrikeFace::kToe, 0.0, &limit), 0.8);
  EXPECT_EQ(limit, DistanceLimit::kLongest);
  EXPECT_DOUBLE_EQ(m.FootSpeedFor(0.01, false, StrikeFace::kToe, 0.0, &limit), 0.2);
  EXPECT_EQ(limit, DistanceLimit::kShortest);
  EXPECT_DOUBLE_EQ(m.FootSpeedFor(1.0, false, StrikeFace::kHeel, 0.0, &limit), 0.0);
  EXPECT_EQ(limit, DistanceLimit::kUncontrolled);
  EXPECT_DOUBLE_EQ(m.FootSpeedFor(std::nan(""), false, StrikeFace::kToe, 0.0, &limit), 0.0);
  EXPECT_EQ(limit, DistanceLimit::kUncontrolled);
  EXPECT_NEAR(m.LongestDistance(false, 0.0), m.MaxDistance(false, StrikeFace::kToe, 0.0), 1e-12);
}

TEST(KickDistanceModelTest, AnEmptyModelControlsNothing) {
  const KickDistanceModel m;
  EXPECT_TRUE(m.empty());
  EXPECT_DOUBLE_EQ(m.LongestDistance(false, 0.0), 0.0);
  EXPECT_FALSE(KickDistanceModel::Parse(kModel, "m.yaml").empty());
}

// Tables per calibrated bearing: at 0° and 30° (toe), a kick at 10° blends them 2:1; the blend
// of the two inverses meets the blended distance law at its range's ends; far from every
// calibrated bearing (and with no bearing-free table) there is no control.
const char* kBearingModel = R"(
ball: {rolling_deceleration_m_s2: 0.13}
precise:
  toe:
    - {bearing_deg: 0, foot_speed_mps: [0.2, 1.0], launch_speed_mps: [0.3, 1.5], roll_fraction: 1.0, direction_spread_deg: 1}
    - {bearing_deg: 30, foot_speed_mps: [0.2, 1.0], launch_speed_mps: [0.2, 1.0], roll_fraction: 1.0, direction_spread_deg: 4}
    - {bearing_deg: 180, foot_speed_mps: [0.3, 0.6], launch_speed_mps: [0.2, 0.4], roll_fraction: 1.0}
)";

TEST(KickDistanceModelTest, BearingTablesBlendBetweenTheCalibratedDirections) {
  const KickDistanceModel m = KickDistanceModel::Parse(kBearingModel, "m.yaml");
  ASSERT_EQ(m.size(), 3);
  const double deg = M_PI / 180.0;
  const KickDistanceBlend at10 = m.Select(false, StrikeFace::kToe, 10.0 * deg);
  ASSERT_TRUE(at10.valid());
  ASSERT_NE(at10.hi, nullptr);
  EXPECT_NEAR(at10.lo->bearing_rad, 0.0, 1e-12);
  EXPECT_NEAR(at10.hi->bearing_rad, 30.0 * deg, 1e-12);
  EXPECT_NEAR(at10.w_hi, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.DirectionSpread(false, StrikeFace::kToe, 10.0 * deg), 2.0, 1e-12);
  // D(v) is the blend of each table's D(v)
  const double d0 = 0.9 * 0.9 / 0.26, d30 = 0.6 * 0.6 / 0.26;  // v_f 0.6: launch 0.9 and 0.6
  EXPECT_NEAR(m.Distance(0.6, false, StrikeFace::kToe, 10.0 * deg), d0 + (d30 - d0) / 3.0, 1e-12);
  // exactly at a calibrated bearing, that table alone
  EXPECT_NEAR(m.Distance(0.6, false, StrikeFace::kToe, 0.0), d0, 1e-12);
  // the ends of the blended range come out as its limits
  DistanceLimit limit = DistanceLimit::kNone;
  const double longest = m.MaxDistance(false, StrikeFace::kToe, 10.0 * deg);
  EXPECT_DOUBLE_EQ(m.FootSpeedFor(longest * 1.5, false, StrikeFace::kToe, 10.0 * deg, &limit), 1.0);
  EXPECT_EQ(limit, DistanceLimit::kLongest);
  (void)m.FootSpeedFor(longest * 0.99, false, StrikeFace::kToe, 10.0 * deg, &limit);
  EXPECT_EQ(limit, DistanceLimit::kNone);
  // across ±180°: 170° and −170° both use the 180° table alone (within 20°)
  for (const double b : {170.0, -170.0, 180.0}) {
    const KickDistanceBlend blend = m.Select(false, StrikeFace::kToe, b * deg);
    ASSERT_TRUE(blend.valid()) << b;
    EXPECT_EQ(blend.hi, nullptr) << b;
    EXPECT_NEAR(std::abs(blend.lo->bearing_rad), M_PI, 1e-12) << b;
  }
  // 90°: 60° from 30° and 90° from 180° — too far from both to be blended or used
  EXPECT_FALSE(m.has(false, StrikeFace::kToe, 90.0 * deg));
  EXPECT_FALSE(m.has(true, StrikeFace::kToe, 0.0));
  EXPECT_FALSE(m.has(false, StrikeFace::kToe, std::nan("")));
}

// The foot speed chosen for a distance gives that distance by the blended law, also where one
// neighbour's table cannot reach it (its launch saturates): blending the tables' inverses instead
// let that neighbour's largest speed into the blend (the shipped table planned 1.80 m at 2.5° to
// go 2.53 m).
TEST(KickDistanceModelTest, FootSpeedForGivesTheRequestedDistanceByTheBlendedLaw) {
  const KickDistanceModel m = KickDistanceModel::Parse(R"(
ball: {rolling_deceleration_m_s2: 0.13}
precise:
  toe:
    - {bearing_deg: 0, foot_speed_mps: [0.2, 0.8, 1.8], launch_speed_mps: [0.3, 0.8, 1.3], roll_fraction: 1.0}
    - {bearing_deg: 15, foot_speed_mps: [0.2, 0.5, 2.0], launch_speed_mps: [0.27, 0.53, 0.66], roll_fraction: 1.0}
)", "m.yaml");
  const double deg = M_PI / 180.0;
  for (const double bearing : {2.5, 7.5, 12.0}) {
    for (const double d : {0.5, 1.0, 1.8, 2.5}) {
      DistanceLimit limit = DistanceLimit::kUncontrolled;
      const double v = m.FootSpeedFor(d, false, StrikeFace::kToe, bearing * deg, &limit);
      if (limit != DistanceLimit::kNone) continue;
      EXPECT_NEAR(m.Distance(v, false, StrikeFace::kToe, bearing * deg), d, 1e-6 * d) << bearing << " deg, " << d << " m";
    }
  }
}

// The launch gain over where along the kick the ball lies: L(v, u) = L(v)·(1 + g·(u − u0)), clamped
// to [0.5, 1.5]; the inverse plans the speed for the ball where it lies (Distance(FootSpeedFor(D, u), u)
// = D), and a ball further forward than u0 with g < 0 needs a faster foot.
TEST(KickDistanceModelTest, TheLaunchGainScalesTheLaunchForWhereTheBallLies) {
  const KickDistanceModel m = KickDistanceModel::Parse(R"(
ball: {rolling_deceleration_m_s2: 0.13}
precise:
  outside:
    - {bearing_deg: 90, foot_speed_mps: [0.2, 0.5, 1.0], launch_speed_mps: [0.2, 0.6, 1.0], roll_fraction: 1,
       launch_gain_per_m: -15, reference_u_m: 0.01}
)", "m.yaml");
  const double b = M_PI / 2;
  const KickDistanceTable& t = m.table(0);
  EXPECT_DOUBLE_EQ(t.LaunchFactor(0.01), 1.0);
  EXPECT_DOUBLE_EQ(t.LaunchFactor(0.03), 1.0 - 15 * 0.02);
  EXPECT_DOUBLE_EQ(t.LaunchFactor(0.2), KickDistanceTable::kMinLaunchFactor);
  EXPECT_DOUBLE_EQ(t.LaunchFactor(-0.2), KickDistanceTable::kMaxLaunchFactor);
  EXPECT_DOUBLE_EQ(t.LaunchFactor(KickDistanceModel::kAtReference), 1.0);
  // D scales with the factor squared
  const double v = 0.5;
  const double at_ref = m.Distance(v, false, StrikeFace::kOutside, b);
  EXPECT_DOUBLE_EQ(m.Distance(v, false, StrikeFace::kOutside, b, 0.01), at_ref);
  EXPECT_NEAR(m.Distance(v, false, StrikeFace::kOutside, b, 0.03), at_ref * 0.7 * 0.7, 1e-12);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> du(-0.02, 0.04);
  for (int i = 0; i < 100; ++i) {
    const double u = du(rng);
    const double lo = m.MinDistance(false, StrikeFace::kOutside, b, u), hi = m.MaxDistance(false, StrikeFace::kOutside, b, u);
    EXPECT_NEAR(lo, m.Distance(0.2, false, StrikeFace::kOutside, b, u), 1e-12);
    const double want = lo + (hi - lo) * (i + 0.5) / 100.0;
    DistanceLimit limit = DistanceLimit::kUncontrolled;
    const double speed = m.FootSpeedFor(want, false, StrikeFace::kOutside, b, &limit, u);
    EXPECT_EQ(limit, DistanceLimit::kNone);
    EXPECT_NEAR(m.Distance(speed, false, StrikeFace::kOutside, b, u), want, 1e-6 * want) << "u " << u;
  }
  DistanceLimit limit = DistanceLimit::kUncontrolled;
  EXPECT_GT(m.FootSpeedFor(1.0, false, StrikeFace::kOutside, b, &limit, 0.03),
            m.FootSpeedFor(1.0, false, StrikeFace::kOutside, b, &limit, 0.01));
}

// The measured direction bias (KickDistanceTable::direction_bias_deg, one per point): linear in
// the speed command between the points, clamped at the ends, plus its gradient over where the ball
// lies about the reference, blended over bearings like the distances; 0 where a table has none or
// no table covers the kick.
TEST(KickDistanceModelTest, TheDirectionBiasFollowsTheSpeedAndBlendsOverBearings) {
  const KickDistanceModel m = KickDistanceModel::Parse(R"(
ball: {rolling_deceleration_m_s2: 0.13}
precise:
  toe:
    - {bearing_deg: 0, foot_speed_mps: [0.2, 0.6, 1.0], launch_speed_mps: [0.3, 0.9, 1.5], roll_fraction: 1.0,
       direction_bias_deg: [0.5, 2.5, -1.5], bias_gradient_deg_per_m: [100, -50], bias_reference_uv_m: [0.01, 0.02],
       bias_radius_m: 0.05}
    - {bearing_deg: 30, foot_speed_mps: [0.2, 1.0], launch_speed_mps: [0.2, 1.0], roll_fraction: 1.0}
)", "m.yaml");
  const double deg = M_PI / 180.0;
  const KickDistanceTable& at0 = *m.Select(false, StrikeFace::kToe, 0.0).lo;
  const double ref = KickDistanceModel::kAtReference;
  EXPECT_DOUBLE_EQ(at0.DirectionBias(0.2, ref, ref), 0.5);
  EXPECT_NEAR(at0.DirectionBias(0.4, ref, ref), 1.5, 1e-12);
  EXPECT_NEAR(at0.DirectionBias(0.8, ref, ref), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(at0.DirectionBias(0.1, ref, ref), 0.5);   // below the table: its first point
  EXPECT_DOUBLE_EQ(at0.DirectionBias(1.4, ref, ref), -1.5);  // above it: its last
  EXPECT_DOUBLE_EQ(at0.DirectionBias(std::nan(""), ref, ref), 0.0);
  // over where the ball lies: the gradient [deg/m] about the reference (u0, v0)
  EXPECT_NEAR(at0.DirectionBias(0.6, 0.03, -0.01), 2.5 + 100.0 * (0.03 - 0.01) - 50.0 * (-0.01 - 0.02), 1e-12);
  EXPECT_NEAR(at0.DirectionBias(0.6, 0.01, 0.02), 2.5, 1e-12);  // at the reference
  EXPECT_NEAR(m.DirectionBias(0.6, false, StrikeFace::kToe, 0.0, 0.02, 0.02), 2.5 + 1.0, 1e-12);
  // not extrapolated beyond the runs' radius (5 cm): a ball 10 cm along u counts as 5 cm
  EXPECT_NEAR(at0.DirectionBias(0.6, 0.11, 0.02), 2.5 + 100.0 * 0.05, 1e-12);
  EXPECT_NEAR(m.DirectionBias(0.6, false, StrikeFace::kToe, 0.0), 2.5, 1e-12);
  // a third of the way to the 30° table, which measured none
  EXPECT_NEAR(m.DirectionBias(0.6, false, StrikeFace::kToe, 10.0 * deg), 2.5 * 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.DirectionBias(0.6, false, StrikeFace::kToe, 30.0 * deg), 0.0);
  EXPECT_DOUBLE_EQ(m.DirectionBias(0.6, false, StrikeFace::kHeel, 0.0), 0.0);  // no table
  EXPECT_DOUBLE_EQ(m.DirectionBias(0.6, true, StrikeFace::kToe, 0.0), 0.0);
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
      {ball + "precise: {toe: [{foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.1, 0.2], roll_fraction: 1}]}\n",
       "precise.toe[0].bearing_deg"},
      {ball + "precise: {toe: [{bearing_deg: 200, foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.1, 0.2], roll_fraction: 1}]}\n",
       "precise.toe[0].bearing_deg"},
      {ball + "precise: {toe: {foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.1, 0.2], roll_fraction: 1, launch_gain_per_m: 90}}\n",
       "precise.toe.launch_gain_per_m"},
      {ball + "precise: {toe: {foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.1, 0.2], roll_fraction: 1, reference_u_m: .nan}}\n",
       "precise.toe.reference_u_m"},
      {ball + "precise: {toe: {foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.1, 0.2], roll_fraction: 1, direction_bias_deg: [1]}}\n",
       "precise.toe.direction_bias_deg"},
      {ball + "precise: {toe: {foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.1, 0.2], roll_fraction: 1, direction_bias_deg: 2}}\n",
       "precise.toe.direction_bias_deg"},
      {ball + "precise: {toe: {foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.1, 0.2], roll_fraction: 1, direction_bias_deg: [1, 45]}}\n",
       "precise.toe.direction_bias_deg[1]"},
      {ball + "precise: {toe: {foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.1, 0.2], roll_fraction: 1, bias_gradient_deg_per_m: [1]}}\n",
       "precise.toe.bias_gradient_deg_per_m"},
      {ball + "precise: {toe: {foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.1, 0.2], roll_fraction: 1, bias_gradient_deg_per_m: [1, 900]}}\n",
       "precise.toe.bias_gradient_deg_per_m[1]"},
      {ball + "precise: {toe: {foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.1, 0.2], roll_fraction: 1, bias_reference_uv_m: [.nan, 0]}}\n",
       "precise.toe.bias_reference_uv_m[0]"},
      {ball + "precise: {toe: {foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.1, 0.2], roll_fraction: 1, bias_radius_m: -1}}\n",
       "precise.toe.bias_radius_m"},
      // a misspelt key, and a bias on a table without a bearing (a bias changes sign with it)
      {ball + "precise: {toe: [{bearing_deg: 0, foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.1, 0.2], roll_fraction: 1, bias_radius: 0.1}]}\n",
       "precise.toe[0].bias_radius is not a table key; accepted: bearing_deg"},
      {ball + "precise: {toe: {foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.1, 0.2], roll_fraction: 1, direction_bias_deg: [1, 2]}}\n",
       "precise.toe has a direction bias but no bearing_deg"},
      {ball + "precise: {toe: {foot_speed_mps: [0.1, 0.2], launch_speed_mps: [0.1, 0.2], roll_fraction: 1, bias_gradient_deg_per_m: [1, 2]}}\n",
       "precise.toe has a direction bias but no bearing_deg"},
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
  for (const double slope : {0.5, 4.5, -1.0, std::nan("")}) {
    c = KickDistanceConfig{};
    c.strong_lift_slope = slope;
    try {
      c.Validate();
      FAIL() << slope;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("distance.strong_lift_slope"), std::string::npos);
    }
  }
  // the strong kick's toe is level unless asked, the precise one's rises
  c = KickDistanceConfig{};
  EXPECT_EQ(c.LiftSlope(true), 0.0);
  EXPECT_EQ(c.LiftSlope(false), c.lift_slope);
  c.strong_lift_slope = 2.0;
  EXPECT_EQ(c.LiftSlope(true), 2.0);
}

}  // namespace
}  // namespace naokick

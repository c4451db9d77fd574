// Tick() never allocates: global operator new/delete are replaced to count heap allocations, and
// 10,000 ticks of repeated full kicks (plus balance actions and bad input) must count zero.
// Skipped under AddressSanitizer, which owns the allocator.
#include <cmath>

#include <gtest/gtest.h>

#include "counting_new.h"
#include "naokick/kick_distance.h"
#include "naokick/kick_engine.h"
#include "naokick/kick_placement.h"

namespace {
using naokick_test::g_counting;
auto& g_allocations = naokick_test::g_news;
}  // namespace

namespace naokick {
namespace {

struct TickCounts {
  long allocations = 0;
  int kicks = 0, waiting = 0, planning = 0, gave_up = 0, ball_moved = 0;
};

// 10000 ticks of kicks in alternating directions, a lift, stands, NaN input, a ball that moves out
// of the kick (aborted: AbortReason::kBallMoved), the start gate's
// wait and give-up and a noisy ball, with the allocations counted.
TickCounts CountTicks(KickEngine& engine) {
  TickCounts n;
  RobotState state;
  state.joint_angles_rad = engine.StandPose();
  state.fsr_n.fill(13.0);
  KickRequest request;
  request.action = KickAction::kKick;
  request.ball_m = {0.17, -0.05};
  request.target_m = {2.0, 0.0};
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 10000; ++k) {
    state.tick = static_cast<std::uint64_t>(k);
    state.time_s = 0.01 * k;
    // every 400 ticks a new request: kicks in alternating directions, a lift, a stand, NaN input,
    // a kick whose ball moves out of reach in the lift (variant 5), a far kick whose strong kick is
    // refused from its ball, kicked precise instead (variant 6, kAuto's fallback).
    const int variant = (k / 400) % 7;
    if (k % 400 == 0) {
      request.id = static_cast<std::uint32_t>(k / 400 + 1);
      request.action = variant == 3 ? KickAction::kLift : KickAction::kKick;
      request.ball_m = variant == 1 ? Eigen::Vector2d(0.17, 0.05) : Eigen::Vector2d(0.17, -0.05);
      request.target_m = variant == 2 ? Eigen::Vector2d(0.5, -2.0) : Eigen::Vector2d(2.0, 0.0);
      if (variant == 6) {
        request.ball_m = {0.117, -0.177};
        request.target_m = {7.1, -7.16};
      }
      request.mode = variant == 4 ? KickMode::kStrong : KickMode::kAuto;
      ++n.kicks;
    }
    if (k % 400 == 350) request.action = KickAction::kStand;
    if (variant == 5 && k % 400 == 40) request.ball_m = {0.30, -0.05};
    if (k % 997 == 0) state.joint_angles_rad[3] = std::numeric_limits<double>::quiet_NaN();
    // the start gate's paths: every 4000 ticks, a swaying robot holds a kick until it is given up
    // (2.5 s), then a rolling ball holds one until it stops
    const int gate_phase = k % 4000;
    state.gyro_rad_s = gate_phase < 300 ? Eigen::Vector3d(0.0, 0.4, 0.0) : Eigen::Vector3d::Zero();
    if (gate_phase >= 300 && gate_phase < 350) request.ball_m.x() = 0.40 - 0.004 * (gate_phase - 300);
    // and the ball filter's paths: a noisy ball (±1 cm, with an outlier every 97 ticks) for a while
    KickRequest seen = request;
    if (gate_phase >= 400 && gate_phase < 1600) {
      const double u = std::sin(12.9898 * k) * 43758.5453, w = std::sin(78.233 * k) * 12345.6789;
      seen.ball_m += 0.01 * Eigen::Vector2d(u - std::floor(u) - 0.5, w - std::floor(w) - 0.5);
      if (k % 97 == 0) seen.ball_m.x() += 0.2;
    }
    const JointCommand cmd = engine.Tick(state, seen);
    state.joint_angles_rad = cmd.angles_rad;
    if (cmd.status == KickStatus::kWaiting) ++(cmd.wait_reason == WaitReason::kPlanning ? n.planning : n.waiting);
    if (cmd.status == KickStatus::kGaveUp) ++n.gave_up;
    if (cmd.status == KickStatus::kAborted && cmd.abort_reason == AbortReason::kBallMoved) ++n.ball_moved;
  }
  g_counting = false;
  n.allocations = static_cast<long>(g_allocations.load());
  return n;
}

TEST(KickEngineAllocation, TenThousandTicksAllocateNothing) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "allocation counting is disabled under AddressSanitizer";
#endif
  // the counter itself must see allocations, or the test proves nothing.
  g_counting = true;
  auto* probe = new int(3);
  g_counting = false;
  delete probe;
  ASSERT_EQ(g_allocations.exchange(0), 1);

  KickEngine engine(KickEngineConfig{}, std::string(NAOKICK_MODEL_DIR) + "/nao.urdf");
  const TickCounts n = CountTicks(engine);
  EXPECT_EQ(n.allocations, 0) << "heap allocations during " << n.kicks << " actions";
  EXPECT_GE(n.ball_moved, 1) << "a moved ball aborted a kick";
  // the nearest-placement query of a refused kick (not for the tick, but allocation-free too)
  KickRequest refused;
  refused.action = KickAction::kKick;
  refused.ball_m = {0.17, -0.04};
  refused.target_m = {2.17, -0.04};
  g_allocations = 0;
  g_counting = true;
  const KickPlacement nearest = engine.NearestPlacement(refused);
  g_counting = false;
  EXPECT_EQ(nearest.status, PlacementStatus::kOk);
  EXPECT_EQ(g_allocations.load(), 0) << "heap allocations in NearestPlacement";
  // the planner's verdict alone (naokick_region --room asks it thousands of times)
  KickRequest accepted = refused;
  accepted.ball_m = nearest.placement;
  accepted.target_m = nearest.placement + (refused.target_m - refused.ball_m);
  g_allocations = 0;
  g_counting = true;
  const bool refused_ok = engine.Accepts(refused), accepted_ok = engine.Accepts(accepted);
  g_counting = false;
  EXPECT_FALSE(refused_ok);
  EXPECT_TRUE(accepted_ok);
  EXPECT_EQ(g_allocations.load(), 0) << "heap allocations in Accepts";
  EXPECT_GT(n.waiting, 0) << "the start gate's wait was exercised";
  EXPECT_GT(n.planning, 0) << "the foot prediction in slices was exercised";
  EXPECT_GT(n.gave_up, 0) << "the start gate's give-up was exercised";
}

// the same with distance control: the time law along the arc length and the model's inverse
TEST(KickEngineAllocation, WithDistanceControlTicksAllocateNothing) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "allocation counting is disabled under AddressSanitizer";
#endif
  KickEngine engine(KickEngineConfig{}, std::string(NAOKICK_MODEL_DIR) + "/nao.urdf");
  engine.SetDistanceModel(KickDistanceModel::Parse(
      "ball: {rolling_deceleration_m_s2: 0.13}\n"
      "precise: {toe: {foot_speed_mps: [0.2, 0.8], launch_speed_mps: [0.25, 1.0], roll_fraction: 1.0},\n"
      "          outside: {foot_speed_mps: [0.2, 0.8], launch_speed_mps: [0.3, 0.9], roll_fraction: 0.9}}\n"
      "strong: {toe: {foot_speed_mps: [0.3, 0.9], launch_speed_mps: [0.4, 1.3], roll_fraction: 1.0}}\n",
      "test"));
  const TickCounts n = CountTicks(engine);
  EXPECT_EQ(n.allocations, 0) << "heap allocations during " << n.kicks << " actions";
  EXPECT_GT(n.planning, 0) << "the foot prediction in slices was exercised";
}

// and as the hosts ship it: the calibrated distance model, whose direction bias the planner trims the
// face against on every (re-)plan (KickPlanner::BiasTrimFor, TryFace's second check), and the region
// table's placements and aim offsets
TEST(KickEngineAllocation, AsShippedTicksAllocateNothing) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "allocation counting is disabled under AddressSanitizer";
#endif
  KickEngine engine(KickEngineConfig{}, std::string(NAOKICK_MODEL_DIR) + "/nao.urdf");
  engine.SetDistanceModel(KickDistanceModel::Load(std::string(NAOKICK_MODEL_DIR) + "/kick_distance.yaml"));
  engine.SetRegionTable(LoadKickRegionTable(std::string(NAOKICK_MODEL_DIR) + "/kick_regions.yaml"));
  // the default kick (0.17, -0.05 -> 2, 0) has a bias to trim
  ASSERT_GT(std::abs(engine.distance_model().DirectionBias(0.6, false, StrikeFace::kToe, 0.0)), 0.1);
  const TickCounts n = CountTicks(engine);
  EXPECT_EQ(n.allocations, 0) << "heap allocations during " << n.kicks << " actions";
  EXPECT_GT(n.planning, 0) << "the foot prediction in slices was exercised";
}

}  // namespace
}  // namespace naokick

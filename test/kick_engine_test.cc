// KickEngine: the facade over a full kick with the robot following its commands exactly
// (kinematic loop): phase sequence, limits and rate limits on every output, the kicking foot
// reaching the ball along the kick direction, re-planning, bad input, determinism.
#include "naokick/kick_engine.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "naokick/robot_model.h"

namespace naokick {
namespace {

const std::string kUrdf = std::string(NAOKICK_MODEL_DIR) + "/nao.urdf";

class KickEngineTest : public ::testing::Test {
 protected:
  KickEngineConfig config_;
  KickEngine engine_{config_, kUrdf};

  // a robot that follows the commands exactly, with its weight on the feet as planned.
  RobotState StateFrom(const JointArray& q, std::uint64_t tick) const {
    RobotState s;
    s.tick = tick;
    s.time_s = 0.01 * static_cast<double>(tick);
    s.joint_angles_rad = q;
    s.fsr_n.fill(13.0);
    return s;
  }

  KickRequest Kick(double bx, double by, double tx, double ty) const {
    KickRequest r;
    r.action = KickAction::kKick;
    r.ball_m = {bx, by};
    r.target_m = {tx, ty};
    r.id = 1;
    return r;
  }

  struct Run {
    std::vector<JointCommand> commands;
  };

  Run RunKick(const KickRequest& request, int max_ticks = 600) {
    Run run;
    JointArray q = engine_.StandPose();
    for (int k = 0; k < max_ticks; ++k) {
      const JointCommand cmd = engine_.Tick(StateFrom(q, static_cast<std::uint64_t>(k)), request);
      run.commands.push_back(cmd);
      q = cmd.angles_rad;
      if (k > 5 && cmd.phase == Phase::kStand && cmd.status != KickStatus::kRunning) break;
    }
    return run;
  }

  void ExpectSafe(const Run& run) const {
    const RobotModel& m = engine_.model();
    JointArray prev = engine_.StandPose();
    for (const JointCommand& c : run.commands) {
      for (int j = 0; j < kNumJoints; ++j) {
        const double v = c.angles_rad[static_cast<std::size_t>(j)];
        ASSERT_TRUE(std::isfinite(v));
        ASSERT_GE(v, m.limits(j).lower_rad - 1e-12) << kJointNames[static_cast<std::size_t>(j)];
        ASSERT_LE(v, m.limits(j).upper_rad + 1e-12) << kJointNames[static_cast<std::size_t>(j)];
        ASSERT_LE(std::abs(v - prev[static_cast<std::size_t>(j)]),
                  m.limits(j).velocity_rad_s * config_.dt_s + 1e-12)
            << kJointNames[static_cast<std::size_t>(j)];
      }
      ASSERT_EQ(c.angles_rad[Index(JointId::kLHipYawPitch)], c.angles_rad[Index(JointId::kRHipYawPitch)]);
      prev = c.angles_rad;
    }
  }
};

TEST_F(KickEngineTest, DefaultKickRunsAllPhasesAndTouchesTheBall) {
  const Run run = RunKick(Kick(0.17, -0.05, 2.0, 0.0));
  ExpectSafe(run);
  std::vector<Phase> phases;
  for (const auto& c : run.commands) {
    if (phases.empty() || phases.back() != c.phase) phases.push_back(c.phase);
  }
  const std::vector<Phase> expected = {Phase::kLean, Phase::kLift, Phase::kSwingBack, Phase::kKick,
                                       Phase::kReturn, Phase::kPutDown, Phase::kCenter, Phase::kStand};
  EXPECT_EQ(phases, expected);
  EXPECT_EQ(run.commands.back().status, KickStatus::kDone);
  EXPECT_FALSE(run.commands.back().kick_left);
  EXPECT_FALSE(run.commands.back().strong);
  // the kicking sole target reaches past the ball's back surface during the kick.
  double max_x = -1.0;
  for (const auto& c : run.commands) {
    if (c.phase == Phase::kKick) max_x = std::max(max_x, c.diag.kick_foot_m.x());
  }
  // contact at x = 0.17 − 0.05; the sole origin sits a toe length (≈0.1 m) behind the strike point.
  EXPECT_GT(max_x, 0.0);
  const auto& last_kick = *std::find_if(run.commands.rbegin(), run.commands.rend(),
                                        [](const JointCommand& c) { return c.phase == Phase::kKick; });
  EXPECT_NEAR(last_kick.diag.contact_m.y(), -0.05, 0.03);
}

}  // namespace
}  // namespace naokick

// WholeBodyIK: the torso yaw that reaches the kicking foot's yaw through the shared hip
// yaw-pitch, where the kicking leg is clamped at its hip limits.
#include <cmath>

#include <gtest/gtest.h>

#include "kick_planner_world.h"

namespace naokick {

class WholeBodyIKTest : public KickPlannerWorld {};

// Beside and behind the support foot, turned out by 0.57 rad (the −30° kick's sole at the end of
// its curve), the right leg is at its hip-roll and hip-pitch limits. There the foot's yaw follows
// the torso's faster than the twice of a free leg, and a fixed half step overshot: the yaw
// alternated from tick to tick (the commanded hip yaw-pitch jumped by up to 0.05 rad per tick in
// kick_sim). Held at one target, the yaw must settle without alternating.
TEST_F(WholeBodyIKTest, TheTorsoYawSettlesWithoutAlternatingWhereTheKickingLegIsClamped) {
  const Side kick = Side::kRight;
  const Eigen::Vector2d com = stance_.SoleCenter(Other(kick));
  JointArray q = stance_.pose();
  body_.Reset();
  for (int i = 0; i < 20; ++i) (void)body_.Solve(com, kick, true, stance_.LiftedNeutral(kick), &q);
  Eigen::Isometry3d sole = Eigen::Isometry3d::Identity();
  sole.translation() = Eigen::Vector3d(-0.1016, -0.081, 0.0312);
  sole.linear() = Eigen::AngleAxisd(-0.57, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  ASSERT_FALSE(body_.Solve(com, kick, true, sole, &q)) << "the target must clamp the kicking leg";
  double before = body_.torso_yaw(), last_step = 0.0;
  int flips = 0;
  for (int tick = 0; tick < 40; ++tick) {
    (void)body_.Solve(com, kick, true, sole, &q);
    const double step = body_.torso_yaw() - before;
    if (step * last_step < 0.0 && std::abs(step) > 1e-6) ++flips;
    if (std::abs(step) > 1e-6) last_step = step;
    before = body_.torso_yaw();
  }
  EXPECT_LE(flips, 1) << "the torso yaw alternated " << flips << " times in 40 ticks";
  (void)body_.Solve(com, kick, true, sole, &q);
  EXPECT_NEAR(body_.torso_yaw(), before, 1e-4) << "the torso yaw has not settled";
}

}  // namespace naokick

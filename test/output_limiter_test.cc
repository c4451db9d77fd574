// OutputLimiter: position and velocity limits, the coupled hip yaw-pitch, non-finite angles, and
// the coordinated leg limit that scales a leg's step as a whole instead of bending the foot's path.
#include "naokick/output_limiter.h"

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "naokick/robot_model.h"

namespace naokick {
namespace {

constexpr double kDt = 0.01;

class OutputLimiterTest : public ::testing::Test {
 protected:
  OutputLimiterTest() {
    for (int j = 0; j < kNumJoints; ++j) limits_[static_cast<std::size_t>(j)] = model_.limits(j);
    // a pose inside every joint's range, away from the limits: the middle of each range
    for (int j = 0; j < kNumJoints; ++j) {
      const JointLimits& l = limits_[static_cast<std::size_t>(j)];
      mid_[static_cast<std::size_t>(j)] = 0.5 * (l.lower_rad + l.upper_rad);
    }
    mid_[Index(JointId::kRHipYawPitch)] = mid_[Index(JointId::kLHipYawPitch)];
  }

  double Step(int joint) const { return limits_[static_cast<std::size_t>(joint)].velocity_rad_s * kDt; }

  RobotModel model_{std::string(NAOKICK_MODEL_DIR) + "/nao.urdf"};
  std::array<JointLimits, kNumJoints> limits_{};
  JointArray mid_{};
};

TEST_F(OutputLimiterTest, EachJointStaysWithinItsRangeAndVelocity) {
  for (const bool coordinated : {false, true}) {
    OutputLimiter limiter(limits_, kDt, 2.0, coordinated);
    limiter.Restart(mid_);
    JointArray want{};
    for (int j = 0; j < kNumJoints; ++j) want[static_cast<std::size_t>(j)] = (j % 2 == 0 ? 1.0 : -1.0) * 10.0;
    want[3] = std::numeric_limits<double>::quiet_NaN();
    JointArray last = mid_;
    for (int tick = 0; tick < 200; ++tick) {
      JointArray out{};
      limiter.Limit(want, &out, tick % 3 == 0 ? std::nullopt : std::optional<Side>(tick % 3 == 1 ? Side::kLeft : Side::kRight));
      for (int j = 0; j < kNumJoints; ++j) {
        const std::size_t i = static_cast<std::size_t>(j);
        ASSERT_TRUE(std::isfinite(out[i])) << "joint " << kJointNames[i] << " tick " << tick;
        EXPECT_GE(out[i], limits_[i].lower_rad - 1e-12) << kJointNames[i];
        EXPECT_LE(out[i], limits_[i].upper_rad + 1e-12) << kJointNames[i];
        EXPECT_LE(std::abs(out[i] - last[i]), Step(j) + 1e-12) << kJointNames[i] << " tick " << tick;
      }
      EXPECT_EQ(out[Index(JointId::kRHipYawPitch)], out[Index(JointId::kLHipYawPitch)]);
      EXPECT_EQ(out[3], mid_[3]) << "a NaN angle keeps the last command";
      last = out;
    }
  }
}

// One joint of the lifted right leg asked to move three times its per-tick limit: per joint, only
// that joint is held back and the leg's step turns; coordinated, all six joints of the leg move
// the same third of their way (the step keeps its direction) and the left leg and arms are
// untouched. With both feet down (no free leg) the coordinated limiter clamps joint by joint.
TEST_F(OutputLimiterTest, TheCoordinatedLimitScalesTheLegsStepAsAWhole) {
  const int knee = Index(JointId::kRKneePitch), pitch = Index(JointId::kRHipPitch);
  const int left_knee = Index(JointId::kLKneePitch), arm = Index(JointId::kRShoulderPitch);
  JointArray want = mid_;
  want[static_cast<std::size_t>(knee)] += 3.0 * Step(knee);
  want[static_cast<std::size_t>(pitch)] += 0.5 * Step(pitch);
  want[static_cast<std::size_t>(left_knee)] += 0.5 * Step(left_knee);
  want[static_cast<std::size_t>(arm)] += 0.5 * Step(arm);

  OutputLimiter per_joint(limits_, kDt, 2.0, false), coordinated(limits_, kDt, 2.0, true);
  per_joint.Restart(mid_);
  coordinated.Restart(mid_);
  JointArray a{}, b{}, down{};
  per_joint.Limit(want, &a, Side::kRight);
  coordinated.Limit(want, &b, Side::kRight);
  OutputLimiter feet_down(limits_, kDt, 2.0, true);
  feet_down.Restart(mid_);
  feet_down.Limit(want, &down);
  for (std::size_t i = 0; i < down.size(); ++i) EXPECT_EQ(down[i], a[i]) << kJointNames[i];
  auto moved = [&](const JointArray& q, int j) { return q[static_cast<std::size_t>(j)] - mid_[static_cast<std::size_t>(j)]; };

  EXPECT_NEAR(moved(a, knee), Step(knee), 1e-12);
  EXPECT_NEAR(moved(a, pitch), 0.5 * Step(pitch), 1e-12) << "per joint: the hip pitch takes its whole step";

  EXPECT_NEAR(moved(b, knee), Step(knee), 1e-12);
  EXPECT_NEAR(moved(b, pitch), 0.5 * Step(pitch) / 3.0, 1e-12) << "coordinated: the hip pitch takes the knee's third";
  EXPECT_NEAR(moved(b, left_knee), 0.5 * Step(left_knee), 1e-12) << "the other leg keeps its own step";
  EXPECT_NEAR(moved(b, arm), 0.5 * Step(arm), 1e-12) << "the arms are limited per joint";
}

// The shared hip yaw-pitch belongs to both legs: it takes the smaller of their two shares, and the
// right one stays equal to the left.
TEST_F(OutputLimiterTest, TheSharedHipYawPitchTakesTheSmallerShare) {
  const int hyp = Index(JointId::kLHipYawPitch), knee = Index(JointId::kRKneePitch);
  JointArray want = mid_;
  want[static_cast<std::size_t>(hyp)] += 0.5 * Step(hyp);
  want[static_cast<std::size_t>(knee)] += 4.0 * Step(knee);
  OutputLimiter limiter(limits_, kDt, 2.0, true);
  limiter.Restart(mid_);
  JointArray out{};
  limiter.Limit(want, &out, Side::kRight);
  EXPECT_NEAR(out[static_cast<std::size_t>(hyp)] - mid_[static_cast<std::size_t>(hyp)], 0.5 * Step(hyp) / 4.0, 1e-12);
  EXPECT_EQ(out[Index(JointId::kRHipYawPitch)], out[static_cast<std::size_t>(hyp)]);
}

// Held at a far target, the coordinated leg arrives there (no step is scaled to nothing).
TEST_F(OutputLimiterTest, TheCoordinatedLegReachesAHeldTarget) {
  JointArray want = mid_;
  for (int k = 1; k < 6; ++k) {
    const std::size_t i = static_cast<std::size_t>(LegJoint(Side::kRight, k));
    want[i] = limits_[i].upper_rad;
  }
  OutputLimiter limiter(limits_, kDt, 2.0, true);
  limiter.Restart(mid_);
  JointArray out{};
  for (int tick = 0; tick < 300; ++tick) limiter.Limit(want, &out, Side::kRight);
  for (int k = 1; k < 6; ++k) {
    const std::size_t i = static_cast<std::size_t>(LegJoint(Side::kRight, k));
    EXPECT_NEAR(out[i], want[i], 1e-9) << kJointNames[i];
  }
}

}  // namespace
}  // namespace naokick

#include "naokick/arm_reaction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "naokick/kick_engine.h"
#include "naokick/kick_engine_config.h"
#include "naokick/robot_model.h"

namespace naokick {
namespace {

constexpr double kDt = 0.01;
constexpr double kG = 9.81;

class ArmReactionTest : public ::testing::Test {
 protected:
  KickEngineConfig engine_config_;
  KickEngine engine_{engine_config_, std::string(NAOKICK_MODEL_DIR) + "/nao.urdf"};
  const RobotModel& model_ = engine_.model();
  ArmReactionConfig config_;
  ArmReaction reaction_{config_, model_, engine_.StandPose(), engine_.StandTorsoPose(), kG, kDt};

  // The multi-body ZMP (ground frame, x and y) of three successive poses h apart, from the
  // second differences of every link's CoM: p = Σ m (r (z̈ + g) − z r̈) / Σ m (z̈ + g); link
  // rotations are left out (the lever k leaves them out too, and they are small here).
  Eigen::Vector2d Zmp(const JointArray& a, const JointArray& b, const JointArray& c, double h) const {
    RobotModel::LinkPoses pa, pb, pc;
    model_.ForwardKinematics(a, &pa);
    model_.ForwardKinematics(b, &pb);
    model_.ForwardKinematics(c, &pc);
    const Eigen::Isometry3d& torso = engine_.StandTorsoPose();
    Eigen::Vector2d num = Eigen::Vector2d::Zero();
    double den = 0.0;
    for (int i = 0; i < model_.num_links(); ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      const Eigen::Vector3d ra = torso * (pa[k] * model_.link_com_m(i));
      const Eigen::Vector3d rb = torso * (pb[k] * model_.link_com_m(i));
      const Eigen::Vector3d rc = torso * (pc[k] * model_.link_com_m(i));
      const Eigen::Vector3d acc = (ra - 2.0 * rb + rc) / (h * h);
      const double m = model_.link_mass_kg(i);
      num += m * (rb.head<2>() * (acc.z() + kG) - rb.z() * acc.head<2>());
      den += m * (acc.z() + kG);
    }
    return num / den;
  }
};

// Both shoulders turned by θ(t) = A sin(ωt): the multi-body ZMP of the moving arms minus that of
// the arms at rest equals k·θ̈ (independent: the whole formula, z̈ terms included, on every link).
TEST_F(ArmReactionTest, LeverIsTheZmpShiftPerShoulderAcceleration) {
  const Eigen::Vector2d k = reaction_.lever();
  // arms swinging back (ShoulderPitch up) push the ZMP forward; both arms to the left push it right
  EXPECT_GT(k.x(), 0.0);
  EXPECT_LT(k.y(), 0.0);
  for (int axis = 0; axis < 2; ++axis) {
    const double amplitude = 0.01, omega = 2.0 * M_PI * 5.0, h = 1e-3;
    double worst = 0.0, peak = 0.0;
    for (double t = 0.01; t < 0.2; t += 0.01) {
      JointArray q[3];
      for (int n = 0; n < 3; ++n) {
        q[n] = engine_.StandPose();
        const double theta = amplitude * std::sin(omega * (t + (n - 1) * h));
        for (Side s : {Side::kLeft, Side::kRight}) q[n][static_cast<std::size_t>(ArmJoint(s, axis))] += theta;
      }
      const JointArray rest = engine_.StandPose();
      const Eigen::Vector2d shift = Zmp(q[0], q[1], q[2], h) - Zmp(rest, rest, rest, h);
      const double theta_dd = -omega * omega * amplitude * std::sin(omega * t);
      const double predicted = k(axis) * theta_dd;
      peak = std::max(peak, std::abs(predicted));
      worst = std::max(worst, std::abs(shift(axis) - predicted));
    }
    // what k leaves out: the arms' static CoM shift, (m_arms / M) r A ≈ 0.2 mm against a
    // dynamic peak of k A ω² ≈ 5 mm, the vertical accelerations of the turning arms (z̈ terms:
    // largest for the roll, whose arms hang slightly out) and the links' own rotation: 8 % and
    // 15 % of the peak; a wrong sign or a factor 2 misses by 100 % or 50 %
    std::printf("axis %d: k %.3e m s^2/rad, predicted peak %.3e m, largest miss %.3e m\n", axis, k(axis), peak, worst);
    EXPECT_LT(worst, 0.2 * peak) << "axis " << axis << ": predicted peak " << peak << " m";
    EXPECT_GT(peak, 1e-4) << "axis " << axis;
  }
}

TEST_F(ArmReactionTest, CancelsTheErrorThenReturnsToNeutral) {
  // the CoP 1 cm ahead of the plan: the arms accelerate so that their reaction moves it back
  const Eigen::Vector2d error(0.01, -0.005);
  (void)reaction_.Step(error, true);
  const Eigen::Vector2d first = reaction_.offset();
  EXPECT_LT(reaction_.lever().x() * first.x(), 0.0);  // the ZMP shift opposes e_x
  EXPECT_LT(reaction_.lever().y() * first.y() * error.y(), 0.0);
  // the commanded acceleration of the first tick is −g_p e / k (the spring is still at rest)
  EXPECT_NEAR(first.x() / (kDt * kDt), -config_.zmp_gain * error.x() / reaction_.lever().x(), 1e-9);
  for (int i = 0; i < 20; ++i) (void)reaction_.Step(error, true);
  // then without the drive: back to neutral, critically damped, within 2 s
  double largest = 0.0;
  for (int i = 0; i < 200; ++i) largest = std::max(largest, reaction_.Step(error, false).cwiseAbs().maxCoeff());
  EXPECT_LT(reaction_.offset().cwiseAbs().maxCoeff(), 0.01 * largest);
  EXPECT_LE(largest, config_.max_offset_rad);
}

TEST_F(ArmReactionTest, KeepsItsLimitsAndIgnoresANonFiniteError) {
  Eigen::Vector2d previous = Eigen::Vector2d::Zero();
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector2d e = i < 150 ? Eigen::Vector2d(0.2, -0.2) : Eigen::Vector2d(-0.2, 0.2);
    const Eigen::Vector2d o = reaction_.Step(e, true);
    EXPECT_LE(o.cwiseAbs().maxCoeff(), config_.max_offset_rad + 1e-12);
    EXPECT_LE((o - previous).cwiseAbs().maxCoeff(), config_.max_speed_rad_s * kDt + 1e-12);
    previous = o;
  }
  reaction_.Reset();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(reaction_.Step(Eigen::Vector2d(nan, 0.0), true).isZero());
  EXPECT_TRUE(reaction_.slow_offset().isZero());
  // applied: both shoulders turned by the offset, within the joint limits
  for (int i = 0; i < 100; ++i) (void)reaction_.Step(Eigen::Vector2d(0.2, 0.2), true);
  JointArray q = engine_.StandPose();
  reaction_.Apply(reaction_.offset(), &q);
  for (Side s : {Side::kLeft, Side::kRight}) {
    for (int k : {0, 1}) {
      const int j = ArmJoint(s, k);
      EXPECT_GE(q[static_cast<std::size_t>(j)], model_.limits(j).lower_rad);
      EXPECT_LE(q[static_cast<std::size_t>(j)], model_.limits(j).upper_rad);
    }
  }
}

// By default the IK compensates the low-passed ShoulderPitch offset only: the roll offset goes on
// after the IK whole, so slow_offset().y() stays zero while the roll moves; with the roll's
// compensation on it follows the offset's low-pass like the pitch.
TEST_F(ArmReactionTest, IkCompensatesTheAxesItIsToldTo) {
  const Eigen::Vector2d error(0.01, 0.01);
  for (int i = 0; i < 30; ++i) (void)reaction_.Step(error, true);
  EXPECT_GT(std::abs(reaction_.offset().y()), 1e-3);
  EXPECT_EQ(reaction_.slow_offset().y(), 0.0);
  EXPECT_GT(std::abs(reaction_.slow_offset().x()), 1e-4);
  EXPECT_LT(reaction_.slow_offset().x() * reaction_.offset().x(), reaction_.offset().x() * reaction_.offset().x());
  ArmReactionConfig both = config_;
  both.ik_compensation_roll = true;
  ArmReaction r(both, model_, engine_.StandPose(), engine_.StandTorsoPose(), kG, kDt);
  ArmReactionConfig neither = config_;
  neither.ik_compensation_pitch = false;
  ArmReaction n(neither, model_, engine_.StandPose(), engine_.StandTorsoPose(), kG, kDt);
  for (int i = 0; i < 30; ++i) {
    (void)r.Step(error, true);
    (void)n.Step(error, true);
  }
  // the offsets themselves do not depend on who compensates them
  EXPECT_EQ(r.offset(), reaction_.offset());
  EXPECT_EQ(n.offset(), reaction_.offset());
  EXPECT_EQ(r.slow_offset().x(), reaction_.slow_offset().x());
  EXPECT_GT(r.slow_offset().y() * r.offset().y(), 0.0);
  EXPECT_TRUE(n.slow_offset().isZero());
}

TEST_F(ArmReactionTest, BadConfigNamesTheField) {
  ArmReactionConfig c;
  c.return_hz = 0.0;
  try {
    c.Validate();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("arms.reaction.return_hz"), std::string::npos) << e.what();
  }
  c = ArmReactionConfig{};
  c.zmp_gain = std::numeric_limits<double>::infinity();
  EXPECT_THROW(c.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace naokick

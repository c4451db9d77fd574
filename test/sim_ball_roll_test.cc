// The SPL ball on the carpet of models/kick_scene.xml: its rolling deceleration must match the
// stated value the scene was calibrated to, 0.13 m/s^2 (B-Human's ball model,
// models/nao_facts.yaml spl_ball.rolling_deceleration_bhuman_m_s2), within ±15 %.

#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "mujoco_util.h"

namespace naokick::sim {
namespace {

constexpr double kStatedDecelerationMps2 = 0.13;  // models/nao_facts.yaml spl_ball
constexpr double kBallRadiusM = 0.05;             // models/nao_facts.yaml spl_ball.diameter / 2

class BallRollTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadModel(ModelPath("kick_scene.xml"));
    data_ = MakeData(model_.get());
    const int joint = mj_name2id(model_.get(), mjOBJ_JOINT, "ball_root");
    ASSERT_GE(joint, 0) << "kick_scene.xml has no free joint 'ball_root'";
    ASSERT_EQ(model_->jnt_type[joint], mjJNT_FREE);
    qpos_ = model_->jnt_qposadr[joint];
    qvel_ = model_->jnt_dofadr[joint];
  }

  /// Puts the ball at (x, y, r), far from the robot, rolling along +x at `speed` without slip
  /// (angular velocity about y = v / r), then simulates `duration_s` and records the
  /// horizontal speed at every step.
  void Roll(double x, double y, double speed, double duration_s) {
    mj_resetData(model_.get(), data_.get());
    double* q = data_->qpos + qpos_;
    q[0] = x;
    q[1] = y;
    q[2] = kBallRadiusM;
    q[3] = 1.0;
    q[4] = q[5] = q[6] = 0.0;
    double* v = data_->qvel + qvel_;
    v[0] = speed;
    v[1] = v[2] = 0.0;
    v[3] = 0.0;
    v[4] = speed / kBallRadiusM;
    v[5] = 0.0;
    mj_forward(model_.get(), data_.get());
    times_.clear();
    speeds_.clear();
    const int steps = static_cast<int>(std::lround(duration_s / model_->opt.timestep));
    for (int i = 0; i < steps; ++i) {
      mj_step(model_.get(), data_.get());
      const double* vel = data_->qvel + qvel_;
      times_.push_back(data_->time);
      speeds_.push_back(std::hypot(vel[0], vel[1]));
    }
  }

  /// Least-squares slope of speed over time for t in [t0, t1] [m/s^2].
  double SpeedSlope(double t0, double t1) const {
    double n = 0, st = 0, sv = 0, stt = 0, stv = 0;
    for (std::size_t i = 0; i < times_.size(); ++i) {
      if (times_[i] < t0 || times_[i] > t1) continue;
      n += 1;
      st += times_[i];
      sv += speeds_[i];
      stt += times_[i] * times_[i];
      stv += times_[i] * speeds_[i];
    }
    return (n * stv - st * sv) / (n * stt - st * st);
  }

  ModelPtr model_;
  DataPtr data_;
  int qpos_ = -1;
  int qvel_ = -1;
  std::vector<double> times_;
  std::vector<double> speeds_;
};

TEST_F(BallRollTest, DeceleratesAtTheStatedRate) {
  Roll(-1.5, 3.0, 1.0, 4.0);
  EXPECT_FALSE(HasWarnings(data_.get())) << DescribeWarnings(data_.get());
  const double decel = -SpeedSlope(1.0, 4.0);
  RecordProperty("rolling_deceleration_mps2", std::to_string(decel));
  std::printf("measured rolling deceleration %.4f m/s^2 (stated %.2f)\n", decel,
              kStatedDecelerationMps2);
  EXPECT_NEAR(decel, kStatedDecelerationMps2, 0.15 * kStatedDecelerationMps2);
  // still rolling, on a straight line along y = 3 m, on the floor
  EXPECT_GT(speeds_.back(), 0.3);
  EXPECT_NEAR(data_->qpos[qpos_ + 1], 3.0, 0.01);
  EXPECT_NEAR(data_->qpos[qpos_ + 2], kBallRadiusM, 0.003);
}

TEST_F(BallRollTest, DecelerationDoesNotDependOnSpeed) {
  // Coulomb-like rolling resistance: a faster ball slows at the same rate (no viscous drag).
  Roll(-3.0, 3.0, 2.0, 4.0);
  EXPECT_FALSE(HasWarnings(data_.get())) << DescribeWarnings(data_.get());
  const double fast = -SpeedSlope(1.0, 4.0);
  Roll(-1.5, 3.0, 1.0, 4.0);
  const double slow = -SpeedSlope(1.0, 4.0);
  EXPECT_NEAR(fast, slow, 0.15 * kStatedDecelerationMps2);
}

TEST_F(BallRollTest, RollsToRestAsConstantDecelerationPredicts) {
  // Coulomb rolling friction decelerates the ball at a constant a to rest: D = v^2 / (2a),
  // t = v / a (the engine's distance model, include/naokick/kick_distance.h, assumes the same);
  // a soft contact would instead let the slow ball creep on as if under viscous drag
  const double a = kStatedDecelerationMps2;
  for (const double v : {0.4, 1.0}) {
    Roll(-3.0, 3.0, v, 1.5 * v / a);
    EXPECT_FALSE(HasWarnings(data_.get())) << DescribeWarnings(data_.get());
    EXPECT_LT(speeds_.back(), 0.005) << "still rolling after 1.5 v/a";
    const double travelled = data_->qpos[qpos_] + 3.0;
    std::printf("rolled at %.1f m/s: rests after %.3f m (model %.3f m)\n", v, travelled, v * v / (2.0 * a));
    EXPECT_NEAR(travelled, v * v / (2.0 * a), 0.1 * v * v / (2.0 * a));
  }
}

TEST_F(BallRollTest, BallAtRestStaysAtRest) {
  Roll(0.0, 3.0, 0.0, 2.0);
  EXPECT_FALSE(HasWarnings(data_.get())) << DescribeWarnings(data_.get());
  EXPECT_NEAR(data_->qpos[qpos_ + 0], 0.0, 1e-3);
  EXPECT_NEAR(data_->qpos[qpos_ + 1], 3.0, 1e-3);
  EXPECT_LT(speeds_.back(), 1e-3);
}

}  // namespace
}  // namespace naokick::sim

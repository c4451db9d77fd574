// models/kick_scene.xml: the NAO in the zero pose with all servo targets 0 stands on its own —
// the scene's masses, contacts, kp and force limits hold it up and the legs track.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <set>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "mujoco_util.h"
#include "naokick/joints.h"

namespace naokick::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;
// models/nao_facts.yaml total_mass.V6_sum_of_links, plus the two 1e-6 kg grippers (models' comment)
constexpr double kRobotMassKg = 5.35975 + 2e-6;
constexpr double kBallMassKg = 0.044;          // models/nao_facts.yaml spl_ball.mass
constexpr double kTorsoHeightM = 0.33309;      // models/nao_facts.yaml kinematics.derived

class StandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadModel(ModelPath("kick_scene.xml"));
    data_ = MakeData(model_.get());
    torso_ = mj_name2id(model_.get(), mjOBJ_BODY, "torso");
    ASSERT_GE(torso_, 0);
  }
  int Joint(const std::string& name) const {
    return mj_name2id(model_.get(), mjOBJ_JOINT, name.c_str());
  }
  ModelPtr model_;
  DataPtr data_;
  int torso_ = -1;
};

TEST_F(StandTest, SceneHasTheNaoJointsActuatorsAndMass) {
  // joint k+1 is JointId k (bodies are written in NAOqi order), 25 actuators named like joints
  ASSERT_EQ(model_->njnt, 1 + kNumJoints + 1);  // root, 26 NAO joints, ball_root
  EXPECT_EQ(model_->jnt_type[0], mjJNT_FREE);
  for (int k = 0; k < kNumJoints; ++k) {
    const std::string name(kJointNames[static_cast<std::size_t>(k)]);
    EXPECT_EQ(Joint(name), k + 1) << name;
    const int act = mj_name2id(model_.get(), mjOBJ_ACTUATOR, name.c_str());
    if (name == "RHipYawPitch") {
      EXPECT_EQ(act, -1) << "RHipYawPitch must follow LHipYawPitch through the equality";
    } else {
      ASSERT_GE(act, 0) << name;
      EXPECT_EQ(model_->actuator_trnid[2 * act], Joint(name));
      // ctrlrange = joint range
      EXPECT_EQ(model_->actuator_ctrlrange[2 * act], model_->jnt_range[2 * (k + 1)]);
      EXPECT_EQ(model_->actuator_ctrlrange[2 * act + 1], model_->jnt_range[2 * (k + 1) + 1]);
    }
  }
  EXPECT_EQ(model_->nu, kNumJoints - 1);
  EXPECT_EQ(model_->neq, 1);
  EXPECT_NEAR(mj_getTotalmass(model_.get()) - kBallMassKg, kRobotMassKg, 1e-9);
  for (const char* site : {"l_sole", "r_sole", "imu", "LFsrFL", "LFsrFR", "LFsrRL", "LFsrRR",
                           "RFsrFL", "RFsrFR", "RFsrRL", "RFsrRR"}) {
    EXPECT_GE(mj_name2id(model_.get(), mjOBJ_SITE, site), 0) << site;
  }
  for (const char* sensor : {"imu_quat", "imu_gyro", "imu_acc"}) {
    EXPECT_GE(mj_name2id(model_.get(), mjOBJ_SENSOR, sensor), 0) << sensor;
  }
}

// The scene's contacts are explicit pairs (feet-floor, ball-floor, feet-ball) plus the automatic
// left-right leg contacts (feet and shins), and nothing else; each pair carries what MuJoCo would
// give the automatic contact of its two geoms (larger condim; element-wise larger sliding,
// torsional, rolling friction).
TEST_F(StandTest, ContactsAreTheFivePairsWithTheGeomsMixedProperties) {
  const mjModel* m = model_.get();
  const auto geom = [&](const char* name) { return mj_name2id(m, mjOBJ_GEOM, name); };
  const int floor = geom("floor"), ball = geom("ball"), lf = geom("l_foot"), rf = geom("r_foot");
  ASSERT_TRUE(floor >= 0 && ball >= 0 && lf >= 0 && rf >= 0);
  ASSERT_EQ(m->npair, 5);
  std::set<std::pair<int, int>> pairs;
  for (int p = 0; p < m->npair; ++p) {
    const int g1 = m->pair_geom1[p], g2 = m->pair_geom2[p];
    pairs.insert({std::min(g1, g2), std::max(g1, g2)});
    EXPECT_EQ(m->pair_dim[p], std::max(m->geom_condim[g1], m->geom_condim[g2])) << "pair " << p;
    const mjtNum* f1 = m->geom_friction + 3 * g1;
    const mjtNum* f2 = m->geom_friction + 3 * g2;
    const mjtNum* pf = m->pair_friction + 5 * p;
    for (int k : {0, 1}) EXPECT_EQ(pf[k], std::max(f1[0], f2[0])) << "pair " << p;
    EXPECT_EQ(pf[2], std::max(f1[1], f2[1])) << "pair " << p;
    for (int k : {3, 4}) EXPECT_EQ(pf[k], std::max(f1[2], f2[2])) << "pair " << p;
  }
  const std::set<std::pair<int, int>> expected = {
      {std::min(floor, lf), std::max(floor, lf)}, {std::min(floor, rf), std::max(floor, rf)},
      {std::min(floor, ball), std::max(floor, ball)}, {std::min(ball, lf), std::max(ball, lf)},
      {std::min(ball, rf), std::max(ball, rf)}};
  EXPECT_EQ(pairs, expected);
  // automatic contacts: only the left leg's foot and shin against the right leg's (leg-leg
  // contacts, tools/gen_models.py), never a leg with itself nor anything else
  const std::set<int> left = {geom("l_foot"), geom("LKneePitchBothCollision")};
  const std::set<int> right = {geom("r_foot"), geom("RKneePitchBothCollision")};
  int leg_pairs = 0;
  for (int a = 0; a < m->ngeom; ++a) {
    for (int b = a + 1; b < m->ngeom; ++b) {
      const bool collide = (m->geom_contype[a] & m->geom_conaffinity[b]) || (m->geom_contype[b] & m->geom_conaffinity[a]);
      const bool legs = (left.count(a) && right.count(b)) || (left.count(b) && right.count(a));
      EXPECT_EQ(collide, legs) << "geoms " << a << " and " << b;
      leg_pairs += collide;
    }
  }
  EXPECT_EQ(leg_pairs, 4);
}

TEST_F(StandTest, SolesTouchTheFloorInTheZeroPose) {
  mj_forward(model_.get(), data_.get());
  EXPECT_NEAR(data_->xpos[3 * torso_ + 2], kTorsoHeightM, 1e-12);
  for (const char* sole : {"l_sole", "r_sole"}) {
    const int s = mj_name2id(model_.get(), mjOBJ_SITE, sole);
    EXPECT_NEAR(data_->site_xpos[3 * s + 2], 0.0, 1e-9) << sole;
  }
}

TEST_F(StandTest, StandsThreeSecondsWithZeroTargets) {
  mj_resetData(model_.get(), data_.get());
  for (int i = 0; i < model_->nu; ++i) data_->ctrl[i] = 0.0;
  const int steps = static_cast<int>(std::lround(3.0 / model_->opt.timestep));
  double min_z = 1e9;
  double worst_leg_error = 0.0;
  double worst_coupling = 0.0;
  std::string worst_joint;
  const int lhyp = Joint("LHipYawPitch");
  const int rhyp = Joint("RHipYawPitch");
  for (int step = 0; step < steps; ++step) {
    mj_step(model_.get(), data_.get());
    ASSERT_FALSE(HasWarnings(data_.get())) << "t=" << data_->time << " "
                                           << DescribeWarnings(data_.get());
    min_z = std::min(min_z, data_->xpos[3 * torso_ + 2]);
    if (data_->time < 0.5) continue;  // initial settling on the soft contacts
    for (Side side : {Side::kLeft, Side::kRight}) {
      for (int k = 0; k < kNumLegJoints; ++k) {
        const int id = LegJoint(side, k);
        const int j = id + 1;
        const double err = std::abs(data_->qpos[model_->jnt_qposadr[j]]);
        if (err > worst_leg_error) {
          worst_leg_error = err;
          worst_joint = std::string(kJointNames[static_cast<std::size_t>(id)]);
        }
      }
    }
    worst_coupling = std::max(worst_coupling, std::abs(data_->qpos[model_->jnt_qposadr[rhyp]] -
                                                       data_->qpos[model_->jnt_qposadr[lhyp]]));
  }
  const double z = data_->xpos[3 * torso_ + 2];
  // torso up-vector: z component of the body z axis (xmat row-major, element [2][2])
  const double up = data_->xmat[9 * torso_ + 8];
  std::printf("standing torso z %.5f m (min %.5f), tilt %.3f deg, worst leg error %.3f deg (%s),"
              " hip yaw-pitch coupling error %.4f deg\n",
              z, min_z, std::acos(std::min(1.0, up)) / kDeg, worst_leg_error / kDeg,
              worst_joint.c_str(), worst_coupling / kDeg);
  RecordProperty("torso_height_m", std::to_string(z));
  RecordProperty("worst_leg_error_deg", std::to_string(worst_leg_error / kDeg));
  EXPECT_GT(min_z, 0.3);
  EXPECT_NEAR(z, kTorsoHeightM, 0.01);
  EXPECT_GT(up, std::cos(5.0 * kDeg));
  EXPECT_LT(worst_leg_error, 1.5 * kDeg) << worst_joint;
  EXPECT_LT(worst_coupling, 0.5 * kDeg);
  // the ball next to the right foot stays where it was put
  const int ball = mj_name2id(model_.get(), mjOBJ_BODY, "ball");
  EXPECT_NEAR(data_->xpos[3 * ball + 0], 0.17, 2e-3);
  EXPECT_NEAR(data_->xpos[3 * ball + 1], -0.05, 2e-3);
}

}  // namespace
}  // namespace naokick::sim

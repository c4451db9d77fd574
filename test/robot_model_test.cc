// RobotModel: URDF loading, forward kinematics against hand-computed poses, the CoM against a
// hand sum over the links, load errors. The MuJoCo cross-check is in sim_model_consistency_test.
#include "naokick/robot_model.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "naokick/support_polygon.h"

namespace naokick {
namespace {

const std::string kUrdf = std::string(NAOKICK_MODEL_DIR) + "/nao.urdf";

class RobotModelTest : public ::testing::Test {
 protected:
  RobotModel model_{kUrdf};
};

TEST_F(RobotModelTest, LoadsAllJointsWithLimits) {
  for (int j = 0; j < kNumJoints; ++j) {
    const JointLimits& lim = model_.limits(j);
    EXPECT_LT(lim.lower_rad, lim.upper_rad) << kJointNames[static_cast<std::size_t>(j)];
    EXPECT_GT(lim.velocity_rad_s, 0.0) << kJointNames[static_cast<std::size_t>(j)];
  }
  // recommended ranges of models/nao_facts.yaml (URDF V5)
  EXPECT_NEAR(model_.limits(Index(JointId::kLKneePitch)).upper_rad, 2.11255, 1e-6);
  EXPECT_NEAR(model_.limits(Index(JointId::kRHipRoll)).lower_rad, -0.79046, 1e-6);
  EXPECT_NEAR(model_.limits(Index(JointId::kLHipYawPitch)).lower_rad, -1.14529, 1e-6);
}

TEST_F(RobotModelTest, TotalMassIsTheV6LinkSum) {
  // models/nao_facts.yaml total_mass.V6_sum_of_links = 5.35975 kg (+ negligible gripper links).
  EXPECT_NEAR(model_.total_mass_kg(), 5.35975, 1e-4);
}

TEST_F(RobotModelTest, ZeroPoseSolesAreBelowTheHips) {
  const JointArray q{};
  const double depth = 0.085 + 0.1 + 0.1029 + 0.04519;
  for (Side s : {Side::kLeft, Side::kRight}) {
    const Eigen::Isometry3d sole = model_.SolePose(s, q);
    EXPECT_NEAR(sole.translation().x(), 0.0, 1e-12);
    EXPECT_NEAR(sole.translation().y(), SideSign(s) * 0.05, 1e-12);
    EXPECT_NEAR(sole.translation().z(), -depth, 1e-12);
    EXPECT_TRUE(sole.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  }
  const LegDimensions& leg = model_.leg_dimensions();
  EXPECT_DOUBLE_EQ(leg.hip_offset_y_m, 0.05);
  EXPECT_DOUBLE_EQ(leg.hip_offset_z_m, 0.085);
  EXPECT_DOUBLE_EQ(leg.thigh_length_m, 0.1);
  EXPECT_DOUBLE_EQ(leg.tibia_length_m, 0.1029);
  EXPECT_DOUBLE_EQ(leg.foot_height_m, 0.04519);
}

TEST_F(RobotModelTest, KneeBendMovesTheSoleByHand) {
  // knee pitch θ: the tibia + foot (0.1029 + 0.04519) swing about the knee 0.185 m below the
  // torso origin: sole = knee + R_y(θ)·(0, 0, −0.14809).
  JointArray q{};
  const double th = 0.7;
  q[Index(JointId::kLKneePitch)] = th;
  const Eigen::Isometry3d sole = model_.SolePose(Side::kLeft, q);
  const double l = 0.1029 + 0.04519;
  EXPECT_NEAR(sole.translation().x(), -l * std::sin(th), 1e-12);
  EXPECT_NEAR(sole.translation().z(), -0.185 - l * std::cos(th), 1e-12);
  // hip yaw-pitch: a rotation about (0, √½, −√½) through the hip joint.
  q = JointArray{};
  q[Index(JointId::kLHipYawPitch)] = 0.4;
  const Eigen::Vector3d hip(0.0, 0.05, -0.085);
  const Eigen::Vector3d axis = Eigen::Vector3d(0.0, 1.0, -1.0).normalized();
  const Eigen::Vector3d expected =
      hip + Eigen::AngleAxisd(0.4, axis) * Eigen::Vector3d(0.0, 0.0, -(0.1 + 0.1029 + 0.04519));
  EXPECT_TRUE(model_.SolePose(Side::kLeft, q).translation().isApprox(expected, 1e-12));
}

// LoadOnJoint against finite differences of the links' CoMs (not the model's tree): a joint moves
// exactly the links below it, each CoM at ∂c/∂q = a × r, so I = Σ m |∂c/∂q|² and τ_g = Σ m g·∂c/∂q
// (minus the potential energy's slope); τ_all against the same sum over every link with r taken
// from the joint's origin, found as the point the moving CoMs turn about.
TEST_F(RobotModelTest, LoadOnJointMatchesFiniteDifferencesOfTheLinks) {
  JointArray q{};
  q[Index(JointId::kLHipYawPitch)] = -0.3;
  q[Index(JointId::kLHipRoll)] = 0.2;
  q[Index(JointId::kLHipPitch)] = -0.6;
  q[Index(JointId::kLKneePitch)] = 1.1;
  q[Index(JointId::kLAnklePitch)] = -0.5;
  q[Index(JointId::kLAnkleRoll)] = 0.1;
  const Eigen::Vector3d g = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1.0, 2.0, 0.5).normalized()) * Eigen::Vector3d(0.0, 0.0, -9.81);
  RobotModel::LinkPoses at{}, moved{};
  model_.ForwardKinematics(q, &at);
  const double h = 1e-6;
  for (JointId j : {JointId::kLHipYawPitch, JointId::kLHipRoll, JointId::kLHipPitch, JointId::kLKneePitch,
                    JointId::kLAnklePitch, JointId::kLAnkleRoll}) {
    JointArray q2 = q;
    q2[Index(j)] += h;
    model_.ForwardKinematics(q2, &moved);
    double inertia = 0.0, torque = 0.0, mass_moved = 0.0;
    for (int l = 0; l < model_.num_links(); ++l) {
      const Eigen::Vector3d d = (moved[l] * model_.link_com_m(l) - at[l] * model_.link_com_m(l)) / h;
      inertia += model_.link_mass_kg(l) * d.squaredNorm();
      torque += model_.link_mass_kg(l) * g.dot(d);
      if (d.norm() > 1e-9) mass_moved += model_.link_mass_kg(l);
    }
    const RobotModel::AxisLoad load = model_.LoadOnJoint(at, Index(j), g);
    EXPECT_GT(mass_moved, 0.1) << Index(j);
    EXPECT_NEAR(load.inertia_kg_m2, inertia, 1e-6 * std::max(1.0, inertia)) << Index(j);
    EXPECT_NEAR(load.gravity_torque_nm, torque, 1e-5) << Index(j);
    EXPECT_GT(load.inertia_kg_m2, 0.0);
  }
  // τ_all of the left ankle roll: the whole robot's weight about the axis, which holds the
  // ankle's origin and the sole's x axis (the ankle roll turns about it); |τ_all| = M |g_⊥| ×
  // the CoM's distance from the axis, signed by (c − p) × g · a
  const int ankle = Index(JointId::kLAnkleRoll);
  const Eigen::Isometry3d sole = model_.SolePose(Side::kLeft, q);
  const Eigen::Vector3d axis = sole.linear().col(0);
  // the ankle roll's origin: the sole's origin raised by the foot height along the sole's z
  const Eigen::Vector3d origin = sole.translation() + model_.leg_dimensions().foot_height_m * sole.linear().col(2);
  const Eigen::Vector3d r = model_.CenterOfMass(q) - origin;
  const double expected = model_.total_mass_kg() * r.cross(g).dot(axis);
  EXPECT_NEAR(model_.LoadOnJoint(at, ankle, g).all_gravity_torque_nm, expected, 1e-6);
  // a joint the model does not have
  EXPECT_EQ(model_.LoadOnJoint(at, -1, g).inertia_kg_m2, 0.0);
}

// ChainInertia against finite differences of the links' CoMs: with the torso still, the kinetic
// energy of the point masses for joint rates v is ½ Σ m |Σ_j ∂c/∂q_j v_j|², so M_ij = Σ m
// ∂c/∂q_i · ∂c/∂q_j over every link (a link a joint does not move has ∂c/∂q = 0); its diagonal
// is LoadOnJoint's inertia, and a bent knee couples the hip pitch and the knee.
TEST_F(RobotModelTest, ChainInertiaMatchesFiniteDifferencesOfTheLinks) {
  for (Side side : {Side::kLeft, Side::kRight}) {
    JointArray q{};
    const double s = side == Side::kLeft ? 1.0 : -1.0;
    const std::array<double, 6> pose = {-0.3, 0.2 * s, -0.6, 1.1, -0.5, 0.1 * s};
    std::array<int, 6> chain{};
    for (int j = 0; j < 6; ++j) {
      chain[static_cast<std::size_t>(j)] = LegJoint(side, j);
      q[static_cast<std::size_t>(LegJoint(side, j))] = pose[static_cast<std::size_t>(j)];
    }
    RobotModel::LinkPoses at{}, moved{};
    model_.ForwardKinematics(q, &at);
    const double h = 1e-6;
    // ∂c_l/∂q_j for every link l and chain joint j
    std::array<std::array<Eigen::Vector3d, 6>, RobotModel::kMaxLinks> d{};
    for (int j = 0; j < 6; ++j) {
      JointArray q2 = q;
      q2[static_cast<std::size_t>(chain[static_cast<std::size_t>(j)])] += h;
      model_.ForwardKinematics(q2, &moved);
      for (int l = 0; l < model_.num_links(); ++l) {
        d[static_cast<std::size_t>(l)][static_cast<std::size_t>(j)] = (moved[l] * model_.link_com_m(l) - at[l] * model_.link_com_m(l)) / h;
      }
    }
    const RobotModel::LegInertia m = model_.ChainInertia(at, chain);
    const Eigen::Vector3d g(0.0, 0.0, -9.81);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        double expected = 0.0;
        for (int l = 0; l < model_.num_links(); ++l) {
          expected += model_.link_mass_kg(l) * d[static_cast<std::size_t>(l)][static_cast<std::size_t>(i)].dot(d[static_cast<std::size_t>(l)][static_cast<std::size_t>(j)]);
        }
        EXPECT_NEAR(m(i, j), expected, 1e-6) << i << "," << j;
      }
      EXPECT_NEAR(m(i, i), model_.LoadOnJoint(at, chain[static_cast<std::size_t>(i)], g).inertia_kg_m2, 1e-12);
    }
    // hip pitch and knee: coupled (the shank and foot swing with both)
    EXPECT_GT(std::abs(m(2, 3)), 0.1 * std::sqrt(m(2, 2) * m(3, 3)));
    EXPECT_TRUE(m.isApprox(m.transpose(), 1e-12));
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<RobotModel::LegInertia>(m).eigenvalues().minCoeff(), 0.0);
  }
}

// The whole-body CoM over random poses is checked against MuJoCo's subtree CoM of the scene in
// sim_model_consistency_test; here only what the facts file says about the zero pose.
TEST_F(RobotModelTest, ZeroPoseCenterOfMassIsOffCentreByTheV6Head) {
  // the links are mirror-symmetric except the V6 head, whose CoM sits 1.46 mm to the left
  // (models/nao_facts.yaml links.v6_head_override): c_y = 0.65973 · 0.00146 / M.
  EXPECT_NEAR(model_.CenterOfMass(JointArray{}).y(), 0.65973 * 0.00146 / model_.total_mass_kg(), 1e-9);
}

TEST_F(RobotModelTest, FootOutlineComesFromTheCollisionBox) {
  const FootOutline& left = model_.foot_outline(Side::kLeft);
  EXPECT_NEAR(left.size_m.x(), 0.16, 1e-9);
  EXPECT_NEAR(left.size_m.y(), 0.09, 1e-9);
  EXPECT_NEAR(left.center_m.x(), 0.0225, 1e-9);
  EXPECT_NEAR(left.center_m.y(), 0.0075, 1e-9);
  EXPECT_NEAR(model_.foot_outline(Side::kRight).center_m.y(), -0.0075, 1e-9);
}

TEST_F(RobotModelTest, SupportPolygonOfBothFeet) {
  Eigen::Isometry3d l = Eigen::Isometry3d::Identity(), r = Eigen::Isometry3d::Identity();
  l.translation() = Eigen::Vector3d(0.0, 0.05, 0.0);
  r.translation() = Eigen::Vector3d(0.0, -0.05, 0.0);
  const auto both = SupportPolygon::FromFeet(model_.foot_outline(Side::kLeft), l, true,
                                             model_.foot_outline(Side::kRight), r, true);
  EXPECT_EQ(both.size(), 4);
  // the outer edges: y = ±(0.05 + 0.0075 + 0.045), x = 0.0225 ± 0.08.
  EXPECT_NEAR(both.DistanceToEdge(Eigen::Vector2d::Zero(), Eigen::Vector2d(0, 1)), 0.1025, 1e-12);
  EXPECT_NEAR(both.DistanceToEdge(Eigen::Vector2d::Zero(), Eigen::Vector2d(1, 0)), 0.1025, 1e-12);
  EXPECT_NEAR(both.DistanceToEdge(Eigen::Vector2d::Zero(), Eigen::Vector2d(-1, 0)), 0.0575, 1e-12);
  EXPECT_NEAR(both.SignedDistance(Eigen::Vector2d(0.0, 0.0)), 0.0575, 1e-12);
  EXPECT_LT(both.SignedDistance(Eigen::Vector2d(0.2, 0.0)), 0.0);
  EXPECT_NEAR(both.SignedDistance(Eigen::Vector2d(0.2, 0.0)), -(0.2 - 0.1025), 1e-12);
  const auto left_only = SupportPolygon::FromFeet(model_.foot_outline(Side::kLeft), l, true,
                                                  model_.foot_outline(Side::kRight), r, false);
  EXPECT_FALSE(left_only.Contains(Eigen::Vector2d(0.0, 0.0)));
  EXPECT_TRUE(left_only.Contains(Eigen::Vector2d(0.02, 0.06)));
  // rotated foot: 90° yaw swaps length and width.
  Eigen::Isometry3d rot = Eigen::Isometry3d::Identity();
  rot.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto turned = SupportPolygon::FromFeet(model_.foot_outline(Side::kLeft), rot, true,
                                               model_.foot_outline(Side::kRight), r, false);
  EXPECT_NEAR(turned.DistanceToEdge(Eigen::Vector2d(-0.0075, 0.0225), Eigen::Vector2d(0, 1)), 0.08, 1e-12);
}

TEST(RobotModelLoad, MissingFileNamesTheFile) {
  try {
    RobotModel m("/nonexistent/nao.urdf");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/nao.urdf"), std::string::npos);
  }
}

TEST(RobotModelLoad, BadXmlAndMissingJointsAreRefused) {
  EXPECT_THROW(RobotModel::FromString("", "empty"), std::runtime_error);
  EXPECT_THROW(RobotModel::FromString("<robot name='x'><link", "truncated"), std::runtime_error);
  EXPECT_THROW(RobotModel::FromString("<robot name='x'><link name='torso'/></robot>", "massless"),
               std::runtime_error);
  try {
    RobotModel::FromString(
        "<robot name='x'><link name='torso'><inertial><mass value='1'/><inertia ixx='1' ixy='0' "
        "ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link></robot>",
        "tiny.urdf");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("tiny.urdf"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos);
  }
  // drop one joint from the real file.
  std::ifstream in(kUrdf);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  const auto pos = xml.find("name=\"LWristYaw\"");
  ASSERT_NE(pos, std::string::npos);
  xml.replace(pos, 16, "name=\"LWristYoo\"");
  EXPECT_THROW(RobotModel::FromString(xml, "edited"), std::runtime_error);
}

}  // namespace
}  // namespace naokick

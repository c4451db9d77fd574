#pragma once
/// @file robot_model.h
/// The NAO's kinematic and mass model, loaded from models/nao.urdf (urdfdom) at construction
/// into fixed-size storage: forward kinematics of every link, whole-body CoM, sole poses, foot
/// outlines. All queries after construction are allocation-free and noexcept.

#include <array>
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naokick/joints.h"

namespace naokick {

/// Limits of one joint, from the URDF <limit> element.
struct JointLimits {
  double lower_rad = 0.0;
  double upper_rad = 0.0;
  double velocity_rad_s = 0.0;
  double effort_nm = 0.0;
};

/// A foot's sole outline: a rectangle in the sole frame (x forward, y left; z = 0 on the sole
/// plane), taken from the foot link's collision box in the URDF.
struct FootOutline {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();  ///< rectangle centre in the sole frame [m]
  Eigen::Vector2d size_m = Eigen::Vector2d::Zero();    ///< length (x) and width (y) [m]
};

/// Leg dimensions needed by the analytic IK, read from the URDF joint origins.
struct LegDimensions {
  double hip_offset_y_m = 0.05;    ///< |y| of the hip joint in the torso frame
  double hip_offset_z_m = 0.085;   ///< depth of the hip joint below the torso origin
  double thigh_length_m = 0.1;     ///< hip pitch → knee
  double tibia_length_m = 0.1029;  ///< knee → ankle pitch
  double foot_height_m = 0.04519;  ///< ankle roll → sole plane
};

class RobotModel {
 public:
  /// Upper bound of links (the NAO URDF has 25 massive links plus grippers and sole frames).
  static constexpr int kMaxLinks = 40;

  using LinkPoses = std::array<Eigen::Isometry3d, kMaxLinks>;

  /// Loads a URDF file. Throws std::runtime_error naming the file and what is wrong (missing
  /// file, parse error, a NAO joint missing, a link without mass, too many links, an FSR frame
  /// missing or not fixed to its ankle).
  explicit RobotModel(const std::string& urdf_path);

  /// Same from an in-memory URDF; `source_name` is used in error messages.
  static RobotModel FromString(const std::string& urdf_xml, const std::string& source_name);

  int num_links() const noexcept { return num_links_; }
  std::string_view link_name(int link) const noexcept;
  /// Index of the link called `name`, or -1.
  int LinkIndex(std::string_view name) const noexcept;
  double link_mass_kg(int link) const noexcept { return links_[static_cast<std::size_t>(link)].mass_kg; }
  /// Link CoM in the link frame [m].
  const Eigen::Vector3d& link_com_m(int link) const noexcept {
    return links_[static_cast<std::size_t>(link)].com_m;
  }
  double total_mass_kg() const noexcept { return total_mass_kg_; }

  const JointLimits& limits(int joint) const noexcept { return limits_[static_cast<std::size_t>(joint)]; }
  const FootOutline& foot_outline(Side s) const noexcept { return feet_[static_cast<std::size_t>(s)]; }
  const LegDimensions& leg_dimensions() const noexcept { return leg_; }
  /// Link index of the sole frame (l_sole / r_sole).
  int sole_link(Side s) const noexcept { return sole_link_[static_cast<std::size_t>(s)]; }
  /// x, y of the foot's pressure sensors in its sole frame [m], in the RobotState order FL, FR,
  /// RL, RR: the URDF's fixed frames LFsrFL_frame … RFsrRR_frame on the ankle link, projected
  /// on the sole plane (not links of the kinematic tree: FK does not visit them).
  const std::array<Eigen::Vector2d, 4>& fsr_xy(Side s) const noexcept { return fsr_xy_[static_cast<std::size_t>(s)]; }

  /// Poses of every link frame in the torso frame for joint angles `q`:
  /// T_j = T_parent · T_origin · Rot(axis, q_joint).
  void ForwardKinematics(const JointArray& q, LinkPoses* poses) const noexcept;

  /// Sole frame (sole plane under the ankle, foot axes) in the torso frame.
  Eigen::Isometry3d SolePose(Side s, const JointArray& q) const noexcept;

  /// Whole-body CoM in the torso frame [m]: c = Σ m_j (p_j + R_j ĉ_j) / M (docs/method.md).
  Eigen::Vector3d CenterOfMass(const JointArray& q) const noexcept;
  /// Same from precomputed link poses.
  Eigen::Vector3d CenterOfMass(const LinkPoses& poses) const noexcept;

  /// What joint `joint` (JointId index) moves, at the link poses `poses` (ForwardKinematics):
  /// the links below it in the tree as point masses m_l at their CoMs c_l, about its axis a
  /// through its origin p. Their inertia about the axis I = Σ m_l |r_l − (r_l·a) a|² [kg·m²],
  /// r_l = c_l − p, and the torque gravity puts on the joint τ = Σ m_l (r_l × g)·a [N·m], `gravity`
  /// in the torso frame [m/s²]; and the same of all links, I_all and τ_all (a joint that carries
  /// the body from a foot on the ground moves and holds the links above it: I_all − I, τ_all − τ).
  /// All 0 for a joint the model does not hold.
  struct AxisLoad {
    double inertia_kg_m2 = 0.0;
    double gravity_torque_nm = 0.0;
    double all_inertia_kg_m2 = 0.0;
    double all_gravity_torque_nm = 0.0;
  };
  AxisLoad LoadOnJoint(const LinkPoses& poses, int joint, const Eigen::Vector3d& gravity) const noexcept;

  /// The joint-space inertia of the leg chain `chain` (kNumLegJoints JointId indices, hip to
  /// ankle, each the child of the one before) with the torso held still, at the link poses
  /// `poses`: M = Σ_l m_l J_lᵀ J_l over the links below the first joint as point masses at their
  /// CoMs c_l, J_l's column j = a_j × (c_l − p_j) for each chain joint j above link l (zero
  /// otherwise) [kg·m²]. Its diagonal is LoadOnJoint()'s inertia; the off-diagonal terms couple
  /// the joints (a bent knee's shank swings with the hip pitch).
  using LegInertia = Eigen::Matrix<double, 6, 6>;
  LegInertia ChainInertia(const LinkPoses& poses, const std::array<int, 6>& chain) const noexcept;

 private:
  RobotModel() = default;
  void Load(const std::string& urdf_xml, const std::string& source_name);

  struct Link {
    std::string name;
    int parent = -1;                  // parent link index, -1 for the root (torso)
    int joint = -1;                   // JointId index of the joint to the parent, -1 if fixed
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent → joint frame
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    int axis_index = -1;              // 0/1/2 if `axis` is ±x/±y/±z (fast path), else -1
    double axis_sign = 1.0;           // sign of that unit axis
    bool origin_translation_only = false;  // origin has no rotation (fast path)
    double mass_kg = 0.0;
    Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
  };

  std::array<Link, kMaxLinks> links_{};
  int num_links_ = 0;
  double total_mass_kg_ = 0.0;
  std::array<JointLimits, kNumJoints> limits_{};
  std::array<FootOutline, 2> feet_{};
  std::array<int, 2> sole_link_{{-1, -1}};
  std::array<std::array<Eigen::Vector2d, 4>, 2> fsr_xy_{};
  LegDimensions leg_{};
};

}  // namespace naokick

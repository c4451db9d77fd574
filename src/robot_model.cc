#include "naokick/robot_model.h"

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <urdf_parser/urdf_parser.h>

namespace naokick {
namespace {

[[noreturn]] void Fail(const std::string& source, const std::string& what) {
  throw std::runtime_error("robot model '" + source + "': " + what);
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                  pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

// the FSR frames of the URDF (models/nao.urdf), per side in the RobotState order
constexpr std::array<std::array<const char*, 4>, 2> kFsrFrames = {{
    {"LFsrFL_frame", "LFsrFR_frame", "LFsrRL_frame", "LFsrRR_frame"},
    {"RFsrFL_frame", "RFsrFR_frame", "RFsrRL_frame", "RFsrRR_frame"}}};

}  // namespace

RobotModel::RobotModel(const std::string& urdf_path) {
  std::ifstream in(urdf_path);
  if (!in) Fail(urdf_path, "cannot open the file (expected a URDF such as models/nao.urdf)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  Load(buffer.str(), urdf_path);
}

RobotModel RobotModel::FromString(const std::string& urdf_xml, const std::string& source_name) {
  RobotModel model;
  model.Load(urdf_xml, source_name);
  return model;
}

std::string_view RobotModel::link_name(int link) const noexcept {
  if (link < 0 || link >= num_links_) return {};
  return links_[static_cast<std::size_t>(link)].name;
}

int RobotModel::LinkIndex(std::string_view name) const noexcept {
  for (int i = 0; i < num_links_; ++i) {
    if (links_[static_cast<std::size_t>(i)].name == name) return i;
  }
  return -1;
}

void RobotModel::Load(const std::string& urdf_xml, const std::string& source) {
  if (urdf_xml.empty()) Fail(source, "the file is empty");
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(urdf_xml);
  if (!urdf) Fail(source, "not a valid URDF (urdfdom could not parse it)");
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (!root || root->name != "torso") Fail(source, "the root link must be 'torso'");

  std::array<bool, kNumJoints> seen{};
  // the FSR frames: fixed to the ankle (checked below); their origins' x, y
  std::array<std::array<bool, 4>, 2> fsr_seen{};
  std::array<std::array<std::string, 4>, 2> fsr_parent{};
  std::array<std::array<Eigen::Vector3d, 4>, 2> fsr_origin{};
  // depth-first traversal keeps every parent before its children, so FK is one forward pass.
  std::array<urdf::LinkConstSharedPtr, kMaxLinks> stack;
  int stack_size = 0;
  stack[static_cast<std::size_t>(stack_size++)] = root;
  num_links_ = 0;
  while (stack_size > 0) {
    const urdf::LinkConstSharedPtr link = stack[static_cast<std::size_t>(--stack_size)];
    bool is_fsr = false;
    for (std::size_t s = 0; s < 2; ++s) {
      for (std::size_t k = 0; k < 4; ++k) {
        if (link->name != kFsrFrames[s][k]) continue;
        is_fsr = true;
        const urdf::JointConstSharedPtr& j = link->parent_joint;
        if (!j || j->type != urdf::Joint::FIXED || !link->child_links.empty()) {
          Fail(source, "FSR frame '" + link->name + "' must be a leaf fixed to its ankle link");
        }
        const urdf::Pose& o = j->parent_to_joint_origin_transform;
        fsr_seen[s][k] = true;
        fsr_parent[s][k] = j->parent_link_name;
        fsr_origin[s][k] = Eigen::Vector3d(o.position.x, o.position.y, o.position.z);
      }
    }
    if (is_fsr) continue;
    if (num_links_ >= kMaxLinks) Fail(source, "more than 40 links");
    Link& out = links_[static_cast<std::size_t>(num_links_)];
    out = Link{};
    out.name = link->name;
    if (link->parent_joint) {
      const urdf::Joint& j = *link->parent_joint;
      out.parent = LinkIndex(j.parent_link_name);
      if (out.parent < 0) Fail(source, "link '" + link->name + "' has an unknown parent");
      out.origin = ToIsometry(j.parent_to_joint_origin_transform);
      out.origin_translation_only = out.origin.linear() == Eigen::Matrix3d::Identity();
      if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
        out.joint = JointIndexByName(j.name);
        if (out.joint < 0) Fail(source, "joint '" + j.name + "' is not a NAO joint name");
        out.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
        if (out.axis.norm() < 1e-9) Fail(source, "joint '" + j.name + "' has a zero axis");
        out.axis.normalize();
        for (int k = 0; k < 3; ++k) {
          if (std::abs(std::abs(out.axis[k]) - 1.0) < 1e-12) {
            out.axis_index = k;
            out.axis_sign = out.axis[k] > 0.0 ? 1.0 : -1.0;
          }
        }
        if (!j.limits) Fail(source, "joint '" + j.name + "' has no <limit>");
        JointLimits& lim = limits_[static_cast<std::size_t>(out.joint)];
        lim = {j.limits->lower, j.limits->upper, j.limits->velocity, j.limits->effort};
        if (!(lim.lower_rad < lim.upper_rad) || !(lim.velocity_rad_s > 0.0)) {
          Fail(source, "joint '" + j.name + "' needs lower < upper and velocity > 0");
        }
        seen[static_cast<std::size_t>(out.joint)] = true;
      } else if (j.type != urdf::Joint::FIXED) {
        Fail(source, "joint '" + j.name + "' must be revolute or fixed");
      }
    }
    // every link that moves (a revolute joint) or is the root carries mass; urdfdom silently
    // drops a malformed <inertial>, which would otherwise load as a massless link.
    if (!link->inertial && (out.joint >= 0 || out.parent < 0)) {
      Fail(source, "link '" + link->name + "' has no valid <inertial> (mass, origin)");
    }
    if (link->inertial) {
      out.mass_kg = link->inertial->mass;
      const urdf::Pose& c = link->inertial->origin;
      out.com_m = Eigen::Vector3d(c.position.x, c.position.y, c.position.z);
      if (!(out.mass_kg > 0.0) || !std::isfinite(out.mass_kg) || !out.com_m.allFinite()) {
        Fail(source, "link '" + link->name + "' needs a positive, finite mass and a finite CoM");
      }
    }
    for (const auto& collision : link->collision_array) {
      if (!collision || !collision->geometry || collision->geometry->type != urdf::Geometry::BOX) {
        continue;
      }
      const Side side = link->name == "l_ankle" ? Side::kLeft : Side::kRight;
      if (link->name != "l_ankle" && link->name != "r_ankle") continue;
      const auto& box = static_cast<const urdf::Box&>(*collision->geometry);
      FootOutline& foot = feet_[static_cast<std::size_t>(side)];
      foot.center_m = Eigen::Vector2d(collision->origin.position.x, collision->origin.position.y);
      foot.size_m = Eigen::Vector2d(box.dim.x, box.dim.y);
    }
    if (link->name == "l_sole") sole_link_[0] = num_links_;
    if (link->name == "r_sole") sole_link_[1] = num_links_;
    ++num_links_;
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it) {
      if (stack_size >= kMaxLinks) Fail(source, "more than 40 links");
      stack[static_cast<std::size_t>(stack_size++)] = *it;
    }
  }
  for (int j = 0; j < kNumJoints; ++j) {
    if (!seen[static_cast<std::size_t>(j)]) {
      Fail(source, "joint '" + std::string(kJointNames[static_cast<std::size_t>(j)]) +
                       "' is missing (all 26 NAO joints are required)");
    }
  }
  for (Side s : {Side::kLeft, Side::kRight}) {
    if (sole_link_[static_cast<std::size_t>(s)] < 0) {
      Fail(source, std::string("link '") + (s == Side::kLeft ? "l_sole" : "r_sole") + "' is missing");
    }
    if (!(feet_[static_cast<std::size_t>(s)].size_m.minCoeff() > 0.0)) {
      Fail(source, std::string("foot link '") + (s == Side::kLeft ? "l_ankle" : "r_ankle") +
                       "' needs a <collision> box (the sole outline)");
    }
  }
  for (Side s : {Side::kLeft, Side::kRight}) {
    const std::size_t si = static_cast<std::size_t>(s);
    const Link& sole = links_[static_cast<std::size_t>(sole_link_[si])];
    const std::string& ankle = links_[static_cast<std::size_t>(sole.parent)].name;
    if (!sole.origin_translation_only || sole.origin.translation().head<2>() != Eigen::Vector2d::Zero()) {
      Fail(source, "sole frame '" + sole.name + "' must lie straight under its ankle (origin 0 0 z, no rotation)");
    }
    for (std::size_t k = 0; k < 4; ++k) {
      if (!fsr_seen[si][k] || fsr_parent[si][k] != ankle || !fsr_origin[si][k].allFinite()) {
        Fail(source, std::string("FSR frame '") + kFsrFrames[si][k] + "' is missing, not finite or not fixed to '" + ankle +
                         "' (the foot pressure sensors)");
      }
      // the sole frame is the ankle frame moved straight down: the same x, y
      fsr_xy_[si][k] = fsr_origin[si][k].head<2>();
    }
  }
  total_mass_kg_ = 0.0;
  for (int i = 0; i < num_links_; ++i) total_mass_kg_ += links_[static_cast<std::size_t>(i)].mass_kg;
  if (!(total_mass_kg_ > 0.0)) Fail(source, "the robot has no mass (no <inertial> elements)");

  // leg dimensions for the analytic IK, from the left leg's joint origins.
  const auto origin_of = [&](std::string_view joint_name) -> Eigen::Vector3d {
    const int joint = JointIndexByName(joint_name);
    for (int i = 0; i < num_links_; ++i) {
      if (links_[static_cast<std::size_t>(i)].joint == joint) {
        return links_[static_cast<std::size_t>(i)].origin.translation();
      }
    }
    return Eigen::Vector3d::Zero();
  };
  const Eigen::Vector3d hip = origin_of("LHipYawPitch");
  leg_.hip_offset_y_m = std::abs(hip.y());
  leg_.hip_offset_z_m = -hip.z();
  leg_.thigh_length_m = -origin_of("LKneePitch").z();
  leg_.tibia_length_m = -origin_of("LAnklePitch").z();
  leg_.foot_height_m = -links_[static_cast<std::size_t>(sole_link_[0])].origin.translation().z();
  if (!(leg_.thigh_length_m > 0.0 && leg_.tibia_length_m > 0.0 && leg_.foot_height_m > 0.0)) {
    Fail(source, "leg chain has non-positive thigh, tibia or foot height");
  }
}

void RobotModel::ForwardKinematics(const JointArray& q, LinkPoses* poses) const noexcept {
  for (int i = 0; i < num_links_; ++i) {
    const Link& link = links_[static_cast<std::size_t>(i)];
    Eigen::Isometry3d& pose = (*poses)[static_cast<std::size_t>(i)];
    if (link.parent < 0) {
      pose.setIdentity();
      continue;
    }
    const Eigen::Isometry3d& parent = (*poses)[static_cast<std::size_t>(link.parent)];
    if (link.origin_translation_only) {
      pose.linear() = parent.linear();
      pose.translation() = parent.translation() + parent.linear() * link.origin.translation();
    } else {
      pose = parent * link.origin;
    }
    if (link.joint < 0) continue;
    const double angle = q[static_cast<std::size_t>(link.joint)];
    if (link.axis_index < 0) {
      pose.linear() = pose.linear() * Eigen::AngleAxisd(angle, link.axis).toRotationMatrix();
      continue;
    }
    // R · Rot(e_k, θ) touches only the two columns a, b with (k, a, b) cyclic:
    // col_a' = c·col_a + s·col_b, col_b' = c·col_b − s·col_a.
    const double s = link.axis_sign * std::sin(angle);
    const double c = std::cos(angle);
    const int a = (link.axis_index + 1) % 3;
    const int b = (link.axis_index + 2) % 3;
    auto r = pose.linear();
    const Eigen::Vector3d col_a = r.col(a);
    r.col(a) = c * col_a + s * r.col(b);
    r.col(b) = c * r.col(b) - s * col_a;
  }
}

Eigen::Isometry3d RobotModel::SolePose(Side s, const JointArray& q) const noexcept {
  LinkPoses poses;
  ForwardKinematics(q, &poses);
  return poses[static_cast<std::size_t>(sole_link_[static_cast<std::size_t>(s)])];
}

Eigen::Vector3d RobotModel::CenterOfMass(const JointArray& q) const noexcept {
  LinkPoses poses;
  ForwardKinematics(q, &poses);
  return CenterOfMass(poses);
}

RobotModel::AxisLoad RobotModel::LoadOnJoint(const LinkPoses& poses, int joint, const Eigen::Vector3d& gravity) const noexcept {
  AxisLoad load;
  if (joint < 0 || joint >= kNumJoints) return load;
  int at = -1;
  for (int i = 0; i < num_links_ && at < 0; ++i) {
    if (links_[static_cast<std::size_t>(i)].joint == joint) at = i;
  }
  if (at < 0) return load;
  const Eigen::Isometry3d& frame = poses[static_cast<std::size_t>(at)];
  const Eigen::Vector3d axis = frame.linear() * links_[static_cast<std::size_t>(at)].axis.normalized();
  const Eigen::Vector3d origin = frame.translation();
  // links are stored parents first: a link is below `at` if its parent is `at` or below it
  std::array<bool, kMaxLinks> below{};
  below[static_cast<std::size_t>(at)] = true;
  for (int i = at + 1; i < num_links_; ++i) {
    const Link& link = links_[static_cast<std::size_t>(i)];
    if (link.parent < 0 || !below[static_cast<std::size_t>(link.parent)]) continue;
    below[static_cast<std::size_t>(i)] = true;
  }
  for (int i = 0; i < num_links_; ++i) {
    const Link& link = links_[static_cast<std::size_t>(i)];
    if (link.mass_kg <= 0.0) continue;
    const Eigen::Vector3d r = poses[static_cast<std::size_t>(i)] * link.com_m - origin;
    const double torque = link.mass_kg * r.cross(gravity).dot(axis);
    const double inertia = link.mass_kg * (r - r.dot(axis) * axis).squaredNorm();
    load.all_gravity_torque_nm += torque;
    load.all_inertia_kg_m2 += inertia;
    if (!below[static_cast<std::size_t>(i)]) continue;
    load.inertia_kg_m2 += inertia;
    load.gravity_torque_nm += torque;
  }
  return load;
}

RobotModel::LegInertia RobotModel::ChainInertia(const LinkPoses& poses, const std::array<int, 6>& chain) const noexcept {
  LegInertia m = LegInertia::Zero();
  // each chain joint's link (the link it moves), axis and origin
  std::array<int, 6> at{};
  std::array<Eigen::Vector3d, 6> axis{}, origin{};
  for (std::size_t j = 0; j < chain.size(); ++j) {
    at[j] = -1;
    for (int i = 0; i < num_links_ && at[j] < 0; ++i) {
      if (links_[static_cast<std::size_t>(i)].joint == chain[j]) at[j] = i;
    }
    if (at[j] < 0) return m;
    const Eigen::Isometry3d& frame = poses[static_cast<std::size_t>(at[j])];
    axis[j] = frame.linear() * links_[static_cast<std::size_t>(at[j])].axis.normalized();
    origin[j] = frame.translation();
  }
  // moved[i][j]: link i lies below chain joint j (links are stored parents first)
  std::array<std::array<bool, 6>, kMaxLinks> moved{};
  for (int i = 0; i < num_links_; ++i) {
    const Link& link = links_[static_cast<std::size_t>(i)];
    for (std::size_t j = 0; j < chain.size(); ++j) {
      moved[static_cast<std::size_t>(i)][j] = i == at[j] || (link.parent >= 0 && moved[static_cast<std::size_t>(link.parent)][j]);
    }
  }
  for (int i = 0; i < num_links_; ++i) {
    const Link& link = links_[static_cast<std::size_t>(i)];
    if (link.mass_kg <= 0.0 || !moved[static_cast<std::size_t>(i)][0]) continue;
    const Eigen::Vector3d c = poses[static_cast<std::size_t>(i)] * link.com_m;
    Eigen::Matrix<double, 3, 6> jac = Eigen::Matrix<double, 3, 6>::Zero();
    for (std::size_t j = 0; j < chain.size(); ++j) {
      if (moved[static_cast<std::size_t>(i)][j]) jac.col(static_cast<Eigen::Index>(j)) = axis[j].cross(c - origin[j]);
    }
    m.noalias() += link.mass_kg * jac.transpose() * jac;
  }
  return m;
}

Eigen::Vector3d RobotModel::CenterOfMass(const LinkPoses& poses) const noexcept {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < num_links_; ++i) {
    const Link& link = links_[static_cast<std::size_t>(i)];
    if (link.mass_kg <= 0.0) continue;
    sum += link.mass_kg * (poses[static_cast<std::size_t>(i)] * link.com_m);
  }
  return sum / total_mass_kg_;
}

}  // namespace naokick

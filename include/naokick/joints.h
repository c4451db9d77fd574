#pragma once
/// @file joints.h
/// The NAO H25's 26 joints (25 degrees of freedom: LHipYawPitch and RHipYawPitch are one
/// motor), in one fixed order shared by RobotState, JointCommand, the URDF and the MuJoCo scene.

#include <array>
#include <cstddef>
#include <string_view>

namespace naokick {

/// Joint indices. The order is the NAOqi order (head, left arm, left leg, right leg, right arm).
enum class JointId : int {
  kHeadYaw = 0,
  kHeadPitch,
  kLShoulderPitch,
  kLShoulderRoll,
  kLElbowYaw,
  kLElbowRoll,
  kLWristYaw,
  kLHand,
  kLHipYawPitch,
  kLHipRoll,
  kLHipPitch,
  kLKneePitch,
  kLAnklePitch,
  kLAnkleRoll,
  kRHipYawPitch,
  kRHipRoll,
  kRHipPitch,
  kRKneePitch,
  kRAnklePitch,
  kRAnkleRoll,
  kRShoulderPitch,
  kRShoulderRoll,
  kRElbowYaw,
  kRElbowRoll,
  kRWristYaw,
  kRHand,
};

inline constexpr int kNumJoints = 26;
inline constexpr int kNumLegJoints = 6;
inline constexpr int kNumArmJoints = 6;

/// Joint angles [rad] (LHand/RHand: open fraction 0..1), indexed by JointId.
using JointArray = std::array<double, kNumJoints>;

/// The joint names, as in models/nao.urdf and models/kick_scene.xml.
inline constexpr std::array<std::string_view, kNumJoints> kJointNames = {
    "HeadYaw",        "HeadPitch",     "LShoulderPitch", "LShoulderRoll", "LElbowYaw",
    "LElbowRoll",     "LWristYaw",     "LHand",          "LHipYawPitch",  "LHipRoll",
    "LHipPitch",      "LKneePitch",    "LAnklePitch",    "LAnkleRoll",    "RHipYawPitch",
    "RHipRoll",       "RHipPitch",     "RKneePitch",     "RAnklePitch",   "RAnkleRoll",
    "RShoulderPitch", "RShoulderRoll", "RElbowYaw",      "RElbowRoll",    "RWristYaw",
    "RHand"};

/// Left or right side of the robot (legs, arms, feet).
enum class Side : int { kLeft = 0, kRight = 1 };

/// The other side.
constexpr Side Other(Side s) noexcept { return s == Side::kLeft ? Side::kRight : Side::kLeft; }

/// +1 for left, -1 for right: the sign of y for mirrored quantities.
constexpr double SideSign(Side s) noexcept { return s == Side::kLeft ? 1.0 : -1.0; }

/// "left" / "right".
constexpr std::string_view SideName(Side s) noexcept {
  return s == Side::kLeft ? "left" : "right";
}

constexpr int Index(JointId j) noexcept { return static_cast<int>(j); }

/// First joint of a leg chain (HipYawPitch, HipRoll, HipPitch, KneePitch, AnklePitch, AnkleRoll).
constexpr JointId FirstLegJoint(Side s) noexcept {
  return s == Side::kLeft ? JointId::kLHipYawPitch : JointId::kRHipYawPitch;
}

/// First joint of an arm chain (ShoulderPitch, ShoulderRoll, ElbowYaw, ElbowRoll, WristYaw, Hand).
constexpr JointId FirstArmJoint(Side s) noexcept {
  return s == Side::kLeft ? JointId::kLShoulderPitch : JointId::kRShoulderPitch;
}

/// Index of joint `k` (0..5) of the leg on side `s`.
constexpr int LegJoint(Side s, int k) noexcept { return Index(FirstLegJoint(s)) + k; }

/// Index of joint `k` (0..5) of the arm on side `s`.
constexpr int ArmJoint(Side s, int k) noexcept { return Index(FirstArmJoint(s)) + k; }

/// Index of the joint called `name`, or -1.
constexpr int JointIndexByName(std::string_view name) noexcept {
  for (int i = 0; i < kNumJoints; ++i) {
    if (kJointNames[static_cast<std::size_t>(i)] == name) return i;
  }
  return -1;
}

}  // namespace naokick

#pragma once
/// @file kick_planner_internal.h
/// Helpers the KickPlanner's translation units share (kick_planner.cc, kick_planner_timing.cc,
/// kick_planner_placement.cc; internal to the library, not installed).

#include <cmath>

#include "naokick/kick_planner.h"

namespace naokick::planner_internal {

/// The placement query's default leg for a kick along `bearing` [rad] (the region table's): left
/// for bearings in (0, π), else right.
inline Side DefaultLeg(double bearing) noexcept {
  const double b = std::remainder(bearing, 2.0 * M_PI);
  return (b > 1e-9 && b < M_PI - 1e-9) ? Side::kLeft : Side::kRight;
}

/// The kick's direction, atan2 of target − ball in the robot frame [rad] (the distance model's bearing).
inline double Bearing(const KickPlan& plan) noexcept {
  const Eigen::Vector2d d = plan.planned_target - plan.planned_ball;
  return std::atan2(d.y(), d.x());
}

}  // namespace naokick::planner_internal


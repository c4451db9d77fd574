#pragma once
/// @file placement_room.h
/// How much room the planner leaves around a placement: the largest disk of ball positions from
/// each of which the engine accepts the kick (KickEngine::Accepts). A placement region holds the
/// 2 cm disk around its placement (kMinRegionHalfM), so it needs at least that much room; with
/// less, no calibration in kick_sim can claim one, however well the kicks aim (docs/method.md,
/// "Where no region is claimed"). A tool for analysis and naokick_region --room, not for a tick.

#include <functional>

#include <Eigen/Core>

namespace naokick {

/// The largest disk of accepted ball positions on a grid (PlacementRoomNear).
struct PlacementRoom {
  /// Radius [m]: the distance from the disk's centre cell to the nearest refused cell or to
  /// the first cell beyond the grid, so it is exact to within one grid step.
  double radius_m = 0.0;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< its centre [m]
  double accepted_area_m2 = 0.0;  ///< the grid's accepted cells times the cell area [m²]
  int cells = 0;                  ///< cells evaluated
};

/// The room around `around` [m]: `accepts` asked at every cell of the square grid of step
/// `grid_m` [m] within `extent_m` [m] of it (per axis, (2·extent/grid + 1)² cells). Throws
/// std::invalid_argument for a non-finite `around`, grid_m not in [0.001, 0.05] or extent_m not in
/// [grid_m, 0.3]. Allocates; calls `accepts` once per cell.
PlacementRoom PlacementRoomNear(const std::function<bool(const Eigen::Vector2d&)>& accepts,
                                const Eigen::Vector2d& around, double extent_m, double grid_m);

}  // namespace naokick

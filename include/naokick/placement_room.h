#pragma once
/// @file placement_room.h
/// How much room the planner leaves around a placement: the largest disk of ball positions from
/// each of which the engine accepts the kick (KickEngine::Accepts). A placement region holds the
/// 2 cm disk around its placement (kMinRegionHalfM), so it needs at least that much room; with
/// less, no calibration in kick_sim can claim one, however well the kicks aim (docs/method.md,
/// "Where the ball should lie: placement and region", paragraph "Room"). A tool for analysis and
/// naokick_region --room, not for a tick.

#include <functional>

#include <Eigen/Core>

namespace naokick {

/// The grid naokick_region --room and the tests use: 4 mm cells within 12 cm of the placement.
inline constexpr double kRoomGridM = 0.004;
inline constexpr double kRoomExtentM = 0.12;

/// The largest disk of accepted ball positions on a grid (PlacementRoomNear). A cell's room is
/// its distance to the nearest refused cell, or to the first cell beyond the grid (not asked, so
/// counted as refused). On the grid that is exact; of the continuous set of accepted balls it is
/// an upper bound on the free radius there (a refused pocket between cells goes unseen), and any
/// disk of accepted balls has a radius of at most radius_m + grid_m/√2.
struct PlacementRoom {
  double radius_m = 0.0;  ///< the largest room of an accepted cell [m] (0: none accepted)
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< that cell [m] (`around` if none is accepted)
  /// The room of the cell at `around` itself [m] (0 if it is refused): the disk a region around
  /// that placement may hold at most.
  double radius_at_around_m = 0.0;
  double accepted_area_m2 = 0.0;  ///< the grid's accepted cells times the cell area [m²]
  int cells = 0;                  ///< cells evaluated
};

/// The room around `around` [m]: `accepts` asked at every cell of the square grid of step
/// `grid_m` [m] centred on it, floor(extent_m/grid_m) cells to each side (per axis
/// 2·floor(extent_m/grid_m) + 1). Throws std::invalid_argument for a non-finite `around`, grid_m
/// not in [0.001, 0.05] or extent_m not in [grid_m, 0.3]. Allocates; calls `accepts` once per cell.
PlacementRoom PlacementRoomNear(const std::function<bool(const Eigen::Vector2d&)>& accepts,
                                const Eigen::Vector2d& around, double extent_m, double grid_m);

}  // namespace naokick

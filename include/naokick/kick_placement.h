#pragma once
/// @file kick_placement.h
/// Where a behaviour should put the ball for a kick: the preferred ball position for a target
/// bearing, strength and leg, and the region around it inside which the engine's kicks were
/// measured to go where they are aimed (the role of B-Human's per-kick ball offsets and HULKs'
/// kick windows, computed for every bearing). Frames: the stand pose's ground frame (origin
/// between the feet, x forward, y left) [m]; bearing = atan2(y, x) of the kick direction.

#include <array>
#include <string>

#include <Eigen/Core>

#include "naokick/joints.h"
#include "naokick/kick_request.h"

namespace naokick {

/// The measured size of the region per calibrated bearing: a rectangle in the kick's own frame
/// (u along the kick direction d, v = d turned +90°) around the placement, u ∈ [−back, front],
/// v ∈ [−right, left] [m]. Written by tools/calibrate_regions.py from kick_sim runs. All sizes 0:
/// the bearing was measured and has no region (KickPlanner::Placement claims none there).
struct KickRegionEntry {
  double bearing_rad = 0.0;
  double back_m = 0.0;
  double front_m = 0.0;
  double right_m = 0.0;
  double left_m = 0.0;
};

/// The calibration of the regions, one entry per calibrated bearing (sorted by bearing in
/// (−π, π]), for one strength.
struct KickRegionTable {
  static constexpr int kMaxEntries = 72;
  std::array<KickRegionEntry, kMaxEntries> precise{};
  int precise_count = 0;
  std::array<KickRegionEntry, kMaxEntries> strong{};
  int strong_count = 0;
};

/// Reads a region table (YAML: `precise:`/`strong:` lists of {bearing_deg, back_m, front_m,
/// right_m, left_m}; `provenance:` free text). Throws std::runtime_error naming the file and the
/// bad entry (non-finite or negative sizes, sizes above 0.2 m, bearings outside [−180, 180],
/// unsorted or repeated bearings, more than kMaxEntries).
KickRegionTable LoadKickRegionTable(const std::string& yaml_path);

/// Why no placement could be named (KickPlacement::refusal).
enum class PlacementStatus : int {
  kOk = 0,
  kInvalidBearing,   ///< the bearing is not finite
  kNoKick,           ///< no ball position near the geometric placement gives an accepted kick
};

/// The answer of the placement query.
struct KickPlacement {
  static constexpr int kMaxRegionVertices = 4;
  PlacementStatus status = PlacementStatus::kOk;
  double bearing_rad = 0.0;
  bool strong = false;
  Side leg = Side::kRight;
  double face_normal_rad = 0.0;  ///< striking face's normal in the sole frame (0 toe, ±π/2 sides, π heel)
  double foot_yaw_rad = 0.0;     ///< how far the kicking foot turns for it
  Eigen::Vector2d placement = Eigen::Vector2d::Zero();  ///< preferred ball centre [m]
  /// The region (counter-clockwise, simple), empty (0 vertices) where no calibration covers the
  /// bearing or it was measured to have none: then only the placement itself is claimed.
  std::array<Eigen::Vector2d, kMaxRegionVertices> region{};
  int region_size = 0;
  /// What the behaviour can expect of the kick from the placement (issue 13):
  /// the kick phase's length as planned there [ticks], and the whole kick's nominal duration,
  /// lean start to center end (the lean may last longer until the CoM is over the support foot) [s];
  int kick_ticks = 0;
  double duration_s = 0.0;
  /// the rest distances the distance model can aim for with this strength and striking face, and
  /// the calibration's measured spreads (median |direction error| [deg], median relative distance
  /// error); all 0 without a distance model for them (the kick's speed is then fixed).
  double min_distance_m = 0.0;
  double max_distance_m = 0.0;
  double direction_spread_deg = 0.0;
  double distance_spread = 0.0;
};

/// Region sizes for `bearing` from the table: the entries of the two calibrated bearings around it
/// (cyclically); each size is the smaller of the two, so the claim is no larger than either
/// measured one. False if the table has fewer than two entries or the bearing lies further than
/// `max_gap_rad` from a calibrated one.
bool RegionSizeFor(const std::array<KickRegionEntry, KickRegionTable::kMaxEntries>& entries, int count,
                   double bearing_rad, double max_gap_rad, KickRegionEntry* out) noexcept;

}  // namespace naokick

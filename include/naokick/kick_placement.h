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

/// The measured placement and region per calibrated bearing, in the kick's own frame (u along the
/// kick direction d, v = d turned +90°) [m], both measured from the geometric placement
/// (KickPlacement::geometric: where the planner's best face meets the ball): the placement lies at
/// (shift_u, shift_v), and the region is the convex polygon `region` (counter-clockwise, at most
/// kMaxVertices vertices). Written by tools/calibrate_regions.py from kick_sim runs. No vertices:
/// the bearing was measured and has no region (KickPlanner::Placement claims none there; the shift
/// still moves the placement to the best measured spot).
/// The region holds for kicks at the speed commands it was checked at: those of the table's
/// provenance (min/max_foot_speed_mps 0), or, for a region found only at a narrower band of speeds
/// (tools/calibrate_regions.py --fallback-speeds), that band [min_foot_speed_mps,
/// max_foot_speed_mps] [m/s]; the distance model must not command others there
/// (tools/calibrations_agree.py).
struct KickRegionEntry {
  static constexpr int kMaxVertices = 16;
  double bearing_rad = 0.0;
  double shift_u_m = 0.0;
  double shift_v_m = 0.0;
  std::array<Eigen::Vector2d, kMaxVertices> region{};  ///< (u, v) [m], from the geometric placement
  int region_size = 0;                                 ///< 0: no region
  double min_foot_speed_mps = 0.0;
  double max_foot_speed_mps = 0.0;
  /// The face's turn from the target direction the bearing was calibrated with [rad],
  /// counter-clockwise (KickPlan::aim_offset_rad; AimConfig): where the kicks went short of the
  /// target on one side, the calibration turns the face by the negative of their median error and
  /// measures the region again; 0: the face along the target.
  double aim_offset_rad = 0.0;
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

/// The smallest region claimed [m, m²]: one that holds the disk of kMinRegionHalfM around its
/// placement (a ball placed within 2 cm lies inside) and covers kMinRegionAreaM2.
inline constexpr double kMinRegionHalfM = 0.02;
inline constexpr double kMinRegionAreaM2 = 16e-4;

/// Reads a region table (YAML: `precise:`/`strong:` lists of {bearing_deg, shift_u_m, shift_v_m,
/// region_uv, foot_speeds_mps, aim_offset_deg}; `provenance:` free text). The region is either
/// `region_uv: [[u, v], ...]`, the polygon's vertices [m] (empty: no region), or the rectangle
/// about the shift `back_m, front_m, right_m, left_m` (u ∈ [shift_u − back, shift_u + front],
/// v ∈ [shift_v − right, shift_v + left]; all four 0: no region). The shifts are optional (0),
/// foot_speeds_mps an optional [lo, hi] band [m/s], aim_offset_deg optional (0) in [−30, 30].
/// Throws std::runtime_error naming the file and the bad entry (non-finite or negative sizes, sizes
/// above 0.2 m, vertices outside [−0.3, 0.3] m, a polygon that is not convex and counter-clockwise
/// or has more than kMaxVertices vertices, both forms or neither, shifts outside [−0.1, 0.1] m,
/// bearings outside [−180, 180], unsorted or repeated bearings, a band not 0 < lo ≤ hi ≤ 5 m/s,
/// more than kMaxEntries).
KickRegionTable LoadKickRegionTable(const std::string& yaml_path);

/// Why no placement could be named (KickPlacement::refusal).
enum class PlacementStatus : int {
  kOk = 0,
  kInvalidBearing,   ///< the bearing is not finite
  kNoKick,           ///< no ball position near the geometric placement gives an accepted kick
};

/// The answer of the placement query.
struct KickPlacement {
  static constexpr int kMaxRegionVertices = KickRegionEntry::kMaxVertices;
  PlacementStatus status = PlacementStatus::kOk;
  double bearing_rad = 0.0;
  bool strong = false;
  Side leg = Side::kRight;
  double face_normal_rad = 0.0;  ///< striking face's normal in the sole frame (0 toe, ±π/2 sides, π heel)
  double foot_yaw_rad = 0.0;     ///< how far the kicking foot turns for it
  Eigen::Vector2d placement = Eigen::Vector2d::Zero();  ///< preferred ball centre [m]
  /// The geometric placement [m]: the best face's strike point on the lifted neutral foot moved
  /// along d by the approach and the ball radius; the calibration's shift is relative to it.
  Eigen::Vector2d geometric = Eigen::Vector2d::Zero();
  /// The region (counter-clockwise, simple), empty (0 vertices) where no calibration covers the
  /// bearing or it was measured to have none: then only the placement itself is claimed.
  std::array<Eigen::Vector2d, kMaxRegionVertices> region{};
  int region_size = 0;
  /// The speed commands [m/s] the region was measured at, where it holds for those only (the
  /// entry's foot_speeds_mps: the distance tables of such a bearing stay inside them); both 0
  /// for a region measured over the whole range the distance model commands, or no region.
  double region_min_foot_speed_mps = 0.0;
  double region_max_foot_speed_mps = 0.0;
  /// What the behaviour can expect of the kick from the placement (issue 13):
  /// the kick phase's length as planned there [ticks], and the whole kick's nominal duration,
  /// lean start to center end [s] (the lean may last longer until the CoM is over the support
  /// foot, and a foot move longer where its joints need it: KickPlanner::TimeMove; from the
  /// placements at 0, ±60, 90 and 180° the return after a kick whose end lay beyond reach added
  /// up to 0.02 s, and a return rising over a ball still at the foot more);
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

/// The shift and region for `bearing` from the table: a calibrated bearing's own entry; between
/// the two calibrated bearings around it (cyclically) the shift is interpolated linearly in the
/// bearing and the region is the intersection of the two measured polygons (each in the kick frame
/// from its own geometric placement), so the claim lies inside both. The placement stays at the
/// interpolated shift where that lies kMinRegionHalfM (a ball placed within 2 cm) inside the
/// intersection; else it moves to the deepest of the two neighbours' shifts and the mean of the
/// intersection's vertices (KickPlanner::Placement claims no region where even that is less deep). No region
/// where either neighbour has none, the polygons do not overlap, or the two were checked at
/// different speed bands or aim offsets (KickRegionEntry: a kick between them would need to lie in
/// both). The aim offset is interpolated like the shift. An intersection with more than
/// kMaxVertices vertices keeps those whose removal loses the least area one by one (what remains
/// lies inside it). False if the table has fewer than two entries or the bearing lies further than
/// `max_gap_rad` from a calibrated one.
bool RegionFor(const std::array<KickRegionEntry, KickRegionTable::kMaxEntries>& entries, int count, double bearing_rad,
               double max_gap_rad, KickRegionEntry* out) noexcept;

/// RegionFor without the region: the calibrated entry at `bearing_rad`, or between two the
/// interpolated shift and aim offset and the lower neighbour's speed band, region_size 0 (what a
/// plan needs of the table, KickPlanner::AimOffsetFor, without intersecting polygons). False as
/// for RegionFor.
bool EntryFor(const std::array<KickRegionEntry, KickRegionTable::kMaxEntries>& entries, int count, double bearing_rad,
              double max_gap_rad, KickRegionEntry* out) noexcept;

/// Whether the entry's region claims one for a ball placed within 2 cm of its placement: a
/// polygon of at least kMinRegionAreaM2 that holds the disk of kMinRegionHalfM around the shift.
bool ClaimsRegion(const KickRegionEntry& entry) noexcept;

/// The indices of the calibrated bearings around `bearing_rad`, cyclically: `hi` the first at or
/// above it, `lo` the one before (RegionFor's neighbours; at a calibrated bearing `hi` is its
/// own). False if the table has fewer than two entries or the bearing is not finite.
bool RegionNeighbours(const std::array<KickRegionEntry, KickRegionTable::kMaxEntries>& entries, int count,
                      double bearing_rad, int* lo, int* hi) noexcept;

}  // namespace naokick

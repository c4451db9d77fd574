// KickPlanner's placement query: where the ball should lie for a kick and the region around it
// (Placement), and the nearest ball position from which a refused kick is accepted
// (NearestAccepted, SearchRings).
#include <algorithm>
#include <array>
#include <cmath>

#include "kick_planner_internal.h"
#include "naokick/kick_engine_config.h"
#include "naokick/kick_placement.h"
#include "naokick/kick_planner.h"

namespace naokick {
using planner_internal::DefaultLeg;

bool KickPlanner::SearchRings(const KickChoice& choice, KickRequest* request, KickPlan* plan) const noexcept {
  const Eigen::Vector2d center = request->ball_m, offset = request->target_m - request->ball_m;
  const int rings = static_cast<int>(std::lround(kPlacementSearchM / kPlacementStepM));
  for (int ring = 0; ring <= rings; ++ring) {
    const int around = ring == 0 ? 1 : 16 * ring;
    for (int k = 0; k < around; ++k) {
      const double a = 2.0 * M_PI * k / around;
      request->ball_m = center + ring * kPlacementStepM * Eigen::Vector2d(std::cos(a), std::sin(a));
      request->target_m = request->ball_m + offset;
      *plan = Plan(*request, choice);
      if (plan->accepted()) return true;
    }
  }
  request->ball_m = center;
  request->target_m = center + offset;
  return false;
}

bool KickPlanner::NearestAccepted(const KickRequest& request, const KickChoice& choice, Eigen::Vector2d* ball) const noexcept {
  if (!request.ball_m.allFinite() || !request.target_m.allFinite()) return false;
  KickRequest r = request;
  KickPlan plan;
  if (!SearchRings(choice, &r, &plan)) return false;
  if (ball != nullptr) *ball = r.ball_m;
  return true;
}

KickPlacement KickPlanner::Placement(double bearing_rad, KickMode mode, KickLeg leg,
                                     const KickRegionTable& table) const noexcept {
  KickPlacement out;
  if (!std::isfinite(bearing_rad)) {
    out.status = PlacementStatus::kInvalidBearing;
    return out;
  }
  const double b = std::remainder(bearing_rad, 2.0 * M_PI);
  out.bearing_rad = b;
  out.strong = mode == KickMode::kStrong;
  const Side rule = DefaultLeg(b);
  // the table was measured for speed-controlled kicks (a distance model, or a fixed speed
  // command): a kick at full speed aims differently there, so it gets the geometric placement
  const bool controlled = SpeedControlled();
  KickRegionEntry size;
  bool calibrated =
      controlled && (out.strong ? RegionFor(table.strong, table.strong_count, b, kRegionGapRad, &size)
                                : RegionFor(table.precise, table.precise_count, b, kRegionGapRad, &size));
  // the table was measured with the default leg: another leg's kick is not calibrated (its faces,
  // strike points and reach differ; the shift and region would be another leg's)
  const Side side = leg == KickLeg::kLeft ? Side::kLeft : leg == KickLeg::kRight ? Side::kRight : rule;
  calibrated = calibrated && side == rule;
  // between two calibrated bearings measured with different legs (around 0° and 180°, where the
  // default leg changes): the shift of the neighbour measured with this leg, no region
  const auto& entries = out.strong ? table.strong : table.precise;
  const int count = out.strong ? table.strong_count : table.precise_count;
  int lo = 0, hi = 0;
  if (calibrated && RegionNeighbours(entries, count, b, &lo, &hi)) {
    const KickRegionEntry& e_lo = entries[static_cast<std::size_t>(lo)];
    const KickRegionEntry& e_hi = entries[static_cast<std::size_t>(hi)];
    // (at a calibrated bearing, −180° being 180°, RegionFor gave that entry's own)
    const auto at = [b](const KickRegionEntry& e) { return std::abs(std::remainder(e.bearing_rad - b, 2.0 * M_PI)) < 1e-9; };
    if (!at(e_lo) && !at(e_hi) && DefaultLeg(e_lo.bearing_rad) != DefaultLeg(e_hi.bearing_rad)) {
      size = DefaultLeg(e_lo.bearing_rad) == side ? e_lo : e_hi;
      size.bearing_rad = b;
      size.region_size = 0;
    }
  }
  out.leg = side;
  KickChoice choice;
  choice.kick_side = side;
  choice.strong = out.strong;
  choice.num_points = static_cast<int>(std::lround(
      (out.strong ? config_.phases.durations.kick_strong_s : config_.phases.durations.kick_precise_s) / config_.dt_s));
  choice.num_control_points = out.strong ? config_.phases.strong_control_points : config_.phases.precise_control_points;
  const Eigen::Vector2d d(std::cos(b), std::sin(b));
  // the geometric placement for the best face
  std::array<double, 4> faces{};
  RankFaces(side, d, &faces);
  const Eigen::Vector2d ideal = GeometricPlacement(side, FootYawFor(faces[0], d), d);
  out.geometric = ideal;
  // the calibrated placement: shifted from the geometric one to the middle of the measured region
  const Eigen::Vector2d n(-d.y(), d.x());
  const Eigen::Vector2d start = calibrated ? Eigen::Vector2d(ideal + size.shift_u_m * d + size.shift_v_m * n) : ideal;
  // the nearest position from which the planner accepts the kick
  KickRequest request;
  request.action = KickAction::kKick;
  request.mode = out.strong ? KickMode::kStrong : KickMode::kPrecise;
  KickPlan plan;
  request.ball_m = start;
  request.target_m = start + 2.0 * d;
  const bool found = SearchRings(choice, &request, &plan);
  if (!found) {
    out.status = PlacementStatus::kNoKick;
    out.placement = start;
    return out;
  }
  out.placement = request.ball_m;
  out.face_normal_rad = plan.face_normal_rad;
  out.foot_yaw_rad = plan.foot_yaw_rad;
  // the kick's expectations (for the 2 m kick planned here): the kick phase timed from the support
  // foot (the whole kick's duration: KickEngine::Placement, from the phase records)
  Time(TorsoOverSupport(Other(side), plan.foot_yaw_rad), stance_.pose()[static_cast<std::size_t>(Index(JointId::kLHipYawPitch))],
       &plan);
  out.kick_ticks = plan.choice.num_points;
  const StrikeFace face = StrikeFaceFor(plan.face_normal_rad, side == Side::kLeft);
  if (distance_ != nullptr && distance_->has(out.strong, face, b)) {
    out.min_distance_m = distance_->MinDistance(out.strong, face, b, plan.ball_along_kick_m);  // (Time() set it)
    out.max_distance_m = distance_->MaxDistance(out.strong, face, b, plan.ball_along_kick_m);
    out.direction_spread_deg = distance_->DirectionSpread(out.strong, face, b);
    out.distance_spread = distance_->DistanceSpread(out.strong, face, b);
  }
  // an entry without vertices records a bearing measured to have no region (so does a bearing
  // between it and a neighbour without one); a placement the ring search moved off the calibrated
  // one claims none either (the region was measured around the calibrated one)
  // one too small for a ball placed within 2 cm (the 2 cm disk, 16 cm^2: ClaimsRegion) claims none either
  const bool moved = (request.ball_m - start).norm() > 1e-9;
  if (calibrated && !moved && ClaimsRegion(size)) {
    for (int i = 0; i < size.region_size; ++i) {
      const Eigen::Vector2d& uv = size.region[static_cast<std::size_t>(i)];
      out.region[static_cast<std::size_t>(i)] = ideal + uv.x() * d + uv.y() * n;
    }
    out.region_size = size.region_size;
    out.region_min_foot_speed_mps = size.min_foot_speed_mps;
    out.region_max_foot_speed_mps = size.max_foot_speed_mps;
  }
  return out;
}

}  // namespace naokick

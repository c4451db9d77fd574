#pragma once
/// @file kick_distance.h
/// How far a kick sends the ball, and how fast the foot must meet it for a requested distance.
///
/// The model has two stages (docs/method.md, "Distance control"):
///   1. kick: the planned strike-point speed along the kick direction at contact, v_f, gives
///      the ball's launch speed v_b = L(v_f), a monotone table measured in kick_sim per strength
///      (tools/calibrate_distance.py writes it to models/kick_distance.yaml with its provenance);
///   2. ball: a ball launched at v_b rolls, once its slip has ended, at κ·v_b and slows at the
///      carpet's constant rolling deceleration a, so it rests after D = (κ·v_b)² / (2a).
/// The inverse, D → v_b → v_f, sets the speed the kick's time law drives the foot through the
/// ball (KickPlanner::Time).

#include <array>
#include <string>

namespace naokick {

/// Parameters of the distance control that are not calibration data.
struct KickDistanceConfig {
  /// Fixed foot speed at contact for every kick [m/s], 0 (by the model and the requested
  /// distance) or [0.05, 3]: what tools/calibrate_distance.py sweeps.
  double foot_speed_mps = 0.0;
  /// How long the kicking foot lags its command at kick speed [s], [0, 0.2]: the time law keeps
  /// the commanded speed for this long past the contact (plus 5 mm) before it slows down, so the
  /// real foot still meets the ball at speed (the strong kick's foot lagged ~4 cm at ~1.2 m/s).
  double foot_lag_s = 0.035;
  /// The strike point reaches the contact speed this far before the contact [m], [0, 0.1].
  double cruise_before_contact_m = 0.01;
  /// With distance control, the strike point rises this much per metre it travels along the
  /// kick direction past the contact plane [m/m], 0 (level, as the curve is planned) or [1, 4]
  /// (KickPlan::lift_slope). A level toe meets the rolling ball's back, which moves up at the
  /// ball's speed: the toe's friction (μ 1) pulls it down, and the ball, wedged between toe and
  /// carpet, is pressed with a mean 9.5-20 N (0.35-0.7 m/s, for 46-138 ms) where it needs
  /// ~0.5 N, and rolls off with the toe's sideways speed (8-18.5 deg off). A toe that rises
  /// faster than that point (slope > 1; 1.2 leaves a margin) turns the friction upward: a mean
  /// 0.9-3.1 N, and the ball leaves along the face (0.5-2.9 deg).
  double lift_slope = 1.2;
  void Validate() const;
};

/// The face of the foot that meets the ball (KickPlan::face_normal_rad): the kick's launch
/// efficiency and spin differ between them, so each has its own table.
enum class StrikeFace : int { kToe = 0, kInside, kOutside, kHeel };
inline constexpr int kNumStrikeFaces = 4;

constexpr const char* StrikeFaceName(StrikeFace f) noexcept {
  switch (f) {
    case StrikeFace::kToe: return "toe";
    case StrikeFace::kInside: return "inside";
    case StrikeFace::kOutside: return "outside";
    case StrikeFace::kHeel: return "heel";
  }
  return "unknown";
}

/// The face whose outward normal in the sole frame is nearest `face_normal_rad` (0 toe, π heel,
/// +π/2 the sole's left side): the left side is the left foot's outside and the right foot's inside.
StrikeFace StrikeFaceFor(double face_normal_rad, bool kick_left) noexcept;

/// One strength's and face's calibration: launch speed over foot speed, and the rolling fraction κ.
struct KickDistanceTable {
  static constexpr int kMaxPoints = 24;
  int count = 0;  ///< points in use, 0 (none) or [2, kMaxPoints]
  std::array<double, kMaxPoints> foot_speed_mps{};    ///< increasing
  std::array<double, kMaxPoints> launch_speed_mps{};  ///< non-decreasing
  double roll_fraction = 1.0;           ///< κ, rolling speed / launch speed, (0, 1.5]
  double direction_spread_deg = 0.0;    ///< measured, for the behaviour (median |error|)
  double distance_spread = 0.0;         ///< measured relative rest-distance spread (median |D/D_model − 1|)
};

/// The limit a requested distance ran into (JointCommand, kick_sim's summary).
enum class DistanceLimit : int {
  kNone = 0,   ///< the requested distance is within the kick's range
  kLongest,    ///< beyond the range: the longest kick
  kShortest,   ///< closer than the shortest controllable kick: the shortest one
  kUncontrolled,  ///< no calibration (or a fixed foot speed): the kick's speed is not chosen by distance
};

constexpr const char* DistanceLimitName(DistanceLimit l) noexcept {
  switch (l) {
    case DistanceLimit::kNone: return "none";
    case DistanceLimit::kLongest: return "longest";
    case DistanceLimit::kShortest: return "shortest";
    case DistanceLimit::kUncontrolled: return "uncontrolled";
  }
  return "unknown";
}

/// The calibrated model (empty: no distance control). Queries are noexcept and allocation-free.
class KickDistanceModel {
 public:
  KickDistanceModel() = default;
  /// Reads models/kick_distance.yaml (std::runtime_error naming the file and the bad key).
  static KickDistanceModel Load(const std::string& path);
  /// The same from YAML text; `source_name` appears in error messages.
  static KickDistanceModel Parse(const std::string& yaml_text, const std::string& source_name);

  bool empty() const noexcept;
  bool has(bool strong, StrikeFace face) const noexcept { return table(strong, face).count >= 2; }
  const KickDistanceTable& table(bool strong, StrikeFace face) const noexcept {
    return tables_[strong ? 1 : 0][static_cast<std::size_t>(face)];
  }
  /// The carpet's rolling deceleration a [m/s²].
  double rolling_deceleration_m_s2() const noexcept { return rolling_deceleration_; }

  /// D = (κ·v_b)² / (2a) [m] for launch speed v_b [m/s].
  double RestDistance(double launch_speed_mps, bool strong, StrikeFace face) const noexcept;
  /// v_b = L(v_f), linear between the table's points, clamped to its ends [m/s].
  double LaunchSpeed(double foot_speed_mps, bool strong, StrikeFace face) const noexcept;
  /// The expected rest distance for foot speed v_f [m].
  double Distance(double foot_speed_mps, bool strong, StrikeFace face) const noexcept;
  /// The foot speed whose expected rest distance is `distance_m`, within the table's range;
  /// `limit` says when the distance lay outside it (and the nearest end was taken).
  double FootSpeedFor(double distance_m, bool strong, StrikeFace face, DistanceLimit* limit) const noexcept;
  /// The distances of the table's slowest and fastest foot speed [m].
  double MinDistance(bool strong, StrikeFace face) const noexcept;
  double MaxDistance(bool strong, StrikeFace face) const noexcept;
  /// The longest expected rest distance of any face of a strength [m] (0 without tables).
  double LongestDistance(bool strong) const noexcept;

 private:
  std::array<std::array<KickDistanceTable, kNumStrikeFaces>, 2> tables_{};  ///< [strong][face]
  double rolling_deceleration_ = 0.13;
};

}  // namespace naokick

#pragma once
/// @file kick_distance.h
/// How far a kick sends the ball, and how fast the foot must meet it for a requested distance.
///
/// The model has two stages (docs/method.md, "Distance control"):
///   1. kick: the time law's speed command along the kick direction, v_f (the joints cap it
///      sample by sample), gives the ball's launch speed v_b = L(v_f), a monotone table measured
///      in kick_sim per strength, face and kick bearing (tools/calibrate_distance.py writes it to
///      models/kick_distance.yaml with its provenance);
///   2. ball: a ball launched at v_b rolls, once its slip has ended, at κ·v_b and slows at the
///      carpet's constant rolling deceleration a, so it rests after D = (κ·v_b)² / (2a).
/// The inverse, D → v_b → v_f, sets the speed the kick's time law drives the foot through the
/// ball (KickPlanner::Time).

#include <array>
#include <limits>
#include <string>

namespace naokick {

/// Parameters of the distance control that are not calibration data.
struct KickDistanceConfig {
  /// Fixed speed command of the time law for every kick [m/s] (the joints cap it sample by
  /// sample), 0 (by the model and the requested distance) or [0.05, 3]: what
  /// tools/calibrate_distance.py sweeps.
  double foot_speed_mps = 0.0;
  /// How long the kicking foot lags its command at kick speed [s], [0, 0.2]: the time law keeps
  /// the commanded speed for this long past the contact (plus 5 mm) before it slows down, so the
  /// real foot still meets the ball at speed (the strong kick's foot lagged ~4 cm at ~1.2 m/s).
  double foot_lag_s = 0.035;
  /// The strike point reaches the contact speed this far before the contact [m], [0, 0.1].
  double cruise_before_contact_m = 0.01;
  /// With distance control, the precise kick's strike point rises this much per metre it travels along the
  /// kick direction past the contact plane [m/m], 0 (level, as the curve is planned) or [1, 4]
  /// (KickPlan::lift_slope). A level toe meets the rolling ball's back, which moves up at the
  /// ball's speed: the toe's friction (μ 1) pulls it down, and the ball, wedged between toe and
  /// carpet, is pressed with a mean 9.5-20 N (0.35-0.7 m/s, for 46-138 ms) where it needs
  /// ~0.5 N, and rolls off with the toe's sideways speed (8-18.5 deg off). A toe that rises
  /// faster than that point (slope > 1; 1.2 leaves a margin) turns the friction upward: a mean
  /// 0.9-3.1 N, and the ball leaves along the face (0.5-2.9 deg).
  double lift_slope = 1.2;
  /// The same for the strong kick [m/m], 0 or [1, 4]: level by default. The rise costs launch
  /// speed (straight ahead, the speed command 0.85 m/s: rising, launch 0.81 m/s; level, 1.33
  /// m/s), and the strong kick serves the long kicks, whose fast toe wedges the ball only briefly
  /// (level, strong: 8.5-9.7° off at 0.7 m/s, 2.4-3.9° at 1.2 m/s), while the precise kick serves
  /// the short ones, which the level toe sends 15° off at 0.5 m/s.
  double strong_lift_slope = 0.0;
  /// The slope for a kick of this strength [m/m].
  double LiftSlope(bool strong) const noexcept { return strong ? strong_lift_slope : lift_slope; }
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

/// One calibrated kick: a strength, a face and (usually) the kick direction it was measured at,
/// with its launch speed over foot speed and the rolling fraction κ. How a foot meets the ball
/// differs with the direction even for one face (the toe straight ahead and at 30°, the inside at
/// 45° and at 90°), so tools/calibrate_distance.py measures one table per calibrated bearing.
struct KickDistanceTable {
  static constexpr int kMaxPoints = 24;
  bool strong = false;                  ///< the strong kick's table (else the precise one's)
  StrikeFace face = StrikeFace::kToe;
  bool any_bearing = true;              ///< measured over all bearings: used where no bearing's table is near
  double bearing_rad = 0.0;             ///< the kick direction it was measured at (robot frame), when !any_bearing
  int count = 0;  ///< points in use, 0 (none) or [2, kMaxPoints]
  std::array<double, kMaxPoints> foot_speed_mps{};    ///< increasing
  std::array<double, kMaxPoints> launch_speed_mps{};  ///< non-decreasing
  double roll_fraction = 1.0;           ///< κ, rolling speed / launch speed, (0, 1.5]
  double direction_spread_deg = 0.0;    ///< measured, for the behaviour (median |error|)
  double distance_spread = 0.0;         ///< measured relative rest-distance spread (median |D/D_model − 1|)
  /// The kick's measured direction bias [deg] (ball direction − target direction, counter-clockwise
  /// positive): per point the median signed error of the point's runs, taken at the runs' mean
  /// ball offset (bias_reference_u_m, bias_reference_v_m) [m] from the geometric placement (u along
  /// the target direction, v to its left: KickPlanner::BiasTrimFor's frame), and one gradient over
  /// that offset [deg/m], [−kMaxBiasGradientDegPerM, kMaxBiasGradientDegPerM], the least-squares
  /// slope of the runs' errors within the points; all 0 where not measured. It changes with the
  /// speed (in models/kick_distance.yaml straight ahead the toe's 0.3–1.3° at 0.25–0.5 m/s, 3.4–3.8°
  /// at 0.8–0.9 m/s; at 30° +3.9° at 0.35 m/s, −2.2° at 0.9 m/s) and with where the ball lies (at ±60° about 1.1°/cm
  /// across the kick). The planner turns the face against it (AimConfig::correct_bias).
  static constexpr double kMaxBiasGradientDegPerM = 500.0;
  std::array<double, kMaxPoints> direction_bias_deg{};
  double bias_gradient_u_deg_per_m = 0.0;
  double bias_gradient_v_deg_per_m = 0.0;
  double bias_reference_u_m = 0.0;
  double bias_reference_v_m = 0.0;
  /// The largest distance of a calibration run's offset from the reference [m], [0, 0.2] (0: not
  /// given, no limit): the gradient was measured within it, and a ball further away is taken at
  /// that distance in its direction (the gradient is not extrapolated: at −60° a ball 4.5 cm from
  /// the reference, outside the runs' 2 cm, was turned 6.6° by the extrapolated gradient and went
  /// 23° off, against 3.9° untrimmed).
  double bias_radius_m = 0.0;
  /// The bias at speed command v_f [deg], linear between the points and clamped to the ends, for a
  /// ball at (ball_u_m, ball_v_m) from the geometric placement (non-finite: at the reference).
  double DirectionBias(double speed_mps, double ball_u_m, double ball_v_m) const noexcept;
  /// Where along the kick the ball lies changes the launch: L(v_f, u) = L(v_f)·clamp(1 + g·(u − u0),
  /// kMinLaunchFactor, kMaxLaunchFactor), u the ball's offset along the kick direction from the
  /// geometric placement (KickPlanner::BallAlongKick) [m]. g [1/m], [−40, 40]: the calibration's
  /// least-squares slope of launch / L(v_f) − 1 over u; u0 [m], [−0.2, 0.2]: its runs' mean u
  /// (0 and 0: no dependence). Measured: straight ahead the toe −4/m, at ±90° the outside −13/m.
  double launch_gain_per_m = 0.0;
  double reference_u_m = 0.0;
  static constexpr double kMinLaunchFactor = 0.5;
  static constexpr double kMaxLaunchFactor = 1.5;
  /// The factor on L for a ball at `ball_u_m` (1 for a non-finite one: at the reference).
  double LaunchFactor(double ball_u_m) const noexcept;
};

/// The tables a kick of one strength, face and direction uses: the calibrated bearings of that
/// strength and face on either side of it, weighted linearly in angle (w_hi on `hi`), or the
/// nearest one alone, or the bearing-free table (lo only, w_hi 0); lo == nullptr: none.
struct KickDistanceBlend {
  const KickDistanceTable* lo = nullptr;
  const KickDistanceTable* hi = nullptr;
  double w_hi = 0.0;
  bool valid() const noexcept { return lo != nullptr; }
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
/// Every query takes the kick direction `bearing_rad` (atan2 of target − ball in the robot frame)
/// and blends the tables of the calibrated bearings around it (Select).
class KickDistanceModel {
 public:
  /// A ball offset for the queries below that means "at each table's reference u0" (factor 1).
  static constexpr double kAtReference = std::numeric_limits<double>::quiet_NaN();
  static constexpr int kMaxTables = 128;
  /// Two calibrated bearings further apart than this are not blended: the nearer alone is used [rad].
  static constexpr double kMaxBlendSpanRad = 0.79;   // 45°: calibrations every 15° or 30°, one missing
  /// The nearest calibrated bearing is used alone only this close [rad]; further away, no table.
  static constexpr double kMaxNearestRad = 0.35;     // 20°

  KickDistanceModel() = default;
  /// Reads models/kick_distance.yaml (std::runtime_error naming the file and the bad key).
  static KickDistanceModel Load(const std::string& path);
  /// The same from YAML text; `source_name` appears in error messages.
  static KickDistanceModel Parse(const std::string& yaml_text, const std::string& source_name);

  bool empty() const noexcept { return count_ == 0; }
  int size() const noexcept { return count_; }
  const KickDistanceTable& table(int i) const noexcept { return tables_[static_cast<std::size_t>(i)]; }
  /// The carpet's rolling deceleration a [m/s²].
  double rolling_deceleration_m_s2() const noexcept { return rolling_deceleration_; }

  /// The tables for a kick of this strength and face towards `bearing_rad` (see KickDistanceBlend).
  KickDistanceBlend Select(bool strong, StrikeFace face, double bearing_rad) const noexcept;
  bool has(bool strong, StrikeFace face, double bearing_rad) const noexcept { return Select(strong, face, bearing_rad).valid(); }

  /// D = (κ·v_b)² / (2a) [m] for launch speed v_b [m/s] and one table's κ.
  double RestDistance(const KickDistanceTable& t, double launch_speed_mps) const noexcept;
  /// v_b = L(v_f), linear between the table's points, clamped to its ends [m/s].
  static double LaunchSpeed(const KickDistanceTable& t, double foot_speed_mps) noexcept;
  /// The expected rest distance for foot speed v_f [m]: the blend of the tables' D(v_f), each with
  /// its launch scaled for a ball `ball_u_m` along the kick from the geometric placement
  /// (KickDistanceTable::LaunchFactor).
  double Distance(double foot_speed_mps, bool strong, StrikeFace face, double bearing_rad,
                  double ball_u_m = kAtReference) const noexcept;
  /// The foot speed whose expected rest distance is `distance_m`: the blended D(v) (Distance())
  /// inverted by bisection, clamped to the tables' speeds, so Distance(FootSpeedFor(D)) = D
  /// wherever the blend reaches D. `limit` says when the distance lay outside the blended range
  /// [MinDistance, MaxDistance] (and the nearest end was taken); kUncontrolled without a table.
  double FootSpeedFor(double distance_m, bool strong, StrikeFace face, double bearing_rad,
                      DistanceLimit* limit, double ball_u_m = kAtReference) const noexcept;
  /// The blended distances of the tables' slowest and fastest foot speeds [m] (0 without a table).
  double MinDistance(bool strong, StrikeFace face, double bearing_rad, double ball_u_m = kAtReference) const noexcept;
  double MaxDistance(bool strong, StrikeFace face, double bearing_rad, double ball_u_m = kAtReference) const noexcept;
  /// The blended measured spreads (median |direction error| [deg], median |D/D_model − 1|).
  double DirectionSpread(bool strong, StrikeFace face, double bearing_rad) const noexcept;
  double DistanceSpread(bool strong, StrikeFace face, double bearing_rad) const noexcept;
  /// The blended measured direction bias at speed command v_f [deg] for a ball at (ball_u_m,
  /// ball_v_m) from the geometric placement (KickDistanceTable::DirectionBias; 0 without a table).
  double DirectionBias(double foot_speed_mps, bool strong, StrikeFace face, double bearing_rad,
                       double ball_u_m = kAtReference, double ball_v_m = kAtReference) const noexcept;
  /// The longest expected rest distance of any face of a strength towards `bearing_rad` [m] (0 without tables).
  double LongestDistance(bool strong, double bearing_rad) const noexcept;
  /// The shortest expected rest distance of any face of a strength towards `bearing_rad` [m] (0 without tables).
  double ShortestDistance(bool strong, double bearing_rad) const noexcept;

 private:
  /// f of the blend's tables, weighted as the blend says (0 for an empty blend).
  template <typename F>
  static double Blended(const KickDistanceBlend& b, F f) noexcept {
    if (!b.valid()) return 0.0;
    const double lo = f(*b.lo);
    return b.hi == nullptr ? lo : lo + b.w_hi * (f(*b.hi) - lo);
  }
  double TableDistance(const KickDistanceTable& t, double foot_speed_mps, double ball_u_m) const noexcept;
  /// The distances of a table's slowest and fastest foot speed [m].
  double TableMinDistance(const KickDistanceTable& t, double ball_u_m) const noexcept {
    return TableDistance(t, t.foot_speed_mps[0], ball_u_m);
  }
  double TableMaxDistance(const KickDistanceTable& t, double ball_u_m) const noexcept {
    return TableDistance(t, t.foot_speed_mps[static_cast<std::size_t>(t.count - 1)], ball_u_m);
  }
  std::array<KickDistanceTable, kMaxTables> tables_{};
  int count_ = 0;
  double rolling_deceleration_ = 0.13;
};

}  // namespace naokick

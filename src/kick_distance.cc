#include "naokick/kick_distance.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "config_check.h"

namespace naokick {
namespace {

[[noreturn]] void Bad(const std::string& source, const std::string& key, const std::string& what) {
  throw std::runtime_error("distance model '" + source + "': " + key + " " + what);
}

double Number(const YAML::Node& n, const std::string& source, const std::string& key, double lo, double hi) {
  if (!n || !n.IsScalar()) Bad(source, key, "is missing or not a number");
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    Bad(source, key, "is not a number");
  }
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream m;
    m << "= " << v << " is out of range; accepted: [" << lo << ", " << hi << "]";
    Bad(source, key, m.str());
  }
  return v;
}

std::vector<double> Numbers(const YAML::Node& n, const std::string& source, const std::string& key) {
  if (!n || !n.IsSequence()) Bad(source, key, "is missing or not a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(Number(n[i], source, key + "[" + std::to_string(i) + "]", 0.0, 10.0));
  }
  return out;
}

void ReadTable(const YAML::Node& n, const std::string& source, const std::string& name, KickDistanceTable* t) {
  if (!n.IsMap()) Bad(source, name, "is not a map");
  // a misspelt key would silently drop what it holds (e.g. the bias's radius: then unbounded)
  static constexpr std::array<const char*, 12> kKeys = {
      "bearing_deg",      "foot_speed_mps",    "launch_speed_mps",        "roll_fraction",
      "direction_spread_deg", "direction_bias_deg", "bias_gradient_deg_per_m", "bias_reference_uv_m",
      "bias_radius_m",    "distance_spread",   "launch_gain_per_m",       "reference_u_m"};
  for (const auto& kv : n) {
    const std::string key = kv.first.as<std::string>();
    if (std::none_of(kKeys.begin(), kKeys.end(), [&key](const char* k) { return key == k; })) {
      std::string accepted;
      for (const char* k : kKeys) accepted += (accepted.empty() ? "" : ", ") + std::string(k);
      Bad(source, name + "." + key, "is not a table key; accepted: " + accepted);
    }
  }
  const std::vector<double> foot = Numbers(n["foot_speed_mps"], source, name + ".foot_speed_mps");
  const std::vector<double> launch = Numbers(n["launch_speed_mps"], source, name + ".launch_speed_mps");
  if (foot.size() != launch.size()) Bad(source, name, "foot_speed_mps and launch_speed_mps differ in length");
  if (foot.size() < 2 || foot.size() > static_cast<std::size_t>(KickDistanceTable::kMaxPoints)) {
    Bad(source, name + ".foot_speed_mps", "needs 2.." + std::to_string(KickDistanceTable::kMaxPoints) + " points");
  }
  for (std::size_t i = 1; i < foot.size(); ++i) {
    if (!(foot[i] > foot[i - 1])) Bad(source, name + ".foot_speed_mps", "must increase");
    if (launch[i] < launch[i - 1]) Bad(source, name + ".launch_speed_mps", "must not decrease");
  }
  t->count = static_cast<int>(foot.size());
  std::copy(foot.begin(), foot.end(), t->foot_speed_mps.begin());
  std::copy(launch.begin(), launch.end(), t->launch_speed_mps.begin());
  t->roll_fraction = Number(n["roll_fraction"], source, name + ".roll_fraction", 0.05, 1.5);
  t->direction_spread_deg = n["direction_spread_deg"] ? Number(n["direction_spread_deg"], source, name + ".direction_spread_deg", 0.0, 180.0) : 0.0;
  t->direction_bias_deg.fill(0.0);
  if (n["direction_bias_deg"]) {
    const YAML::Node b = n["direction_bias_deg"];
    if (!b.IsSequence() || b.size() != foot.size()) Bad(source, name + ".direction_bias_deg", "is not a list as long as foot_speed_mps");
    for (std::size_t i = 0; i < b.size(); ++i) {
      t->direction_bias_deg[i] = Number(b[i], source, name + ".direction_bias_deg[" + std::to_string(i) + "]", -30.0, 30.0);
    }
  }
  // (u, v) pairs: the bias's gradient [deg/m] and reference [m]
  const auto pair = [&](const char* key, double limit, double* u, double* v) {
    *u = *v = 0.0;
    const YAML::Node p = n[key];
    if (!p) return;
    if (!p.IsSequence() || p.size() != 2) Bad(source, name + "." + key, "is not a list of two numbers [u, v]");
    *u = Number(p[0], source, name + "." + key + "[0]", -limit, limit);
    *v = Number(p[1], source, name + "." + key + "[1]", -limit, limit);
  };
  pair("bias_gradient_deg_per_m", KickDistanceTable::kMaxBiasGradientDegPerM, &t->bias_gradient_u_deg_per_m,
       &t->bias_gradient_v_deg_per_m);
  pair("bias_reference_uv_m", 0.2, &t->bias_reference_u_m, &t->bias_reference_v_m);
  t->bias_radius_m = n["bias_radius_m"] ? Number(n["bias_radius_m"], source, name + ".bias_radius_m", 0.0, 0.2) : 0.0;
  t->distance_spread = n["distance_spread"] ? Number(n["distance_spread"], source, name + ".distance_spread", 0.0, 10.0) : 0.0;
  t->launch_gain_per_m = n["launch_gain_per_m"] ? Number(n["launch_gain_per_m"], source, name + ".launch_gain_per_m", -40.0, 40.0) : 0.0;
  t->reference_u_m = n["reference_u_m"] ? Number(n["reference_u_m"], source, name + ".reference_u_m", -0.2, 0.2) : 0.0;
  t->any_bearing = !n["bearing_deg"];
  // a bias is signed: a kick towards −b is the mirror of one towards b, so it belongs to a bearing
  if (t->any_bearing && (n["direction_bias_deg"] || n["bias_gradient_deg_per_m"])) {
    Bad(source, name, "has a direction bias but no bearing_deg: the bias changes sign with the bearing");
  }
  if (!t->any_bearing) t->bearing_rad = Number(n["bearing_deg"], source, name + ".bearing_deg", -180.0, 180.0) * M_PI / 180.0;
}

double Lerp(double a, double b, double w) noexcept { return a + w * (b - a); }

// y(v_f) of one of the table's per-point columns, linear between the points, clamped to the ends
// (0 for a table without points or a non-finite speed).
double OverFootSpeed(const KickDistanceTable& t, const std::array<double, KickDistanceTable::kMaxPoints>& y,
                     double foot_speed_mps) noexcept {
  if (t.count < 2 || !std::isfinite(foot_speed_mps)) return 0.0;
  const auto n = static_cast<std::size_t>(t.count);
  if (foot_speed_mps <= t.foot_speed_mps[0]) return y[0];
  if (foot_speed_mps >= t.foot_speed_mps[n - 1]) return y[n - 1];
  std::size_t i = 1;
  while (t.foot_speed_mps[i] < foot_speed_mps) ++i;
  const double w = (foot_speed_mps - t.foot_speed_mps[i - 1]) / (t.foot_speed_mps[i] - t.foot_speed_mps[i - 1]);
  return Lerp(y[i - 1], y[i], w);
}

}  // namespace

void KickDistanceConfig::Validate() const {
  detail::Require(std::isfinite(foot_speed_mps) && (foot_speed_mps == 0.0 || (foot_speed_mps >= 0.05 && foot_speed_mps <= 3.0)),
          "distance.foot_speed_mps", foot_speed_mps, "0 (by the model) or [0.05, 3] m/s");
  detail::Require(std::isfinite(foot_lag_s) && foot_lag_s >= 0.0 && foot_lag_s <= 0.2, "distance.foot_lag_s", foot_lag_s, "[0, 0.2] s");
  detail::Require(std::isfinite(cruise_before_contact_m) && cruise_before_contact_m >= 0.0 && cruise_before_contact_m <= 0.1,
          "distance.cruise_before_contact_m", cruise_before_contact_m, "[0, 0.1] m");
  detail::Require(std::isfinite(lift_slope) && (lift_slope == 0.0 || (lift_slope >= 1.0 && lift_slope <= 4.0)),
                  "distance.lift_slope", lift_slope, "0 (level) or [1, 4] m/m");
  detail::Require(std::isfinite(strong_lift_slope) && (strong_lift_slope == 0.0 || (strong_lift_slope >= 1.0 && strong_lift_slope <= 4.0)),
                  "distance.strong_lift_slope", strong_lift_slope, "0 (level) or [1, 4] m/m");
}

KickDistanceModel KickDistanceModel::Load(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  if (!file || !(text << file.rdbuf())) throw std::runtime_error("distance model '" + path + "': cannot be read");
  return Parse(text.str(), path);
}

KickDistanceModel KickDistanceModel::Parse(const std::string& yaml_text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("distance model '" + source_name + "': " + e.what());
  }
  if (!root.IsMap()) throw std::runtime_error("distance model '" + source_name + "' is not a YAML map");
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (k != "provenance" && k != "ball" && k != "precise" && k != "strong") Bad(source_name, k, "is not a known key (provenance, ball, precise, strong)");
  }
  KickDistanceModel m;
  const YAML::Node ball = root["ball"];
  if (!ball || !ball.IsMap()) Bad(source_name, "ball", "is missing or not a map");
  m.rolling_deceleration_ = Number(ball["rolling_deceleration_m_s2"], source_name, "ball.rolling_deceleration_m_s2", 0.01, 5.0);
  for (int strong = 0; strong < 2; ++strong) {
    const char* mode = strong ? "strong" : "precise";
    const YAML::Node n = root[mode];
    if (!n) continue;  // a strength without calibration
    if (!n.IsMap()) Bad(source_name, mode, "is not a map");
    for (const auto& kv : n) {
      const std::string face = kv.first.as<std::string>();
      const std::string name = std::string(mode) + "." + face;
      int f = 0;
      while (f < kNumStrikeFaces && face != StrikeFaceName(static_cast<StrikeFace>(f))) ++f;
      if (f == kNumStrikeFaces) Bad(source_name, name, "is not a face (toe, inside, outside, heel)");
      // a map: one table for every bearing; a list: one table per calibrated bearing
      const bool list = kv.second.IsSequence();
      const std::size_t entries = list ? kv.second.size() : 1;
      for (std::size_t i = 0; i < entries; ++i) {
        const std::string entry = list ? name + "[" + std::to_string(i) + "]" : name;
        if (m.count_ >= kMaxTables) Bad(source_name, entry, "exceeds " + std::to_string(kMaxTables) + " tables");
        KickDistanceTable& t = m.tables_[static_cast<std::size_t>(m.count_)];
        ReadTable(list ? kv.second[i] : kv.second, source_name, entry, &t);
        if (list && t.any_bearing) Bad(source_name, entry + ".bearing_deg", "is missing (a list holds one table per bearing)");
        t.strong = strong != 0;
        t.face = static_cast<StrikeFace>(f);
        ++m.count_;
      }
    }
  }
  return m;
}

KickDistanceBlend KickDistanceModel::Select(bool strong, StrikeFace face, double bearing_rad) const noexcept {
  KickDistanceBlend out;
  if (!std::isfinite(bearing_rad)) return out;
  const KickDistanceTable* below = nullptr;  // nearest calibrated bearing at or clockwise of the kick's
  const KickDistanceTable* above = nullptr;  // nearest counter-clockwise of it
  const KickDistanceTable* any = nullptr;
  double d_below = -1e9, d_above = 1e9;
  for (int i = 0; i < count_; ++i) {
    const KickDistanceTable& t = tables_[static_cast<std::size_t>(i)];
    if (t.strong != strong || t.face != face) continue;
    if (t.any_bearing) {
      any = &t;
      continue;
    }
    const double d = std::remainder(t.bearing_rad - bearing_rad, 2.0 * M_PI);  // (−π, π]
    if (d <= 0.0 && d > d_below) {
      d_below = d;
      below = &t;
    }
    if (d > 0.0 && d < d_above) {
      d_above = d;
      above = &t;
    }
  }
  if (below != nullptr && above != nullptr && d_above - d_below <= kMaxBlendSpanRad) {
    out.lo = below;
    out.hi = above;
    out.w_hi = -d_below / (d_above - d_below);
    return out;
  }
  const KickDistanceTable* nearest = -d_below <= d_above ? below : above;
  if (nearest == nullptr) nearest = below != nullptr ? below : above;
  if (nearest != nullptr && std::abs(std::remainder(nearest->bearing_rad - bearing_rad, 2.0 * M_PI)) <= kMaxNearestRad) {
    out.lo = nearest;
    return out;
  }
  out.lo = any;
  return out;
}

double KickDistanceModel::RestDistance(const KickDistanceTable& t, double launch_speed_mps) const noexcept {
  const double v = t.roll_fraction * std::max(0.0, launch_speed_mps);
  return v * v / (2.0 * rolling_deceleration_);
}

double KickDistanceModel::LaunchSpeed(const KickDistanceTable& t, double foot_speed_mps) noexcept {
  return OverFootSpeed(t, t.launch_speed_mps, foot_speed_mps);
}

double KickDistanceTable::DirectionBias(double speed_mps, double ball_u_m, double ball_v_m) const noexcept {
  double du = std::isfinite(ball_u_m) ? ball_u_m - bias_reference_u_m : 0.0;
  double dv = std::isfinite(ball_v_m) ? ball_v_m - bias_reference_v_m : 0.0;
  const double r = std::hypot(du, dv);
  if (bias_radius_m > 0.0 && r > bias_radius_m) {  // (not extrapolated beyond the runs)
    du *= bias_radius_m / r;
    dv *= bias_radius_m / r;
  }
  return OverFootSpeed(*this, direction_bias_deg, speed_mps) + bias_gradient_u_deg_per_m * du + bias_gradient_v_deg_per_m * dv;
}

double KickDistanceTable::LaunchFactor(double ball_u_m) const noexcept {
  if (!std::isfinite(ball_u_m)) return 1.0;
  return std::clamp(1.0 + launch_gain_per_m * (ball_u_m - reference_u_m), kMinLaunchFactor, kMaxLaunchFactor);
}

double KickDistanceModel::TableDistance(const KickDistanceTable& t, double foot_speed_mps, double ball_u_m) const noexcept {
  return RestDistance(t, LaunchSpeed(t, foot_speed_mps) * t.LaunchFactor(ball_u_m));
}

double KickDistanceModel::Distance(double foot_speed_mps, bool strong, StrikeFace face, double bearing_rad,
                                   double ball_u_m) const noexcept {
  return Blended(Select(strong, face, bearing_rad),
                 [&](const KickDistanceTable& t) { return TableDistance(t, foot_speed_mps, ball_u_m); });
}

double KickDistanceModel::MinDistance(bool strong, StrikeFace face, double bearing_rad, double ball_u_m) const noexcept {
  return Blended(Select(strong, face, bearing_rad), [&](const KickDistanceTable& t) { return TableMinDistance(t, ball_u_m); });
}

double KickDistanceModel::MaxDistance(bool strong, StrikeFace face, double bearing_rad, double ball_u_m) const noexcept {
  return Blended(Select(strong, face, bearing_rad), [&](const KickDistanceTable& t) { return TableMaxDistance(t, ball_u_m); });
}

double KickDistanceModel::DirectionSpread(bool strong, StrikeFace face, double bearing_rad) const noexcept {
  return Blended(Select(strong, face, bearing_rad), [](const KickDistanceTable& t) { return t.direction_spread_deg; });
}

double KickDistanceModel::DistanceSpread(bool strong, StrikeFace face, double bearing_rad) const noexcept {
  return Blended(Select(strong, face, bearing_rad), [](const KickDistanceTable& t) { return t.distance_spread; });
}

double KickDistanceModel::DirectionBias(double foot_speed_mps, bool strong, StrikeFace face, double bearing_rad,
                                        double ball_u_m, double ball_v_m) const noexcept {
  return Blended(Select(strong, face, bearing_rad),
                 [&](const KickDistanceTable& t) { return t.DirectionBias(foot_speed_mps, ball_u_m, ball_v_m); });
}

double KickDistanceModel::LongestDistance(bool strong, double bearing_rad) const noexcept {
  double d = 0.0;
  for (int f = 0; f < kNumStrikeFaces; ++f) d = std::max(d, MaxDistance(strong, static_cast<StrikeFace>(f), bearing_rad));
  return d;
}

double KickDistanceModel::ShortestDistance(bool strong, double bearing_rad) const noexcept {
  double d = 0.0;
  for (int f = 0; f < kNumStrikeFaces; ++f) {
    const double face_min = MinDistance(strong, static_cast<StrikeFace>(f), bearing_rad);  // 0: no table
    if (face_min > 0.0 && (d == 0.0 || face_min < d)) d = face_min;
  }
  return d;
}

StrikeFace StrikeFaceFor(double face_normal_rad, bool kick_left) noexcept {
  const double a = std::remainder(face_normal_rad, 2.0 * M_PI);
  if (std::abs(a) <= M_PI / 4.0) return StrikeFace::kToe;
  if (std::abs(a) >= 3.0 * M_PI / 4.0) return StrikeFace::kHeel;
  const bool left_side = a > 0.0;
  return left_side == kick_left ? StrikeFace::kOutside : StrikeFace::kInside;
}

double KickDistanceModel::FootSpeedFor(double distance_m, bool strong, StrikeFace face, double bearing_rad,
                                       DistanceLimit* limit, double ball_u_m) const noexcept {
  const KickDistanceBlend b = Select(strong, face, bearing_rad);
  DistanceLimit l = DistanceLimit::kNone;
  double v = 0.0;
  if (!b.valid() || !std::isfinite(distance_m)) {
    l = DistanceLimit::kUncontrolled;
  } else {
    // the blended D(v) inverted (bisection: each table's D(v) is non-decreasing and flat beyond
    // its ends, so the blend is too), so that Distance(FootSpeedFor(D)) = D within the range.
    // (Blending the tables' inverses instead let a neighbour that cannot reach D push its
    // largest speed into the blend: 1.80 m at 2.5° was planned to go 2.53 m.)
    const KickDistanceTable& lo_t = *b.lo;
    const KickDistanceTable& hi_t = b.hi != nullptr ? *b.hi : *b.lo;
    const auto at = [&](double speed) {
      return Blended(b, [&](const KickDistanceTable& t) { return TableDistance(t, speed, ball_u_m); });
    };
    double lo = std::min(lo_t.foot_speed_mps[0], hi_t.foot_speed_mps[0]);
    double hi = std::max(lo_t.foot_speed_mps[static_cast<std::size_t>(lo_t.count - 1)],
                         hi_t.foot_speed_mps[static_cast<std::size_t>(hi_t.count - 1)]);
    if (distance_m <= at(lo)) {
      v = lo;
    } else if (distance_m >= at(hi)) {
      v = hi;
    } else {
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (at(mid) < distance_m ? lo : hi) = mid;
      }
      v = hi;
    }
    // outside the blended range [MinDistance, MaxDistance]
    if (distance_m > Blended(b, [&](const KickDistanceTable& t) { return TableMaxDistance(t, ball_u_m); }) * (1.0 + 1e-9)) {
      l = DistanceLimit::kLongest;
    } else if (distance_m < Blended(b, [&](const KickDistanceTable& t) { return TableMinDistance(t, ball_u_m); }) * (1.0 - 1e-9)) {
      l = DistanceLimit::kShortest;
    }
  }
  if (limit != nullptr) *limit = l;
  return v;
}

}  // namespace naokick

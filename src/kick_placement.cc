#include "naokick/kick_placement.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

namespace naokick {
namespace {

constexpr double kMaxSizeM = 0.2;
constexpr double kMaxShiftM = 0.1;
constexpr double kMaxFootSpeedMps = 5.0;

void ReadEntries(const YAML::Node& list, const std::string& path, const char* key,
                 std::array<KickRegionEntry, KickRegionTable::kMaxEntries>* out, int* count) {
  *count = 0;
  if (!list) return;
  if (!list.IsSequence()) throw std::runtime_error("region table '" + path + "': '" + key + "' is not a list");
  if (list.size() > static_cast<std::size_t>(KickRegionTable::kMaxEntries)) {
    throw std::runtime_error("region table '" + path + "': '" + key + "' has " + std::to_string(list.size()) +
                             " entries; accepted: at most " + std::to_string(KickRegionTable::kMaxEntries));
  }
  double last = -1e9;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    const std::string where = "region table '" + path + "': " + key + "[" + std::to_string(i) + "]";
    if (!e.IsMap()) throw std::runtime_error(where + " is not a map");
    const auto number = [&](const char* name, double lo, double hi) {
      const YAML::Node v = e[name];
      double x = std::nan("");
      try {
        if (v && v.IsScalar()) x = v.as<double>();
      } catch (const YAML::Exception&) {
      }
      if (!std::isfinite(x) || x < lo || x > hi) {
        throw std::runtime_error(where + "." + name + " is missing or out of range; accepted: [" +
                                 std::to_string(lo) + ", " + std::to_string(hi) + "]");
      }
      return x;
    };
    KickRegionEntry r;
    const double deg = number("bearing_deg", -180.0, 180.0);
    if (deg <= last) throw std::runtime_error(where + ".bearing_deg is not above the one before (sorted, no repeats)");
    last = deg;
    r.bearing_rad = deg * M_PI / 180.0;
    const auto optional = [&](const char* name) { return e[name] ? number(name, -kMaxShiftM, kMaxShiftM) : 0.0; };
    r.shift_u_m = optional("shift_u_m");
    r.shift_v_m = optional("shift_v_m");
    r.back_m = number("back_m", 0.0, kMaxSizeM);
    r.front_m = number("front_m", 0.0, kMaxSizeM);
    r.right_m = number("right_m", 0.0, kMaxSizeM);
    r.left_m = number("left_m", 0.0, kMaxSizeM);
    if (const YAML::Node band = e["foot_speeds_mps"]) {
      double lo = std::nan(""), hi = std::nan("");
      try {
        if (band.IsSequence() && band.size() == 2) {
          lo = band[0].as<double>();
          hi = band[1].as<double>();
        }
      } catch (const YAML::Exception&) {
      }
      if (!(lo > 0.0 && lo <= hi && hi <= kMaxFootSpeedMps)) {
        throw std::runtime_error(where + ".foot_speeds_mps is not a band [lo, hi]; accepted: 0 < lo <= hi <= " +
                                 std::to_string(kMaxFootSpeedMps) + " m/s");
      }
      r.min_foot_speed_mps = lo;
      r.max_foot_speed_mps = hi;
    }
    r.aim_offset_rad = e["aim_offset_deg"] ? number("aim_offset_deg", -30.0, 30.0) * M_PI / 180.0 : 0.0;
    (*out)[static_cast<std::size_t>((*count)++)] = r;
  }
}

}  // namespace

KickRegionTable LoadKickRegionTable(const std::string& yaml_path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("region table '" + yaml_path + "': " + e.what());
  }
  if (!root.IsMap()) throw std::runtime_error("region table '" + yaml_path + "' is not a YAML map");
  KickRegionTable t;
  ReadEntries(root["precise"], yaml_path, "precise", &t.precise, &t.precise_count);
  ReadEntries(root["strong"], yaml_path, "strong", &t.strong, &t.strong_count);
  return t;
}

bool RegionNeighbours(const std::array<KickRegionEntry, KickRegionTable::kMaxEntries>& entries, int count,
                      double bearing_rad, int* lo, int* hi) noexcept {
  if (count < 2 || !std::isfinite(bearing_rad) || lo == nullptr || hi == nullptr) return false;
  const double b = std::remainder(bearing_rad, 2.0 * M_PI);
  int after = 0;
  while (after < count && entries[static_cast<std::size_t>(after)].bearing_rad < b) ++after;
  *hi = after % count;
  *lo = (after + count - 1) % count;
  return true;
}

bool RegionSizeFor(const std::array<KickRegionEntry, KickRegionTable::kMaxEntries>& entries, int count,
                   double bearing_rad, double max_gap_rad, KickRegionEntry* out) noexcept {
  int i_lo = 0, i_hi = 0;
  if (out == nullptr || !RegionNeighbours(entries, count, bearing_rad, &i_lo, &i_hi)) return false;
  const double b = std::remainder(bearing_rad, 2.0 * M_PI);
  // the entries before and after b, cyclically
  const KickRegionEntry& hi = entries[static_cast<std::size_t>(i_hi)];
  const KickRegionEntry& lo = entries[static_cast<std::size_t>(i_lo)];
  const double gap_lo = std::abs(std::remainder(b - lo.bearing_rad, 2.0 * M_PI));
  const double gap_hi = std::abs(std::remainder(hi.bearing_rad - b, 2.0 * M_PI));
  if (gap_hi < 1e-9 || gap_lo < 1e-9) {  // a calibrated bearing (−180° is 180°): its own entry
    *out = gap_hi < 1e-9 ? hi : lo;
    return true;
  }
  if (std::min(gap_lo, gap_hi) > max_gap_rad || gap_lo + gap_hi > 2.0 * max_gap_rad + 1e-9) return false;
  const double w = gap_lo / (gap_lo + gap_hi);  // 0 at lo, 1 at hi
  out->bearing_rad = b;
  out->shift_u_m = (1.0 - w) * lo.shift_u_m + w * hi.shift_u_m;
  out->shift_v_m = (1.0 - w) * lo.shift_v_m + w * hi.shift_v_m;
  out->aim_offset_rad = (1.0 - w) * lo.aim_offset_rad + w * hi.aim_offset_rad;
  const auto none = [](const KickRegionEntry& e) {
    return !(e.back_m > 0.0 && e.front_m > 0.0 && e.right_m > 0.0 && e.left_m > 0.0);
  };
  // the intersection of the two rectangles, u in [u0, u1], v in [v0, v1]
  const double u0 = std::max(lo.shift_u_m - lo.back_m, hi.shift_u_m - hi.back_m);
  const double u1 = std::min(lo.shift_u_m + lo.front_m, hi.shift_u_m + hi.front_m);
  const double v0 = std::max(lo.shift_v_m - lo.right_m, hi.shift_v_m - hi.right_m);
  const double v1 = std::min(lo.shift_v_m + lo.left_m, hi.shift_v_m + hi.left_m);
  const bool same_band = std::abs(lo.min_foot_speed_mps - hi.min_foot_speed_mps) < 1e-9 &&
                         std::abs(lo.max_foot_speed_mps - hi.max_foot_speed_mps) < 1e-9;
  out->min_foot_speed_mps = lo.min_foot_speed_mps;
  out->max_foot_speed_mps = lo.max_foot_speed_mps;
  const bool same_aim = std::abs(lo.aim_offset_rad - hi.aim_offset_rad) < 1e-9;
  if (none(lo) || none(hi) || !same_band || !same_aim || !(u1 > u0) || !(v1 > v0)) {
    out->back_m = out->front_m = out->right_m = out->left_m = 0.0;
    return true;
  }
  // inside the intersection, kMinRegionHalfM (a ball placed within 2 cm) from its sides where it is large enough
  const double iu = std::min(kMinRegionHalfM, 0.5 * (u1 - u0)), iv = std::min(kMinRegionHalfM, 0.5 * (v1 - v0));
  out->shift_u_m = std::clamp(out->shift_u_m, u0 + iu, u1 - iu);
  out->shift_v_m = std::clamp(out->shift_v_m, v0 + iv, v1 - iv);
  out->back_m = out->shift_u_m - u0;
  out->front_m = u1 - out->shift_u_m;
  out->right_m = out->shift_v_m - v0;
  out->left_m = v1 - out->shift_v_m;
  return true;
}

}  // namespace naokick

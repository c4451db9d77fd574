#include "naokick/kick_placement.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

#include "naokick/convex_polygon.h"

namespace naokick {
namespace {

constexpr double kMaxSizeM = 0.2;
constexpr double kMaxVertexM = 0.3;
constexpr double kMaxShiftM = 0.1;
constexpr double kMaxFootSpeedMps = 5.0;

// the region of an entry: region_uv's polygon, or the rectangle of the four sizes about the shift
void ReadRegion(const YAML::Node& e, const std::string& where, const std::function<double(const char*, double, double)>& number,
                KickRegionEntry* r) {
  const bool sizes = e["back_m"] || e["front_m"] || e["right_m"] || e["left_m"];
  const YAML::Node poly = e["region_uv"];
  if (sizes == static_cast<bool>(poly)) {
    throw std::runtime_error(where + " needs one region: region_uv (a polygon) or back_m, front_m, right_m, left_m");
  }
  if (sizes) {
    const double back = number("back_m", 0.0, kMaxSizeM), front = number("front_m", 0.0, kMaxSizeM);
    const double right = number("right_m", 0.0, kMaxSizeM), left = number("left_m", 0.0, kMaxSizeM);
    if (back + front > 0.0 && right + left > 0.0) {
      const Eigen::Vector2d c(r->shift_u_m, r->shift_v_m);
      r->region = {};
      r->region[0] = c + Eigen::Vector2d(-back, -right);
      r->region[1] = c + Eigen::Vector2d(front, -right);
      r->region[2] = c + Eigen::Vector2d(front, left);
      r->region[3] = c + Eigen::Vector2d(-back, left);
      r->region_size = 4;
    }
    return;
  }
  const std::string accepted = "; accepted: an empty list or 3 to " + std::to_string(KickRegionEntry::kMaxVertices) +
                               " vertices [u, v] in [" + std::to_string(-kMaxVertexM) + ", " + std::to_string(kMaxVertexM) +
                               "] m, convex and counter-clockwise";
  if (!poly.IsSequence() || poly.size() > static_cast<std::size_t>(KickRegionEntry::kMaxVertices) ||
      poly.size() == 1 || poly.size() == 2) {
    throw std::runtime_error(where + ".region_uv is not a polygon" + accepted);
  }
  const int n = static_cast<int>(poly.size());
  for (int i = 0; i < n; ++i) {
    double u = std::nan(""), v = std::nan("");
    try {
      const YAML::Node p = poly[static_cast<std::size_t>(i)];
      if (p.IsSequence() && p.size() == 2) {
        u = p[0].as<double>();
        v = p[1].as<double>();
      }
    } catch (const YAML::Exception&) {
    }
    if (!(std::abs(u) <= kMaxVertexM && std::abs(v) <= kMaxVertexM)) {
      throw std::runtime_error(where + ".region_uv[" + std::to_string(i) + "] is not a vertex" + accepted);
    }
    r->region[static_cast<std::size_t>(i)] = Eigen::Vector2d(u, v);
  }
  if (n > 0 && !convex::IsConvexCounterClockwise(r->region.data(), n)) {
    throw std::runtime_error(where + ".region_uv is not convex and counter-clockwise" + accepted);
  }
  r->region_size = n;
}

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
    const std::function<double(const char*, double, double)> number = [&](const char* name, double lo, double hi) {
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
    ReadRegion(e, where, number, &r);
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

namespace {

// removes vertices of the convex polygon v[0, n) one by one, each time the one whose removal loses
// the least area, until at most `max_vertices` remain (the rest: the hull of a subset, inside it)
int Reduce(Eigen::Vector2d* v, int n, int max_vertices) noexcept {
  while (n > max_vertices && n > 3) {
    int best = 0;
    double loss = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = v[(i + n - 1) % n];
      const Eigen::Vector2d& b = v[i];
      const Eigen::Vector2d& c = v[(i + 1) % n];
      const double l = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());  // the triangle cut off
      if (l < loss) {
        loss = l;
        best = i;
      }
    }
    for (int i = best; i + 1 < n; ++i) v[i] = v[i + 1];
    --n;
  }
  return n;
}

// how deep p lies inside the polygon [m] (< 0 outside)
double Depth(const KickRegionEntry& e, const Eigen::Vector2d& p) noexcept {
  return e.region_size >= 3 ? -convex::SignedDistance(e.region.data(), e.region_size, p) : -1.0;
}

// Where `bearing_rad` lies in the table: at a calibrated entry (*own), or between the neighbours
// *lo and *hi, w of the way from lo to hi; false as RegionFor.
bool Bracket(const std::array<KickRegionEntry, KickRegionTable::kMaxEntries>& entries, int count, double bearing_rad,
             double max_gap_rad, const KickRegionEntry** own, const KickRegionEntry** lo, const KickRegionEntry** hi,
             double* w) noexcept {
  int i_lo = 0, i_hi = 0;
  if (!RegionNeighbours(entries, count, bearing_rad, &i_lo, &i_hi)) return false;
  const double b = std::remainder(bearing_rad, 2.0 * M_PI);
  *hi = &entries[static_cast<std::size_t>(i_hi)];
  *lo = &entries[static_cast<std::size_t>(i_lo)];
  const double gap_lo = std::abs(std::remainder(b - (*lo)->bearing_rad, 2.0 * M_PI));
  const double gap_hi = std::abs(std::remainder((*hi)->bearing_rad - b, 2.0 * M_PI));
  if (gap_hi < 1e-9 || gap_lo < 1e-9) {  // a calibrated bearing (−180° is 180°): its own entry
    *own = gap_hi < 1e-9 ? *hi : *lo;
    return true;
  }
  *own = nullptr;
  if (std::min(gap_lo, gap_hi) > max_gap_rad || gap_lo + gap_hi > 2.0 * max_gap_rad + 1e-9) return false;
  *w = gap_lo / (gap_lo + gap_hi);
  return true;
}

// the shift, aim offset and band between lo and hi, w of the way (no region)
void Interpolate(const KickRegionEntry& lo, const KickRegionEntry& hi, double w, double bearing_rad,
                 KickRegionEntry* out) noexcept {
  out->bearing_rad = std::remainder(bearing_rad, 2.0 * M_PI);
  out->shift_u_m = (1.0 - w) * lo.shift_u_m + w * hi.shift_u_m;
  out->shift_v_m = (1.0 - w) * lo.shift_v_m + w * hi.shift_v_m;
  out->aim_offset_rad = (1.0 - w) * lo.aim_offset_rad + w * hi.aim_offset_rad;
  out->min_foot_speed_mps = lo.min_foot_speed_mps;
  out->max_foot_speed_mps = lo.max_foot_speed_mps;
  out->region_size = 0;
}

}  // namespace

bool ClaimsRegion(const KickRegionEntry& entry) noexcept {
  return entry.region_size >= 3 && convex::Area(entry.region.data(), entry.region_size) >= kMinRegionAreaM2 - 1e-12 &&
         Depth(entry, Eigen::Vector2d(entry.shift_u_m, entry.shift_v_m)) >= kMinRegionHalfM - 1e-9;
}

bool EntryFor(const std::array<KickRegionEntry, KickRegionTable::kMaxEntries>& entries, int count, double bearing_rad,
              double max_gap_rad, KickRegionEntry* out) noexcept {
  const KickRegionEntry *own = nullptr, *lo = nullptr, *hi = nullptr;
  double w = 0.0;
  if (out == nullptr || !Bracket(entries, count, bearing_rad, max_gap_rad, &own, &lo, &hi, &w)) return false;
  if (own != nullptr) {
    *out = *own;
  } else {
    Interpolate(*lo, *hi, w, bearing_rad, out);
  }
  return true;
}

bool RegionFor(const std::array<KickRegionEntry, KickRegionTable::kMaxEntries>& entries, int count, double bearing_rad,
               double max_gap_rad, KickRegionEntry* out) noexcept {
  const KickRegionEntry *own = nullptr, *plo = nullptr, *phi = nullptr;
  double w = 0.0;
  if (out == nullptr || !Bracket(entries, count, bearing_rad, max_gap_rad, &own, &plo, &phi, &w)) return false;
  if (own != nullptr) {  // a calibrated bearing: its own entry, region and all
    *out = *own;
    return true;
  }
  const KickRegionEntry& lo = *plo;
  const KickRegionEntry& hi = *phi;
  Interpolate(lo, hi, w, bearing_rad, out);
  const bool same_band = std::abs(lo.min_foot_speed_mps - hi.min_foot_speed_mps) < 1e-9 &&
                         std::abs(lo.max_foot_speed_mps - hi.max_foot_speed_mps) < 1e-9;
  const bool same_aim = std::abs(lo.aim_offset_rad - hi.aim_offset_rad) < 1e-9;
  if (lo.region_size < 3 || hi.region_size < 3 || !same_band || !same_aim) return true;
  std::array<Eigen::Vector2d, convex::kMaxIntersectionVertices> both;
  int n = convex::Intersect(lo.region.data(), lo.region_size, hi.region.data(), hi.region_size, both.data(),
                            convex::kMaxIntersectionVertices);
  n = Reduce(both.data(), n, KickRegionEntry::kMaxVertices);
  if (n < 3) return true;
  std::copy(both.begin(), both.begin() + n, out->region.begin());
  out->region_size = n;
  // the placement: the interpolated shift where a ball placed within 2 cm stays inside, else the
  // deepest of the neighbours' shifts and the mean of the intersection's vertices
  Eigen::Vector2d shift(out->shift_u_m, out->shift_v_m);
  if (Depth(*out, shift) < kMinRegionHalfM) {
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (int i = 0; i < n; ++i) centroid += out->region[static_cast<std::size_t>(i)] / n;
    const std::array<Eigen::Vector2d, 3> candidates{Eigen::Vector2d(lo.shift_u_m, lo.shift_v_m),
                                                    Eigen::Vector2d(hi.shift_u_m, hi.shift_v_m), centroid};
    double deepest = Depth(*out, shift);
    for (const Eigen::Vector2d& c : candidates) {
      if (Depth(*out, c) > deepest) {
        deepest = Depth(*out, c);
        shift = c;
      }
    }
  }
  out->shift_u_m = shift.x();
  out->shift_v_m = shift.y();
  return true;
}

}  // namespace naokick

// The placement query's region calibration: loading (and refusing bad files), the size for a
// bearing between calibrated ones (inside both), and KickEngine::Placement's region
// polygon (counter-clockwise, around the placement, allocation-free answer), and the calibrated
// shift of the placement.
#include "naokick/kick_placement.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "naokick/kick_engine.h"

namespace naokick {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = std::string(NAOKICK_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// The region table applies to speed-controlled kicks (KickPlanner::Placement): a fixed speed command.
KickEngineConfig Controlled() {
  KickEngineConfig c;
  c.distance.foot_speed_mps = 0.6;
  return c;
}

// The entry's region as the rectangle u ∈ [shift_u − back, shift_u + front], v ∈ [shift_v − right,
// shift_v + left] that bounds it [m]; all 0 without a region.
struct Box {
  double back = 0.0, front = 0.0, right = 0.0, left = 0.0;
};
Box BoxOf(const KickRegionEntry& e) {
  Box b;
  if (e.region_size == 0) return b;
  double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9;
  for (int i = 0; i < e.region_size; ++i) {
    const Eigen::Vector2d& p = e.region[static_cast<std::size_t>(i)];
    u0 = std::min(u0, p.x());
    u1 = std::max(u1, p.x());
    v0 = std::min(v0, p.y());
    v1 = std::max(v1, p.y());
  }
  b.back = e.shift_u_m - u0;
  b.front = u1 - e.shift_u_m;
  b.right = e.shift_v_m - v0;
  b.left = v1 - e.shift_v_m;
  return b;
}

std::string Refusal(const std::string& text) {
  try {
    // one file per test: ctest runs the tests of this binary in parallel processes
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    (void)LoadKickRegionTable(Write("regions_bad_" + test + ".yaml", text));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

const char* kTwo =
    "precise:\n"
    "  - {bearing_deg: 0, back_m: 0.02, front_m: 0.03, right_m: 0.01, left_m: 0.04}\n"
    "  - {bearing_deg: 30, back_m: 0.04, front_m: 0.01, right_m: 0.02, left_m: 0.02}\n";
// the same large enough to be claimed (the 2 cm disk, 16 cm^2), both at bearings the query kicks
// with the left leg (so a kick between them is calibrated: KickPlacementQuery.TheTableHoldsForTheLeg...)
const char* kTwoLarge =
    "precise:\n"
    "  - {bearing_deg: 5, back_m: 0.03, front_m: 0.03, right_m: 0.02, left_m: 0.05}\n"
    "  - {bearing_deg: 30, back_m: 0.05, front_m: 0.02, right_m: 0.03, left_m: 0.03}\n";

TEST(KickRegionTable, LoadsAndClaimsTheIntersectionOfTheNeighbours) {
  const KickRegionTable t = LoadKickRegionTable(Write("regions_two.yaml", kTwo));
  ASSERT_EQ(t.precise_count, 2);
  EXPECT_EQ(t.strong_count, 0);
  KickRegionEntry e;
  ASSERT_TRUE(RegionFor(t.precise, t.precise_count, 15.0 * M_PI / 180.0, 0.27, &e));
  // unshifted: the intersection u in [-0.02, 0.01], v in [-0.01, 0.02], the placement in its middle
  EXPECT_NEAR(e.shift_u_m - BoxOf(e).back, -0.02, 1e-12);
  EXPECT_NEAR(e.shift_u_m + BoxOf(e).front, 0.01, 1e-12);
  EXPECT_NEAR(e.shift_v_m - BoxOf(e).right, -0.01, 1e-12);
  EXPECT_NEAR(e.shift_v_m + BoxOf(e).left, 0.02, 1e-12);
  EXPECT_NEAR(e.shift_u_m, -0.005, 1e-12);
  ASSERT_TRUE(RegionFor(t.precise, t.precise_count, 30.0 * M_PI / 180.0, 0.27, &e));  // its own
  EXPECT_NEAR(BoxOf(e).back, 0.04, 1e-12);
  // 90° lies 60° from the nearest calibrated bearing: no claim
  EXPECT_FALSE(RegionFor(t.precise, t.precise_count, M_PI / 2, 0.27, &e));
  EXPECT_FALSE(RegionFor(t.strong, t.strong_count, 0.0, 0.27, &e));
  EXPECT_FALSE(RegionFor(t.precise, t.precise_count, std::nan(""), 0.27, &e));
  // −180° is the calibrated 180°: its own entry, not the smaller of it and −165°
  const KickRegionTable w = LoadKickRegionTable(Write("regions_wrap.yaml",
      "precise:\n"
      "  - {bearing_deg: -165, back_m: 0.01, front_m: 0.01, right_m: 0.01, left_m: 0.01}\n"
      "  - {bearing_deg: 180, back_m: 0.03, front_m: 0.03, right_m: 0.03, left_m: 0.03}\n"));
  ASSERT_TRUE(RegionFor(w.precise, w.precise_count, -M_PI, 0.27, &e));
  EXPECT_NEAR(BoxOf(e).back, 0.03, 1e-12);
  ASSERT_TRUE(RegionFor(w.precise, w.precise_count, M_PI, 0.27, &e));
  EXPECT_NEAR(BoxOf(e).back, 0.03, 1e-12);
}

// Shifted entries: between two calibrated bearings the shift is interpolated and the claim is the
// intersection of the two measured rectangles (each about its own shift), checked here against the
// rectangles written out by hand.
TEST(KickRegionTable, ShiftsInterpolateAndTheClaimLiesInsideBothRectangles) {
  const KickRegionTable t = LoadKickRegionTable(Write("regions_shift.yaml",
      "precise:\n"
      "  - {bearing_deg: 0, shift_u_m: 0.02, shift_v_m: -0.01, back_m: 0.03, front_m: 0.03, right_m: 0.03, left_m: 0.03}\n"
      "  - {bearing_deg: 30, shift_u_m: 0.04, shift_v_m: 0.01, back_m: 0.03, front_m: 0.03, right_m: 0.02, left_m: 0.04}\n"));
  KickRegionEntry e;
  ASSERT_TRUE(RegionFor(t.precise, t.precise_count, 0.0, 0.27, &e));  // its own
  EXPECT_DOUBLE_EQ(e.shift_u_m, 0.02);
  EXPECT_DOUBLE_EQ(e.shift_v_m, -0.01);
  ASSERT_TRUE(RegionFor(t.precise, t.precise_count, 15.0 * M_PI / 180.0, 0.27, &e));
  // rectangles: u [-0.01, 0.05] and [0.01, 0.07] -> [0.01, 0.05]; v [-0.04, 0.02] and [-0.01, 0.05] -> [-0.01, 0.02]
  EXPECT_NEAR(e.shift_u_m - BoxOf(e).back, 0.01, 1e-12);
  EXPECT_NEAR(e.shift_u_m + BoxOf(e).front, 0.05, 1e-12);
  EXPECT_NEAR(e.shift_v_m - BoxOf(e).right, -0.01, 1e-12);
  EXPECT_NEAR(e.shift_v_m + BoxOf(e).left, 0.02, 1e-12);
  // the interpolated shift (0.03, 0) lies 2 cm inside along u; across, the 3 cm band's middle
  EXPECT_NEAR(e.shift_u_m, 0.03, 1e-12);
  EXPECT_NEAR(e.shift_v_m, 0.005, 1e-12);
  // rectangles that do not overlap: no region, the shift still interpolated
  const KickRegionTable apart = LoadKickRegionTable(Write("regions_apart.yaml",
      "precise:\n"
      "  - {bearing_deg: 0, shift_u_m: -0.05, back_m: 0.02, front_m: 0.02, right_m: 0.02, left_m: 0.02}\n"
      "  - {bearing_deg: 30, shift_u_m: 0.05, back_m: 0.02, front_m: 0.02, right_m: 0.02, left_m: 0.02}\n"));
  ASSERT_TRUE(RegionFor(apart.precise, apart.precise_count, 15.0 * M_PI / 180.0, 0.27, &e));
  EXPECT_EQ(e.region_size, 0);
  EXPECT_NEAR(e.shift_u_m, 0.0, 1e-12);
  EXPECT_NE(Refusal("precise: [{bearing_deg: 0, shift_u_m: 0.3, back_m: 0, front_m: 0, right_m: 0, left_m: 0}]\n")
                .find("precise[0].shift_u_m"), std::string::npos);
}

// The calibrated shift moves the placement from the geometric one (in the kick frame) and the
// region is claimed about the moved placement.
TEST(KickPlacementQuery, TheCalibratedShiftMovesThePlacementInTheKickFrame) {
  KickEngine engine(Controlled(), std::string(NAOKICK_MODEL_DIR) + "/nao.urdf");
  const KickPlacement plain = engine.Placement(0.0);
  ASSERT_EQ(plain.status, PlacementStatus::kOk);
  EXPECT_LT((plain.placement - plain.geometric).norm(), 1e-12) << "no table: the geometric placement";
  engine.SetRegionTable(LoadKickRegionTable(Write("regions_shift_engine.yaml",
      "precise:\n"
      "  - {bearing_deg: -15, shift_u_m: 0.02, shift_v_m: -0.01, back_m: 0.02, front_m: 0.02, right_m: 0.02, left_m: 0.02}\n"
      "  - {bearing_deg: 0, shift_u_m: 0.02, shift_v_m: -0.01, back_m: 0.02, front_m: 0.02, right_m: 0.02, left_m: 0.02}\n")));
  const KickPlacement p = engine.Placement(0.0);
  ASSERT_EQ(p.status, PlacementStatus::kOk);
  EXPECT_LT((p.geometric - plain.geometric).norm(), 1e-12);
  EXPECT_NEAR(p.placement.x() - p.geometric.x(), 0.02, 1e-9);  // along the kick direction (+x)
  EXPECT_NEAR(p.placement.y() - p.geometric.y(), -0.01, 1e-9);  // to its right
  ASSERT_EQ(p.region_size, 4);
  EXPECT_NEAR(p.region[0].x(), p.placement.x() - 0.02, 1e-9);
  EXPECT_NEAR(p.region[2].y(), p.placement.y() + 0.02, 1e-9);
}

// The table was measured with the default leg (left for bearings in (0, pi), else right): the same
// leg asked for by name gets the same answer, the other leg neither the shift nor a region; and
// between two entries measured with different legs (around 0 and 180 deg) a kick gets the shift of
// the neighbour measured with its leg, and no region.
TEST(KickPlacementQuery, TheTableHoldsForTheLegItWasMeasuredWithOnly) {
  const std::string urdf = std::string(NAOKICK_MODEL_DIR) + "/nao.urdf";
  const KickEngine engine(Controlled(), urdf, Write("regions_leg.yaml", kTwoLarge));
  for (const double deg : {5.0, 10.0, 20.0, 30.0}) {
    const double b = deg * M_PI / 180.0;
    const KickPlacement a = engine.Placement(b);
    ASSERT_EQ(a.status, PlacementStatus::kOk) << deg;
    EXPECT_EQ(a.leg, Side::kLeft) << deg;
    EXPECT_EQ(a.region_size, 4) << deg << " deg: the table covers it";
    const KickPlacement same = engine.Placement(b, KickMode::kPrecise, KickLeg::kLeft);
    EXPECT_LT((same.placement - a.placement).norm(), 1e-12) << deg;
    EXPECT_EQ(same.region_size, 4) << deg;
    const KickPlacement other = engine.Placement(b, KickMode::kPrecise, KickLeg::kRight);
    EXPECT_EQ(other.leg, Side::kRight) << deg;
    EXPECT_EQ(other.region_size, 0) << deg << " deg: a region measured with the other leg";
    if (other.status == PlacementStatus::kOk && (other.placement - other.geometric).norm() > 1e-12) {
      // moved off the geometric placement only by the ring search (to a ball the planner accepts)
      KickEngine probe(Controlled(), urdf);
      KickRequest r;
      r.action = KickAction::kKick;
      r.mode = KickMode::kPrecise;
      r.leg = KickLeg::kRight;
      r.ball_m = other.geometric;
      r.target_m = other.geometric + 2.0 * Eigen::Vector2d(std::cos(b), std::sin(b));
      EXPECT_FALSE(probe.Accepts(r)) << deg << " deg: the placement moved off an accepted geometric one";
    }
  }
  // entries at -15 (right leg) and 15 deg (left leg), each with its own shift along the kick
  const KickEngine straddle(Controlled(), urdf, Write("regions_leg_straddle.yaml",
      "precise:\n"
      "  - {bearing_deg: -15, shift_u_m: 0.01, back_m: 0.03, front_m: 0.03, right_m: 0.03, left_m: 0.03}\n"
      "  - {bearing_deg: 15, shift_u_m: 0.02, back_m: 0.03, front_m: 0.03, right_m: 0.03, left_m: 0.03}\n"));
  for (const double deg : {-5.0, 5.0}) {
    const KickPlacement p = straddle.Placement(deg * M_PI / 180.0);
    ASSERT_EQ(p.status, PlacementStatus::kOk) << deg;
    EXPECT_EQ(p.leg, deg > 0.0 ? Side::kLeft : Side::kRight) << deg;
    EXPECT_EQ(p.region_size, 0) << deg << " deg: between two legs' regions";
    const Eigen::Vector2d d(std::cos(deg * M_PI / 180.0), std::sin(deg * M_PI / 180.0));
    EXPECT_LT((p.placement - p.geometric - (deg > 0.0 ? 0.02 : 0.01) * d).norm(), 1e-9) << deg << " deg: its own leg's shift";
  }
}

// Without speed control (no distance model, no fixed speed command) the kick runs at full speed,
// for which the table was not measured: the geometric placement, no region.
TEST(KickPlacementQuery, AKickAtFullSpeedIgnoresTheTable) {
  const std::string table = Write("regions_full_speed.yaml", kTwoLarge);
  const KickEngine full(KickEngineConfig{}, std::string(NAOKICK_MODEL_DIR) + "/nao.urdf", table);
  const KickEngine controlled(Controlled(), std::string(NAOKICK_MODEL_DIR) + "/nao.urdf", table);
  const KickPlacement f = full.Placement(10.0 * M_PI / 180.0), c = controlled.Placement(10.0 * M_PI / 180.0);
  ASSERT_EQ(f.status, PlacementStatus::kOk);
  EXPECT_EQ(f.region_size, 0);
  EXPECT_EQ(c.region_size, 4);
  EXPECT_LT((f.placement - f.geometric).norm(), 1e-12);
}

// A region found only at a band of speed commands (calibrate_regions.py --fallback-speeds) carries
// its band; between two entries the claim needs the same band on both (a kick there would have to
// lie in both), else there is none, whatever the rectangles.
TEST(KickRegionTable, ABandedRegionIsClaimedBetweenNeighboursOfTheSameBandOnly) {
  const char* entry = "{bearing_deg: %d, back_m: 0.03, front_m: 0.03, right_m: 0.03, left_m: 0.03%s}";
  const auto table = [&](const char* band0, const char* band1) {
    char a[200], b[200];
    std::snprintf(a, sizeof(a), entry, 0, band0);
    std::snprintf(b, sizeof(b), entry, 15, band1);
    return LoadKickRegionTable(Write("regions_band.yaml", std::string("precise:\n  - ") + a + "\n  - " + b + "\n"));
  };
  KickRegionEntry e;
  const KickRegionTable same = table(", foot_speeds_mps: [0.9, 1.2]", ", foot_speeds_mps: [0.9, 1.2]");
  EXPECT_DOUBLE_EQ(same.precise[0].min_foot_speed_mps, 0.9);
  EXPECT_DOUBLE_EQ(same.precise[0].max_foot_speed_mps, 1.2);
  ASSERT_TRUE(RegionFor(same.precise, same.precise_count, 7.5 * M_PI / 180.0, 0.27, &e));
  EXPECT_NEAR(BoxOf(e).back + BoxOf(e).front, 0.06, 1e-12);
  EXPECT_DOUBLE_EQ(e.max_foot_speed_mps, 1.2);
  for (const KickRegionTable& t : {table(", foot_speeds_mps: [0.9, 1.2]", ""),
                                   table("", ", foot_speeds_mps: [0.9, 1.05]")}) {
    ASSERT_TRUE(RegionFor(t.precise, t.precise_count, 7.5 * M_PI / 180.0, 0.27, &e));
    EXPECT_EQ(e.region_size, 0);
    ASSERT_TRUE(RegionFor(t.precise, t.precise_count, 0.0, 0.27, &e));  // each its own
    EXPECT_NEAR(BoxOf(e).back, 0.03, 1e-12);
  }
  // the placement query passes the band on with the region it claims (none: 0, 0)
  const std::string urdf = std::string(NAOKICK_MODEL_DIR) + "/nao.urdf";
  const KickEngine banded(Controlled(), urdf,
                          Write("regions_band_engine.yaml",
                                "precise:\n"
                                "  - {bearing_deg: 5, back_m: 0.03, front_m: 0.03, right_m: 0.02, left_m: 0.05, foot_speeds_mps: [0.9, 1.2]}\n"
                                "  - {bearing_deg: 30, back_m: 0.05, front_m: 0.02, right_m: 0.03, left_m: 0.03, foot_speeds_mps: [0.9, 1.2]}\n"));
  const KickPlacement q = banded.Placement(10.0 * M_PI / 180.0);
  ASSERT_EQ(q.region_size, 4);
  EXPECT_DOUBLE_EQ(q.region_min_foot_speed_mps, 0.9);
  EXPECT_DOUBLE_EQ(q.region_max_foot_speed_mps, 1.2);
  const KickPlacement none = banded.Placement(M_PI / 2);
  EXPECT_EQ(none.region_size, 0);
  EXPECT_DOUBLE_EQ(none.region_max_foot_speed_mps, 0.0);
  for (const char* bad : {"[1.2, 0.9]", "[0, 1]", "[0.9]", "0.9", "[0.9, 9]", "[a, 1]"}) {
    EXPECT_NE(Refusal(std::string("precise: [{bearing_deg: 0, back_m: 0, front_m: 0, right_m: 0, left_m: 0, "
                                  "foot_speeds_mps: ") + bad + "}]\n").find("precise[0].foot_speeds_mps"),
              std::string::npos) << bad;
  }
}

// An entry's aim offset (aim_offset_deg, the face's turn the bearing was calibrated with) is read
// in degrees and interpolated between two entries like the shift; a region is claimed between
// neighbours of the same offset only (a kick there would have to lie in both).
TEST(KickRegionTable, AnAimedRegionIsClaimedBetweenNeighboursOfTheSameAimOnly) {
  const auto table = [&](const char* aim0, const char* aim1) {
    return LoadKickRegionTable(Write("regions_aim.yaml", std::string("precise:\n") +
                                                             "  - {bearing_deg: 0, back_m: 0.03, front_m: 0.03, right_m: 0.03, left_m: 0.03" + aim0 + "}\n" +
                                                             "  - {bearing_deg: 15, back_m: 0.03, front_m: 0.03, right_m: 0.03, left_m: 0.03" + aim1 + "}\n"));
  };
  KickRegionEntry e;
  const KickRegionTable same = table(", aim_offset_deg: 6", ", aim_offset_deg: 6");
  EXPECT_NEAR(same.precise[0].aim_offset_rad, 6.0 * M_PI / 180.0, 1e-15);
  ASSERT_TRUE(RegionFor(same.precise, same.precise_count, 7.5 * M_PI / 180.0, 0.27, &e));
  EXPECT_NEAR(BoxOf(e).back + BoxOf(e).front, 0.06, 1e-12);
  EXPECT_NEAR(e.aim_offset_rad, 6.0 * M_PI / 180.0, 1e-12);
  const KickRegionTable differ = table(", aim_offset_deg: 6", "");
  ASSERT_TRUE(RegionFor(differ.precise, differ.precise_count, 5.0 * M_PI / 180.0, 0.27, &e));
  EXPECT_EQ(e.region_size, 0);
  EXPECT_NEAR(e.aim_offset_rad, 4.0 * M_PI / 180.0, 1e-12);  // 2/3 of 6° at 5° of 0–15°
  ASSERT_TRUE(RegionFor(differ.precise, differ.precise_count, 0.0, 0.27, &e));  // its own entry
  EXPECT_NEAR(BoxOf(e).back, 0.03, 1e-12);
  for (const char* bad : {"31", "-30.5", "a", "[1]", ".nan"}) {
    EXPECT_NE(Refusal(std::string("precise: [{bearing_deg: 0, back_m: 0, front_m: 0, right_m: 0, left_m: 0, "
                                  "aim_offset_deg: ") + bad + "}]\n").find("precise[0].aim_offset_deg"),
              std::string::npos) << bad;
  }
}

TEST(KickRegionTable, RefusesBadFilesNamingTheEntry) {
  EXPECT_NE(Refusal("precise: [{bearing_deg: 0, back_m: -0.01, front_m: 0, right_m: 0, left_m: 0}]\n")
                .find("precise[0].back_m"), std::string::npos);
  EXPECT_NE(Refusal("precise: [{bearing_deg: 0, back_m: 0.5, front_m: 0, right_m: 0, left_m: 0}]\n")
                .find("back_m"), std::string::npos);
  EXPECT_NE(Refusal("precise: [{bearing_deg: 10, back_m: 0, front_m: 0, right_m: 0, left_m: 0},\n"
                    "          {bearing_deg: 10, back_m: 0, front_m: 0, right_m: 0, left_m: 0}]\n")
                .find("sorted"), std::string::npos);
  EXPECT_NE(Refusal("precise: [{bearing_deg: 400, back_m: 0, front_m: 0, right_m: 0, left_m: 0}]\n")
                .find("bearing_deg"), std::string::npos);
  EXPECT_NE(Refusal("precise: {a: 1}\n").find("not a list"), std::string::npos);
  EXPECT_NE(Refusal("[1, 2]\n").find("not a YAML map"), std::string::npos);
  EXPECT_THROW((void)LoadKickRegionTable("/nonexistent/regions.yaml"), std::runtime_error);
}

// Whether p lies inside the entry's polygon, by the side of each edge (an independent check of
// RegionFor's clipping).
bool InsideUv(const KickRegionEntry& e, const Eigen::Vector2d& p, double tol) {
  if (e.region_size < 3) return false;
  for (int i = 0; i < e.region_size; ++i) {
    const Eigen::Vector2d& a = e.region[static_cast<std::size_t>(i)];
    const Eigen::Vector2d& b = e.region[static_cast<std::size_t>((i + 1) % e.region_size)];
    if (((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / (b - a).norm() < -tol) return false;
  }
  return true;
}

// A polygon entry (region_uv) is read as written, and between two of them the claim is their
// intersection: on a 1 mm grid, a point lies in the claim exactly where it lies in both.
TEST(KickRegionTable, APolygonRegionIsReadAndIntersectedWithItsNeighbour) {
  const KickRegionTable t = LoadKickRegionTable(Write("regions_poly.yaml",
      "precise:\n"
      "  - {bearing_deg: 40, shift_u_m: 0.02, shift_v_m: 0, region_uv: [[-0.02, -0.03], [0.06, -0.03], [0.06, 0.01], [0.0, 0.04], [-0.02, 0.02]]}\n"
      "  - {bearing_deg: 50, shift_u_m: 0.03, shift_v_m: 0.01, region_uv: [[0.03, -0.04], [0.08, 0.01], [0.03, 0.06], [-0.01, 0.01]]}\n"));
  ASSERT_EQ(t.precise_count, 2);
  const KickRegionEntry& first = t.precise[0];
  ASSERT_EQ(first.region_size, 5);
  EXPECT_DOUBLE_EQ(first.region[3].x(), 0.0);
  EXPECT_DOUBLE_EQ(first.region[3].y(), 0.04);
  EXPECT_TRUE(ClaimsRegion(first));  // 40 cm^2 less a corner, the shift 2 cm from the nearest edge
  KickRegionEntry e;
  ASSERT_TRUE(RegionFor(t.precise, t.precise_count, 45.0 * M_PI / 180.0, 0.27, &e));
  ASSERT_GE(e.region_size, 3);
  int in_both = 0;
  for (int i = -40; i <= 100; ++i) {
    for (int j = -60; j <= 80; ++j) {
      const Eigen::Vector2d p(i * 1e-3, j * 1e-3);
      const bool both = InsideUv(t.precise[0], p, 0.0) && InsideUv(t.precise[1], p, 0.0);
      in_both += both;
      if (both) {
        EXPECT_TRUE(InsideUv(e, p, 1e-12)) << p.transpose();
      }
      if (!InsideUv(t.precise[0], p, 1e-12) || !InsideUv(t.precise[1], p, 1e-12)) {
        EXPECT_FALSE(InsideUv(e, p, -1e-12)) << p.transpose();
      }
    }
  }
  EXPECT_GT(in_both, 1000);
  // the interpolated shift (0.025, 0.005) lies 2 cm inside both: kept
  EXPECT_NEAR(e.shift_u_m, 0.025, 1e-12);
  EXPECT_NEAR(e.shift_v_m, 0.005, 1e-12);
  EXPECT_TRUE(ClaimsRegion(e));
}

// The query maps a polygon entry's vertices into the robot frame from the geometric placement
// (u along the kick, v to its left).
TEST(KickPlacementQuery, APolygonRegionIsClaimedInTheRobotFrame) {
  const KickEngine engine(Controlled(), std::string(NAOKICK_MODEL_DIR) + "/nao.urdf",
                          Write("regions_poly_engine.yaml",
                                "precise:\n"
                                "  - {bearing_deg: 0, shift_u_m: 0.01, region_uv: [[-0.02, -0.03], [0.05, -0.02], [0.04, 0.03], [-0.02, 0.03]]}\n"
                                "  - {bearing_deg: 15, shift_u_m: 0.01, region_uv: []}\n"));
  const double b = 0.0;
  const KickPlacement p = engine.Placement(b);
  ASSERT_EQ(p.status, PlacementStatus::kOk);
  ASSERT_EQ(p.region_size, 4);
  EXPECT_NEAR(p.region[1].x() - p.geometric.x(), 0.05, 1e-9);
  EXPECT_NEAR(p.region[1].y() - p.geometric.y(), -0.02, 1e-9);
  EXPECT_NEAR(p.placement.x() - p.geometric.x(), 0.01, 1e-9);
  EXPECT_EQ(engine.Placement(15.0 * M_PI / 180.0).region_size, 0);  // an empty polygon: measured, none
  EXPECT_EQ(engine.Placement(7.0 * M_PI / 180.0).region_size, 0);
}

// More vertices in the intersection than an entry holds: those whose removal loses the least area
// go, and what remains lies inside both.
TEST(KickRegionTable, AnIntersectionWithTooManyVerticesIsReducedInsideIt) {
  std::string yaml = "precise:\n";
  for (int k = 0; k < 2; ++k) {
    yaml += "  - {bearing_deg: " + std::to_string(10 * k) + ", region_uv: [";
    for (int i = 0; i < KickRegionEntry::kMaxVertices; ++i) {
      const double a = 2.0 * M_PI * (i + 0.5 * k) / KickRegionEntry::kMaxVertices;
      yaml += std::string(i ? ", " : "") + "[" + std::to_string(0.05 * std::cos(a)) + ", " + std::to_string(0.05 * std::sin(a)) + "]";
    }
    yaml += "]}\n";
  }
  const KickRegionTable t = LoadKickRegionTable(Write("regions_many.yaml", yaml));
  KickRegionEntry e;
  ASSERT_TRUE(RegionFor(t.precise, t.precise_count, 5.0 * M_PI / 180.0, 0.27, &e));
  EXPECT_EQ(e.region_size, KickRegionEntry::kMaxVertices);  // 32 before the reduction
  double area = 0.0;
  for (int i = 0; i < e.region_size; ++i) {
    const Eigen::Vector2d& a = e.region[static_cast<std::size_t>(i)];
    const Eigen::Vector2d& c = e.region[static_cast<std::size_t>((i + 1) % e.region_size)];
    area += 0.5 * (a.x() * c.y() - a.y() * c.x());
    EXPECT_TRUE(InsideUv(t.precise[0], a, 1e-12) && InsideUv(t.precise[1], a, 1e-12)) << i;
  }
  EXPECT_GT(area, 0.9 * M_PI * 0.05 * 0.05);  // most of the (nearly round) intersection: 0.947 of the disk
  EXPECT_TRUE(ClaimsRegion(e));
}

// EntryFor, which a plan calls for the aim offset, gives what RegionFor gives but the polygon: over
// the shipped table every half degree, the same aim offset and band, and at a calibrated bearing the
// entry itself.
TEST(KickRegionTable, EntryForIsRegionForWithoutTheRegion) {
  const KickRegionTable t = LoadKickRegionTable(std::string(NAOKICK_MODEL_DIR) + "/kick_regions.yaml");
  int between = 0;
  for (int i = -360; i < 360; ++i) {
    const double b = i * 0.5 * M_PI / 180.0;
    KickRegionEntry r, e;
    const bool has_r = RegionFor(t.precise, t.precise_count, b, 0.27, &r);
    ASSERT_EQ(EntryFor(t.precise, t.precise_count, b, 0.27, &e), has_r) << i * 0.5;
    if (!has_r) continue;
    EXPECT_DOUBLE_EQ(e.aim_offset_rad, r.aim_offset_rad) << i * 0.5;
    EXPECT_DOUBLE_EQ(e.min_foot_speed_mps, r.min_foot_speed_mps) << i * 0.5;
    EXPECT_DOUBLE_EQ(e.max_foot_speed_mps, r.max_foot_speed_mps) << i * 0.5;
    if (i % 15 == 0) {  // every 7.5°: a calibrated bearing
      EXPECT_EQ(e.region_size, r.region_size) << i * 0.5;
      EXPECT_DOUBLE_EQ(e.shift_u_m, r.shift_u_m) << i * 0.5;
    } else {
      EXPECT_EQ(e.region_size, 0) << i * 0.5;
      between += r.region_size > 0;
    }
  }
  EXPECT_GT(between, 50);  // (RegionFor claims between calibrated bearings: else this compares little)
}

TEST(KickRegionTable, RefusesBadPolygonsNamingTheEntry) {
  const std::string head = "precise: [{bearing_deg: 0, ";
  EXPECT_NE(Refusal(head + "region_uv: [[0, 0], [0, 0.03], [0.03, 0]]}]\n").find("precise[0].region_uv is not convex and counter-clockwise"),
            std::string::npos) << "clockwise";
  EXPECT_NE(Refusal(head + "region_uv: [[0, 0], [0.03, 0], [0.01, 0.01], [0.03, 0.03], [0, 0.03]]}]\n").find("not convex"),
            std::string::npos) << "a notch";
  EXPECT_NE(Refusal(head + "region_uv: [[0, 0], [0.03, 0]]}]\n").find("region_uv is not a polygon"), std::string::npos);
  EXPECT_NE(Refusal(head + "region_uv: [[0, 0], [0.5, 0], [0, 0.03]]}]\n").find("region_uv[1] is not a vertex"), std::string::npos);
  EXPECT_NE(Refusal(head + "region_uv: [[0, 0], [a, 0], [0, 0.03]]}]\n").find("region_uv[1]"), std::string::npos);
  EXPECT_NE(Refusal(head + "region_uv: [], back_m: 0, front_m: 0, right_m: 0, left_m: 0}]\n").find("needs one region"),
            std::string::npos) << "both forms";
  EXPECT_NE(Refusal(head + "shift_u_m: 0}]\n").find("precise[0] needs one region"), std::string::npos) << "neither";
  std::string many = head + "region_uv: [";
  for (int i = 0; i <= KickRegionEntry::kMaxVertices; ++i) {
    const double a = 2.0 * M_PI * i / (KickRegionEntry::kMaxVertices + 1);
    many += std::string(i ? ", " : "") + "[" + std::to_string(0.05 * std::cos(a)) + ", " + std::to_string(0.05 * std::sin(a)) + "]";
  }
  EXPECT_NE(Refusal(many + "]}]\n").find("region_uv is not a polygon; accepted: an empty list or 3 to 16"), std::string::npos);
}

TEST(KickPlacementQuery, RegionIsACounterClockwiseRectangleAroundThePlacement) {
  const KickEngine engine(Controlled(), std::string(NAOKICK_MODEL_DIR) + "/nao.urdf",
                          Write("regions_two_engine.yaml", kTwoLarge));
  const KickPlacement p = engine.Placement(10.0 * M_PI / 180.0);
  ASSERT_EQ(p.status, PlacementStatus::kOk);
  ASSERT_EQ(p.region_size, 4);
  double area = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d& a = p.region[static_cast<std::size_t>(i)];
    const Eigen::Vector2d& b = p.region[static_cast<std::size_t>((i + 1) % 4)];
    area += 0.5 * (a.x() * b.y() - a.y() * b.x());
    // the placement lies left of every edge (inside)
    EXPECT_GT((b - a).x() * (p.placement - a).y() - (b - a).y() * (p.placement - a).x(), 0.0);
  }
  EXPECT_NEAR(area, (0.03 + 0.02) * (0.02 + 0.03), 1e-12);  // the neighbours' intersection
  // a claim under the 2 cm disk is none: the small table's intersection at 10° is 3 x 3 cm
  const KickEngine small(Controlled(), std::string(NAOKICK_MODEL_DIR) + "/nao.urdf",
                         Write("regions_two_small.yaml", kTwo));
  EXPECT_EQ(small.Placement(10.0 * M_PI / 180.0).region_size, 0);
  // outside the calibrated bearings, and for strong kicks (none calibrated): no region
  EXPECT_EQ(engine.Placement(M_PI / 2).region_size, 0);
  EXPECT_EQ(engine.Placement(0.0, KickMode::kStrong).region_size, 0);
  EXPECT_EQ(engine.Placement(std::nan("")).status, PlacementStatus::kInvalidBearing);
}

TEST(KickPlacementQuery, AZeroSizedEntryIsABearingMeasuredWithoutRegion) {
  // 15° measured without a region (tools/calibrate_regions.py writes zero sizes): no region at it
  // nor between it and its neighbours; 0° itself keeps its own
  const KickEngine engine(Controlled(), std::string(NAOKICK_MODEL_DIR) + "/nao.urdf",
                          Write("regions_zero.yaml",
                                "precise:\n"
                                "  - {bearing_deg: 0, back_m: 0.02, front_m: 0.03, right_m: 0.02, left_m: 0.04}\n"
                                "  - {bearing_deg: 15, back_m: 0, front_m: 0, right_m: 0, left_m: 0}\n"
                                "  - {bearing_deg: 30, back_m: 0.04, front_m: 0.02, right_m: 0.02, left_m: 0.02}\n"));
  EXPECT_EQ(engine.Placement(15.0 * M_PI / 180.0).region_size, 0);
  EXPECT_EQ(engine.Placement(7.0 * M_PI / 180.0).region_size, 0);
  EXPECT_EQ(engine.Placement(22.0 * M_PI / 180.0).region_size, 0);
  EXPECT_EQ(engine.Placement(0.0).region_size, 4);
  EXPECT_EQ(engine.Placement(30.0 * M_PI / 180.0).region_size, 4);
}

// The shipped calibration (models/kick_regions.yaml), every half degree for both strengths: each
// claim is a convex counter-clockwise polygon that holds the 2 cm disk around its placement and
// covers 16 cm^2 (what tools/region_suite.py then checks in kick_sim), checked edge by edge here.
TEST(KickPlacementQuery, EveryClaimOfTheShippedTableHoldsTheDiskAndTheArea) {
  const KickEngine engine(Controlled(), std::string(NAOKICK_MODEL_DIR) + "/nao.urdf",
                          std::string(NAOKICK_MODEL_DIR) + "/kick_regions.yaml");
  int claimed = 0;
  for (KickMode mode : {KickMode::kPrecise, KickMode::kStrong}) {
    for (int i = -360; i < 360; ++i) {
      const KickPlacement p = engine.Placement(i * 0.5 * M_PI / 180.0, mode);
      if (p.status != PlacementStatus::kOk || p.region_size == 0) continue;
      ++claimed;
      const int n = p.region_size;
      ASSERT_GE(n, 3) << "bearing " << i * 0.5;
      double area = 0.0;
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector2d& a = p.region[static_cast<std::size_t>(k)];
        const Eigen::Vector2d& b = p.region[static_cast<std::size_t>((k + 1) % n)];
        const Eigen::Vector2d& c = p.region[static_cast<std::size_t>((k + 2) % n)];
        EXPECT_GT((b - a).x() * (c - b).y() - (b - a).y() * (c - b).x(), 0.0) << "bearing " << i * 0.5 << ": convex, ccw";
        area += 0.5 * (a.x() * b.y() - a.y() * b.x());
        // the placement's distance to the edge's line, positive on its left (inside)
        const Eigen::Vector2d e = b - a;
        EXPECT_GE((e.x() * (p.placement - a).y() - e.y() * (p.placement - a).x()) / e.norm(), kMinRegionHalfM - 1e-9)
            << "bearing " << i * 0.5 << ", edge " << k;
      }
      EXPECT_GE(area, kMinRegionAreaM2 - 1e-12) << "bearing " << i * 0.5;
    }
  }
  EXPECT_GT(claimed, 0);  // (the table claims something: else this checks nothing)
}

}  // namespace
}  // namespace naokick

namespace naokick {
namespace {

// A kick of 2 m along `bearing` [rad] from the placement, automatic leg.
KickRequest KickFromPlacement(const KickPlacement& p, double bearing, KickMode mode) {
  KickRequest r;
  r.action = KickAction::kKick;
  r.mode = mode;
  r.id = 1;
  r.ball_m = p.placement;
  r.target_m = p.placement + 2.0 * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
  return r;
}

// Standing in the stand pose, the weight on both feet.
RobotState StandingState(const KickEngine& engine) {
  RobotState s;
  s.joint_angles_rad = engine.StandPose();
  s.fsr_n.fill(13.0);
  return s;
}

// The kick's expected duration (issue 13) against the engine's own kick from the placement: ticked
// open loop (the state is the last command) from the first lean tick to the finished outcome. The
// nominal duration is a lower bound (within a tick: the phase boundaries): the engine lengthens a
// foot move whose joints need longer (KickPlanner::TimeMove), here the return after a kick whose
// end lay beyond reach, by up to 0.035 s (measured: 0.02 s at -60 deg, 0 at the others).
TEST(KickPlacementQuery, DurationIsHowLongTheKickFromThePlacementTakes) {
  KickEngine engine(KickEngineConfig{}, std::string(NAOKICK_MODEL_DIR) + "/nao.urdf");
  for (const KickMode mode : {KickMode::kPrecise, KickMode::kStrong}) {
    for (const double bearing_deg : {0.0, 90.0, -60.0, 180.0}) {
      const double b = bearing_deg * M_PI / 180.0;
      const KickPlacement p = engine.Placement(b, mode);
      ASSERT_EQ(p.status, PlacementStatus::kOk) << bearing_deg;
      engine.Reset(false);
      KickRequest r = KickFromPlacement(p, b, mode);
      RobotState s = StandingState(engine);
      int ticks = 0;
      for (int k = 0; k < 1000; ++k) {
        s.tick = static_cast<std::uint64_t>(k);
        s.time_s = 0.01 * k;
        const JointCommand c = engine.Tick(s, r);
        s.joint_angles_rad = c.angles_rad;
        // the kicked ball rolls away along the kick (no ball in this loop): seen 0.3 m on from the
        // kick phase (the plan is frozen then), so the foot's way back need not rise over it
        // (that would lengthen the return beyond the placement's nominal duration)
        if (c.phase == Phase::kKick) r.ball_m = p.placement + 0.3 * Eigen::Vector2d(std::cos(b), std::sin(b));
        if (c.outcome == KickOutcome::kFinished) break;
        if (c.phase != Phase::kStand) ++ticks;
      }
      EXPECT_GE(0.01 * ticks, p.duration_s - 0.015) << "bearing " << bearing_deg << (mode == KickMode::kStrong ? " strong" : "");
      EXPECT_LE(0.01 * ticks, p.duration_s + 0.035) << "bearing " << bearing_deg << (mode == KickMode::kStrong ? " strong" : "");
      EXPECT_DOUBLE_EQ(p.max_distance_m, 0.0) << "no distance model: no range";
    }
  }
}

// With a distance model the placement names the range its face can aim for, and its spreads.
TEST(KickPlacementQuery, DistanceRangeIsTheModelsForTheFace) {
  KickEngine engine(KickEngineConfig{}, std::string(NAOKICK_MODEL_DIR) + "/nao.urdf");
  const KickDistanceModel model = KickDistanceModel::Parse(
      "ball: {rolling_deceleration_m_s2: 0.13}\n"
      "precise: {outside: {foot_speed_mps: [0.2, 0.8], launch_speed_mps: [0.3, 0.9], roll_fraction: 0.9,\n"
      "                    direction_spread_deg: 2.5, distance_spread: 0.1}}\n",
      "test");
  engine.SetDistanceModel(model);
  const KickPlacement side = engine.Placement(M_PI / 2);
  ASSERT_EQ(side.status, PlacementStatus::kOk);
  EXPECT_EQ(StrikeFaceFor(side.face_normal_rad, side.leg == Side::kLeft), StrikeFace::kOutside);
  EXPECT_DOUBLE_EQ(side.min_distance_m, model.MinDistance(false, StrikeFace::kOutside, M_PI / 2));
  EXPECT_DOUBLE_EQ(side.max_distance_m, model.MaxDistance(false, StrikeFace::kOutside, M_PI / 2));
  EXPECT_DOUBLE_EQ(side.direction_spread_deg, 2.5);
  EXPECT_DOUBLE_EQ(side.distance_spread, 0.1);
  const KickPlacement ahead = engine.Placement(0.0);  // the toe: no table
  EXPECT_DOUBLE_EQ(ahead.max_distance_m, 0.0);
}

// The leg a behaviour gets for an automatic request from the placement is the leg the placement
// was computed for (KickLeg::kAuto: left for bearings in (0, pi), else right), at every bearing of
// the circle (1 deg steps), precise and strong: a behaviour that walks to the placement and asks
// for "auto" kicks with the foot the region was measured for. (Before the cross-kick rule asked
// for a ball in front of the feet, a ball behind the left foot kicked to 160-170 deg went to the
// right leg.)
TEST(KickPlacementQuery, TheAutomaticLegAtThePlacementIsThePlacementsLeg) {
  KickEngine engine(KickEngineConfig{}, std::string(NAOKICK_MODEL_DIR) + "/nao.urdf");
  int checked = 0;
  for (const KickMode mode : {KickMode::kPrecise, KickMode::kStrong}) {
    for (int deg = -180; deg < 180; ++deg) {
      const double b = deg * M_PI / 180.0;
      const KickPlacement p = engine.Placement(b, mode);
      if (p.status != PlacementStatus::kOk) continue;
      engine.Reset(false);
      const KickRequest r = KickFromPlacement(p, b, mode);  // (leg: automatic)
      RobotState s = StandingState(engine);
      JointCommand c;
      for (int k = 0; k < 100 && c.phase != Phase::kLean && c.refusal == KickRefusal::kNone; ++k) {
        s.tick = static_cast<std::uint64_t>(k);  // (the start gate may wait a few ticks)
        s.time_s = 0.01 * k;
        c = engine.Tick(s, r);
        s.joint_angles_rad = c.angles_rad;
      }
      EXPECT_EQ(c.phase, Phase::kLean) << "bearing " << deg << (mode == KickMode::kStrong ? " strong" : "")
                                       << ": the automatic kick from the placement " << p.placement.transpose()
                                       << " is not accepted (refusal " << static_cast<int>(c.refusal) << ")";
      if (c.phase == Phase::kLean) {
        EXPECT_EQ(c.kick_left, p.leg == Side::kLeft) << "bearing " << deg << (mode == KickMode::kStrong ? " strong" : "")
                                                     << ", ball " << p.placement.transpose();
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 600);
}

}  // namespace
}  // namespace naokick

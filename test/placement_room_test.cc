// PlacementRoomNear against shapes whose largest inscribed disk is known, and against the
// engine's planner: the room around a claimed region's placement holds the region's 2 cm disk.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "naokick/kick_engine.h"
#include "naokick/kick_placement.h"
#include "naokick/placement_room.h"

namespace naokick {
namespace {

TEST(PlacementRoomTest, ADiskOfAcceptedBallsHasItsRadiusAndCentre) {
  const Eigen::Vector2d c(0.13, -0.04);
  for (double r : {0.015, 0.03, 0.055}) {
    const auto inside = [&](const Eigen::Vector2d& p) { return (p - c).norm() <= r; };
    const PlacementRoom room = PlacementRoomNear(inside, Eigen::Vector2d(0.1, 0.0), 0.12, 0.002);
    // the distance to the nearest refused cell: between r and r plus one grid step
    EXPECT_GE(room.radius_m, r - 1e-9) << r;
    EXPECT_LE(room.radius_m, r + 0.002 + 1e-9) << r;
    EXPECT_LE((room.center - c).norm(), 0.002 + 1e-9) << r;
    EXPECT_NEAR(room.accepted_area_m2, M_PI * r * r, 2.0 * M_PI * r * 0.002) << r;
    EXPECT_EQ(room.cells, 121 * 121);
    // the queried point (0.1, 0) lies 5 cm from the disk's centre: inside only the largest disk
    EXPECT_NEAR(room.radius_at_around_m, std::max(0.0, r - 0.05), 0.0025) << r;
  }
}

TEST(PlacementRoomTest, ABandIsAsRoomyAsHalfItsWidthAndTheGridEdgeBoundsIt) {
  // a diagonal band 3 cm wide: room 1.5 cm, wherever along it
  const Eigen::Vector2d n = Eigen::Vector2d(1.0, 1.0).normalized();
  const auto band = [&](const Eigen::Vector2d& p) { return std::abs(p.dot(n)) <= 0.015; };
  const PlacementRoom room = PlacementRoomNear(band, Eigen::Vector2d::Zero(), 0.1, 0.002);
  EXPECT_GE(room.radius_m, 0.015 - 1e-9);
  EXPECT_LE(room.radius_m, 0.015 + 0.002 + 1e-9);
  EXPECT_LE(std::abs(room.center.dot(n)), 0.002 + 1e-9);
  // everything accepted: the room ends at the first cell beyond the grid
  const PlacementRoom all = PlacementRoomNear([](const Eigen::Vector2d&) { return true; }, Eigen::Vector2d::Zero(), 0.05, 0.01);
  EXPECT_NEAR(all.radius_m, 0.06, 1e-12);
  const PlacementRoom none = PlacementRoomNear([](const Eigen::Vector2d&) { return false; }, Eigen::Vector2d::Zero(), 0.05, 0.01);
  EXPECT_EQ(none.radius_m, 0.0);
  EXPECT_EQ(none.accepted_area_m2, 0.0);
}

TEST(PlacementRoomTest, BadGridIsRefusedWithTheRange) {
  const auto any = [](const Eigen::Vector2d&) { return true; };
  try {
    (void)PlacementRoomNear(any, Eigen::Vector2d::Zero(), 0.1, 0.0);
    FAIL() << "grid 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("grid_m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[0.001, 0.05]"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)PlacementRoomNear(any, Eigen::Vector2d::Zero(), 0.5, 0.004), std::invalid_argument);
  EXPECT_THROW((void)PlacementRoomNear(any, Eigen::Vector2d(std::nan(""), 0.0), 0.1, 0.004), std::invalid_argument);
}

// Every claimed region needs the room for its 2 cm disk around its placement, and the planner
// must accept every ball in it; a region is measured in kick_sim, the room comes from the planner
// alone, so the two are independent checks of one claim.
TEST(PlacementRoomTest, EveryClaimedRegionAtThe30DegreeBearingsHasRoomForItsDisk) {
  KickEngine engine(KickEngineConfig{}, std::string(NAOKICK_MODEL_DIR) + "/nao.urdf");
  engine.SetRegionTable(LoadKickRegionTable(std::string(NAOKICK_MODEL_DIR) + "/kick_regions.yaml"));
  engine.SetDistanceModel(KickDistanceModel::Load(std::string(NAOKICK_MODEL_DIR) + "/kick_distance.yaml"));
  int claimed = 0;
  for (int k = -5; k <= 6; ++k) {
    const double b = k * M_PI / 6.0;
    const KickPlacement p = engine.Placement(b, KickMode::kPrecise, KickLeg::kAuto);
    ASSERT_EQ(p.status, PlacementStatus::kOk) << k * 30;
    KickRequest request;
    request.mode = KickMode::kPrecise;
    request.leg = p.leg == Side::kLeft ? KickLeg::kLeft : KickLeg::kRight;
    const Eigen::Vector2d d(std::cos(b), std::sin(b));
    const auto accepts = [&](const Eigen::Vector2d& ball) {
      request.ball_m = ball;
      request.target_m = ball + 2.0 * d;
      return engine.Accepts(request);
    };
    if (p.region_size == 0) continue;  // (the room there: naokick_region --bearing B --room --json -)
    ++claimed;
    // the room at the placement on naokick_region's grid, out to just past the disk (the grid's
    // edge counts as refused, so the at-placement room is capped at the extent plus one cell)
    const PlacementRoom room = PlacementRoomNear(accepts, p.placement, kMinRegionHalfM + 2.0 * kRoomGridM, kRoomGridM);
    std::printf("bearing %4d deg: %.1f cm of room at the placement (the grid ends at %.1f cm)\n", k * 30,
                100.0 * room.radius_at_around_m, 100.0 * (kMinRegionHalfM + 3.0 * kRoomGridM));
    // the grid cells within 2 cm of the placement lie in the region's disk: all accepted
    EXPECT_GE(room.radius_at_around_m, kMinRegionHalfM - 1e-9) << k * 30;
    // and every ball of the region (a 4 mm grid over its bounding box, the points inside it)
    Eigen::Vector2d lo = p.region[0], hi = p.region[0];
    for (int i = 1; i < p.region_size; ++i) {
      lo = lo.cwiseMin(p.region[static_cast<std::size_t>(i)]);
      hi = hi.cwiseMax(p.region[static_cast<std::size_t>(i)]);
    }
    int inside = 0, refused = 0;
    for (double x = lo.x(); x <= hi.x() + 1e-12; x += kRoomGridM) {
      for (double y = lo.y(); y <= hi.y() + 1e-12; y += kRoomGridM) {
        bool in = true;  // counter-clockwise polygon: left of every edge
        for (int i = 0; i < p.region_size && in; ++i) {
          const Eigen::Vector2d e0 = p.region[static_cast<std::size_t>(i)];
          const Eigen::Vector2d e1 = p.region[static_cast<std::size_t>((i + 1) % p.region_size)];
          in = (e1 - e0).x() * (y - e0.y()) - (e1 - e0).y() * (x - e0.x()) >= -1e-12;
        }
        if (!in) continue;
        ++inside;
        if (!accepts(Eigen::Vector2d(x, y))) {
          ++refused;
          std::printf("bearing %4d deg: ball (%.4f, %.4f) in the region is refused\n", k * 30, x, y);
        }
      }
    }
    EXPECT_GT(inside, 80) << k * 30;  // 16 cm² at least: about 100 points
    EXPECT_EQ(refused, 0) << k * 30 << ": " << refused << " of " << inside << " balls in the claimed region refused";
  }
  EXPECT_GE(claimed, 8);
}

}  // namespace
}  // namespace naokick

// PlacementRoomNear against shapes whose largest inscribed disk is known, and against the
// engine's planner: the room around a claimed region's placement holds the region's 2 cm disk.
#include <cmath>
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

// Every claimed region needs the room for its 2 cm disk; a region is measured in kick_sim, the
// room comes from the planner alone, so the two are independent checks of one claim.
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
    const PlacementRoom room = PlacementRoomNear(accepts, p.placement, 0.08, 0.004);
    std::printf("bearing %4d deg: room %.1f cm at (%.3f, %.3f), %s\n", k * 30, 100.0 * room.radius_m, room.center.x(),
                room.center.y(), p.region_size > 0 ? "region claimed" : "no region");
    if (p.region_size == 0) continue;
    ++claimed;
    EXPECT_GE(room.radius_m, kMinRegionHalfM) << k * 30;
    // and the planner accepts the kick from every corner of the claimed region
    for (int i = 0; i < p.region_size; ++i) EXPECT_TRUE(accepts(p.region[static_cast<std::size_t>(i)])) << k * 30 << " corner " << i;
  }
  EXPECT_GE(claimed, 8);
}

}  // namespace
}  // namespace naokick

// naokick_region: where the ball should lie for a kick, and the region around it within which the
// engine's kicks were measured to go within 10° of the aim (KickEngine::Placement), as JSON.
//
//   naokick_region --bearing DEG [--mode precise|strong] [--leg auto|left|right] [--config F]
//                  [--urdf F] [--regions F] [--room] --json PATH|-
//
// --room adds the planner's room around the placement (placement_room.h): the largest disk of ball
// positions, on a 4 mm grid within 12 cm of it, from each of which the engine accepts the same
// kick (2 m along the bearing, the placement's leg and strength), and the room at the placement
// itself. A region around the placement needs 2 cm of the latter.
//
// Exit status: 0 with the JSON written; 1 when no placement exists for the kick; 2 on bad input
// (one line on stderr naming the flag and what is accepted).

#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>

#include <CLI/CLI.hpp>

#include "naokick/kick_engine.h"
#include "naokick/placement_room.h"

namespace {

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

std::string Point(const Eigen::Vector2d& p) { return "[" + Number(p.x()) + ", " + Number(p.y()) + "]"; }

int Fail(const std::string& message) {
  std::fprintf(stderr, "naokick_region: %s\n", message.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"naokick_region: the ball placement and region for a kick, as JSON"};
  double bearing_deg = std::nan("");
  std::string mode = "precise", leg = "auto", json_path, config_path;
  std::string urdf = NAOKICK_DEFAULT_MODEL_DIR "/nao.urdf";
  std::string regions = NAOKICK_DEFAULT_MODEL_DIR "/kick_regions.yaml";
  std::string distance_model = NAOKICK_DEFAULT_MODEL_DIR "/kick_distance.yaml";
  bool room = false;
  app.add_option("--bearing", bearing_deg, "kick direction atan2(y, x) [deg], [-180, 180]")->required();
  app.add_option("--mode", mode, "precise|strong (default precise)");
  app.add_option("--leg", leg, "auto|left|right (default auto)");
  app.add_option("--config", config_path, "engine parameters (YAML)");
  app.add_option("--urdf", urdf, "robot model (default models/nao.urdf)");
  app.add_option("--regions", regions, "region calibration (default models/kick_regions.yaml; 'none': the geometric placement, no region)");
  app.add_option("--distance-model", distance_model, "distance calibration for the distance range (default models/kick_distance.yaml; 'none': no range, and a kick at full speed: the geometric placement, no region)");
  app.add_flag("--room", room, "also the planner's room around the placement: the largest disk of ball positions (4 mm grid, within 12 cm) from which the kick is accepted");
  app.add_option("--json", json_path, "write the JSON to PATH, or '-' for stdout")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return Fail(std::string(e.what()) + " (see --help)");
  }
  if (!std::isfinite(bearing_deg) || std::abs(bearing_deg) > 180.0) {
    return Fail("--bearing " + Number(bearing_deg) + " is out of range; accepted: a number of degrees in [-180, 180]");
  }
  naokick::KickMode m;
  if (mode == "precise") m = naokick::KickMode::kPrecise;
  else if (mode == "strong") m = naokick::KickMode::kStrong;
  else return Fail("--mode '" + mode + "' is not known; accepted: precise|strong");
  naokick::KickLeg l;
  if (leg == "auto") l = naokick::KickLeg::kAuto;
  else if (leg == "left") l = naokick::KickLeg::kLeft;
  else if (leg == "right") l = naokick::KickLeg::kRight;
  else return Fail("--leg '" + leg + "' is not known; accepted: auto|left|right");
  std::string out;
  try {
    const naokick::KickEngineConfig config =
        config_path.empty() ? naokick::KickEngineConfig{} : naokick::LoadKickEngineConfig(config_path);
    naokick::KickEngine engine(config, urdf);
    if (regions != "none") engine.SetRegionTable(naokick::LoadKickRegionTable(regions));
    if (distance_model != "none") {
      try {
        engine.SetDistanceModel(naokick::KickDistanceModel::Load(distance_model));
      } catch (const std::exception& e) {
        return Fail("--distance-model: " + std::string(e.what()) + "; accepted: a distance calibration or 'none'");
      }
    }
    const naokick::KickPlacement p = engine.Placement(bearing_deg * M_PI / 180.0, m, l);
    if (p.status != naokick::PlacementStatus::kOk) {
      std::fprintf(stderr, "naokick_region: no ball position near the foot gives an accepted %s kick at %s deg with the %s leg\n",
                   mode.c_str(), Number(bearing_deg).c_str(), p.leg == naokick::Side::kLeft ? "left" : "right");
      return 1;
    }
    out = "{\"bearing_deg\": " + Number(bearing_deg) + ", \"mode\": \"" + mode + "\", \"leg\": \"" +
          (p.leg == naokick::Side::kLeft ? "left" : "right") + "\", \"face_normal_deg\": " +
          Number(p.face_normal_rad * 180.0 / M_PI) + ", \"foot_yaw_deg\": " + Number(p.foot_yaw_rad * 180.0 / M_PI) +
          ", \"placement\": " + Point(p.placement) + ", \"geometric_placement\": " + Point(p.geometric) +
          ", \"region\": [";
    for (int i = 0; i < p.region_size; ++i) out += (i ? ", " : "") + Point(p.region[static_cast<std::size_t>(i)]);
    out += "]";
    if (p.region_max_foot_speed_mps > 0.0) {
      out += ", \"region_foot_speeds_mps\": " + Point(Eigen::Vector2d(p.region_min_foot_speed_mps, p.region_max_foot_speed_mps));
    }
    out += ", \"duration_s\": " + Number(p.duration_s) + ", \"distance_range_m\": " +
           Point(Eigen::Vector2d(p.min_distance_m, p.max_distance_m)) + ", \"direction_spread_deg\": " +
           Number(p.direction_spread_deg) + ", \"distance_spread\": " + Number(p.distance_spread);
    if (room) {
      const Eigen::Vector2d d(std::cos(p.bearing_rad), std::sin(p.bearing_rad));
      naokick::KickRequest request;
      request.action = naokick::KickAction::kKick;
      request.mode = m;
      request.leg = p.leg == naokick::Side::kLeft ? naokick::KickLeg::kLeft : naokick::KickLeg::kRight;
      const auto accepts = [&](const Eigen::Vector2d& ball) {
        request.ball_m = ball;
        request.target_m = ball + 2.0 * d;
        return engine.Accepts(request);
      };
      const naokick::PlacementRoom r =
          naokick::PlacementRoomNear(accepts, p.placement, naokick::kRoomExtentM, naokick::kRoomGridM);
      out += ", \"room\": {\"radius_m\": " + Number(r.radius_m) + ", \"center\": " + Point(r.center) +
             ", \"radius_at_placement_m\": " + Number(r.radius_at_around_m) + ", \"accepted_area_m2\": " +
             Number(r.accepted_area_m2) + ", \"grid_m\": " + Number(naokick::kRoomGridM) + ", \"extent_m\": " +
             Number(naokick::kRoomExtentM) + "}";
    }
    out += "}\n";
  } catch (const std::exception& e) {
    return Fail(e.what());
  }
  if (json_path == "-") {
    std::fputs(out.c_str(), stdout);
    return 0;
  }
  std::ofstream f(json_path);
  if (!(f << out)) return Fail("--json '" + json_path + "' cannot be written; accepted: a writable file path or '-'");
  return 0;
}

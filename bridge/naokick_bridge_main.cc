// naokick_bridge: a KickEngine hosted behind LCM (issue 5).
//
//   naokick_bridge --lcm URL [--config PATH] [--urdf PATH] [--state-timeout S] [--stats PATH]
//
// Each NAOKICK_STATE message → one engine tick → one NAOKICK_COMMAND (same tick) and one
// NAOKICK_STATUS; NAOKICK_REQUEST sets the request of the next tick (rules in lcm_bridge.h).
// Runs until SIGINT/SIGTERM (or --exit-after S without any message), then prints one line with
// the tick count and the latency (state received → command published, median / p99) and writes
// --stats. Exit status: 0 after a signal or --exit-after, 2 bad input (one line on stderr).

#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>


#include <CLI/CLI.hpp>

#include "cli_util.h"
#include "engine_cli.h"
#include <lcm/lcm-cpp.hpp>

#include "lcm_bridge.h"
#include "naokick/kick_engine.h"
#include "naokick/kick_engine_config.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }


using naokick::cli::OneLine;
using naokick::cli::SilencedStderr;
using naokick::cli::UsageError;

int Run(int argc, char** argv) {
  CLI::App app{"naokick_bridge: the naokick KickEngine behind LCM (NAOKICK_STATE/REQUEST in, NAOKICK_COMMAND/STATUS out)",
               "naokick_bridge"};
  std::string url = "udpm://239.255.76.67:7667?ttl=0";
  std::string config_path, stats_path;
  std::string urdf_path = std::string(NAOKICK_MODEL_DIR) + "/nao.urdf";
  std::string distance_path = std::string(NAOKICK_MODEL_DIR) + "/kick_distance.yaml";
  std::string regions_path = std::string(NAOKICK_MODEL_DIR) + "/kick_regions.yaml";
  double state_timeout_s = 0.1, exit_after_s = 0.0;
  app.add_option("--lcm", url, "LCM URL (default udpm://239.255.76.67:7667?ttl=0: this host only)");
  app.add_option("--config", config_path, "engine parameters (YAML, KickEngineConfig fields)");
  app.add_option("--urdf", urdf_path, "robot model (default models/nao.urdf)");
  app.add_option("--distance-model", distance_path, "distance control from this calibration (default models/kick_distance.yaml; 'none': off)");
  app.add_option("--regions", regions_path, "the face's aim offsets per bearing from this region calibration "
                                           "(default models/kick_regions.yaml; 'none': the face along the target)");
  app.add_option("--state-timeout", state_timeout_s, "no state for this long → hold command [s] (default 0.1)");
  app.add_option("--exit-after", exit_after_s, "exit after this long without any message [s] (default 0: never)");
  app.add_option("--stats", stats_path, "write counters and latency JSON to PATH at exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    throw UsageError("command line", OneLine(e.what()), "the flags listed by naokick_bridge --help");
  }
  if (!(exit_after_s >= 0.0 && exit_after_s <= 86400.0)) {
    throw UsageError("--exit-after", std::to_string(exit_after_s) + " is out of range", "seconds in [0, 86400]");
  }

  naokick::KickEngineConfig config;
  if (!config_path.empty()) {
    try {
      config = naokick::LoadKickEngineConfig(config_path);
    } catch (const std::exception& e) {
      throw UsageError("--config", OneLine(e.what()), "a YAML file of KickEngineConfig fields in their ranges");
    }
  }
  std::optional<naokick::KickEngine> engine;
  try {
    const SilencedStderr quiet;
    engine.emplace(config, urdf_path);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--config", OneLine(e.what()), "KickEngineConfig fields in their ranges");
  } catch (const std::exception& e) {
    throw UsageError("--urdf", OneLine(e.what()), "a NAO URDF like models/nao.urdf");
  }
  if (distance_path != "none") engine->SetDistanceModel(naokick::cli::LoadDistanceOption(distance_path));
  if (regions_path != "none") engine->SetRegionTable(naokick::cli::LoadRegionOption(regions_path));

  naokick::bridge::LcmBridgeConfig bc;
  bc.state_timeout_s = state_timeout_s;
  try {
    bc.Validate();
  } catch (const std::exception& e) {
    throw UsageError("--state-timeout", OneLine(e.what()), "seconds in (0, 10]");
  }
  lcm::LCM lcm(url);
  if (!lcm.good()) throw UsageError("--lcm", "cannot open '" + url + "'", "an LCM URL such as udpm://239.255.76.67:7667?ttl=0");
  naokick::bridge::LcmBridge bridge(&lcm, &*engine, bc);
  bridge.Subscribe();

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::fprintf(stderr, "naokick_bridge: listening on %s\n", url.c_str());
  std::int64_t last_message_us = naokick::bridge::WallClockUs();
  while (g_stop == 0) {
    // 2 ms: the state watchdog's resolution; the engine tick itself never waits on I/O
    const int handled = lcm.handleTimeout(2);
    const std::int64_t now = naokick::bridge::WallClockUs();
    if (handled > 0) last_message_us = now;
    if (handled < 0) break;
    bridge.OnIdle(now);
    if (exit_after_s > 0.0 && static_cast<double>(now - last_message_us) > exit_after_s * 1e6) break;
  }

  const naokick::bridge::LatencyStats lat = bridge.ComputeLatencyStats();
  const naokick::bridge::BridgeCounters& c = bridge.counters();
  std::fprintf(stderr,
               "naokick_bridge: %llu ticks, latency state received -> command published: median %.1f us, "
               "p99 %.1f us, max %.1f us; command %d bytes; %llu undecodable dropped\n",
               static_cast<unsigned long long>(c.ticks), lat.median_us, lat.p99_us, lat.max_us,
               bridge.last_command_bytes(), static_cast<unsigned long long>(c.undecodable));
  if (!stats_path.empty()) {
    std::ofstream out(stats_path, std::ios::trunc);
    out << "{\"ticks\": " << c.ticks << ", \"states\": " << c.states << ", \"retransmits\": " << c.retransmits
        << ", \"stale\": " << c.stale << ", \"non_finite\": " << c.non_finite << ", \"gaps\": " << c.gaps
        << ", \"timeouts\": " << c.timeouts << ", \"requests\": " << c.requests
        << ", \"bad_requests\": " << c.bad_requests << ", \"undecodable\": " << c.undecodable
        << ", \"publish_errors\": " << c.publish_errors << ", \"command_bytes\": " << bridge.last_command_bytes()
        << ", \"latency_us\": {\"count\": " << lat.count << ", \"median\": " << lat.median_us
        << ", \"p99\": " << lat.p99_us << ", \"max\": " << lat.max_us << "}}\n";
    if (!out) throw UsageError("--stats", "'" + stats_path + "' could not be written", "a writable file path");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "naokick_bridge: %s\n", OneLine(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "naokick_bridge: internal error: %s\n", OneLine(e.what()).c_str());
    return 1;
  }
}

// libFuzzer target: the YAML configuration parser, ParseKickEngineConfig (issue 7).
//
// Any text either parses into a configuration that validates, or is refused with a
// std::runtime_error whose message names the source ("config 'fuzz': ..."). Anything else — a
// yaml-cpp exception escaping untranslated, std::invalid_argument, a crash, a sanitizer report —
// is a finding. A configuration that parses is then used: an engine is built from it (it may
// refuse with std::invalid_argument / std::runtime_error, e.g. a Riccati solve that does not
// converge) and ticked through a kick, and every command must pass fuzz::CheckCommand.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

#include "fuzz_checks.h"
#include "naokick/kick_engine.h"
#include "naokick/kick_engine_config.h"

namespace {

[[noreturn]] void Finding(const char* what, const char* message) {
  std::fprintf(stderr, "fuzz finding: %s: %s\n", what, message);
  std::fflush(stderr);
  std::abort();
}

void Drive(const naokick::KickEngineConfig& config) {
  std::unique_ptr<naokick::KickEngine> engine;
  try {
    engine = std::make_unique<naokick::KickEngine>(config, std::string(NAOKICK_MODEL_DIR) + "/nao.urdf");
  } catch (const std::invalid_argument&) {
    return;
  } catch (const std::runtime_error&) {
    return;
  }
  naokick::RobotState state;
  state.fsr_n.fill(13.0);
  naokick::KickRequest request;
  request.action = naokick::KickAction::kKick;
  request.id = 1;
  naokick::JointCommand previous;
  const double dt = engine->config().dt_s;
  for (std::uint64_t k = 0; k < 250; ++k) {  // through the kick phase
    state.tick = k;
    state.time_s = static_cast<double>(k) * dt;
    state.joint_angles_rad = k == 0 ? engine->StandPose() : previous.angles_rad;
    const naokick::JointCommand cmd = engine->Tick(state, request);
    naokick::fuzz::CheckCommand(engine->model(), dt, k == 0 ? nullptr : &previous, cmd, k);
    previous = cmd;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  naokick::KickEngineConfig config;
  try {
    config = naokick::ParseKickEngineConfig(text, "fuzz");
  } catch (const YAML::Exception& e) {
    Finding("a yaml-cpp exception escaped ParseKickEngineConfig", e.what());
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind("config 'fuzz': ", 0) != 0) Finding("message does not name the source", e.what());
    return 0;
  } catch (const std::exception& e) {
    Finding("ParseKickEngineConfig threw something other than std::runtime_error", e.what());
  }
  try {
    config.Validate();
  } catch (const std::exception& e) {
    Finding("a parsed configuration does not validate", e.what());
  }
  Drive(config);
  return 0;
}

#pragma once
/// @file engine_cli.h
/// Loading the engine for a command-line tool (not part of the library): a bad --config or
/// --urdf becomes the one-line UsageError of the README's kick_sim section instead of an exception or urdfdom's own
/// stderr output.

#include <optional>
#include <stdexcept>
#include <string>

#include "cli_util.h"
#include "naokick/kick_engine.h"
#include "naokick/kick_engine_config.h"
#include "naokick/kick_placement.h"

namespace naokick::cli {

/// LoadKickEngineConfig(path), or UsageError("--config", why, "a YAML file of KickEngineConfig
/// fields in their ranges").
inline KickEngineConfig LoadConfigOption(const std::string& path) {
  try {
    return LoadKickEngineConfig(path);
  } catch (const std::exception& e) {
    throw UsageError("--config", OneLine(e.what()), "a YAML file of KickEngineConfig fields in their ranges");
  }
}

/// KickDistanceModel::Load(path), or UsageError("--distance-model", why, ...).
inline KickDistanceModel LoadDistanceOption(const std::string& path) {
  try {
    return KickDistanceModel::Load(path);
  } catch (const std::exception& e) {
    throw UsageError("--distance-model", OneLine(e.what()), "a distance calibration written by tools/calibrate_distance.py, or 'none'");
  }
}

/// LoadKickRegionTable(path), or UsageError("--regions", why, ...): the placement regions and the
/// faces' aim offsets the engine kicks with (KickRegionEntry::aim_offset_rad).
inline KickRegionTable LoadRegionOption(const std::string& path) {
  try {
    return LoadKickRegionTable(path);
  } catch (const std::exception& e) {
    throw UsageError("--regions", OneLine(e.what()), "a region table written by tools/calibrate_regions.py, or 'none'");
  }
}

/// Constructs the engine into `engine`; a config it refuses is UsageError("--config"), a model it
/// cannot load UsageError("--urdf").
inline void MakeEngine(const KickEngineConfig& config, const std::string& urdf_path, std::optional<KickEngine>* engine) {
  try {
    const SilencedStderr quiet;
    engine->emplace(config, urdf_path);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--config", OneLine(e.what()), "KickEngineConfig fields in their ranges");
  } catch (const std::exception& e) {
    throw UsageError("--urdf", OneLine(e.what()), "a NAO URDF like models/nao.urdf");
  }
}

}  // namespace naokick::cli

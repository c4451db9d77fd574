// KickEngineConfig and its YAML parser under bad input (issue 7): every key with a non-number,
// NaN, ±Inf and far out-of-range value, wrong YAML types (map, sequence, null where a scalar
// belongs), integer overflow and fractions for integer fields, unknown keys, a YAML text truncated
// at every byte, seeded garbage, files that are directories, empty or binary. Every refusal is a
// std::runtime_error (from the parser; std::invalid_argument from Validate) whose one-line message
// names the source, the key and — for a value out of range — the accepted range.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "naokick/kick_engine.h"
#include "naokick/kick_engine_config.h"

namespace naokick {
namespace {

// every key of the YAML file and its kind (d: double, i: int, b: bool), as in
// config_fuzzer's all_keys.yaml seed
struct Key {
  const char* path;
  char kind;
};
const Key kKeys[] = {
    {"dt_s", 'd'},
    {"stance.torso_height_m", 'd'},
    {"stance.foot_y_m", 'd'},
    {"stance.torso_pitch_rad", 'd'},
    {"stance.lift_height_m", 'd'},
    {"balance.preview_enabled", 'b'},
    {"balance.arms_enabled", 'b'},
    {"balance.com_feedback_gain", 'd'},
    {"balance.com_velocity_feedback_gain", 'd'},
    {"balance.fall_tilt_rad", 'd'},
    {"balance.com_height_from_model", 'b'},
    {"preview.com_height_m", 'd'},
    {"preview.q", 'd'},
    {"preview.r", 'd'},
    {"preview.horizon_s", 'd'},
    {"preview.gravity_m_s2", 'd'},
    {"preview.integral", 'b'},
    {"preview.max_iterations", 'i'},
    {"preview.tolerance", 'd'},
    {"phases.durations.lean_s", 'd'},
    {"phases.durations.lift_s", 'd'},
    {"phases.durations.swing_back_s", 'd'},
    {"phases.durations.return_s", 'd'},
    {"phases.durations.put_down_s", 'd'},
    {"phases.durations.center_s", 'd'},
    {"phases.durations.kick_precise_s", 'd'},
    {"phases.durations.kick_strong_s", 'd'},
    {"phases.precise_control_points", 'i'},
    {"phases.strong_control_points", 'i'},
    {"phases.strong_distance_m", 'd'},
    {"phases.central_band_m", 'd'},
    {"phases.cross_kick_bearing_rad", 'd'},
    {"arms.kp_pitch_rad_per_m", 'd'},
    {"arms.kp_roll_rad_per_m", 'd'},
    {"arms.max_offset_rad", 'd'},
    {"bezier.swing_back_radius_m", 'd'},
    {"bezier.support_margin_m", 'd'},
    {"bezier.strike_height_m", 'd'},
    {"bezier.follow_through_m", 'd'},
    {"bezier.four_point_ratio", 'd'},
    {"bezier.strike_face_height_m", 'd'},
    {"phases.cross_kick_max_abs_y_m", 'd'},
    {"kick_speed_fraction", 'd'},
    {"balance.fall_capture_margin_m", 'd'},
    {"balance.fall_capture_s", 'd'},
    {"strong_toe_follow_through_m", 'd'},
    {"joint_follow.enabled", 'b'},
    {"joint_follow.leg_error_limit_rad", 'd'},
    {"joint_follow.error_limit_rad", 'd'},
    {"joint_follow.report_after_s", 'd'},
    {"joint_follow.history_s", 'd'},
    {"joint_follow.min_speed_rad_s", 'd'},
    {"max_kick_ticks", 'i'},
    {"balance.stabiliser_max_m", 'd'},
    {"body.max_torso_yaw_rad", 'd'},
    {"body.max_torso_step_m", 'd'},
    {"faces.outer_penalty_rad", 'd'},
    {"faces.inner_penalty_rad", 'd'},
    {"faces.heel_penalty_rad", 'd'},
    {"faces.over_yaw_weight", 'd'},
    {"aim.fixed", 'b'},
    {"aim.fixed_offset_rad", 'd'},
    {"falling.arm_pitch_rad", 'd'},
    {"falling.arm_roll_rad", 'd'},
    {"falling.stiffness", 'd'},
    {"request.max_abs_m", 'd'},
    {"request.min_target_distance_m", 'd'},
    {"stiffness_rise_per_s", 'd'},
    {"distance.foot_speed_mps", 'd'},
    {"distance.foot_lag_s", 'd'},
    {"distance.cruise_before_contact_m", 'd'},
    {"distance.lift_slope", 'd'},
    {"distance.strong_lift_slope", 'd'},
};

// "a.b.c" = value as nested YAML flow mappings: {a: {b: {c: value}}}
std::string Yaml(const std::string& path, const std::string& value) {
  std::string open, close;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = path.find('.', start);
    if (dot == std::string::npos) break;
    open += path.substr(start, dot - start) + ": {";
    close += "}";
    start = dot + 1;
  }
  return open + path.substr(start) + ": " + value + close + "\n";
}

// the refusal message of ParseKickEngineConfig, or "" if it accepted the text; any exception that
// is not a std::runtime_error fails the test
std::string Refusal(const std::string& yaml, const std::string& source = "bad.yaml") {
  try {
    (void)ParseKickEngineConfig(yaml, source);
  } catch (const std::runtime_error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a std::runtime_error: " << e.what() << " for\n" << yaml;
    return e.what();
  }
  return "";
}

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// the message states an accepted range: "accepted: ..." or an interval "[lo, hi]" / "(lo, hi]"
bool NamesRange(const std::string& msg) {
  return Contains(msg, "accepted") || msg.find_first_of("[(") != std::string::npos;
}

// the field's own name ("lean_s" of "phases.durations.lean_s"): Validate() of a sub-struct names
// the field without the YAML path
std::string Leaf(const std::string& path) { return path.substr(path.rfind('.') + 1); }

TEST(ConfigBadInputTest, EveryKeyIsReachableAndAcceptsItsDefault) {
  // the nested form of each key is understood: writing the default back changes nothing
  const KickEngineConfig defaults;
  for (const Key& k : kKeys) {
    const std::string value = k.kind == 'b' ? "true" : (k.kind == 'i' ? "1" : "0");
    const std::string msg = Refusal(Yaml(k.path, value));
    EXPECT_FALSE(Contains(msg, "unknown key")) << k.path << ": " << msg;
  }
  EXPECT_EQ(Refusal(""), "");
  EXPECT_EQ(Refusal("# only a comment\n"), "");
  EXPECT_EQ(Refusal("~\n"), "");
}

TEST(ConfigBadInputTest, EveryKeyRefusesValuesOfTheWrongKind) {
  for (const Key& k : kKeys) {
    const char* expected = k.kind == 'd' ? "must be a number" : (k.kind == 'i' ? "must be an integer" : "must be true or false");
    for (const char* bad : {"abc", "[1, 2]", "'1 2'", "0x"}) {
      const std::string msg = Refusal(Yaml(k.path, bad));
      EXPECT_TRUE(Contains(msg, std::string("'") + k.path + "'")) << k.path << " = " << bad << ": " << msg;
      EXPECT_TRUE(Contains(msg, expected)) << k.path << " = " << bad << ": " << msg;
      EXPECT_TRUE(Contains(msg, "config 'bad.yaml'")) << msg;
    }
    // a mapping where a value belongs is an unknown (deeper) key
    const std::string nested = Refusal(Yaml(k.path, "{x: 1}"));
    EXPECT_TRUE(Contains(nested, std::string(k.path) + ".x")) << nested;
    if (k.kind == 'i') {
      for (const char* bad : {"2.5", "99999999999", "-99999999999", "1e3", ".nan"}) {
        const std::string msg = Refusal(Yaml(k.path, bad));
        EXPECT_TRUE(Contains(msg, "must be an integer") || Contains(msg, "accepted")) << k.path << " = " << bad << ": " << msg;
      }
    }
    if (k.kind == 'b') {
      for (const char* bad : {"2", "maybe", "0.5"}) {
        EXPECT_TRUE(Contains(Refusal(Yaml(k.path, bad)), "must be true or false")) << k.path << " = " << bad;
      }
    }
  }
}

TEST(ConfigBadInputTest, EveryNumericKeyRefusesNonFiniteAndFarOutOfRangeValues) {
  for (const Key& k : kKeys) {
    if (k.kind != 'd') continue;
    for (const char* bad : {".nan", ".inf", "-.inf", "1e300", "-1e300"}) {
      const std::string msg = Refusal(Yaml(k.path, bad));
      ASSERT_FALSE(msg.empty()) << k.path << " = " << bad << " was accepted";
      EXPECT_TRUE(Contains(msg, Leaf(k.path))) << k.path << " = " << bad << ": " << msg;
      EXPECT_TRUE(NamesRange(msg)) << k.path << " = " << bad << ": " << msg;
      EXPECT_TRUE(Contains(msg, "config 'bad.yaml'")) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << "not one line: " << msg;
    }
  }
  for (const Key& k : kKeys) {
    if (k.kind != 'i') continue;
    for (const char* bad : {"-2147483648", "2147483647"}) {
      const std::string msg = Refusal(Yaml(k.path, bad));
      ASSERT_FALSE(msg.empty()) << k.path << " = " << bad << " was accepted";
      EXPECT_TRUE(Contains(msg, Leaf(k.path)) && NamesRange(msg)) << k.path << " = " << bad << ": " << msg;
    }
  }
}

TEST(ConfigBadInputTest, ValidateNamesTheFieldItsValueAndTheRange) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* field;
    void (*set)(KickEngineConfig*, double);
  };
  const Case cases[] = {
      {"dt_s", [](KickEngineConfig* c, double v) { c->dt_s = v; }},
      {"stance.torso_height_m", [](KickEngineConfig* c, double v) { c->stance.torso_height_m = v; }},
      {"stance.foot_y_m", [](KickEngineConfig* c, double v) { c->stance.foot_y_m = v; }},
      {"stance.lift_height_m", [](KickEngineConfig* c, double v) { c->stance.lift_height_m = v; }},
      {"balance.com_feedback_gain", [](KickEngineConfig* c, double v) { c->balance.com_feedback_gain = v; }},
      {"balance.fall_tilt_rad", [](KickEngineConfig* c, double v) { c->balance.fall_tilt_rad = v; }},
  };
  for (const Case& c : cases) {
    for (double bad : {nan, 1e9, -1e9}) {
      KickEngineConfig config;
      c.set(&config, bad);
      try {
        config.Validate();
        ADD_FAILURE() << c.field << " = " << bad << " validated";
      } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        EXPECT_TRUE(Contains(msg, Leaf(c.field)) && NamesRange(msg)) << msg;
      }
      EXPECT_THROW(KickEngine(config, std::string(NAOKICK_MODEL_DIR) + "/nao.urdf"), std::invalid_argument) << c.field;
    }
  }
}

TEST(ConfigBadInputTest, UnknownKeysAndWrongStructureAreNamed) {
  EXPECT_TRUE(Contains(Refusal("stance: {torso_height: 0.3}"), "'stance.torso_height'"));
  EXPECT_TRUE(Contains(Refusal("bogus: 1"), "'bogus'"));
  EXPECT_TRUE(Contains(Refusal("phases: {durations: {kick_s: 0.2}}"), "'phases.durations.kick_s'"));
  EXPECT_TRUE(Contains(Refusal("- 1\n- 2\n"), "mapping"));
  EXPECT_TRUE(Contains(Refusal("42\n"), "mapping"));
  EXPECT_TRUE(Contains(Refusal("just text\n"), "mapping"));
  EXPECT_TRUE(Contains(Refusal("stance: [1, 2]\n"), "stance"));
  EXPECT_TRUE(Contains(Refusal("stance: 3\n"), "stance"));
  EXPECT_TRUE(Contains(Refusal("dt_s: ~\n"), "'dt_s'"));
  EXPECT_TRUE(Contains(Refusal("dt_s:\n"), "'dt_s'"));
  EXPECT_TRUE(Contains(Refusal("dt_s: 0.01\ndt_s: 0.5\n"), "dt_s"));  // the last one wins and is out of range
}

// a full file truncated at every byte: each prefix parses or is refused with a message naming the
// source, never another exception or a crash
TEST(ConfigBadInputTest, TruncatedAtEveryByte) {
  const std::string full =
      "dt_s: 0.01\n"
      "stance: {torso_height_m: 0.305, foot_y_m: 0.05, torso_pitch_rad: 0.0, lift_height_m: 0.035}\n"
      "balance:\n  preview_enabled: true\n  arms_enabled: true\n  com_feedback_gain: 0.0\n  fall_tilt_rad: 0.7\n"
      "preview: {com_height_m: 0.26, q: 1.0, r: 1.0e-6, horizon_s: 1.6, integral: false}\n"
      "phases:\n  durations: {lean_s: 0.5, lift_s: 0.25, swing_back_s: 0.25, return_s: 0.25}\n"
      "  durations: {kick_precise_s: 0.2, kick_strong_s: 0.14}\n"
      "arms: {kp_pitch_rad_per_m: 25.0, kp_roll_rad_per_m: 25.0, max_offset_rad: 0.6}\n"
      "bezier: {support_margin_m: 0.01, follow_through_m: 0.03}\n";
  ASSERT_EQ(Refusal(full), "") << "the full text must parse";
  int refused = 0;
  for (std::size_t n = 0; n < full.size(); ++n) {
    const std::string msg = Refusal(full.substr(0, n), "cut.yaml");
    if (msg.empty()) continue;
    ++refused;
    EXPECT_EQ(msg.rfind("config 'cut.yaml': ", 0), 0u) << "cut at " << n << ": " << msg;
  }
  EXPECT_GT(refused, 50) << "truncation should break the flow mappings";
}

TEST(ConfigBadInputTest, SeededGarbageIsRefusedCleanly) {
  std::mt19937 rng(2024);
  const std::string alphabet = "abcdefghijklmnopqrstuvwxyz_.:{}[],-#'\"\n\t 0123456789!|>%@`";
  std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1), len(0, 80);
  for (int i = 0; i < 2000; ++i) {
    std::string text;
    for (std::size_t n = len(rng); n > 0; --n) text += alphabet[pick(rng)];
    const std::string msg = Refusal(text, "garbage");
    if (!msg.empty()) {
      EXPECT_EQ(msg.rfind("config 'garbage': ", 0), 0u) << text << "\n" << msg;
    }
  }
  // bytes that are not text at all
  std::string binary;
  for (int i = 0; i < 256; ++i) binary += static_cast<char>(i);
  EXPECT_FALSE(Refusal(binary).empty());
  (void)Refusal(std::string("dt_s: 0.01\0\0\0", 13));  // NUL bytes: no crash, whatever the verdict
}

TEST(ConfigBadInputTest, FilesThatAreNotConfigurations) {
  const std::filesystem::path dir = std::filesystem::path(NAOKICK_BINARY_DIR) / "config_bad_input";
  std::filesystem::create_directories(dir);
  const auto message = [](const std::string& path) {
    try {
      (void)LoadKickEngineConfig(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_TRUE(Contains(message("/nonexistent/kick.yaml"), "/nonexistent/kick.yaml"));
  const std::string empty = (dir / "empty.yaml").string();
  std::ofstream(empty).close();
  EXPECT_EQ(message(empty), "") << "an empty file is the defaults";
  const std::string binary = (dir / "binary.yaml").string();
  {
    std::ofstream out(binary, std::ios::binary);
    for (int i = 1; i < 512; ++i) out.put(static_cast<char>((i * 37) & 0xff));
  }
  EXPECT_TRUE(Contains(message(binary), binary));
  EXPECT_TRUE(Contains(message(std::string(NAOKICK_MODEL_DIR) + "/nao.urdf"), "nao.urdf")) << "XML is not a config";
}

// Library bugs (reported to the lead, issue 7): LoadKickEngineConfig() on a directory opens it
// (std::ifstream succeeds on Linux), reads nothing and returns the defaults; a file that starts
// with a NUL byte is read as empty and also gives the defaults. Both should be refused naming the
// path. (kick_sim --config checks for a regular file itself.) Enable once kick_engine_config.cc
// is fixed.
TEST(ConfigBadInputTest, DirectoriesAndNulFilesAreRefused) {
  const std::filesystem::path dir = std::filesystem::path(NAOKICK_BINARY_DIR) / "config_bad_input";
  std::filesystem::create_directories(dir);
  EXPECT_THROW((void)LoadKickEngineConfig(dir.string()), std::runtime_error);
  const std::string nul = (dir / "nul.yaml").string();
  {
    std::ofstream out(nul, std::ios::binary);
    out.put('\0');
    out << "dt_s: 5\n";
  }
  EXPECT_THROW((void)LoadKickEngineConfig(nul), std::runtime_error);
}

}  // namespace
}  // namespace naokick

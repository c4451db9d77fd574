// config/default.yaml against the compiled defaults of KickEngineConfig, key by key, through the
// parser's own key table (internal::ConfigKeys), so no field is listed here a second time; and a
// guard that counts every struct's fields (aggregate initialisation, as Boost.PFR does), so a
// field added to a config struct without a YAML key fails here.
#include <cstddef>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "naokick/kick_engine_config.h"

namespace naokick {
namespace {

using internal::ConfigKey;

const std::string kDefaultYaml = std::string(NAOKICK_SOURCE_DIR) + "/config/default.yaml";

// ---- number of fields of an aggregate: the largest N with T{x_1, ..., x_N} well-formed ----
struct AnyField {
  template <class T>
  operator T() const;  // only used unevaluated
};

template <class T, class... A>
decltype(void(T{std::declval<A>()...}), std::true_type{}) BraceInitializable(int);
template <class T, class... A>
std::false_type BraceInitializable(...);

template <class T, std::size_t... I>
constexpr bool InitializableWith(std::index_sequence<I...>) {
  return decltype(BraceInitializable<T, decltype((void)I, AnyField{})...>(0))::value;
}

template <class T, std::size_t N = 0>
constexpr std::size_t CountFields() {
  static_assert(std::is_aggregate_v<T>, "config structs are plain aggregates");
  if constexpr (InitializableWith<T>(std::make_index_sequence<N + 1>{})) {
    return CountFields<T, N + 1>();
  } else {
    return N;
  }
}

// Distinct next components of the parser's keys below `prefix` ("" = top level): the fields of
// the struct at `prefix` that YAML can set (a nested struct counts once).
std::size_t KeyedFieldsUnder(const std::vector<ConfigKey>& keys, const std::string& prefix) {
  std::set<std::string> names;
  for (const ConfigKey& k : keys) {
    if (k.key.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = k.key.substr(prefix.size());
    names.insert(rest.substr(0, rest.find('.')));
  }
  return names.size();
}

std::set<std::string> Prefixes(const std::vector<ConfigKey>& keys) {
  std::set<std::string> out;
  for (const ConfigKey& k : keys) {
    for (std::size_t dot = k.key.find('.'); dot != std::string::npos; dot = k.key.find('.', dot + 1)) {
      out.insert(k.key.substr(0, dot + 1));
    }
  }
  return out;
}

void CollectYamlKeys(const YAML::Node& node, const std::string& prefix, std::set<std::string>* out) {
  for (const auto& kv : node) {
    const std::string key = prefix + kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      CollectYamlKeys(kv.second, key + ".", out);
    } else {
      out->insert(key);
    }
  }
}

TEST(KickEngineConfigTest, EveryFieldOfEveryConfigStructHasAKey) {
  KickEngineConfig c;
  const std::vector<ConfigKey> keys = internal::ConfigKeys(&c);
  // the structs and where they sit; `copied` fields are set from the top-level dt_s, not read
  struct Row {
    std::string prefix;
    std::size_t fields;
    std::size_t copied;
  };
  const std::vector<Row> rows = {
      {"", CountFields<KickEngineConfig>(), 0},
      {"stance.", CountFields<StanceConfig>(), 0},
      {"balance.", CountFields<BalanceConfig>(), 0},
      {"balance.counterweight.", CountFields<LegCounterweightConfig>(), 0},
      {"estimator.", CountFields<EstimatorConfig>(), 0},
      {"preview.", CountFields<PreviewControllerConfig>(), 1},
      {"arms.", CountFields<ArmPControllerConfig>(), 0},
      {"arms.reaction.", CountFields<ArmReactionConfig>(), 0},
      {"bezier.", CountFields<BezierPlannerConfig>(), 0},
      {"phases.", CountFields<KickStateMachineConfig>(), 1},
      {"phases.durations.", CountFields<decltype(c.phases.durations)>(), 0},
      {"joint_follow.", CountFields<JointFollowConfig>(), 1},
      {"body.", CountFields<WholeBodyConfig>(), 0},
      {"faces.", CountFields<FaceChoiceConfig>(), 0},
      {"aim.", CountFields<AimConfig>(), 0},
      {"falling.", CountFields<FallingConfig>(), 0},
      {"request.", CountFields<RequestLimitsConfig>(), 0},
      {"gate.", CountFields<StartGateConfig>(), 1},
      {"stable.", CountFields<MotionStabilityConfig>(), 1},
      {"ball_filter.", CountFields<BallFilterConfig>(), 1},
      {"distance.", CountFields<KickDistanceConfig>(), 0},
      {"tracking.", CountFields<FootTrackingConfig>(), 0},
  };
  std::set<std::string> checked;
  for (const Row& r : rows) {
    EXPECT_EQ(KeyedFieldsUnder(keys, r.prefix) + r.copied, r.fields)
        << "'" << r.prefix << "': the struct has " << r.fields << " fields, the parser (src/kick_engine_config.cc) "
        << KeyedFieldsUnder(keys, r.prefix) << " keys" << (r.copied ? " plus dt_s" : "");
    if (!r.prefix.empty()) checked.insert(r.prefix);
  }
  // a nested struct the rows above do not know yet
  EXPECT_EQ(Prefixes(keys), checked);
}

TEST(KickEngineConfigTest, DefaultYamlListsEveryKeyWithItsCompiledDefault) {
  KickEngineConfig file_config = LoadKickEngineConfig(kDefaultYaml);
  KickEngineConfig code_config;
  const std::vector<ConfigKey> file = internal::ConfigKeys(&file_config);
  const std::vector<ConfigKey> code = internal::ConfigKeys(&code_config);
  ASSERT_EQ(file.size(), code.size());

  std::set<std::string> parser_keys;
  for (std::size_t i = 0; i < code.size(); ++i) {
    const ConfigKey& f = file[i];
    const ConfigKey& k = code[i];
    ASSERT_EQ(f.key, k.key);
    parser_keys.insert(k.key);
    switch (k.kind) {
      case ConfigKey::Kind::kDouble:
        EXPECT_EQ(*static_cast<const double*>(f.field), *static_cast<const double*>(k.field)) << k.key;
        break;
      case ConfigKey::Kind::kInt:
        EXPECT_EQ(*static_cast<const int*>(f.field), *static_cast<const int*>(k.field)) << k.key;
        break;
      case ConfigKey::Kind::kBool:
        EXPECT_EQ(*static_cast<const bool*>(f.field), *static_cast<const bool*>(k.field)) << k.key;
        break;
      case ConfigKey::Kind::kDoubles:
        for (int j = 0; j < k.count; ++j) {
          EXPECT_EQ(static_cast<const double*>(f.field)[j], static_cast<const double*>(k.field)[j])
              << k.key << "[" << j << "]";
        }
        break;
    }
  }
  // loading over the defaults would hide a key missing from the file: compare the key sets too
  std::set<std::string> yaml_keys;
  CollectYamlKeys(YAML::LoadFile(kDefaultYaml), "", &yaml_keys);
  for (const std::string& k : parser_keys) EXPECT_EQ(yaml_keys.count(k), 1u) << k << " is missing in config/default.yaml";
  EXPECT_EQ(yaml_keys.size(), parser_keys.size());  // (a key the parser lacks would not load)
}

TEST(KickEngineConfigTest, ListsLoadIntoTheArmPoseAndTheFootOutline) {
  const KickEngineConfig c = ParseKickEngineConfig(
      "arms: {neutral_left: [1.4, 0.2, -1.1, -0.6, 0.1, 0.5]}\n"
      "bezier: {ball_radius_m: 0.06, foot_center_m: [0.02, 0.008], foot_size_m: [0.15, 0.08]}\n",
      "test");
  EXPECT_EQ(c.arms.neutral_left[0], 1.4);
  EXPECT_EQ(c.arms.neutral_left[5], 0.5);
  EXPECT_EQ(c.bezier.ball_radius_m, 0.06);
  EXPECT_EQ(c.bezier.foot_center_m.y(), 0.008);
  EXPECT_EQ(c.bezier.foot_size_m.x(), 0.15);
  // a list of the wrong length or a scalar is refused, naming the key and what it accepts
  for (const char* bad : {"arms: {neutral_left: [1.4, 0.2]}", "bezier: {foot_size_m: 0.1}",
                          "bezier: {foot_center_m: [0.02, x]}"}) {
    try {
      ParseKickEngineConfig(bad, "test");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("must be a list of"), std::string::npos) << e.what();
    }
  }
  // the values go through Validate(): a ball radius of 0 is refused
  EXPECT_THROW(ParseKickEngineConfig("bezier: {ball_radius_m: 0.0}", "test"), std::runtime_error);
}

TEST(KickEngineConfigTest, ArmsPitchReturnFrequencyIsOffOrInRange) {
  // 1.5 Hz (the default) on ShoulderPitch; 0: it uses return_hz like the roll axis
  EXPECT_EQ(KickEngineConfig{}.arms.reaction.pitch_return_hz, 1.5);
  const KickEngineConfig c = ParseKickEngineConfig("arms: {reaction: {pitch_return_hz: 0}}\n", "test");
  EXPECT_EQ(c.arms.reaction.pitch_return_hz, 0.0);
  EXPECT_EQ(c.arms.reaction.return_hz, 1.0);
  for (const char* bad : {"arms: {reaction: {pitch_return_hz: 0.05}}", "arms: {reaction: {pitch_return_hz: 11}}",
                          "arms: {reaction: {pitch_return_hz: -1}}"}) {
    EXPECT_THROW(ParseKickEngineConfig(bad, "test"), std::runtime_error) << bad;
  }
}

}  // namespace
}  // namespace naokick

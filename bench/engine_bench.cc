// Engine cost: KickEngine::Tick over a full default kick (kinematic loop: the robot follows its
// commands), reported per tick with median/p99 over repetitions, and the construction cost.
#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "naokick/kick_engine.h"

namespace {

const std::string kUrdf = std::string(NAOKICK_MODEL_DIR) + "/nao.urdf";

naokick::KickRequest DefaultKick(std::uint32_t id) {
  naokick::KickRequest r;
  r.action = naokick::KickAction::kKick;
  r.ball_m = {0.17, -0.05};
  r.target_m = {2.0, 0.0};
  r.id = id;
  return r;
}

// One Tick per iteration, cycling through whole kicks; the per-tick wall times feed p50/p99.
void BM_TickFullKick(benchmark::State& bench) {
  naokick::KickEngine engine(naokick::KickEngineConfig{}, kUrdf);
  naokick::RobotState s;
  s.joint_angles_rad = engine.StandPose();
  s.fsr_n.fill(13.0);
  std::uint32_t id = 1;
  naokick::KickRequest r = DefaultKick(id);
  std::vector<double> ns;
  ns.reserve(1 << 20);
  std::uint64_t tick = 0;
  for (auto _ : bench) {
    s.tick = tick++;
    const auto t0 = std::chrono::steady_clock::now();
    const naokick::JointCommand cmd = engine.Tick(s, r);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(cmd);
    if (ns.size() < ns.capacity()) ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    s.joint_angles_rad = cmd.angles_rad;
    if (cmd.status == naokick::KickStatus::kDone) r = DefaultKick(++id);
  }
  std::sort(ns.begin(), ns.end());
  if (!ns.empty()) {
    bench.counters["p50_us"] = ns[ns.size() / 2] / 1000.0;
    bench.counters["p99_us"] = ns[ns.size() * 99 / 100] / 1000.0;
    bench.counters["max_us"] = ns.back() / 1000.0;
  }
  bench.counters["kicks"] = id - 1;
}
BENCHMARK(BM_TickFullKick)->MinTime(2.0);

void BM_Construction(benchmark::State& bench) {
  for (auto _ : bench) {
    naokick::KickEngine engine(naokick::KickEngineConfig{}, kUrdf);
    benchmark::DoNotOptimize(engine.com_height_m());
  }
}
BENCHMARK(BM_Construction)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

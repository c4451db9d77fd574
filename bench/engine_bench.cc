// Engine cost: KickEngine::Tick over a full default kick and over the kick sweep's grid with a
// jittered ball (kinematic loop: the robot follows its commands), reported per tick with
// median/p99/max, each at full speed (the library's defaults) and as shipped (*Shipped: the
// distance model with its bias trim and the region table, as kick_sim, naokick_bridge and
// naokick_lola load them), and the construction cost.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <time.h>

#include <benchmark/benchmark.h>

#include "naokick/kick_distance.h"
#include "naokick/kick_engine.h"
#include "naokick/kick_placement.h"

namespace {

const std::string kUrdf = std::string(NAOKICK_MODEL_DIR) + "/nao.urdf";

// what the hosts load by default: distance control from models/kick_distance.yaml (the planner
// then times every kick for its distance and trims the face against the measured bias) and the
// calibrated placements and aim offsets of models/kick_regions.yaml
void UseShippedModels(naokick::KickEngine* engine) {
  engine->SetDistanceModel(naokick::KickDistanceModel::Load(std::string(NAOKICK_MODEL_DIR) + "/kick_distance.yaml"));
  engine->SetRegionTable(naokick::LoadKickRegionTable(std::string(NAOKICK_MODEL_DIR) + "/kick_regions.yaml"));
}

naokick::KickRequest DefaultKick(std::uint32_t id) {
  naokick::KickRequest r;
  r.action = naokick::KickAction::kKick;
  r.ball_m = {0.17, -0.05};
  r.target_m = {2.0, 0.0};
  r.id = id;
  return r;
}

// One Tick per iteration, cycling through whole kicks; the per-tick wall times feed p50/p99.
void TickFullKick(benchmark::State& bench, bool shipped) {
  naokick::KickEngine engine(naokick::KickEngineConfig{}, kUrdf);
  if (shipped) UseShippedModels(&engine);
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
void BM_TickFullKick(benchmark::State& bench) { TickFullKick(bench, false); }
void BM_TickFullKickShipped(benchmark::State& bench) { TickFullKick(bench, true); }
BENCHMARK(BM_TickFullKick)->MinTime(2.0);
BENCHMARK(BM_TickFullKickShipped)->MinTime(2.0);

// The worst case over many kicks, in the kinematic loop with the ball jittered by up to ±2 mm per
// axis every tick (seeded), as a ball estimate would be, so that the planner re-plans the swing
// back whenever the ball moves (> 0.1 mm). Each kick starts from a reset engine and runs until
// done or refused (a refused request costs one tick: the planner tried every face). One benchmark
// iteration runs the whole set; the counters are the per-tick wall times, the per-tick thread CPU
// times (*_cpu_us) and the kick of the tick with the most CPU time (worst_*).
// this thread's CPU time [ns]: unlike the wall clock, it leaves out the time the thread was
// preempted (on a loaded machine the wall-clock max is a scheduler quantum, not the engine)
double ThreadCpuNs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e9 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec);
}

struct Kick {
  Eigen::Vector2d ball;
  Eigen::Vector2d target;
  naokick::KickMode mode;
};

std::vector<double> Grid(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(n == 1 ? a : a + (b - a) * i / (n - 1));
  return v;
}

Eigen::Vector2d Along(double bearing_deg, double distance_m) {
  const double b = bearing_deg * M_PI / 180.0;
  return distance_m * Eigen::Vector2d(std::cos(b), std::sin(b));
}

void RunKicks(benchmark::State& bench, const std::vector<Kick>& kicks, bool shipped) {
  naokick::KickEngine engine(naokick::KickEngineConfig{}, kUrdf);
  if (shipped) UseShippedModels(&engine);
  std::vector<double> ns, cpu_ns;
  ns.reserve(kicks.size() * 400);
  cpu_ns.reserve(kicks.size() * 400);
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> jitter(-0.002, 0.002);
  std::uint32_t id = 0;
  int done = 0, refused = 0, other = 0;
  double worst_ns = 0.0;
  Kick worst = kicks.front();
  for (auto _ : bench) {
    for (const Kick& k : kicks) {
      engine.Reset(false);
      naokick::RobotState s;
      s.joint_angles_rad = engine.StandPose();
      s.fsr_n.fill(13.0);
      naokick::KickRequest r;
      r.action = naokick::KickAction::kKick;
      r.mode = k.mode;
      r.target_m = k.target;
      r.id = ++id;
      for (std::uint64_t tick = 0; tick < 400; ++tick) {
        s.tick = tick;
        s.time_s = 0.01 * static_cast<double>(tick);
        r.ball_m = k.ball + Eigen::Vector2d(jitter(rng), jitter(rng));
        const double c0 = ThreadCpuNs();
        const auto t0 = std::chrono::steady_clock::now();
        const naokick::JointCommand cmd = engine.Tick(s, r);
        const auto t1 = std::chrono::steady_clock::now();
        const double c1 = ThreadCpuNs();
        benchmark::DoNotOptimize(cmd);
        const double t = std::chrono::duration<double, std::nano>(t1 - t0).count();
        ns.push_back(t);
        cpu_ns.push_back(c1 - c0);
        if (c1 - c0 > worst_ns) {
          worst_ns = c1 - c0;
          worst = k;
        }
        s.joint_angles_rad = cmd.angles_rad;
        if (cmd.status == naokick::KickStatus::kDone || cmd.status == naokick::KickStatus::kUnreachable ||
            cmd.status == naokick::KickStatus::kFalling || cmd.status == naokick::KickStatus::kAborted) {
          (cmd.status == naokick::KickStatus::kDone ? done : cmd.status == naokick::KickStatus::kUnreachable ? refused : other)++;
          break;
        }
      }
    }
  }
  std::sort(ns.begin(), ns.end());
  bench.counters["p50_us"] = ns[ns.size() / 2] / 1000.0;
  bench.counters["p99_us"] = ns[ns.size() * 99 / 100] / 1000.0;
  bench.counters["p999_us"] = ns[ns.size() * 999 / 1000] / 1000.0;
  bench.counters["max_us"] = ns.back() / 1000.0;
  std::sort(cpu_ns.begin(), cpu_ns.end());
  bench.counters["p99_cpu_us"] = cpu_ns[cpu_ns.size() * 99 / 100] / 1000.0;
  bench.counters["max_cpu_us"] = cpu_ns.back() / 1000.0;
  bench.counters["ticks"] = static_cast<double>(ns.size());
  bench.counters["kicks"] = done;
  bench.counters["refused"] = refused;
  bench.counters["aborted_or_fell"] = other;
  bench.counters["worst_ball_x"] = worst.ball.x();
  bench.counters["worst_ball_y"] = worst.ball.y();
  const Eigen::Vector2d d = worst.target - worst.ball;
  bench.counters["worst_bearing_deg"] = std::atan2(d.y(), d.x()) * 180.0 / M_PI;
}

// the kick sweep's grid: tools/sweep.py kick --ball-x -0.15:0.2:8 --ball-y -0.2:0.2:9
// --bearing -180:150:12 (target 2 m from the ball along the bearing), auto mode: 864 requests,
// most of them out of reach (refused after trying every face)
void TickKickGrid(benchmark::State& bench, bool shipped) {
  std::vector<Kick> kicks;
  for (const double bx : Grid(-0.15, 0.2, 8)) {
    for (const double by : Grid(-0.2, 0.2, 9)) {
      for (const double bearing : Grid(-180.0, 150.0, 12)) {
        const Eigen::Vector2d ball(bx, by);
        kicks.push_back({ball, ball + Along(bearing, 2.0), naokick::KickMode::kAuto});
      }
    }
  }
  RunKicks(bench, kicks, shipped);
}
void BM_TickKickGrid(benchmark::State& bench) { TickKickGrid(bench, false); }
void BM_TickKickGridShipped(benchmark::State& bench) { TickKickGrid(bench, true); }
BENCHMARK(BM_TickKickGrid)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TickKickGridShipped)->Iterations(1)->Unit(benchmark::kMillisecond);

// the placement map's kicks: every 10° of bearing, precise and strong, the ball where
// KickEngine::Placement puts it (accepted kicks, each through all its phases; as shipped, the
// region table's calibrated placements)
void TickPlacementKicks(benchmark::State& bench, bool shipped) {
  naokick::KickEngine engine(naokick::KickEngineConfig{}, kUrdf);
  if (shipped) UseShippedModels(&engine);
  std::vector<Kick> kicks;
  for (const naokick::KickMode mode : {naokick::KickMode::kPrecise, naokick::KickMode::kStrong}) {
    for (int bearing = -180; bearing < 180; bearing += 10) {
      const naokick::KickPlacement p = engine.Placement(bearing * M_PI / 180.0, mode);
      if (p.status != naokick::PlacementStatus::kOk) continue;
      kicks.push_back({p.placement, p.placement + Along(bearing, 2.0), mode});
    }
  }
  RunKicks(bench, kicks, shipped);
}
void BM_TickPlacementKicks(benchmark::State& bench) { TickPlacementKicks(bench, false); }
void BM_TickPlacementKicksShipped(benchmark::State& bench) { TickPlacementKicks(bench, true); }
BENCHMARK(BM_TickPlacementKicks)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TickPlacementKicksShipped)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_Construction(benchmark::State& bench) {
  for (auto _ : bench) {
    naokick::KickEngine engine(naokick::KickEngineConfig{}, kUrdf);
    benchmark::DoNotOptimize(engine.com_height_m());
  }
}
BENCHMARK(BM_Construction)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

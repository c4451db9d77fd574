// Closed-loop cost: one 10 ms tick of kick_sim's loop — NaoPlant::ReadState, KickEngine::Tick,
// NaoPlant::Apply, NaoPlant::Step (5 × mj_step of 2 ms) — over default kicks (ball 0.17,-0.05,
// target 2,0). Counters: ticks_per_s (wall-clock rate of whole ticks) and realtime_factor
// (simulated seconds per wall second = ticks_per_s · 0.01 s). A fresh plant is built (untimed)
// for every kick so each kick starts from the stand pose with the ball in place.
#include <memory>
#include <string>

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include "naokick/kick_engine.h"
#include "plant.h"

namespace {

constexpr double kTickS = 0.01;
const std::string kUrdf = std::string(NAOKICK_MODEL_DIR) + "/nao.urdf";

void IgnoreWarning(const char*) {}

naokick::KickRequest DefaultKick(std::uint32_t id) {
  naokick::KickRequest r;
  r.action = naokick::KickAction::kKick;
  r.ball_m = {0.17, -0.05};
  r.target_m = {2.0, 0.0};
  r.id = id;
  return r;
}

std::unique_ptr<naokick::sim::NaoPlant> MakePlant(const naokick::KickEngine& engine) {
  naokick::sim::PlantConfig pc;
  pc.tick_s = kTickS;
  pc.max_duration_s = 600.0;
  naokick::JointArray vmax{};
  for (int j = 0; j < naokick::kNumJoints; ++j) {
    vmax[static_cast<std::size_t>(j)] = engine.model().limits(j).velocity_rad_s;
  }
  return std::make_unique<naokick::sim::NaoPlant>(pc, engine.StandPose(), engine.StandTorsoPose(), vmax);
}

void BM_ClosedLoopTick(benchmark::State& bench) {
  mju_user_warning = IgnoreWarning;
  naokick::KickEngine engine(naokick::KickEngineConfig{}, kUrdf);
  std::unique_ptr<naokick::sim::NaoPlant> plant = MakePlant(engine);
  std::uint32_t id = 1;
  naokick::KickRequest request = DefaultKick(id);
  std::uint64_t ticks = 0, kicks = 0, falls = 0;
  for (auto _ : bench) {
    const naokick::RobotState state = plant->ReadState();
    request.ball_m = plant->Truth().ball_m.head<2>();
    const naokick::JointCommand cmd = engine.Tick(state, request);
    plant->Apply(cmd);
    const naokick::sim::PlantStatus st = plant->Step();
    ++ticks;
    if (cmd.status == naokick::KickStatus::kDone || st != naokick::sim::PlantStatus::kOk) {
      bench.PauseTiming();
      if (st != naokick::sim::PlantStatus::kOk) ++falls;
      ++kicks;
      plant = MakePlant(engine);
      engine.Reset();
      request = DefaultKick(++id);
      bench.ResumeTiming();
    }
  }
  bench.counters["ticks_per_s"] = benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
  bench.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(ticks) * kTickS, benchmark::Counter::kIsRate);
  bench.counters["kicks"] = static_cast<double>(kicks);
  bench.counters["falls"] = static_cast<double>(falls);
}
// wall-clock rates: the realtime factor is about wall time (tools/bench.sh also prints CPU-time rates)
BENCHMARK(BM_ClosedLoopTick)->MinTime(3.0)->UseRealTime()->Unit(benchmark::kMicrosecond);

// MuJoCo alone: one mj_step of the scene (2 ms) with the robot standing on zero targets.
void BM_MujocoStep(benchmark::State& bench) {
  mju_user_warning = IgnoreWarning;
  naokick::KickEngine engine(naokick::KickEngineConfig{}, kUrdf);
  std::unique_ptr<naokick::sim::NaoPlant> plant = MakePlant(engine);
  for (auto _ : bench) {
    mj_step(plant->model(), plant->data());
  }
}
BENCHMARK(BM_MujocoStep)->MinTime(1.0)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

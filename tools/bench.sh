#!/usr/bin/env bash
# Run the Google Benchmark binaries (bench/) and print one table: engine Tick per tick (median,
# p99, max over a full default kick; over the kick sweep's grid and the placement map's kicks
# with a jittered ball: the worst-case tick bound; at full speed and as shipped, with the distance
# model and the region table), engine construction, closed loop ticks/s and realtime
# factor (plant + engine, kick_sim's loop), one mj_step.
#   tools/bench.sh                 # uses build/ (NAOKICK_BUILD_DIR=dir for another one)
#   BENCH_REPS=5 tools/bench.sh    # repetitions (median over them; default 3)
# Timings on a shared or loaded machine are upper bounds.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${NAOKICK_BUILD_DIR:-build}"
reps="${BENCH_REPS:-3}"
for b in engine_bench closed_loop_bench; do
  [ -x "$build_dir/bench/$b" ] || { echo "bench: $build_dir/bench/$b not built (tools/setup.sh, or cmake --build $build_dir --target $b)"; exit 2; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "bench: running engine_bench and closed_loop_bench ($reps repetitions each) ..." >&2
"$build_dir/bench/engine_bench" --benchmark_repetitions="$reps" --benchmark_format=json >"$tmp/engine.json" 2>/dev/null
"$build_dir/bench/closed_loop_bench" --benchmark_repetitions="$reps" --benchmark_format=json >"$tmp/loop.json" 2>/dev/null
/usr/bin/python3 - "$tmp/engine.json" "$tmp/loop.json" <<'PY'
import json, statistics, sys
runs = []
for p in sys.argv[1:]:
    d = json.load(open(p))
    runs += [b for b in d["benchmarks"] if b.get("run_type", "iteration") == "iteration"]
ctx = json.load(open(sys.argv[1]))["context"]

def of(name):  # run names carry suffixes like "/min_time:3.000"
    return [b for b in runs if b["run_name"].split("/")[0] == name]

def vals(name, field):
    return [b[field] for b in of(name) if field in b]

def med(name, field):
    v = vals(name, field)
    return statistics.median(v) if v else float("nan")

def to_us(name, field="real_time"):
    unit = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}
    v = [b[field] * unit[b["time_unit"]] for b in of(name)]
    return statistics.median(v) if v else float("nan")

loop_wall, loop_cpu = to_us("BM_ClosedLoopTick"), to_us("BM_ClosedLoopTick", "cpu_time")

rows = [
    ("engine Tick, full default kick: median", f"{med('BM_TickFullKick', 'p50_us'):.1f} us"),
    ("engine Tick: p99", f"{med('BM_TickFullKick', 'p99_us'):.1f} us"),
    ("engine Tick: max", f"{med('BM_TickFullKick', 'max_us'):.1f} us"),
    ("engine Tick, kick sweep grid (864 requests, 2 mm jitter): median", f"{med('BM_TickKickGrid', 'p50_us'):.1f} us"),
    ("engine Tick, kick sweep grid: p99 / p99.9 / max", f"{med('BM_TickKickGrid', 'p99_us'):.1f} / {med('BM_TickKickGrid', 'p999_us'):.1f} / {med('BM_TickKickGrid', 'max_us'):.1f} us"),
    ("engine Tick, kick sweep grid: thread CPU p99 / max (no preemption)", f"{med('BM_TickKickGrid', 'p99_cpu_us'):.1f} / {med('BM_TickKickGrid', 'max_cpu_us'):.1f} us"),
    ("engine Tick, placement-map kicks (2 mm jitter): median", f"{med('BM_TickPlacementKicks', 'p50_us'):.1f} us"),
    ("engine Tick, placement-map kicks: p99 / p99.9 / max", f"{med('BM_TickPlacementKicks', 'p99_us'):.1f} / {med('BM_TickPlacementKicks', 'p999_us'):.1f} / {med('BM_TickPlacementKicks', 'max_us'):.1f} us"),
    ("engine Tick, placement-map kicks: thread CPU p99 / max (no preemption)", f"{med('BM_TickPlacementKicks', 'p99_cpu_us'):.1f} / {med('BM_TickPlacementKicks', 'max_cpu_us'):.1f} us"),
    ("as shipped (distance model + region table), full default kick: median / p99 / max", f"{med('BM_TickFullKickShipped', 'p50_us'):.1f} / {med('BM_TickFullKickShipped', 'p99_us'):.1f} / {med('BM_TickFullKickShipped', 'max_us'):.1f} us"),
    ("as shipped, kick sweep grid: p99 / p99.9 / thread CPU max", f"{med('BM_TickKickGridShipped', 'p99_us'):.1f} / {med('BM_TickKickGridShipped', 'p999_us'):.1f} / {med('BM_TickKickGridShipped', 'max_cpu_us'):.1f} us"),
    ("as shipped, placement-map kicks: p99 / p99.9 / thread CPU max", f"{med('BM_TickPlacementKicksShipped', 'p99_us'):.1f} / {med('BM_TickPlacementKicksShipped', 'p999_us'):.1f} / {med('BM_TickPlacementKicksShipped', 'max_cpu_us'):.1f} us"),
    ("engine construction (URDF + Riccati)", f"{to_us('BM_Construction') / 1000:.2f} ms wall, {to_us('BM_Construction', 'cpu_time') / 1000:.2f} ms CPU"),
    ("closed loop tick (ReadState+Tick+Apply+5 mj_step)", f"{loop_wall:.0f} us wall, {loop_cpu:.0f} us CPU"),
    ("closed loop ticks per second", f"{1e6 / loop_wall:.0f} /s wall, {1e6 / loop_cpu:.0f} /s CPU"),
    ("closed loop realtime factor (10 ms ticks)", f"{1e4 / loop_wall:.1f} x wall, {1e4 / loop_cpu:.1f} x CPU"),
    ("one mj_step (2 ms) of the scene", f"{to_us('BM_MujocoStep'):.0f} us wall, {to_us('BM_MujocoStep', 'cpu_time'):.0f} us CPU"),
]
w = max(len(r[0]) for r in rows)
print(f"{'figure':<{w}}  value (median of {len(vals('BM_TickFullKick', 'p50_us'))} repetitions; "
      f"{ctx.get('num_cpus')} CPUs, load {', '.join(format(x, '.1f') for x in ctx.get('load_avg', []))})")
print("-" * (w + 20))
for name, v in rows:
    print(f"{name:<{w}}  {v}")
PY

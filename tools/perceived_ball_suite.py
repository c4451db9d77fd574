#!/usr/bin/python3
"""Kicks with the ball as perception gives it (issue 13): late by --latency ticks and with
Gaussian noise of --noise m per coordinate, over --seeds seeds, against the clean ball, for the
default kick and one precise kick per 30 deg bearing, target 2 m from the ball, from
naokick_region's placement for it (the direction suite's; --hand-placements: the hand-made table
PLACEMENT below, which the README's figures before 2026-12-24 were measured from).

    tools/perceived_ball_suite.py KICK_SIM [--latency 2] [--noise 0.01] [--seeds 5]
                                  [--bearings 0,-90,90,...] [--config YAML] [--jobs N]
                                  [--region NAOKICK_REGION] [--hand-placements] [--first-seed 1]
                                  [--max-share-over-10 SHARE] [--max-falls N]

Prints one line per bearing (clean: error, distance; perceived: median and worst error, median
distance, falls, runs not ok, kicks the engine refused for the ball it saw) and the totals. Exits 1
if a clean kick is refused or a run gives no summary for another reason, or, where asked, if more
than SHARE of the perceived kicks that ran went over 10 deg or more than N of them fell.
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from placements import region_placement  # noqa: E402

# bearing [deg] -> ball centre (x, y) [m]: the hand placements tools/direction_suite.py used
# before it took naokick_region's (--hand-placements; at 120 deg the engine now refuses its ball:
# out of reach, the nearest kickable ball 1 cm away).
PLACEMENT = {
    -180: (-0.15, -0.05), -150: (-0.05, -0.16), -120: (0.07, -0.19), -90: (0.05, -0.16),
    -60: (0.05, -0.16), -30: (0.10, -0.16), 0: (0.17, -0.05), 30: (0.10, 0.16),
    60: (0.05, 0.16), 90: (0.05, 0.16), 120: (0.07, 0.19), 150: (-0.05, 0.16),
}


def run(kick_sim, bearing, placement, extra):
    if bearing == "default":
        args = []
    else:
        bx, by = placement[bearing]
        tx = bx + 2.0 * math.cos(math.radians(bearing))
        ty = by + 2.0 * math.sin(math.radians(bearing))
        args = ["--ball", f"{bx},{by}", "--target", f"{tx:.4f},{ty:.4f}", "--kick", "precise"]
    p = subprocess.run([kick_sim, *args, *extra, "--json", "-"], capture_output=True, text=True)
    try:
        return json.loads(p.stdout)
    except json.JSONDecodeError:
        if p.returncode == 2 and "unreachable" in p.stderr:
            return "refused"  # the engine refused the kick for the ball it saw
        sys.stderr.write(f"{bearing}: no summary (exit {p.returncode}): {p.stderr.strip()}\n")
        return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("kick_sim")
    ap.add_argument("--latency", type=int, default=2)
    ap.add_argument("--noise", type=float, default=0.01)
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--first-seed", type=int, default=1, help="the noise seeds are FIRST..FIRST+SEEDS-1")
    ap.add_argument("--max-share-over-10", type=float, help="fail if more of the perceived kicks went over 10 deg")
    ap.add_argument("--max-falls", type=int, help="fail if more of the perceived kicks fell")
    ap.add_argument("--bearings", default="default," + ",".join(str(b) for b in sorted(PLACEMENT)))
    ap.add_argument("--config", help="engine configuration for every run (e.g. ball_filter: {enabled: false})")
    ap.add_argument("--distance-model", help="passed to kick_sim ('none': the full-speed kick; default kick_sim's)")
    ap.add_argument("--request-at", type=float, default=0.0,
                    help="the kick request from this time on [s] (kick_sim --request-at), clean runs too")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--region", help="naokick_region (default: src/naokick_region beside KICK_SIM's sim/)")
    ap.add_argument("--hand-placements", action="store_true", help="the hand-made PLACEMENT table instead of naokick_region's")
    a = ap.parse_args()
    bearings = [b if b == "default" else int(b) for b in a.bearings.split(",")]
    if a.hand_placements:
        placement = PLACEMENT
    else:
        region = a.region or os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(a.kick_sim))), "src", "naokick_region")
        # (the same distance model as the kicks: at full speed the geometric placements)
        placement = {b: region_placement(region, b, distance_model=a.distance_model) for b in bearings if b != "default"}
        unnamed = [b for b, p in placement.items() if p is None]
        if unnamed:
            print(f"perceived_ball_suite.py: naokick_region names no placement at {unnamed} deg", file=sys.stderr)
            return 2
    common = (["--config", a.config] if a.config else []) + (["--request-at", str(a.request_at)] if a.request_at else [])
    common += ["--distance-model", a.distance_model] if a.distance_model else []
    jobs = []
    for b in bearings:
        jobs.append((b, None, common))
        for seed in range(a.first_seed, a.first_seed + a.seeds):
            jobs.append((b, seed, common + ["--ball-latency", str(a.latency), "--ball-noise", str(a.noise),
                                            "--noise-seed", str(seed)]))
    with ThreadPoolExecutor(a.jobs) as ex:
        results = list(ex.map(lambda j: (j[0], j[1], run(a.kick_sim, j[0], placement, j[2])), jobs))
    missing = 0
    all_clean, all_noisy, all_falls, all_failed, all_refused, all_runs = [], [], 0, 0, 0, 0
    print(f"perceived ball: latency {a.latency} ticks, noise {a.noise} m, seeds {a.first_seed}..{a.first_seed + a.seeds - 1}, "
          f"{'hand placements' if a.hand_placements else 'naokick_region placements'}"
          + (f", request at {a.request_at} s" if a.request_at else "") + (f", config {a.config}" if a.config else ""))
    for b in bearings:
        clean = [s for (bb, seed, s) in results if bb == b and seed is None][0]
        runs = [s for (bb, seed, s) in results if bb == b and seed is not None]
        if clean is None or clean == "refused" or any(s is None for s in runs):
            missing += 1
            print(f"{str(b):>7}: clean {clean if clean == 'refused' else 'no summary'}")
            continue
        noisy = [s for s in runs if s != "refused"]
        refused = len(runs) - len(noisy)
        e_clean = clean["ball"]["direction_error_deg"]
        errors = [s["ball"]["direction_error_deg"] for s in noisy if s["ball"]["direction_error_deg"] is not None]
        dists = [s["ball"]["distance_m"] for s in noisy]
        falls = sum(1 for s in noisy if s["fell"])
        failed = sum(1 for s in noisy if s["status"] != "ok")
        all_clean.append(e_clean if e_clean is not None else float("nan"))
        all_noisy += errors
        all_falls += falls
        all_failed += failed
        all_refused += refused
        all_runs += len(runs)
        med = statistics.median(errors) if errors else float("nan")
        worst = max(errors) if errors else float("nan")
        dist = statistics.median(dists) if dists else float("nan")
        print(f"{str(b):>7}: clean {clean['status']} error {e_clean if e_clean is None else round(e_clean, 1)} deg "
              f"{clean['ball']['distance_m']:.2f} m | perceived error median {med:.1f} worst {worst:.1f} deg, "
              f"distance median {dist:.2f} m, falls {falls}, not ok {failed}, refused {refused} of {len(runs)}")
    if all_noisy:
        print(f"all: clean error median {statistics.median(all_clean):.1f} deg; perceived error median "
              f"{statistics.median(all_noisy):.1f} deg, worst {max(all_noisy):.1f} deg, "
              f"{sum(1 for e in all_noisy if e > 10)} of {len(all_noisy)} over 10 deg, falls {all_falls}, "
              f"not ok {all_failed}, refused {all_refused} of {all_runs} runs")
    failed = []
    over = sum(1 for e in all_noisy if e > 10)
    if a.max_share_over_10 is not None and (not all_noisy or over > a.max_share_over_10 * len(all_noisy)):
        failed.append(f"{over} of {len(all_noisy)} perceived kicks over 10 deg (more than {a.max_share_over_10:g})")
    if a.max_falls is not None and all_falls > a.max_falls:
        failed.append(f"{all_falls} perceived kicks fell (more than {a.max_falls})")
    if missing:
        failed.append(f"{missing} bearings without a clean kick or a summary")
    if failed:
        print("FAILED: " + "; ".join(failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

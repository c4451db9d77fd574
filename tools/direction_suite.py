#!/usr/bin/python3
"""The full circle of kick directions: one precise kick per bearing (-180..150 deg, 30 deg
steps), the ball at naokick_region's placement for the bearing (in front, beside or behind a
foot; the placement a behaviour layer walks to, KickEngine::Placement), target 2 m from the ball.

    tools/direction_suite.py KICK_SIM [--region NAOKICK_REGION] [--max-median DEG] [--max-each DEG] [--jobs N]
                             [--config F] [--ablation F]

NAOKICK_REGION defaults to src/naokick_region in KICK_SIM's build folder.

Prints one line per bearing and the median direction error; exits 1 if a kick fails or an
error bound is exceeded.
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

BEARINGS = list(range(-180, 180, 30))


def run(kick_sim, bearing, ball, extra=()):
    bx, by = ball
    tx = bx + 2.0 * math.cos(math.radians(bearing))
    ty = by + 2.0 * math.sin(math.radians(bearing))
    p = subprocess.run([kick_sim, "--ball", f"{bx},{by}", "--target", f"{tx:.4f},{ty:.4f}",
                        "--kick", "precise", "--json", "-", *extra], capture_output=True, text=True)
    try:
        return bearing, json.loads(p.stdout), p.returncode, p.stderr.strip()
    except json.JSONDecodeError:
        return bearing, None, p.returncode, p.stderr.strip()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("kick_sim")
    ap.add_argument("--max-median", type=float, default=10.0)
    ap.add_argument("--max-each", type=float, default=30.0)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="parallel kick_sim runs (default: every core)")
    ap.add_argument("--distance-model", help="passed to kick_sim (default: kick_sim's, models/kick_distance.yaml; "
                                             "'none': the full-speed kick)")
    ap.add_argument("--region", help="naokick_region (default: src/naokick_region beside KICK_SIM's sim/)")
    ap.add_argument("--config", help="kick_sim --config for the kicks (the placements stay the shipped configuration's)")
    ap.add_argument("--ablation", metavar="F", help="kick the same balls to the same targets again with kick_sim --config F "
                                                  "(e.g. a component switched off) and fail unless that median error is larger")
    a = ap.parse_args()
    region = a.region or os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(a.kick_sim))), "src", "naokick_region")
    # (the same distance model as the kicks: at full speed the geometric placements)
    placement = {b: region_placement(region, b, distance_model=a.distance_model) for b in BEARINGS}
    bad = [b for b in BEARINGS if placement[b] is None]
    for b in bad:
        print(f"{b:5d} deg: naokick_region names no placement")
    extra = ["--distance-model", a.distance_model] if a.distance_model else []
    median, worst, bad, n = suite(a, placement, extra + (["--config", a.config] if a.config else []), bad)
    print(f"median direction error {median:.1f} deg, worst {worst:.1f} deg over {n} bearings; failed: {bad}")
    ok = not bad and median <= a.max_median
    if a.ablation:
        print(f"ablation (kick_sim --config {a.ablation}):")
        ab_median, ab_worst, _, _ = suite(a, placement, extra + ["--config", a.ablation], [])
        print(f"ablation: median direction error {ab_median:.1f} deg, worst {ab_worst:.1f} deg; "
              f"{'larger' if ab_median > median else 'NOT larger'} than {median:.1f} deg")
        ok = ok and ab_median > median
    return 0 if ok else 1


def suite(a, placement, extra, bad):
    """Kicks every placement once: the median and worst error [deg], the failed bearings and how many
    kicks gave an error."""
    errors, bad = [], list(bad)
    with ThreadPoolExecutor(a.jobs) as ex:
        results = list(ex.map(lambda b: run(a.kick_sim, b, placement[b], extra), [b for b in BEARINGS if placement[b]]))
    for bearing, s, rc, err in results:
        if s is None:
            print(f"{bearing:5d} deg: no summary (exit {rc}): {err}")
            bad.append(bearing)
            continue
        b = s["ball"]
        e = b["direction_error_deg"]
        print(f"{bearing:5d} deg: ball ({placement[bearing][0]:.4f}, {placement[bearing][1]:.4f}) {s['kick_leg']:>5} leg, status {s['status']}, "
              f"error {e if e is None else round(e, 1)} deg, distance {b['distance_m']:.2f} m, "
              f"launch {b['launch_speed_mps']:.2f} m/s")
        if s["status"] != "ok" or e is None or e > a.max_each:
            bad.append(bearing)
        if e is not None:
            errors.append(e)
    median = statistics.median(errors) if errors else float("inf")
    worst = max(errors) if errors else float("inf")
    return median, worst, bad, len(errors)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Checks the claimed placement regions (models/kick_regions.yaml through naokick_region) in kick_sim.

For each strength, the 12 bearings at 30 deg steps and --random-bearings seeded random others:
naokick_region's region for the bearing must contain the 2 cm disk around the placement and cover
at least 16 cm^2; --balls ball positions drawn uniformly inside it (seeded) are kicked by kick_sim
with the placement's leg to a target --distance from the ball along the bearing (2 m precise, 6 m strong; LO..HI: drawn
per ball, seeded); with --grid STEP every point of the STEP grid (multiples of STEP in x and y) inside it instead,
so no part of a region goes unchecked. Per strength: at least
--min-share of the kicks go within --max-error of the target direction and none falls; at least
--min-claimed of the 12 main bearings carry a region. Bearings without a region are printed.

    tools/region_suite.py BUILD_DIR --seed S [--modes precise,strong] [--balls 3 | --grid 0.01] [--jobs N]

Exits 1 when a check fails.
"""
import argparse
import json
import math
import os
import random
import statistics
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from kick_run import outcome, run_kick  # noqa: E402
from region_polygon import area, disk_inside, inside  # noqa: E402

MAIN = list(range(-180, 180, 30))
MIN_HALF_M = 0.02
MIN_AREA_M2 = 16e-4


def query(region_bin, bearing_deg, mode, regions):
    cmd = [region_bin, "--bearing", f"{bearing_deg:.4f}", "--mode", mode, "--json", "-"]
    if regions:
        cmd += ["--regions", regions]
    p = subprocess.run(cmd, capture_output=True, text=True)
    return json.loads(p.stdout) if p.returncode == 0 else None


def random_points(poly, n, rng):
    """n points drawn uniformly inside the polygon (rejection from its bounding box), one at a time,
    so the caller's own draws between them keep their place in the seeded sequence."""
    xs, ys = [p[0] for p in poly], [p[1] for p in poly]
    for _ in range(n):
        while True:
            p = (rng.uniform(min(xs), max(xs)), rng.uniform(min(ys), max(ys)))
            if inside(poly, p):
                break
        yield p


def grid_points(poly, step):
    """The points (i step, j step) inside the polygon."""
    xs, ys = [p[0] for p in poly], [p[1] for p in poly]
    i0, i1 = math.ceil(min(xs) / step), math.floor(max(xs) / step)
    j0, j1 = math.ceil(min(ys) / step), math.floor(max(ys) / step)
    return [(i * step, j * step) for i in range(i0, i1 + 1) for j in range(j0, j1 + 1) if inside(poly, (i * step, j * step))]


def kick(kick_sim, mode, leg, ball, bearing_deg, distance):
    code, s, _ = run_kick(kick_sim, ball, bearing_deg, distance, mode, leg)
    return outcome(code, s), (s["ball"]["direction_error_deg"] if s else None)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build_dir")
    ap.add_argument("--seed", type=int, required=True, help="seed of the random bearings and balls")
    ap.add_argument("--modes", default="precise,strong")
    ap.add_argument("--balls", type=int, default=3, help="balls per bearing and strength")
    ap.add_argument("--grid", type=float, help="[m] instead of --balls: every point of this grid inside each region")
    ap.add_argument("--distance", default="precise:2,strong:6",
                    help="target distance from the ball per strength [m], or LO..HI: drawn per ball (seeded)")
    ap.add_argument("--random-bearings", type=int, default=6)
    ap.add_argument("--extra-bearings", default="", help="more bearings to check, comma-separated [deg]")
    ap.add_argument("--max-error", type=float, default=10.0, help="[deg]")
    ap.add_argument("--min-share", type=float, default=0.95, help="share of kicks within --max-error")
    ap.add_argument("--min-claimed", type=int, default=9, help="main (30 deg) bearings that must carry a region")
    ap.add_argument("--regions", help="region table (default: naokick_region's, models/kick_regions.yaml)")
    ap.add_argument("--kick-sim", help="kick_sim (default BUILD_DIR/sim/kick_sim)")
    ap.add_argument("--region", help="naokick_region (default BUILD_DIR/src/naokick_region)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = ap.parse_args()
    if a.grid is not None and not 0.001 <= a.grid <= 0.05:
        ap.error(f"--grid {a.grid:g}: the grid step must lie in [0.001, 0.05] m")
    kick_sim = a.kick_sim or os.path.join(a.build_dir, "sim", "kick_sim")
    region_bin = a.region or os.path.join(a.build_dir, "src", "naokick_region")
    # per strength: a target distance [m], or LO..HI: one drawn uniformly per ball (seeded)
    distance = {k: tuple(float(x) for x in v.split("..")) for k, v in (x.split(":") for x in a.distance.split(","))}
    rng = random.Random(a.seed)
    others = [round(rng.uniform(-180.0, 180.0), 2) for _ in range(a.random_bearings)]
    others += [float(x) for x in a.extra_bearings.split(",") if x.strip()]
    failed = []
    jobs = []  # (mode, bearing, ball)
    claimed = {}
    for mode in a.modes.split(","):
        claimed[mode] = []
        for b in MAIN + others:
            q = query(region_bin, b, mode, a.regions)
            if q is None:
                print(f"{mode:7} {b:8.2f} deg: no placement")
                failed.append(f"{mode} {b}: no placement")
                continue
            poly = [tuple(v) for v in q["region"]]
            if not poly:
                print(f"{mode:7} {b:8.2f} deg: no region claimed")
                continue
            c = tuple(q["placement"])
            ar = area(poly)
            if not (disk_inside(poly, c, MIN_HALF_M) and ar >= MIN_AREA_M2 - 1e-6):  # 0.01 cm^2: the printed 1 um
                print(f"{mode:7} {b:8.2f} deg: region {ar * 1e4:.1f} cm^2 does not hold the 2 cm disk or 16 cm^2")
                failed.append(f"{mode} {b}: region too small")
                continue
            if b in MAIN and b not in claimed[mode]:  # (an --extra-bearings main bearing counts once)
                claimed[mode].append(b)
            for p in grid_points(poly, a.grid) if a.grid else random_points(poly, a.balls, rng):
                dist = distance[mode]
                jobs.append((mode, b, p, ar, q["leg"], rng.uniform(dist[0], dist[-1]) if len(dist) > 1 else dist[0]))
    with ThreadPoolExecutor(a.jobs) as ex:
        results = list(ex.map(lambda j: kick(kick_sim, j[0], j[4], j[2], j[1], j[5]), jobs))
    for mode in a.modes.split(","):
        rows = [(j, r) for j, r in zip(jobs, results) if j[0] == mode]
        for (m, b, p, ar, _, dist), (status, e) in rows:
            print(f"{m:7} {b:8.2f} deg: region {ar * 1e4:5.1f} cm^2, ball ({p[0]:.4f}, {p[1]:.4f}), target {dist:.2f} m: {status}, "
                  f"error {'-' if e is None else f'{e:.1f}'} deg")
        errors = [e if e is not None else 180.0 for _, (s, e) in rows]
        good = sum(1 for _, (s, e) in rows if s == "ok" and e is not None and e <= a.max_error)
        falls = sum(1 for _, (s, e) in rows if s == "fell")
        share = good / len(rows) if rows else 0.0
        med = statistics.median(errors) if errors else float("nan")
        worst = max(errors) if errors else float("nan")
        none = [b for b in MAIN if b not in claimed[mode]]
        print(f"{mode}: {len(claimed[mode])} of 12 main bearings claim a region (none at {none}); "
              f"{good} of {len(rows)} kicks within {a.max_error:g} deg ({100 * share:.1f} %), median {med:.1f} deg, "
              f"worst {worst:.1f} deg, {falls} fell")
        if not rows or share < a.min_share:
            failed.append(f"{mode}: {100 * share:.1f} % within {a.max_error:g} deg")
        if falls:
            failed.append(f"{mode}: {falls} fell")
        if len(claimed[mode]) < a.min_claimed:
            failed.append(f"{mode}: only {len(claimed[mode])} main bearings claim a region (< {a.min_claimed})")
    print(f"seed {a.seed}, random and extra bearings {others}: {'FAILED ' + '; '.join(failed) if failed else 'all checks passed'}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Kicks a grid of balls around one bearing's geometric placement in kick_sim and prints the
signed direction errors, the samples that pass at every speed and the largest all-passing
rectangle, as tools/calibrate_regions.py would measure that bearing.

The grid lies in the kick's own frame (u along the kick direction, v to its left) around
naokick_region's geometric placement (--regions none); every sample is kicked once per fixed speed
command (distance.foot_speed_mps) with the placement's leg to a target --distance metres away. A
sample passes when at every speed the robot stays up (status ok) and the ball goes within
--max-error. --config-yaml adds kick_sim configuration to each speed's file (e.g. an aim probe:
'aim: {fixed: true, fixed_offset_rad: 0.14}'), and naokick_region gets it too.

Cells: the signed error [deg] (counter-clockwise positive), or t (refused: the ball touches a
foot), r (out of reach), c (the feet too close), p (the swing back would push the ball), F (fell),
A (aborted), X (another refusal or failure).

Usage: tools/kick_grid.py BUILD_DIR --bearing DEG [--mode precise|strong] [--speeds 0.25/0.45/0.65/0.9]
                          [--grid 0.01] [--u-min -0.02] [--u-max 0.08] [--v-max 0.06] [--max-error 8]
                          [--config-yaml TEXT] [--jobs N]
"""
import argparse
import math
import os
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from calibrate_regions import best_rectangle  # noqa: E402
from kick_run import run_kick, signed_error  # noqa: E402
from placements import region_query  # noqa: E402

REFUSALS = (("touches a foot", "t"), ("reach", "r"), ("too close", "c"), ("push the ball", "p"))


def cell(code, summary, err):
    """The grid cell of one run: the signed error [deg] or a letter."""
    if summary is None:
        return next((letter for text, letter in REFUSALS if text in err), "X")
    if summary.get("fell"):
        return "F"
    err_deg = signed_error(summary)
    if summary["status"] != "ok" or err_deg is None:
        return "A" if summary["status"] == "aborted" else "X"
    return err_deg


def fail(message):
    """Bad input: one line on stderr, exit 2 (as every naokick tool)."""
    print(f"kick_grid.py: {message}", file=sys.stderr)
    sys.exit(2)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build_dir")
    ap.add_argument("--bearing", type=float, required=True, help="kick bearing [deg]")
    ap.add_argument("--mode", default="precise", choices=("precise", "strong"))
    ap.add_argument("--speeds", default="0.25/0.45/0.65/0.9", help="fixed speed commands V1/V2/... [m/s]")
    ap.add_argument("--distance", type=float, help="target distance [m] (default 2 precise, 6 strong)")
    ap.add_argument("--grid", type=float, default=0.01, help="grid spacing [m]")
    ap.add_argument("--u-min", type=float, default=-0.02)
    ap.add_argument("--u-max", type=float, default=0.08)
    ap.add_argument("--v-max", type=float, default=0.06)
    ap.add_argument("--max-error", type=float, default=8.0, help="largest |error| of a passing sample [deg]")
    ap.add_argument("--min-half", type=float, default=0.02, help="smallest rectangle half-size [m]")
    ap.add_argument("--min-area", type=float, default=16.0, help="smallest rectangle area [cm^2]")
    ap.add_argument("--config-yaml", default="", help="more kick_sim configuration (YAML text)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = ap.parse_args()
    try:
        speeds = [float(s) for s in a.speeds.split("/")]
    except ValueError:
        fail(f"--speeds '{a.speeds}' is not a list V1/V2/... of speeds [m/s]")
    if not speeds or any(not (0.0 < s <= 5.0) for s in speeds) or a.grid <= 0.0 or a.u_max < a.u_min or a.v_max < 0.0:
        fail("a speed, --grid, --u-min/--u-max or --v-max is out of range; accepted: speeds in (0, 5] m/s, "
             "--grid > 0, --u-max >= --u-min, --v-max >= 0")
    tmp = tempfile.TemporaryDirectory()
    extra_cfg = os.path.join(tmp.name, "extra.yaml")
    with open(extra_cfg, "w") as f:
        f.write(a.config_yaml + "\n")
    configs = {}
    for s in speeds:
        configs[s] = os.path.join(tmp.name, f"speed_{s:g}.yaml")
        with open(configs[s], "w") as f:
            f.write(a.config_yaml + "\n" + f"distance: {{foot_speed_mps: {s:g}}}\n")
    q = region_query(os.path.join(a.build_dir, "src", "naokick_region"), f"{a.bearing:g}", a.mode, regions="none",
                     extra=["--config", extra_cfg])
    if q is None:
        fail(f"naokick_region names no placement at {a.bearing:g} deg (or refused --config-yaml)")
    g, leg = q["geometric_placement"], q["leg"]
    b = math.radians(a.bearing)
    d, n = (math.cos(b), math.sin(b)), (-math.sin(b), math.cos(b))
    us = [a.u_min + i * a.grid for i in range(int(round((a.u_max - a.u_min) / a.grid)) + 1)]
    vs = [-a.v_max + j * a.grid for j in range(int(round(2 * a.v_max / a.grid)) + 1)]
    distance = a.distance or (6.0 if a.mode == "strong" else 2.0)
    kick_sim = os.path.join(a.build_dir, "sim", "kick_sim")

    def run(job):
        i, j, s = job
        ball = (g[0] + us[i] * d[0] + vs[j] * n[0], g[1] + us[i] * d[1] + vs[j] * n[1])
        # without the region table: the face along the target, unless --config-yaml turns it
        return job, cell(*run_kick(kick_sim, ball, a.bearing, distance, a.mode, leg,
                                   ["--regions", "none", "--config", configs[s]]))

    jobs = [(i, j, s) for s in speeds for i in range(len(us)) for j in range(len(vs))]
    with ThreadPoolExecutor(a.jobs) as ex:
        res = dict(ex.map(run, jobs))
    print(f"bearing {a.bearing:g} deg, {a.mode}, leg {leg}, geometric placement ({g[0]:.4f}, {g[1]:.4f}); "
          f"rows u [cm], columns v [cm]")
    for s in speeds:
        print(f"speed command {s:g} m/s")
        print("  u\\v " + " ".join(f"{v * 100:5.1f}" for v in vs))
        for i, u in enumerate(us):
            row = (res[(i, j, s)] for j in range(len(vs)))
            print(f"{u * 100:5.1f} " + " ".join(f"{c:5.1f}" if isinstance(c, float) else f"{c:>5}" for c in row))
    ok = lambda c: isinstance(c, float) and abs(c) <= a.max_error  # noqa: E731
    passed = [[all(ok(res[(i, j, s)]) for s in speeds) for j in range(len(vs))] for i in range(len(us))]
    worst = [[max(abs(res[(i, j, s)]) if isinstance(res[(i, j, s)], float) else 0.0 for s in speeds)
              for j in range(len(vs))] for i in range(len(us))]
    print(f"pass at every speed (within {a.max_error:g} deg): {sum(map(sum, passed))} of {len(us) * len(vs)}")
    for half, area in ((a.min_half, a.min_area), (0.0, 0.0)):
        r = best_rectangle(passed, worst, len(us), len(vs), a.grid, half, area * 1e-4)
        what = f"half-sizes >= {half * 100:g} cm, >= {area:g} cm^2" if half > 0.0 or area > 0.0 else "any size"
        if r is None:
            print(f"largest all-passing rectangle ({what}): none")
        else:
            i0, i1, j0, j1 = r[:4]
            print(f"largest all-passing rectangle ({what}): u {us[i0] * 100:g}..{us[i1] * 100:g} cm x "
                  f"v {vs[j0] * 100:g}..{vs[j1] * 100:g} cm, {(us[i1] - us[i0]) * (vs[j1] - vs[j0]) * 1e4:.0f} cm^2")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Kicks as far as asked? Requested vs reached rest distance in kick_sim, with the distance model.

For each bearing and each requested distance (a ball drawn within --jitter of where naokick_region
places it, seeded), kick_sim kicks towards a target that far from the ball (--kick auto: the engine picks the strength) and
the ball's rest distance is compared with the request: within --tolerance (relative; at least
--min-tolerance-m) for bearing 0, --side-tolerance for the others, and the direction within
--max-error. Prints one line per kick and a summary; --json writes all rows, --plot a figure.
Exit 1 when fewer than --min-share of the kicks meet both.

Usage: tools/distance_suite.py BUILD_DIR [--bearings 0,45,-45,90,-90] [--distances ...]
"""
import argparse
import json
import os
import random
import statistics
import sys
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
MODEL = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "models", "kick_distance.yaml")
from kick_run import run_kick  # noqa: E402
from placements import around, region_placement, region_range  # noqa: E402


def kick(kick_sim, ball, bearing, distance, extra, mode="auto"):
    _, s, err = run_kick(kick_sim, ball, bearing, distance, mode, extra=extra, digits=4)
    if s is None:
        return {"bearing": bearing, "requested_m": distance, "status": "no summary", "error": err.strip()}
    b = s["ball"]
    return {"bearing": bearing, "requested_m": distance, "status": s["status"], "mode": s["kick_mode"],
            "face": b["face"], "reached_m": b["distance_m"], "expected_m": b["expected_distance_m"],
            "limit": b["distance_limit"], "direction_error_deg": b["direction_error_deg"], "at_rest": b["at_rest"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build_dir")
    ap.add_argument("--model", default=MODEL, help="the distance calibration (default models/kick_distance.yaml)")
    ap.add_argument("--bearings", default="0,45,-45,90,-90")
    ap.add_argument("--distances", default="0.5,0.75,1,1.5,2,2.5,3")
    ap.add_argument("--far-distances", default="4,5,6",
                    help="requests beyond --distances, straight ahead only (the strong kick's range)")
    ap.add_argument("--tolerance", type=float, default=0.2)
    ap.add_argument("--side-tolerance", type=float, default=0.3)
    ap.add_argument("--min-tolerance-m", type=float, default=0.15)
    ap.add_argument("--max-error", type=float, default=10.0)
    ap.add_argument("--min-share", type=float, default=0.0, help="exit 1 below this share of good kicks")
    ap.add_argument("--min-share-straight", type=float, default=0.0,
                    help="exit 1 below this share of good kicks straight ahead (bearing 0)")
    ap.add_argument("--jitter", type=float, default=0.02, help="each ball drawn within this radius of the placement [m]")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--repeats", type=int, default=1,
                    help="balls per bearing and distance, each drawn anew (a larger sample for the shares)")
    ap.add_argument("--duration", type=float, default=15.0,
                    help="simulated seconds per kick [s]: long enough for the ball to come to rest")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--mode", choices=("auto", "precise", "strong"), default="auto",
                    help="the strength asked for (kick_sim --kick), the ball at its placement (auto: the one auto kicks)")
    ap.add_argument("--json", help="write the rows here")
    ap.add_argument("--plot", help="write a PNG of requested vs reached distance here")
    ap.add_argument("kick_sim_args", nargs="*", help="after --: passed to kick_sim")
    a = ap.parse_args()
    kick_sim = os.path.join(a.build_dir, "sim", "kick_sim")
    region = os.path.join(a.build_dir, "src", "naokick_region")
    bearings = [int(b) for b in a.bearings.split(",")]
    distances = [float(x) for x in a.distances.split(",")]
    rng = random.Random(a.seed)
    far = [float(x) for x in a.far_distances.split(",")] if a.far_distances else []
    jobs = []
    for b in bearings:
        # the ball where the behaviour would put it: the precise kick's placement, or the strong
        # kick's for a request beyond the precise kick's range there (what --kick auto kicks)
        precise_top = region_range(region, b, "precise", a.model)[1]
        for dist in distances + (far if b == 0 else []):
            mode = a.mode if a.mode != "auto" else "strong" if precise_top > 0.0 and dist > precise_top else "precise"
            ball = region_placement(region, b, mode, distance_model=a.model)
            if ball is None:
                print(f"{b} deg {mode}: no placement")
                continue
            for _ in range(a.repeats):
                jobs.append((around(ball, a.jitter, rng), b, dist))
    with ThreadPoolExecutor(a.jobs) as ex:
        rows = list(ex.map(lambda j: kick(kick_sim, *j, ["--distance-model", a.model, "--duration", f"{a.duration:g}"]
                                           + a.kick_sim_args, a.mode), jobs))
    good = 0
    for r in rows:
        if "reached_m" not in r:
            print(f"{r['bearing']:5d} deg {r['requested_m']:.2f} m: {r['status']} {r.get('error', '')}")
            r["ok"] = False
            continue
        rel = a.tolerance if r["bearing"] == 0 else a.side_tolerance
        tol = max(rel * r["requested_m"], a.min_tolerance_m)
        e = r["direction_error_deg"]
        r["ok"] = (r["status"] == "ok" and abs(r["reached_m"] - r["requested_m"]) <= tol
                   and e is not None and e <= a.max_error)
        good += r["ok"]
        print(f"{r['bearing']:5d} deg {r['requested_m']:.2f} m: {r['status']:7} {r['mode']:7} {r['face']:7} "
              f"reached {r['reached_m']:.2f} m (model {r['expected_m']:.2f}, limit {r['limit']}), "
              f"error {e if e is None else round(e, 1)} deg {'ok' if r['ok'] else 'MISS'}")
    print("per bearing: kicks, within tolerance, median |reached / requested - 1|, median direction error [deg]")
    for b in bearings:
        at = [r for r in rows if r["bearing"] == b and "reached_m" in r]
        if at:
            rel = statistics.median(abs(r["reached_m"] / r["requested_m"] - 1.0) for r in at)
            errs = [r["direction_error_deg"] for r in at if r["direction_error_deg"] is not None]
            print(f"{b:5d} deg: {len(at)} kicks, {sum(r['ok'] for r in at)} ok, distance spread {100 * rel:.1f} %, "
                  f"direction {statistics.median(errs) if errs else float('nan'):.1f} deg")
    share = good / len(rows) if rows else 0.0
    print(f"{good} of {len(rows)} kicks within the distance tolerance and {a.max_error:g} deg ({100 * share:.0f} %)")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 5))
        top = max(r["requested_m"] for r in rows) * 1.15
        ax.fill_between([0, top], [0, top * (1 - a.tolerance)], [0, top * (1 + a.tolerance)], color="0.9",
                        label=f"±{100 * a.tolerance:.0f} %")
        ax.plot([0, top], [0, top], "k--", lw=0.8)
        for b in bearings:
            pts = [(r["requested_m"], r["reached_m"]) for r in rows if r["bearing"] == b and "reached_m" in r]
            if pts:
                ax.plot(*zip(*pts), "o-", label=f"{b}°")
        ax.set_xlabel("requested distance [m]")
        ax.set_ylabel("rest distance in kick_sim [m]")
        ax.set_xlim(0, top)
        ax.set_ylim(0, top)
        ax.legend()
        ax.set_title("naokick: distance control (kick_sim)")
        fig.tight_layout()
        fig.savefig(a.plot, dpi=110)
    straight = [r for r in rows if r["bearing"] == 0]
    straight_share = sum(r["ok"] for r in straight) / len(straight) if straight else 1.0
    if straight_share < a.min_share_straight:
        print(f"straight ahead: {100 * straight_share:.0f} % good, below {100 * a.min_share_straight:.0f} %")
    return 0 if share >= a.min_share and straight_share >= a.min_share_straight else 1


if __name__ == "__main__":
    sys.exit(main())

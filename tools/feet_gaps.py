#!/usr/bin/python3
"""The predicted kicking foot against kick_sim, from a tools/sweep.py kick sweep (.jsonl) run with
the prediction on and no refusal from it (e.g. `-- --config F` with `tracking: {check: true,
min_gap_m: -0.01}`).

    tools/feet_gaps.py kick.jsonl [--thresholds 0,0.002,0.004]
        [--min-kicks N] [--max-wider M] [--median LO,HI] [--no-touch-at T]

For every accepted kick (a summary with both `ball.predicted_feet_gap_m` and `feet_min_gap_m`):
the prediction's error (predicted − kick_sim's gap between the soles' outlines) and, per threshold
tracking.min_gap_m, how many kicks the check would keep, how many of those had the feet touch
(`foot_contact_ticks`) or their outlines overlap, and the smallest real gap among them.
The --min-kicks/--max-wider/--median/--no-touch-at checks make it exit 1 with one line naming
what failed: at least N such kicks, the prediction at most M [m] wider than the real gap for every
kick, its median error within [LO, HI] [m], and no kick whose prediction keeps T [m] touching.
"""
import argparse
import json
import statistics
import sys


def percentile(values, q):
    s = sorted(values)
    return s[min(len(s) - 1, int(q * len(s)))]


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep", nargs="+")
    ap.add_argument("--thresholds", default="0,0.002,0.004,0.006", help="tracking.min_gap_m values [m], comma-separated")
    ap.add_argument("--min-kicks", type=int, help="check: at least this many accepted kicks with a prediction")
    ap.add_argument("--max-wider", type=float, metavar="M", help="check: no prediction more than M [m] wider than the real gap")
    ap.add_argument("--median", metavar="LO,HI", help="check: the median error (predicted - real) within [LO, HI] [m]")
    ap.add_argument("--no-touch-at", type=float, metavar="T", help="check: no kick predicted to keep T [m] had its feet touch")
    a = ap.parse_args(argv)
    kicks = []
    for path in a.sweep:
        with open(path) as f:
            for line in f:
                r = json.loads(line)
                s = r.get("summary")
                if not s or r.get("exit") == 2:
                    continue
                predicted, real = s.get("ball", {}).get("predicted_feet_gap_m"), s.get("feet_min_gap_m")
                if predicted is None or real is None:
                    continue
                kicks.append((predicted, real, s.get("foot_contact_ticks", 0), r["params"]))
    if not kicks:
        sys.exit("feet_gaps.py: no accepted kick with a predicted gap (run the sweep with tracking.check on)")
    err = [p - t for p, t, _, _ in kicks]
    print(f"{len(kicks)} accepted kicks; predicted - real gap: median {1e3 * statistics.median(err):.1f} mm, "
          f"90th percentile {1e3 * percentile(err, 0.9):.1f} mm, 99th {1e3 * percentile(err, 0.99):.1f} mm, "
          f"largest {1e3 * max(err):.1f} mm wider, {1e3 * -min(err):.1f} mm narrower")
    for t in (float(x) for x in a.thresholds.split(",")):
        kept = [k for k in kicks if k[0] >= t]
        touch = sum(1 for k in kept if k[2] > 0)
        overlap = sum(1 for k in kept if k[1] <= 0.0)
        low = min((k[1] for k in kept), default=float("nan"))
        print(f"min_gap_m {t:.3f}: {len(kept)} kept, feet touched in {touch}, outlines overlapped in {overlap}, "
              f"smallest real gap {1e3 * low:.1f} mm")
    for p, t, c, q in kicks:
        if c > 0:
            print(f"feet touched ({c} ticks): ball ({q['ball_x']}, {q['ball_y']}) -> {q['bearing_deg']} deg, "
                  f"predicted {1e3 * p:.1f} mm, real {1e3 * t:.1f} mm")
    failed = []
    if a.min_kicks is not None and len(kicks) < a.min_kicks:
        failed.append(f"{len(kicks)} accepted kicks with a prediction < {a.min_kicks}")
    if a.max_wider is not None and max(err) > a.max_wider:
        failed.append(f"a prediction {1e3 * max(err):.1f} mm wider than the real gap > {1e3 * a.max_wider:.1f} mm")
    if a.median:
        lo, hi = (float(x) for x in a.median.split(","))
        if not lo <= statistics.median(err) <= hi:
            failed.append(f"median error {1e3 * statistics.median(err):.1f} mm outside [{1e3 * lo:.1f}, {1e3 * hi:.1f}] mm")
    if a.no_touch_at is not None:
        bad = [k for k in kicks if k[0] >= a.no_touch_at and k[2] > 0]
        if bad:
            failed.append(f"{len(bad)} kicks predicted to keep {1e3 * a.no_touch_at:.1f} mm had their feet touch")
    for f in failed:
        print(f"CHECK FAILED: {f}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main(sys.argv[1:])

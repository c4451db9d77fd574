#!/usr/bin/python3
"""Maps from tools/sweep.py results (.jsonl), and the figures behind them on stdout.

    tools/sweep_maps.py results/sweep/*.jsonl [--out-dir results/sweep]

kick lines    → kick_map.png: per target bearing, over the ball positions (top view, x forward,
                y left): direction error [deg], ball distance [m], outcome (ok / aborted / fell /
                refused as out of reach).
balance lines → balance_map.png: per phase, push force × direction: survived / kick aborted /
                fell.
bisect lines  → push_limits.png: largest survived push per direction (polar), as a fraction of
                the capture-point bound J = M d_edge sqrt(g / z_c), and in newtons.
Uses Debian's python3-matplotlib (run with /usr/bin/python3).
"""
import argparse
import json
import math
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

OUTCOMES = ["ok", "aborted", "fell", "refused"]
OUTCOME_COLORS = ["#4caf50", "#ff9800", "#e53935", "#bdbdbd"]


REASONS = {"touches a foot": "ball_on_foot", "out of the kicking leg's reach": "out_of_reach",
           "too close to the support foot": "feet_too_close", "push the ball while swinging back": "ball_in_swing_path",
           "ball or target is invalid": "invalid_request"}


def leg_contact(rec, key="leg_contact_ticks"):
    """Ticks in which the legs (key foot_contact_ticks: the feet) touched each other in the run (0
    for runs recorded before kick_sim reported it)."""
    return (rec.get("summary") or {}).get(key, 0)


def refusal_reason(rec):
    """The reason kick_sim named for a refused run (its stderr), or "none named"."""
    err = rec.get("stderr") or ""
    text = err if isinstance(err, str) else " ".join(err)
    for phrase, name in REASONS.items():
        if phrase in text:
            return name
    return "none named"


def outcome(rec):
    s = rec.get("summary")
    if rec["exit"] == 2 or s is None:
        return "refused"
    if s.get("fell"):
        return "fell"
    return "ok" if rec["exit"] == 0 else "aborted"


def load(paths):
    recs = {}
    for p in paths:
        with open(p) as f:
            for line in f:
                try:
                    r = json.loads(line)
                    recs[r["key"]] = r  # a resumed or concatenated sweep: the last line of a key wins
                except (ValueError, KeyError):
                    continue
    return list(recs.values())


def kick_map(recs, out):
    xs = sorted({r["params"]["ball_x"] for r in recs})
    ys = sorted({r["params"]["ball_y"] for r in recs})
    bs = sorted({r["params"]["bearing_deg"] for r in recs})
    cell = {(r["params"]["ball_x"], r["params"]["ball_y"], r["params"]["bearing_deg"]): r for r in recs}
    fig, axes = plt.subplots(3, len(bs), figsize=(2.3 * len(bs) + 1.5, 7.8), squeeze=False)
    nan = float("nan")
    dmax = max([r["summary"]["ball"]["distance_m"] for r in recs if outcome(r) != "refused"] + [0.1])
    extent = [ys[0] - 0.5 * step(ys), ys[-1] + 0.5 * step(ys), xs[0] - 0.5 * step(xs), xs[-1] + 0.5 * step(xs)]
    ims = [None, None]
    for j, b in enumerate(bs):
        err, dist, kind = [], [], []
        for x in reversed(xs):
            er, dr, kr = [], [], []
            for y in ys:
                r = cell.get((x, y, b))
                o = outcome(r) if r else "refused"
                ball = (r or {}).get("summary") or {}
                ball = ball.get("ball", {})
                e = ball.get("direction_error_deg")
                er.append(e if (o == "ok" and e is not None) else nan)
                dr.append(ball.get("distance_m", nan) if o in ("ok", "aborted") else nan)
                kr.append(OUTCOMES.index(o))
            err.append(er)
            dist.append(dr)
            kind.append(kr)
        ims[0] = axes[0][j].imshow(err, extent=extent, cmap="viridis_r", vmin=0, vmax=20, aspect="auto")
        ims[1] = axes[1][j].imshow(dist, extent=extent, cmap="magma", vmin=0, vmax=dmax, aspect="auto")
        axes[2][j].imshow(kind, extent=extent, cmap=ListedColormap(OUTCOME_COLORS), vmin=-0.5,
                          vmax=len(OUTCOMES) - 0.5, aspect="auto")
        axes[0][j].set_title(f"target bearing {b:+.0f}°", fontsize=9)
        for i in range(3):
            ax = axes[i][j]
            ax.invert_xaxis()  # y left: the left of the robot is on the left of the plot
            ax.tick_params(labelsize=7)
            if j == 0:
                ax.set_ylabel(["direction error", "ball distance", "outcome"][i] + "\nball x [m]", fontsize=8)
            if i == 2:
                ax.set_xlabel("ball y [m]", fontsize=8)
    fig.colorbar(ims[0], ax=list(axes[0]), label="deg", shrink=0.9)
    fig.colorbar(ims[1], ax=list(axes[1]), label="m", shrink=0.9)
    axes[2][-1].legend(handles=[Patch(color=c, label=k) for k, c in zip(OUTCOMES, OUTCOME_COLORS)],
                       fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    fig.suptitle("kick sweep: ball positions (top view, robot frame) × target bearings "
                 "(blank = no successful kick)")
    if out:
        fig.savefig(out, dpi=90)
    plt.close(fig)
    ok = [r for r in recs if outcome(r) == "ok"]
    errs = [r["summary"]["ball"]["direction_error_deg"] for r in ok]
    dists = [r["summary"]["ball"]["distance_m"] for r in ok]
    speeds = [r["summary"]["ball"]["launch_speed_mps"] for r in ok]
    counts = {k: sum(1 for r in recs if outcome(r) == k) for k in OUTCOMES}
    print(f"kick: {len(recs)} runs: " + ", ".join(f"{counts[k]} {k}" for k in OUTCOMES))
    if ok:
        print(f"  successful kicks: direction error median {statistics.median(errs):.1f}°, "
              f"p90 {quantile(errs, 0.9):.1f}°, max {max(errs):.1f}°; distance median {statistics.median(dists):.2f} m "
              f"(range {min(dists):.2f}–{max(dists):.2f}); launch speed median {statistics.median(speeds):.2f} m/s")
    reasons = {}
    for r in recs:
        if outcome(r) == "refused":
            k = refusal_reason(r)
            reasons[k] = reasons.get(k, 0) + 1
    print("  refusals by reason: " + ", ".join(f"{v} {k}" for k, v in sorted(reasons.items())))
    touched = [r for r in recs if outcome(r) != "refused" and leg_contact(r)]
    feet = [r for r in touched if leg_contact(r, "foot_contact_ticks")]
    where = sorted({r["params"]["bearing_deg"] for r in touched})
    print(f"  accepted kicks whose legs touched each other: {len(touched)}"
          + (f" (deepest {1000.0 * max(r['summary']['leg_contact_max_depth_m'] for r in touched):.2f} mm, "
             f"bearings {', '.join(f'{b:g}' for b in where)}), {len(feet)} of them feet" if touched else ""))
    floor = [r for r in recs if outcome(r) != "refused" and (r["summary"] or {}).get("kick_foot_floor_ticks", 0) > 0]
    print(f"  accepted kicks whose kicking foot touched the floor in the swing back, kick or return "
          f"(kick_foot_floor_ticks): {len(floor)}"
          + (f", {sum(1 for r in floor if went_wrong(r))} of them went wrong" if floor else ""))
    kick_foot_tracking(recs)
    print("  per bearing, balls not on a foot: accepted (ok, aborted or fell) / all; within 10° of the accepted; "
          "median error of the ok kicks; falls")
    for b in bs:
        rows = [r for r in recs if r["params"]["bearing_deg"] == b
                and not (outcome(r) == "refused" and refusal_reason(r) == "ball_on_foot")]
        acc = [r for r in rows if outcome(r) != "refused"]
        sub = [r for r in acc if outcome(r) == "ok"]
        e = [r["summary"]["ball"]["direction_error_deg"] for r in sub]
        good = sum(1 for x in e if x <= 10.0)
        fell = sum(1 for r in acc if outcome(r) == "fell")
        med = f"{statistics.median(e):.1f}°" if e else "-"
        share = f"{100.0 * good / len(acc):.0f} %" if acc else "-"
        print(f"  bearing {b:+6.1f}°: accepted {len(acc)}/{len(rows)} ({100.0 * len(acc) / max(1, len(rows)):.0f} %), "
              f"within 10° {good} ({share}), median {med}, fell {fell}")
    if out:
        print(out)


def balance_map(recs, out):
    phases = []
    for r in sorted(recs, key=lambda r: r["params"]["push_t_s"]):
        if r["params"]["phase"] not in phases:
            phases.append(r["params"]["phase"])
    fs = sorted({r["params"]["force_n"] for r in recs})
    ds = sorted({r["params"]["direction_deg"] for r in recs})
    cell = {(r["params"]["phase"], r["params"]["force_n"], r["params"]["direction_deg"]): r for r in recs}
    fig, axes = plt.subplots(1, len(phases), figsize=(3.2 * len(phases) + 1, 3.6), squeeze=False)
    extent = [ds[0] - 0.5 * step(ds), ds[-1] + 0.5 * step(ds), fs[0] - 0.5 * step(fs), fs[-1] + 0.5 * step(fs)]
    for j, ph in enumerate(phases):
        kind = [[OUTCOMES.index(outcome(cell[(ph, f, d)])) if (ph, f, d) in cell else 3 for d in ds]
                for f in reversed(fs)]
        ax = axes[0][j]
        ax.imshow(kind, extent=extent, cmap=ListedColormap(OUTCOME_COLORS), vmin=-0.5, vmax=len(OUTCOMES) - 0.5,
                  aspect="auto")
        t = next(r["params"]["push_t_s"] for r in recs if r["params"]["phase"] == ph)
        ax.set_title(("both feet" if ph == "stand" else f"kick, {ph.replace('_', ' ')} phase") + f" (t {t:.2f} s)",
                     fontsize=9)
        ax.set_xlabel("push direction [deg] (0 = +x forward, 90 = +y left)", fontsize=7)
        ax.set_xticks(ds)
        ax.tick_params(labelsize=7)
        if j == 0:
            ax.set_ylabel("force [N], 20 ms", fontsize=8)
    axes[0][-1].legend(handles=[Patch(color=c, label=k) for k, c in zip(OUTCOMES[:3], OUTCOME_COLORS[:3])],
                       fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    fig.suptitle("balance sweep: 20 ms torso pushes (aborted = robot up, kick failed)")
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    print(f"balance: {len(recs)} runs")
    for ph in phases:
        line = []
        for d in ds:
            surv = [f for f in fs if (ph, f, d) in cell and outcome(cell[(ph, f, d)]) != "fell"]
            line.append(f"{d:g}°:{max(surv) if surv else 0:g}")
        print(f"  {ph:>10}: largest force without a fall per direction [N]: " + " ".join(line))
    print(out)


def push_limits(recs, out):
    scen = sorted({r["params"]["scenario"] for r in recs})
    fig = plt.figure(figsize=(10, 4.6))
    ax1 = fig.add_subplot(1, 2, 1, projection="polar")
    ax2 = fig.add_subplot(1, 2, 2, projection="polar")
    print("push limits (bisection, 20 ms pushes):")
    for s in scen:
        rs = sorted((r for r in recs if r["params"]["scenario"] == s), key=lambda r: r["params"]["direction_deg"])
        th = [math.radians(r["params"]["direction_deg"]) for r in rs]
        frac = [r["fraction_of_bound"] if r["fraction_of_bound"] is not None else float("nan") for r in rs]
        force = [r["max_survived_force_n"] for r in rs]
        label = {"stand": "both feet", "lean": "CoM over the left foot", "lift": "on the left foot"}.get(s, s)
        ax1.plot(th + th[:1], frac + frac[:1], "o-", label=label)
        ax2.plot(th + th[:1], force + force[:1], "o-", label=label)
        for r in rs:
            f = r["fraction_of_bound"]
            print(f"  {s:>6} {r['params']['direction_deg']:6.1f}°: {r['max_survived_force_n']:6.1f} N "
                  f"= {r['max_survived_impulse_ns']:.2f} N·s of {r['capture_point_bound_ns'] or float('nan'):.2f} N·s "
                  f"({'n/a' if f is None else format(f, '.2f')})")
        fr = [f for f in frac if not math.isnan(f)]
        if fr:
            print(f"  {s:>6}: fraction of the bound min {min(fr):.2f}, median {statistics.median(fr):.2f}, "
                  f"max {max(fr):.2f}")
    ax1.set_title("largest survived push / capture-point bound", fontsize=9)
    ax1.set_rlim(0, 1.2)
    ax2.set_title("largest survived push force [N] (20 ms)", fontsize=9)
    for ax in (ax1, ax2):
        ax.tick_params(labelsize=7)
    ax2.legend(fontsize=8, loc="lower left", bbox_to_anchor=(0.8, -0.12))
    fig.suptitle("push direction: 0° = forward (+x), 90° = left (+y)")
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    print(out)


def went_wrong(r):
    """An accepted kick that did not end ok or went more than 10° off its target direction."""
    e = r["summary"]["ball"]["direction_error_deg"]
    return outcome(r) != "ok" or e is None or e > 10.0


def kick_foot_tracking(recs):
    """How far the real kicking foot's yaw was off its command in the accepted kicks (kick_sim's
    kick_foot_tracking), and how that goes with the kicks that went wrong (over 10° off or not ok)."""
    rows = []
    for r in recs:
        if outcome(r) == "refused":
            continue
        y = (r["summary"].get("kick_foot_tracking") or {}).get("max_yaw_error_deg")
        if y is not None:
            rows.append((y, went_wrong(r)))
    if not rows:
        return
    ys = [y for y, _ in rows]
    bad = [y for y, wrong in rows if wrong]
    print(f"  kicking foot's yaw off its command (kick phase) over {len(rows)} accepted kicks: median "
          f"{statistics.median(ys):.1f}°, p90 {quantile(ys, 0.9):.1f}°, max {max(ys):.1f}°; of the {len(bad)} "
          f"that went wrong {sum(1 for y in bad if y > 5.0)} had more than 5° (of the other {len(rows) - len(bad)}, "
          f"{sum(1 for y, wrong in rows if not wrong and y > 5.0)}); more than 10°: {sum(1 for y in ys if y > 10.0)}, "
          f"{sum(1 for y in bad if y > 10.0)} of them wrong")


def step(v):
    return (v[1] - v[0]) if len(v) > 1 else 1.0


def quantile(v, q):
    s = sorted(v)
    return s[min(len(s) - 1, int(q * len(s)))]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("jsonl", nargs="+")
    ap.add_argument("--out-dir", default=".")
    ap.add_argument("--check", action="store_true",
                    help="kick lines: exit 1 if an accepted kick fell or had its feet touch each other, or a refusal named no reason")
    ap.add_argument("--no-plot", action="store_true", help="figures on stdout only")
    a = ap.parse_args()
    recs = load(a.jsonl)
    if not recs:
        sys.exit("sweep_maps: no sweep lines in " + " ".join(a.jsonl))
    os.makedirs(a.out_dir, exist_ok=True)
    by_mode = {}
    for r in recs:
        by_mode.setdefault(r["mode"], []).append(r)
    if "kick" in by_mode:
        kick_map(by_mode["kick"], None if a.no_plot else os.path.join(a.out_dir, "kick_map.png"))
        if a.check:
            kicks = by_mode["kick"]
            fell = [r for r in kicks if outcome(r) == "fell"]
            unnamed = [r for r in kicks if outcome(r) == "refused" and refusal_reason(r) == "none named"]
            touched = [r for r in kicks if outcome(r) != "refused" and leg_contact(r, "foot_contact_ticks")]
            for r in fell + unnamed:
                print(f"CHECK FAILED: {outcome(r)} {json.dumps(r['params'])} {str(r.get('stderr'))[:200]}")
            for r in touched:
                print(f"CHECK FAILED: the feet touched in {leg_contact(r, 'foot_contact_ticks')} ticks: {json.dumps(r['params'])}")
            if fell or unnamed or touched:
                sys.exit(1)
            print(f"check: {len(kicks)} kicks, none of the accepted fell or had its feet touch, "
                  "every refusal named its reason")
    if "balance" in by_mode:
        balance_map(by_mode["balance"], os.path.join(a.out_dir, "balance_map.png"))
    if "bisect_result" in by_mode:
        push_limits(by_mode["bisect_result"], os.path.join(a.out_dir, "push_limits.png"))


if __name__ == "__main__":
    main()

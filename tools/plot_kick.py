#!/usr/bin/python3
"""Plots of one kick_sim run from its per-tick CSV (--log) and summary JSON (--json).

    tools/plot_kick.py run.csv [--json run.json] [--out kick.png]

Draws (1) CoM and ZMP, reference and measured, against time with the phases as bands, for x and
y, and (2) a top view: feet, kicking-sole target and true sole paths, the Bezier control points
and curve of the kick, the ball's path and the target. Uses Debian's python3-matplotlib.
"""
import argparse
import csv
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

PHASE_COLORS = {
    "lean": "#e8f0fe", "lift": "#fde8e8", "swing_back": "#fff4d6", "kick": "#ffd6d6",
    "return": "#e6f7e6", "put_down": "#efe6f7", "center": "#e6f3f7", "hold": "#f0f0f0",
}
FOOT = {"size": (0.16, 0.09), "center": (0.0225, 0.0075)}  # models/nao.urdf foot box


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_kick: {path} has no rows")
    cols = {k: [] for k in rows[0]}
    for r in rows:
        for k, v in r.items():
            try:
                cols[k].append(float(v))
            except (TypeError, ValueError):
                cols[k].append(v)
    return cols


def phase_bands(ax, t, phase):
    start = 0
    for i in range(1, len(t) + 1):
        if i == len(t) or phase[i] != phase[start]:
            color = PHASE_COLORS.get(phase[start])
            if color:
                ax.axvspan(t[start], t[i - 1], color=color, lw=0)
                ax.text(0.5 * (t[start] + t[i - 1]), 1.0, phase[start].replace("_", " "),
                        transform=ax.get_xaxis_transform(), ha="center", va="bottom",
                        fontsize=7, rotation=30)
            start = i


def foot_rect(ax, x, y, left, **kw):
    cx, cy = FOOT["center"]
    cy = cy if left else -cy
    w, h = FOOT["size"]
    ax.add_patch(Rectangle((x + cx - w / 2, y + cy - h / 2), w, h, fill=False, **kw))


def bezier(points, n=60):
    k = len(points) - 1
    out = []
    for i in range(n + 1):
        t = i / n
        x = y = 0.0
        for j, (px, py) in enumerate(points):
            b = math.comb(k, j) * t ** j * (1 - t) ** (k - j)
            x += b * px
            y += b * py
        out.append((x, y))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("--json", help="summary JSON of the same run (target, outcome in the title)")
    ap.add_argument("--out", default="kick.png")
    a = ap.parse_args()
    c = load(a.csv)
    summary = {}
    if a.json:
        with open(a.json) as f:
            summary = json.load(f)
    t = c["t"]
    fig = plt.figure(figsize=(13, 8))
    gs = fig.add_gridspec(2, 2, width_ratios=[1.5, 1])
    for row, axis in enumerate("xy"):
        ax = fig.add_subplot(gs[row, 0])
        phase_bands(ax, t, c["phase"])
        ax.plot(t, c[f"zmp_ref_{axis}"], "k--", lw=1, label="ZMP reference")
        ax.plot(t, c[f"zmp_true_{axis}"], color="tab:orange", lw=0.8, label="ZMP measured (contacts)")
        ax.plot(t, c[f"com_ref_{axis}"], color="tab:blue", lw=1.5, label="CoM reference")
        ax.plot(t, c[f"com_true_{axis}"], color="tab:green", lw=1.2, label="CoM measured (MuJoCo)")
        ax.set_ylabel(f"{axis} [m]")
        ax.grid(alpha=0.3)
        if row == 1:
            ax.set_xlabel("time [s]")
        if row == 0:
            ax.legend(fontsize=8, loc="lower left")
    ax = fig.add_subplot(gs[:, 1])
    foot_rect(ax, c["l_sole_x"][0], c["l_sole_y"][0], True, ec="0.3")
    foot_rect(ax, c["r_sole_x"][0], c["r_sole_y"][0], False, ec="0.3")
    kick = [i for i, p in enumerate(c["phase"]) if p == "kick"]
    ax.plot(c["kick_foot_target_x"], c["kick_foot_target_y"], color="tab:purple", lw=1, label="kicking sole target")
    side = "l" if summary.get("kick_leg") == "left" else "r"
    ax.plot(c[f"{side}_sole_x"], c[f"{side}_sole_y"], color="tab:pink", lw=1, label="kicking sole (true)")
    if kick:
        i = kick[-1]
        n = int(c["num_control_points"][i])
        cps = [(c[f"cp{j}_x"][i], c[f"cp{j}_y"][i]) for j in range(n)]
        curve = bezier(cps)
        ax.plot([p[0] for p in curve], [p[1] for p in curve], "r-", lw=2, label=f"Bezier kick curve ({n} points)")
        ax.plot([p[0] for p in cps], [p[1] for p in cps], "ro--", ms=4, lw=0.6, label="control points")
        ax.plot(c["swing_back_x"][i], c["swing_back_y"][i], "s", color="tab:olive", label="swing-back point")
    ax.plot(c["ball_x"], c["ball_y"], color="k", lw=1, label="ball path")
    ax.add_patch(plt.Circle((c["ball_x"][0], c["ball_y"][0]), 0.05, fill=False, ec="k"))
    if "ball" in summary:
        start = summary["ball"]["start"]
        bearing = math.radians(summary["ball"]["target_direction_deg"])
        ax.annotate("", xy=(start[0] + 0.4 * math.cos(bearing), start[1] + 0.4 * math.sin(bearing)),
                    xytext=(start[0], start[1]), arrowprops=dict(arrowstyle="->", color="tab:red"))
    ax.set_aspect("equal")
    ax.set_xlim(-0.15, 0.4)   # the feet and the ball's start; the ball's full path is in the title
    ax.set_ylim(-0.25, 0.25)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title("top view (arrow: direction to the target)", fontsize=9)
    if summary:
        b = summary.get("ball", {})

        def num(v, fmt):
            return format(v, fmt) if isinstance(v, (int, float)) else "n/a"
        fig.suptitle(f"kick_sim: status {summary.get('status')}, {summary.get('kick_leg')} leg, "
                     f"{summary.get('kick_mode')}; ball {num(b.get('distance_m'), '.2f')} m at "
                     f"{num(b.get('direction_deg'), '.1f')}° (target {num(b.get('target_direction_deg'), '.1f')}°), "
                     f"kick {num(summary.get('kick_duration_s'), '.2f')} s")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print(a.out)


if __name__ == "__main__":
    main()

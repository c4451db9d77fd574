#!/usr/bin/python3
"""Joint angle targets of one kick_sim run (--log CSV) against the joint limits of the URDF.

    tools/plot_joints.py run.csv [--urdf models/nao.urdf] [--out joints.png]

One panel per joint (the 26 of include/naokick/joints.h, CSV columns named as in NAOqi): the
commanded angle against time over the phase bands, the URDF's lower/upper limits as red lines,
and the closest approach to a limit in the panel title. Limits are read from the URDF's
<joint><limit lower upper/> with Python's xml module. Prints the output path, and on stderr any
joint whose command left its limits (the engine clamps, so that would be a bug).
"""
import argparse
import math
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_kick import load, phase_bands  # noqa: E402

JOINTS = [  # include/naokick/joints.h order
    "HeadYaw", "HeadPitch",
    "LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw", "LHand",
    "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll",
    "RHipYawPitch", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll",
    "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw", "RHand",
]


def urdf_limits(path):
    """{joint name: (lower, upper)} of the revolute/prismatic joints of a URDF."""
    limits = {}
    for j in ET.parse(path).getroot().iter("joint"):
        lim = j.find("limit")
        if lim is not None and j.get("type") in ("revolute", "prismatic"):
            limits[j.get("name")] = (float(lim.get("lower")), float(lim.get("upper")))
    return limits


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("--urdf", default=os.path.join(here, "..", "models", "nao.urdf"))
    ap.add_argument("--out", default="joints.png")
    a = ap.parse_args()
    c = load(a.csv)
    limits = urdf_limits(a.urdf)
    names = [n for n in JOINTS if n in c]
    if not names:
        sys.exit(f"plot_joints: {a.csv} has no joint columns")
    t = c["t"]
    cols = 6
    rows = math.ceil(len(names) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(18, 2.4 * rows), sharex=True)
    outside = []
    for i, (ax, name) in enumerate(zip(axes.flat, names)):
        q = [math.degrees(v) for v in c[name]]
        top_row = i < cols
        if top_row:
            phase_bands(ax, t, c["phase"])  # labelled bands on the top row only
        else:
            for j in range(1, len(t)):
                if c["phase"][j] != c["phase"][j - 1]:
                    ax.axvline(t[j], color="0.85", lw=0.6)
        ax.plot(t, q, color="tab:blue", lw=1.2)
        title = name
        if name in limits:
            lo, hi = (math.degrees(v) for v in limits[name])
            ax.axhline(lo, color="tab:red", lw=0.8)
            ax.axhline(hi, color="tab:red", lw=0.8)
            margin = min(min(v - lo for v in q), min(hi - v for v in q))
            title += f"  (margin {margin:.1f}°)"
            if margin < -1e-6:
                outside.append(f"{name} {margin:.3f}°")
            span = hi - lo
            ax.set_ylim(lo - 0.08 * span, hi + 0.08 * span)
        ax.set_title(title, fontsize=8, y=1.12 if top_row else 1.0)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[len(names):]:
        ax.axis("off")
    for ax in axes[-1]:
        ax.set_xlabel("time [s]", fontsize=8)
    for ax in axes[:, 0]:
        ax.set_ylabel("angle [deg]", fontsize=8)
    fig.suptitle("joint targets (blue) against the URDF limits (red); margin = closest approach to a limit")
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)
    if outside:
        print("plot_joints: commands outside the limits: " + ", ".join(outside), file=sys.stderr)
    print(a.out)


if __name__ == "__main__":
    main()

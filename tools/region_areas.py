#!/usr/bin/python3
"""What the placement query claims over the circle: asks naokick_region every --step degrees and
prints how many bearings claim a region, their mean and largest area, the area at the 12 main
(30 deg) bearings and the bearings whose region reaches --goal cm^2.

    tools/region_areas.py BUILD_DIR [--mode precise] [--regions F] [--step 0.5] [--goal 50]
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from region_polygon import area  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build_dir")
    ap.add_argument("--mode", default="precise", choices=("precise", "strong"))
    ap.add_argument("--regions", help="region table (default: naokick_region's, models/kick_regions.yaml)")
    ap.add_argument("--step", type=float, default=0.5, help="[deg]; divides 30")
    ap.add_argument("--goal", type=float, default=50.0, help="[cm^2]")
    a = ap.parse_args()
    n = int(round(360.0 / a.step))
    if n < 12 or abs(n * a.step - 360.0) > 1e-9 or abs(30.0 / a.step - round(30.0 / a.step)) > 1e-9:
        sys.exit(f"region_areas.py: --step {a.step:g}; accepted: a divisor of 30 deg")
    tool = os.path.join(a.build_dir, "src", "naokick_region")
    areas = {}
    for i in range(n):
        b = -180.0 + a.step * (i + 1)
        cmd = [tool, f"--bearing={b:g}", "--mode", a.mode, "--json", "-"] + (["--regions", a.regions] if a.regions else [])
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"region_areas.py: {' '.join(cmd)}: {p.stderr.strip()}")
        areas[b] = area([tuple(v) for v in json.loads(p.stdout)["region"]]) * 1e4
    claimed = {b: x for b, x in areas.items() if x > 0}
    print(f"{a.mode}: {len(claimed)} of {n} bearings (every {a.step:g} deg) claim a region", end="")
    if claimed:
        best = max(claimed, key=claimed.get)
        print(f"; mean area {sum(claimed.values()) / len(claimed):.1f} cm^2, largest {claimed[best]:.1f} cm^2 at {best:g} deg")
    else:
        print()
    print("main bearings [cm^2]: " + ", ".join(f"{b:g}: {areas[float(b)]:.1f}" for b in range(-150, 181, 30)))
    print(f"at least {a.goal:g} cm^2: " + (", ".join(f"{b:g}" for b in sorted(b for b, x in claimed.items() if x >= a.goal)) or "none"))
    return 0


if __name__ == "__main__":
    sys.exit(main())

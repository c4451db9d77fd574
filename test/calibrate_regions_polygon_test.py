#!/usr/bin/python3
"""tools/calibrate_regions.py's polygon claim on prepared results, checked against the samples.

A runs file (--runs) holds every sample of the calibration grid (u -2..8 cm, v +-6 cm at 1 cm) at
0 and 180 deg (--step 180; the library needs two entries), the same at both: those inside an ellipse (u 3 +- 5 cm, v +- 6 cm) pass, one of them fails (a hole at u 6,
v 2 cm), the rest fail. So no kick_sim runs. The tool writes the table once with --shape rectangle
and once with --shape polygon (the default). Checked:
- the polygon is convex and counter-clockwise, its vertices are passing samples, it holds the
  rectangle, no failing sample lies within the fail margin (5 mm) of it, and it is larger;
- the placement (the shift) is the rectangle's middle in both;
- the library reads it: naokick_region --regions TABLE claims a polygon of the same area.

Usage: calibrate_regions_polygon_test.py SOURCE_DIR BUILD_DIR WORK_DIR
"""
import json
import math
import os
import subprocess
import sys

import yaml

src, build, work = sys.argv[1], sys.argv[2], sys.argv[3]
sys.path.insert(0, os.path.join(src, "tools"))
from region_polygon import area, cross, distance, inside  # noqa: E402

os.makedirs(work, exist_ok=True)
us = [round(-0.02 + 0.01 * i, 6) for i in range(11)]
vs = [round(-0.06 + 0.01 * j, 6) for j in range(13)]
HOLE = (0.06, 0.02)


def passes(u, v):
    return ((u - 0.03) / 0.05) ** 2 + (v / 0.06) ** 2 <= 1.0 + 1e-9 and (u, v) != HOLE


runs = os.path.join(work, "runs.jsonl")
with open(runs, "w") as f:
    for u, v, bearing in ((u, v, b) for u in us for v in vs for b in (0.0, 180.0)):
        f.write(json.dumps({"mode": "precise", "bearing_deg": bearing, "u": u, "v": v, "ball": [0.0, 0.0], "status": "ok",
                            "error_deg": 2.0 if passes(u, v) else 12.0, "pass": "main"}) + "\n")
failed = []


def calibrate(shape):
    out = os.path.join(work, f"regions_{shape}.yaml")
    p = subprocess.run(["/usr/bin/python3", os.path.join(src, "tools", "calibrate_regions.py"), build, "--modes", "precise",
                        "--step", "180", "--max-error", "8", "--foot-speeds", "precise:0.45", "--shape", shape, "--jobs", "1",
                        "--runs", runs, "--out", out], capture_output=True, text=True)
    if p.returncode != 0:
        failed.append(f"--shape {shape}: exited {p.returncode}: {p.stderr.strip()[-300:]}")
        return None, out
    entry = next(e for e in yaml.safe_load(open(out))["precise"] if e["bearing_deg"] == 180)
    return entry, out


rect, _ = calibrate("rectangle")
poly, table = calibrate("polygon")
if rect and poly:
    r = [tuple(x) for x in rect["region_uv"]]
    g = [tuple(x) for x in poly["region_uv"]]
    cells = [(u, v) for u in us for v in vs]
    if len(r) != 4 or len(g) < 5:
        failed.append(f"expected a rectangle and a polygon of 5 or more vertices: {r}, {g}")
    n = len(g)
    if any(cross(g[i], g[(i + 1) % n], g[(i + 2) % n]) <= 0 for i in range(n)):
        failed.append(f"the polygon is not convex and counter-clockwise: {g}")
    if any(not passes(round(u, 6), round(v, 6)) for u, v in g):
        failed.append(f"a vertex is not a passing sample: {g}")
    if any(not inside(g, c, 1e-9) for c in r):
        failed.append("the polygon does not hold the rectangle")
    near = [c for c in cells if not passes(*c) and distance(g, c) < 0.005 - 1e-9]
    if near:
        failed.append(f"failing samples within 5 mm of the polygon: {near}")
    if not area(g) > area(r) + 1e-6:
        failed.append(f"the polygon ({area(g) * 1e4:.1f} cm^2) is not larger than the rectangle ({area(r) * 1e4:.1f} cm^2)")
    middle = (0.5 * (min(c[0] for c in r) + max(c[0] for c in r)), 0.5 * (min(c[1] for c in r) + max(c[1] for c in r)))
    for e in (rect, poly):
        if math.hypot(e["shift_u_m"] - middle[0], e["shift_v_m"] - middle[1]) > 1e-9:
            failed.append(f"the shift ({e['shift_u_m']}, {e['shift_v_m']}) is not the rectangle's middle {middle}")
    q = subprocess.run([os.path.join(build, "src", "naokick_region"), "--bearing", "180", "--regions", table, "--json", "-"],
                       capture_output=True, text=True)
    claim = [tuple(x) for x in json.loads(q.stdout)["region"]] if q.returncode == 0 else []
    if len(claim) != n or abs(area(claim) - area(g)) > 1e-7:
        failed.append(f"naokick_region claims {len(claim)} vertices, {area(claim) * 1e4:.2f} cm^2, not the table's {n}, "
                      f"{area(g) * 1e4:.2f} cm^2 ({q.stderr.strip()})")
    print(f"rectangle {area(r) * 1e4:.0f} cm^2, polygon {area(g) * 1e4:.1f} cm^2 ({n} vertices)")
print("\n".join(failed) if failed else "the polygon claim holds against the samples and the library reads it")
sys.exit(1 if failed else 0)

#!/usr/bin/python3
"""tools/centre_placements.py on a table with one bearing without a region of one strength (by
default 150 deg precise, the heel kick; its placement at the geometric one; the claimed entries
kept as shipped): that entry's placement moves towards its room's centre, the placement the library
gives then has more room (the largest disk of accepted balls around it, naokick_region --room) than
before, the kick from there goes within --max-error at the speed commands it was checked at (with
--keep-error-within D: or at most D deg worse than from the placement before), and no other entry
changes.

Usage: centre_placements_test.py SOURCE_DIR BUILD_DIR WORK_DIR [MODE BEARING SPEEDS DISTANCE MAX_ERROR [KEEP]]
  e.g. strong 30 0.7/1.4 6 10 1
"""
import json
import math
import os
import re
import subprocess
import sys

src, build, work = sys.argv[1], sys.argv[2], sys.argv[3]
mode, bearing, speeds, distance, max_error = (sys.argv[4], sys.argv[5], sys.argv[6], float(sys.argv[7]), float(sys.argv[8])) \
    if len(sys.argv) > 8 else ("precise", "150", "0.45/0.9", 2.0, 8.0)
keep = float(sys.argv[9]) if len(sys.argv) > 9 else None
entry = f"  - {{bearing_deg: {bearing},"
os.makedirs(work, exist_ok=True)
sys.path.insert(0, os.path.join(src, "tools"))
from kick_run import run_kick, signed_error  # noqa: E402

table_in, table_out = os.path.join(work, "in.yaml"), os.path.join(work, "out.yaml")
lines, section = [], None
for line in open(os.path.join(src, "models", "kick_regions.yaml")).read().split("\n"):
    if re.match(r"^[a-z_]+:", line):
        section = line.split(":")[0]
    unclaimed = line.startswith("  - {") and "region_uv: []" in line
    if section == mode and unclaimed and not line.startswith(entry) and mode == "precise":
        continue  # (the strong section keeps its entries: the query needs the bearing's neighbours)
    if section == mode and unclaimed and line.startswith(entry):
        # from the geometric placement, the back edge of the kickable zone
        line = re.sub(r"shift_u_m: [-0-9.e]+, shift_v_m: [-0-9.e]+", "shift_u_m: 0, shift_v_m: 0", line).split("; placement")[0]
    lines.append(line)
open(table_in, "w").write("\n".join(lines))
region = os.path.join(build, "src", "naokick_region")


def query(table):
    p = subprocess.run([region, "--bearing", bearing, "--mode", mode, "--regions", table, "--room", "--json", "-"],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


before = query(table_in)
p = subprocess.run([sys.executable, os.path.join(src, "tools", "centre_placements.py"), build, "--regions", table_in,
                    "--out", table_out, "--mode", mode, "--foot-speeds", speeds, "--distance", f"{distance:g}",
                    "--max-error", f"{max_error:g}", "--steps", "1,0.75,0.5", "--jobs", "2", "--bearings", bearing]
                   + (["--keep-error-within", f"{keep:g}"] if keep is not None else []),
                   capture_output=True, text=True)
print(p.stdout, p.stderr)
assert p.returncode == 0
after = query(table_out)
out_lines = open(table_out).read().split("\n")
changed = [line for line in out_lines if line not in lines]
assert [line for line in changed if not line.startswith("#")] and all(
    line.startswith(entry) or line.startswith("#") for line in changed), changed
assert len([line for line in lines if line not in out_lines]) == 1, f"only the {bearing} deg entry changed"
moved = math.dist(after["placement"], before["placement"])
r0, r1 = before["room"]["radius_at_placement_m"], after["room"]["radius_at_placement_m"]
print(f"{mode} {bearing} deg: placement moved {moved * 100:.1f} cm, room at it {r0 * 100:.1f} -> {r1 * 100:.1f} cm")
assert moved > 0.005, moved
assert r1 > r0, (r0, r1)
for speed in (float(v) for v in speeds.split("/")):
    cfg = os.path.join(work, f"speed_{speed}.yaml")
    open(cfg, "w").write(f"distance: {{foot_speed_mps: {speed}}}\naim: {{correct_bias: false}}\n")

    def kick(ball):
        code, s, err = run_kick(os.path.join(build, "sim", "kick_sim"), ball, float(bearing), distance, mode,
                                after["leg"], ["--regions", "none", "--config", cfg])
        assert code == 0 and s["status"] == "ok" and not s["fell"], err
        return abs(signed_error(s))
    e = kick(after["placement"])
    e0 = kick(before["placement"]) if keep is not None else None
    print(f"  at {speed} m/s: error {e:.2f} deg" + (f" (from the placement before {e0:.2f} deg)" if e0 is not None else ""))
    assert e <= max_error or (keep is not None and e <= e0 + keep), (e, e0)
print("ok")

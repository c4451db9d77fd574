#!/usr/bin/python3
"""tools/centre_placements.py on a table with one precise bearing without a region (150 deg, the
heel kick, its placement at the geometric one; the claimed entries kept as shipped): that entry's
placement moves towards its room's
centre, the placement the library gives then has more room (the largest disk of accepted balls
around it, naokick_region --room) than before, the kick from there goes within 8 deg at the speed
commands it was checked at, and no other entry changes.

Usage: centre_placements_test.py SOURCE_DIR BUILD_DIR WORK_DIR
"""
import json
import math
import os
import re
import subprocess
import sys

src, build, work = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(work, exist_ok=True)
sys.path.insert(0, os.path.join(src, "tools"))
from kick_run import run_kick, signed_error  # noqa: E402

table_in, table_out = os.path.join(work, "in.yaml"), os.path.join(work, "out.yaml")
lines, section = [], None
for line in open(os.path.join(src, "models", "kick_regions.yaml")).read().split("\n"):
    if re.match(r"^[a-z_]+:", line):
        section = line.split(":")[0]
    unclaimed = line.startswith("  - {") and "region_uv: []" in line
    if section == "precise" and unclaimed and not line.startswith("  - {bearing_deg: 150,"):
        continue
    if section == "precise" and unclaimed:
        # from the geometric placement, the back edge of the kickable zone
        line = re.sub(r"shift_u_m: [-0-9.e]+, shift_v_m: [-0-9.e]+", "shift_u_m: 0, shift_v_m: 0", line).split("; placement")[0]
    lines.append(line)
open(table_in, "w").write("\n".join(lines))
region = os.path.join(build, "src", "naokick_region")


def query(table):
    p = subprocess.run([region, "--bearing", "150", "--regions", table, "--room", "--json", "-"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


before = query(table_in)
p = subprocess.run([sys.executable, os.path.join(src, "tools", "centre_placements.py"), build, "--regions", table_in,
                    "--out", table_out, "--foot-speeds", "0.45/0.9", "--steps", "1,0.75,0.5", "--jobs", "2"],
                   capture_output=True, text=True)
print(p.stdout, p.stderr)
assert p.returncode == 0
after = query(table_out)
out_lines = open(table_out).read().split("\n")
changed = [line for line in out_lines if line not in lines]
assert [line for line in changed if not line.startswith("#")] and all(
    line.startswith("  - {bearing_deg: 150,") or line.startswith("#") for line in changed), changed
assert len([line for line in lines if line not in out_lines]) == 1, "only the 150 deg entry changed"
moved = math.dist(after["placement"], before["placement"])
r0, r1 = before["room"]["radius_at_placement_m"], after["room"]["radius_at_placement_m"]
print(f"150 deg: placement moved {moved * 100:.1f} cm, room at it {r0 * 100:.1f} -> {r1 * 100:.1f} cm")
assert moved > 0.005, moved
assert r1 > r0, (r0, r1)
for speed in (0.45, 0.9):
    cfg = os.path.join(work, f"speed_{speed}.yaml")
    open(cfg, "w").write(f"distance: {{foot_speed_mps: {speed}}}\naim: {{correct_bias: false}}\n")
    code, s, err = run_kick(os.path.join(build, "sim", "kick_sim"), after["placement"], 150.0, 2.0, "precise",
                            after["leg"], ["--regions", "none", "--config", cfg])
    e = signed_error(s)
    print(f"  at {speed} m/s: exit {code}, error {e}")
    assert code == 0 and s["status"] == "ok" and not s["fell"] and abs(e) <= 8.0, err
print("ok")

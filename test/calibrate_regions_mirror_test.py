#!/usr/bin/python3
"""tools/calibrate_regions.py's aim pass on prepared results: the secant search, the choice of the
claimed turn, and the mirror step, which gives a bearing whose search claims no region the negated
turn of its mirror bearing's claim.

A runs file (--runs) holds every sample's result of a tiny grid (3 x 3 at 1 cm, one speed command)
at the bearings -60, 60 and 180 deg for the main pass and the secant steps; the tool reuses them
and runs kick_sim only for what the file lacks: the mirror step's turn at -60 deg (9 kicks).
- 60 deg: unturned median -6 deg, one sample beyond 8 deg (no region); turned 6 deg all pass at
  +1 deg, turned 5 deg (the secant's next turn) all pass at -0.5 deg: both claim the same 2 x 2 cm,
  the one closer to zero, 5 deg, is claimed.
- -60 deg: unturned +4 deg; its secant tries -4, -2.5 and -3 deg, each with one failing sample;
  then the mirror step tries -5 deg, which the file lacks: kick_sim runs it.
- 180 deg: every sample passes unturned at 0.5 deg (no search).

Usage: calibrate_regions_mirror_test.py SOURCE_DIR BUILD_DIR WORK_DIR
"""
import json
import os
import re
import subprocess
import sys

src, build, work = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(work, exist_ok=True)
us, vs = (0.02, 0.03, 0.04), (-0.01, 0.0, 0.01)
# (bearing [deg], pass) -> the signed error of every sample; the first sample's own error if it fails
PLAN = {
    (60.0, "main"): (-6.0, -9.0), (60.0, "aim"): (1.0, None), (60.0, "aim2"): (-0.5, None),
    (-60.0, "main"): (4.0, 9.0), (-60.0, "aim"): (-3.0, -9.0), (-60.0, "aim2"): (2.0, 9.0),
    (-60.0, "aim3"): (1.5, 9.0), (180.0, "main"): (0.5, None),
}
runs = os.path.join(work, "runs.jsonl")
with open(runs, "w") as f:
    for (bearing, pass_name), (error, first) in PLAN.items():
        for k, (u, v) in enumerate((u, v) for u in us for v in vs):
            e = first if (k == 0 and first is not None) else error
            f.write(json.dumps({"mode": "precise", "bearing_deg": bearing, "u": u, "v": v, "ball": [0.0, 0.0],
                                "status": "ok", "error_deg": e, "pass": pass_name}) + "\n")
out = os.path.join(work, "regions.yaml")
p = subprocess.run(["/usr/bin/python3", os.path.join(src, "tools", "calibrate_regions.py"), build, "--modes", "precise",
                    "--step", "120", "--u-min", "0.02", "--u-max", "0.04", "--v-max", "0.01", "--min-half", "0.01",
                    "--min-area", "1", "--max-error", "8", "--foot-speeds", "precise:0.45", "--aim-modes", "precise",
                    "--jobs", "2", "--runs", runs, "--out", out], capture_output=True, text=True)
failed = []
if p.returncode != 0:
    failed.append(f"calibrate_regions.py exited {p.returncode}: {p.stderr.strip()[-400:]}")
log = p.stderr
m60 = re.search(r"^precise -60 deg: aim pass: (.*)$", log, re.M)
p60 = re.search(r"^precise 60 deg: aim pass: (.*)$", log, re.M)
if not m60 or not m60.group(1).startswith("0 deg -> median +4.0 deg, -4 deg -> median -3.0 deg, "
                                           "-2.5 deg -> median +2.0 deg, -3 deg -> median +1.5 deg, -5 deg -> median "):
    failed.append(f"-60 deg: expected the secant's -4, -2.5, -3 deg and then the mirror's -5 deg: {m60 and m60.group(1)}")
if not p60 or p60.group(1) != "0 deg -> median -6.0 deg, 6 deg -> median +1.0 deg (a region), 5 deg -> median -0.5 deg (a region)":
    failed.append(f"60 deg: expected 6 and 5 deg, both claiming, and no mirror step: {p60 and p60.group(1)}")
table = open(out).read() if os.path.exists(out) else ""
if not re.search(r"\{bearing_deg: 60, .*aim_offset_deg: 5\}", table):
    failed.append("60 deg: the claimed turn is not 5 deg (the median closer to zero of two equal regions)")
if re.search(r"\{bearing_deg: 180, .*aim_offset_deg", table):
    failed.append("180 deg: turned although it claims unturned with a median of 0.5 deg")
with open(runs) as f:
    mirror = [json.loads(line) for line in f if '"aim-mirror"' in line]
if len(mirror) != 9 or any(r["bearing_deg"] != -60.0 for r in mirror):
    failed.append(f"the mirror step ran {len(mirror)} samples (expected the 9 of -60 deg)")
print("\n".join(failed) if failed else "the aim pass's secant, choice and mirror step as expected")
sys.exit(1 if failed else 0)

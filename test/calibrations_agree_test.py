#!/usr/bin/python3
"""tools/calibrations_agree.py itself: a table a claimed kick uses that runs faster than the
regions were checked at is caught, one no claimed kick uses is not; with the library's placement
query (naokick_region), a claimed bearing whose face has no distance table is caught; on copies of
the shipped models.

Usage: calibrations_agree_test.py SOURCE_DIR WORK_DIR NAOKICK_REGION
"""
import os
import subprocess
import sys

import yaml  # python3-yaml (tools/setup.sh)

src, work, region_tool = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(work, exist_ok=True)
regions = os.path.join(src, "models", "kick_regions.yaml")
with open(os.path.join(src, "models", "kick_distance.yaml")) as f:
    shipped = yaml.safe_load(f)


def agree(model, name, ask_library=False):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        yaml.safe_dump(model, f)
    p = subprocess.run(["/usr/bin/python3", os.path.join(src, "tools", "calibrations_agree.py"), "--regions", regions,
                        "--distance", path] + (["--region-tool", region_tool] if ask_library else []),
                       capture_output=True, text=True)
    return p.returncode, p.stdout


def faster(face, bearing):
    """The shipped model with the precise `face` table at `bearing` extended to 2.5 m/s."""
    model = yaml.safe_load(yaml.safe_dump(shipped))
    t = next(t for t in model["precise"][face] if t["bearing_deg"] == bearing)
    t["foot_speed_mps"].append(2.5)
    t["launch_speed_mps"].append(t["launch_speed_mps"][-1] + 0.1)
    return model


failed = 0
code, out = agree(shipped, "shipped.yaml")
if code != 0:
    print(f"FAIL: the shipped models disagree:\n{out}")
    failed += 1
# the straight toe kick claims its region at 0 deg; the outside table at 135 deg only bounds the
# 120 deg kick's speed (weight 0 there); the heel's at 165 deg the 172.5-180 deg claims use, which
# were checked at 0.9-1.2 m/s only; the heel at 150 deg no claimed kick uses
for face, bearing, used in (("toe", 0, True), ("outside", 135, True), ("heel", 165, True), ("heel", 150, False)):
    code, out = agree(faster(face, bearing), f"{face}{bearing}.yaml")
    caught = code == 1 and f"precise {face} {bearing} deg" in out
    if caught != used:
        print(f"FAIL: {face} table at {bearing} deg up to 2.5 m/s: exit {code}, expected "
              f"{'a disagreement naming it' if used else 'agreement'}:\n{out}")
        failed += 1
# the 172.5-180 deg claims blend the heel tables at +-165 and 180 deg: without them the nearest heel
# tables (+-150) are 22.5-30 deg away, beyond the model's reach, so those kicks would go at full
# speed; only the library's query sees that (the table check has no table left to check there)
model = yaml.safe_load(yaml.safe_dump(shipped))
model["precise"]["heel"] = [t for t in model["precise"]["heel"] if abs(t["bearing_deg"]) not in (165, 180)]
code, out = agree(model, "no_heel_165.yaml", ask_library=True)
if not (code == 1 and "precise 180 deg: claimed, but no distance table" in out):
    print(f"FAIL: without the heel tables at +-165 and 180 deg: exit {code}, expected the 180 deg claim named:\n{out}")
    failed += 1
code, out = agree(shipped, "shipped_asked.yaml", ask_library=True)
if code != 0:
    print(f"FAIL: the shipped models disagree with the library asked:\n{out}")
    failed += 1
print("PASS" if failed == 0 else f"{failed} failed")
sys.exit(1 if failed else 0)

#!/usr/bin/python3
"""Checks that the two calibrations agree on the speeds they were measured at.

The region table (models/kick_regions.yaml, tools/calibrate_regions.py --foot-speeds) claims its
regions for kicks at the fixed speed commands it checked every sample at: the range of its
--foot-speeds, or an entry's own foot_speeds_mps band where a region was found only there
(--fallback-speeds). The distance model
(models/kick_distance.yaml, tools/calibrate_distance.py) chooses the speed command for a requested
distance from its tables, and never a command outside a table's ends (a request beyond them gets
the nearest end). So a strength's regions hold for every requested distance only when each
distance table a kick inside a claimed region uses lies within the speeds that region was checked
at: a faster side kick, for one, aims worse from the far part of a region than any checked speed
did. Which tables those are follows the library's blend (tools/region_claims.py: the tables
bracketing, or nearest to, a claimed bearing, of every face, a bracketing one of weight 0
included, since its end still bounds the speed the model may command); the others (the heel at
+-150 deg, where no region is claimed) may run faster. A strength that claims no region is not
checked.

With --region-tool (build/src/naokick_region), each claimed bearing is also asked of the library
itself, with both files: its placement query must find the kick and give it a distance range. A
bearing whose face has no distance table near it (the range 0, 0) would be kicked at full speed,
at which no region was checked.

Usage: tools/calibrations_agree.py [--regions models/kick_regions.yaml] [--distance models/kick_distance.yaml]
                                   [--region-tool build/src/naokick_region]
Exit 1, with one line per table outside or bearing without a table, when they disagree; 2 when a
file cannot be read or the region tool cannot be run.
"""
import argparse
import json
import os
import re
import subprocess
import sys

import yaml  # python3-yaml (tools/setup.sh)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from kick_run import per_mode  # noqa: E402
from region_claims import claimed_bearings, used_tables  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def checked_speeds(regions):
    """Per strength, the --foot-speeds of the region table's provenance [m/s] (empty: none given)."""
    tool = str(regions.get("provenance", {}).get("tool", ""))
    m = re.search(r"--foot-speeds\s+(\S+)", tool)
    if not m:
        return {}
    return per_mode(m.group(1))


def tableless(tool, mode, claims, regions_path, distance_path):
    """The claimed bearings [deg] the library's placement query (naokick_region) finds no kick
    for, or no distance table: [(bearing, why)]. Raises OSError when the tool cannot be run."""
    out = []
    for b in sorted({round(b, 1) for b, _ in claims}):
        p = subprocess.run([tool, f"--bearing={b:g}", "--mode", mode, "--regions", regions_path,
                            "--distance-model", distance_path, "--json", "-"], capture_output=True, text=True)
        if p.returncode != 0:
            out.append((b, f"the placement query finds no kick ({p.stderr.strip()})"))
            continue
        q = json.loads(p.stdout)
        if max(q["distance_range_m"]) <= 0.0:
            out.append((b, f"no distance table for its face (face normal {q['face_normal_deg']:g} deg): "
                           "kicked at full speed"))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--regions", default=os.path.join(ROOT, "models", "kick_regions.yaml"))
    ap.add_argument("--distance", default=os.path.join(ROOT, "models", "kick_distance.yaml"))
    ap.add_argument("--region-tool", help="naokick_region: ask the library for each claimed bearing")
    a = ap.parse_args()
    try:
        with open(a.regions) as f:
            regions = yaml.safe_load(f)
        with open(a.distance) as f:
            distance = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        print(f"calibrations_agree.py: {e}; accepted: a region table and a distance model (YAML)", file=sys.stderr)
        return 2
    speeds = checked_speeds(regions)
    bad = 0
    for mode in ("precise", "strong"):
        if not claimed_bearings(regions.get(mode)):
            print(f"{mode}: claims no region, not checked")
            continue
        if mode not in speeds:
            print(f"{mode}: the region table names no --foot-speeds: its claim is for no range of speeds")
            bad += 1
            continue
        lo, hi = min(speeds[mode]), max(speeds[mode])
        claims = claimed_bearings(regions.get(mode), (lo, hi))
        bands = sorted({band for _, band in claims})
        tables = unused = 0
        for face, entries in (distance.get(mode) or {}).items():
            used = used_tables(claims, [t["bearing_deg"] for t in entries])
            for t in entries:
                if t["bearing_deg"] not in used:
                    unused += 1
                    continue
                tables += 1
                v = t["foot_speed_mps"]
                t_lo, t_hi = used[t["bearing_deg"]]  # what every claim using the table was checked at
                if min(v) < t_lo - 1e-9 or max(v) > t_hi + 1e-9:
                    checked = f"{t_lo:g}..{t_hi:g} m/s" if t_lo <= t_hi else "no common speed (claims of different bands)"
                    print(f"{mode} {face} {t['bearing_deg']} deg: speed commands {min(v):g}..{max(v):g} m/s outside the "
                          f"claims' checked {checked}")
                    bad += 1
        if a.region_tool:
            try:
                missing = tableless(a.region_tool, mode, claims, a.regions, a.distance)
            except OSError as e:
                print(f"calibrations_agree.py: --region-tool: {e}; accepted: the naokick_region binary", file=sys.stderr)
                return 2
            for b, why in missing:
                print(f"{mode} {b:g} deg: claimed, but {why}")
            bad += len(missing)
            print(f"{mode}: {len({round(b, 1) for b, _ in claims})} claimed bearings asked of the library, "
                  f"{len(missing)} without a distance table or kick")
        print(f"{mode}: {tables} distance tables used by claimed kicks, regions checked at "
              f"{', '.join(f'{b[0]:g}..{b[1]:g}' for b in bands)} m/s "
              f"({unused} tables no claimed kick uses, not checked)")
    print("agree" if bad == 0 else f"{bad} disagreements")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

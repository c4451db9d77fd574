#!/usr/bin/env python3
"""Moves the placement of every bearing of one strength of the region table that claims no region
towards the middle of the ball positions the engine accepts there (its room), as far as the kick
stays good.

A bearing without a region keeps the shift of its passing sample nearest the geometric placement
(tools/calibrate_regions.py), which lies at the back edge of the kickable zone: at 150 deg a ball
4-8 mm from it is refused, while 2 cm away the engine accepts balls 16 mm off in any direction. A
behaviour places the ball about 2 cm off, so there most of its kicks were refused.

For each such entry: naokick_region --room (the largest disk of accepted balls within 12 cm, its
centre c, with the table as it is), then the candidates p(t) = p0 + t (c - p0) for t in --steps
(largest first; p0 the placement now), each kicked by kick_sim as calibrate_regions.py kicks a
sample (the placement's leg, --regions none, no bias trim, target --distance m away, at each speed
command of --foot-speeds); the first candidate whose kicks all stayed up and went within
--max-error deg becomes the placement (its shift from the geometric placement, in the kick frame,
rounded to 1 mm, and only where the query then places the ball there: it checks its own 2 m kick
and otherwise moves to the nearest ball where that is accepted); none passing keeps p0. With --keep-error-within D a kick that errs more than
--max-error also passes where it errs at most D deg more than the same kick from p0: the strong
kick errs 5-13 deg at its slower commands from most placements (its level toe wedges the ball,
docs/method.md), and there the move is for the room, not for the aim. Claimed entries are not touched, so neither are their
regions, nor the distance tables' bands (tools/calibrations_agree.py). The distance tables are
measured at the placements: re-run tools/calibrate_distance.py afterwards.

    tools/centre_placements.py build [--mode precise|strong] [--regions models/kick_regions.yaml] [--out F] [--jobs N]
"""
import argparse
import math
import os
import re
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from kick_run import config_file, outcome, run_kick, signed_error  # noqa: E402
from placements import region_query  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ENTRY = re.compile(r"^(  - \{bearing_deg: )(-?[0-9.]+)(, shift_u_m: )([-0-9.e]+)(, shift_v_m: )([-0-9.e]+)(, region_uv: \[\])(.*)$")


def unclaimed_entries(lines, mode):
    """(line index, bearing [deg]) of the entries of strength `mode` with an empty region_uv."""
    out, section = [], None
    for i, line in enumerate(lines):
        if re.match(r"^[a-z_]+:", line):
            section = line.split(":")[0]
        m = ENTRY.match(line)
        if m and section == mode:
            out.append((i, float(m.group(2))))
    return out


def kick_frame(bearing_deg, dx, dy):
    """(u, v): the robot-frame offset (dx, dy) along the kick direction and to its left."""
    b = math.radians(bearing_deg)
    return dx * math.cos(b) + dy * math.sin(b), -dx * math.sin(b) + dy * math.cos(b)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("build_dir")
    ap.add_argument("--regions", default=os.path.join(ROOT, "models", "kick_regions.yaml"))
    ap.add_argument("--out", help="the table written (default: --regions, in place)")
    ap.add_argument("--foot-speeds", default="0.25/0.45/0.65/0.9", help="speed commands [m/s] each candidate is kicked at")
    ap.add_argument("--max-error", type=float, default=8.0, help="largest direction error of a passing kick [deg]")
    ap.add_argument("--distance", type=float, default=2.0, help="target distance from the ball [m]")
    ap.add_argument("--steps", default="1,0.75,0.5,0.25", help="fractions t of the way to the room's centre, tried largest first")
    ap.add_argument("--mode", choices=("precise", "strong"), default="precise", help="the strength whose entries move")
    ap.add_argument("--bearings", help="B1,B2,...: only these entries [deg] (default: every one without a region)")
    ap.add_argument("--keep-error-within", type=float, metavar="DEG",
                    help="a kick beyond --max-error also passes where it errs at most DEG more than from the placement now")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = ap.parse_args()
    region_bin = os.path.join(a.build_dir, "src", "naokick_region")
    kick_sim = os.path.join(a.build_dir, "sim", "kick_sim")
    speeds = [float(v) for v in a.foot_speeds.split("/")]
    steps = sorted((float(t) for t in a.steps.split(",")), reverse=True)
    if not speeds or not steps or any(not 0.0 < t <= 1.0 for t in steps):
        sys.exit("centre_placements.py: --steps takes fractions in (0, 1], --foot-speeds at least one speed")
    with open(a.regions) as f:
        lines = f.read().split("\n")
    entries = unclaimed_entries(lines, a.mode)
    if a.bearings:
        only = [float(b) for b in a.bearings.split(",")]
        entries = [e for e in entries if any(abs(e[1] - b) < 1e-9 for b in only)]
    tmp = tempfile.mkdtemp(prefix="centre_placements_")
    configs = [config_file(tmp, f"speed_{v:g}.yaml", f"distance: {{foot_speed_mps: {v:g}}}\naim: {{correct_bias: false}}\n")
               for v in speeds]

    def errors(ball, bearing, leg):
        """|direction error| [deg] of the kick at each speed command, None for one not ok."""
        out = []
        for cfg in configs:
            code, s, _ = run_kick(kick_sim, ball, bearing, a.distance, a.mode, leg, ["--regions", "none", "--config", cfg])
            e = signed_error(s)
            out.append(abs(e) if outcome(code, s) == "ok" and e is not None else None)
        return out

    def passes(ball, bearing, leg, before):
        for e, e0 in zip(errors(ball, bearing, leg), before):
            within = a.keep_error_within is not None and e0 is not None and e is not None and e <= e0 + a.keep_error_within
            if e is None or (e > a.max_error and not within):
                return False
        return True

    def queried_at(i, bearing, u, v, p):
        """Whether the query, with entry i's shift set to (u, v), places the ball within 1.5 mm of p."""
        m = ENTRY.match(lines[i])
        trial = list(lines)
        trial[i] = f"{m.group(1)}{m.group(2)}{m.group(3)}{u:g}{m.group(5)}{v:g}{m.group(7)}{m.group(8)}"
        path = os.path.join(tmp, f"trial_{bearing:g}.yaml")
        with open(path, "w") as f:
            f.write("\n".join(trial))
        q = region_query(region_bin, bearing, a.mode, regions=path)
        return q is not None and math.dist(q["placement"], p) <= 1.5e-3

    def centre(entry):
        i, bearing = entry
        q = region_query(region_bin, bearing, a.mode, regions=a.regions, extra=["--room"])
        if q is None or "room" not in q:
            return i, bearing, None, f"{bearing:g} deg: no placement or room, kept"
        p0, g, room = q["placement"], q["geometric_placement"], q["room"]
        c = room["center"]
        before = errors(p0, bearing, q["leg"]) if a.keep_error_within is not None else []
        for t in steps:
            p = (p0[0] + t * (c[0] - p0[0]), p0[1] + t * (c[1] - p0[1]))
            u, v = kick_frame(bearing, p[0] - g[0], p[1] - g[1])
            # the placement the query gives from that shift (its 2 m kick accepted there, else the
            # nearest ball where it is) must be the candidate, to the shift's rounding
            if not queried_at(i, bearing, round(u, 3), round(v, 3), p):
                continue
            if passes(p, bearing, q["leg"], before or [None] * len(configs)):
                note = (f"placement moved {t:g} of the way to its room's centre (tools/centre_placements.py: room "
                        f"{room['radius_m'] * 100:.1f} cm there, {room['radius_at_placement_m'] * 100:.1f} cm at the sample)")
                return i, bearing, (round(u, 3), round(v, 3), note), (
                    f"{bearing:g} deg: moved {t:g} of the way, {math.dist(p, p0) * 100:.1f} cm, to ({p[0]:.4f}, {p[1]:.4f}); "
                    f"room {room['radius_m'] * 100:.1f} cm at the centre, {room['radius_at_placement_m'] * 100:.1f} cm before")
        return i, bearing, None, f"{bearing:g} deg: no candidate passed, kept (room {room['radius_at_placement_m'] * 100:.1f} cm)"

    with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        results = list(pool.map(centre, entries))
    moved = 0
    for i, _, new, message in results:
        print(message, flush=True)
        if new is None:
            continue
        m = ENTRY.match(lines[i])
        u, v, note = new
        comment = m.group(8)
        comment = comment.split("; placement moved")[0]
        lines[i] = f"{m.group(1)}{m.group(2)}{m.group(3)}{u:g}{m.group(5)}{v:g}{m.group(7)}{comment}; {note}"
        moved += 1
    note = "# Where no region is claimed, tools/centre_placements.py may have moved the placement towards the"
    if moved and note not in lines:
        at = next((k for k, line in enumerate(lines) if line.startswith("provenance:")), 0)
        lines[at:at] = [note, "# middle of the balls the engine accepts there (the entry's comment says how far)."]
    out = a.out or a.regions
    with open(out, "w") as f:
        f.write("\n".join(lines))
    print(f"{moved} of {len(entries)} {a.mode} placements without a region moved; written to {out}")
    # the room the moved placements have now (the table written)
    for _, bearing, new, _ in results:
        if new is not None:
            q = region_query(region_bin, bearing, a.mode, regions=out, extra=["--room"])
            r = q["room"]["radius_at_placement_m"] if q and "room" in q else float("nan")
            print(f"  {bearing:g} deg: placement ({q['placement'][0]:.4f}, {q['placement'][1]:.4f}), room there {r * 100:.1f} cm")


if __name__ == "__main__":
    main()

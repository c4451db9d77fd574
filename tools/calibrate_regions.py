#!/usr/bin/python3
"""Calibrates the placement regions (KickRegionTable, include/naokick/kick_placement.h) in kick_sim
and writes models/kick_regions.yaml.

For each strength and each bearing (every --step degrees over the full circle) the ball is put at
naokick_region's placement and around it, and kicked by kick_sim with the placement's leg to a
target 2 m from the ball along the bearing. A probe passes when the robot stays up (status ok) and the ball goes within
--max-error of the target direction. In the kick's own frame (u along the kick direction, v to its
left) the tool finds the largest rectangle u in [-back, front], v in [-right, left] around the
placement inside which every probe passed:

1. the placement and, along each of the four half-axes, the offsets of --levels: a half-size is
   the largest level up to which every probe on that half-axis passed;
2. rounds of the rectangle's 4 corners and --random seeded interior points: a failing probe cuts
   the rectangle just inside it (along the side it sticks out of most, relative to the sizes);
   repeated until a round passes whole (at most --rounds rounds);
3. the claim is the fully passing rectangle times --margin (a claim for random draws, not only
   for the probes). A bearing whose claim does not contain the 2 cm disk around the placement
   (a half-size under 0.02 m) or covers under 16 cm^2 claims no region: its entry has zero
   sizes, so neither it nor a bearing interpolated from it claims one (RegionSizeFor takes the
   smaller neighbour).

Usage: tools/calibrate_regions.py BUILD_DIR [--out models/kick_regions.yaml] [--jobs N] [--seed S]
"""
import argparse
import datetime
import hashlib
import json
import math
import os
import random
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from placements import region_query  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MIN_HALF_M = 0.02     # the claim contains the 2 cm disk around the placement
MIN_AREA_M2 = 16e-4   # and covers at least 16 cm^2
SIDES = ("back", "front", "right", "left")
AXES = {"back": (-1.0, 0.0), "front": (1.0, 0.0), "right": (0.0, -1.0), "left": (0.0, 1.0)}


def kick(kick_sim, mode, leg, ball, bearing_deg, duration, extra):
    """One kick_sim run with the placement's leg: (status, direction error [deg] or None)."""
    d = (math.cos(math.radians(bearing_deg)), math.sin(math.radians(bearing_deg)))
    target = (ball[0] + 2.0 * d[0], ball[1] + 2.0 * d[1])
    cmd = [kick_sim, "--kick", mode, "--leg", leg, "--ball", f"{ball[0]:.5f},{ball[1]:.5f}",
           "--target", f"{target[0]:.5f},{target[1]:.5f}", "--json", "-"] + extra
    if duration:
        cmd += ["--duration", f"{duration:g}"]
    p = subprocess.run(cmd, capture_output=True, text=True)
    try:
        s = json.loads(p.stdout)
    except json.JSONDecodeError:
        return ("refused" if p.returncode == 2 else f"exit {p.returncode}"), None
    return s["status"], s["ball"]["direction_error_deg"]


class Case:
    """One strength and bearing: its probes (cached by their kick-frame offset) and the search."""

    def __init__(self, tool, mode, bearing_deg, placement, leg):
        self.tool, self.mode, self.bearing, self.placement, self.leg = tool, mode, bearing_deg, placement, leg
        b = math.radians(bearing_deg)
        self.d = (math.cos(b), math.sin(b))
        self.n = (-self.d[1], self.d[0])
        self.probes = {}  # (u, v) rounded to 0.1 mm -> (status, error)
        self.rounds = 0
        self.note = ""

    def ball(self, u, v):
        return (self.placement[0] + u * self.d[0] + v * self.n[0], self.placement[1] + u * self.d[1] + v * self.n[1])

    def passed(self, r):
        return r[0] == "ok" and r[1] is not None and r[1] <= self.tool.max_error

    def probe(self, points):
        """Runs the points not yet probed (in parallel through the tool's pool)."""
        keys = []
        for u, v in points:
            k = (round(u, 4), round(v, 4))
            if k not in self.probes and k not in keys:
                keys.append(k)
        for k, r in zip(keys, self.tool.map(lambda k: self.tool.kick(self.mode, self.leg, self.ball(*k), self.bearing), keys)):
            self.probes[k] = r

    def failing_inside(self, h):
        return [k for k, r in self.probes.items() if not self.passed(r)
                and -h["back"] - 1e-9 <= k[0] <= h["front"] + 1e-9 and -h["right"] - 1e-9 <= k[1] <= h["left"] + 1e-9]

    def search(self):
        t = self.tool
        lowest = t.min_half / t.margin  # a fully passing half-size below this gives no claim
        pts = [(0.0, 0.0)] + [(L * AXES[side][0], L * AXES[side][1]) for side in SIDES for L in t.levels]
        self.probe(pts)
        if not self.passed(self.probes[(0.0, 0.0)]):
            st, e = self.probes[(0.0, 0.0)]
            self.note = f"the placement itself fails ({st}{'' if e is None else f', {e:.1f} deg'})"
            return None
        h = {}
        for side in SIDES:
            h[side] = 0.0
            for L in t.levels:
                k = (round(L * AXES[side][0], 4), round(L * AXES[side][1], 4))
                if not self.passed(self.probes[k]):
                    break
                h[side] = L
        rng = random.Random(f"{t.seed}:{self.mode}:{self.bearing}")
        for self.rounds in range(1, t.max_rounds + 1):
            if min(h.values()) < lowest - 1e-9:
                self.note = "passing half-axes back %g front %g right %g left %g m" % tuple(h[s] for s in SIDES)
                return None
            pts = [(-h["back"], -h["right"]), (h["front"], -h["right"]), (h["front"], h["left"]), (-h["back"], h["left"])]
            pts += [(rng.uniform(-h["back"], h["front"]), rng.uniform(-h["right"], h["left"])) for _ in range(t.random)]
            self.probe(pts)
            bad = self.failing_inside(h)
            if not bad:
                return h
            for u, v in bad:  # cut the rectangle just inside each failing probe
                if not (-h["back"] - 1e-9 <= u <= h["front"] + 1e-9 and -h["right"] - 1e-9 <= v <= h["left"] + 1e-9):
                    continue  # an earlier cut excluded it already
                su = "front" if u > 0 else "back"
                sv = "left" if v > 0 else "right"
                ru = abs(u) / h[su] if h[su] > 0 else 0.0
                rv = abs(v) / h[sv] if h[sv] > 0 else 0.0
                side, c = (su, abs(u)) if ru >= rv else (sv, abs(v))
                h[side] = min(h[side], max(0.0, c - t.cut))
        self.note = f"no fully passing rectangle after {t.max_rounds} rounds"
        return None


class Tool:
    def __init__(self, a):
        self.kick_sim = os.path.join(a.build_dir, "sim", "kick_sim")
        self.region = os.path.join(a.build_dir, "src", "naokick_region")
        self.max_error, self.margin, self.cut, self.min_half = a.max_error, a.margin, a.cut, a.min_half
        self.levels = [float(x) for x in a.levels.split(",")]
        self.random, self.max_rounds, self.seed = a.random, a.rounds, a.seed
        self.duration = a.duration
        self.extra = a.kick_sim_arg or []
        self.slots = threading.Semaphore(a.jobs)
        self.runs = 0
        self.lock = threading.Lock()

    def kick(self, mode, leg, ball, bearing):
        with self.slots:
            r = kick(self.kick_sim, mode, leg, ball, bearing, self.duration, self.extra)
        with self.lock:
            self.runs += 1
        return r

    def map(self, f, items):
        # each case runs in its own thread; its probes run in parallel threads that share the slots
        with ThreadPoolExecutor(max(1, len(items))) as ex:
            return list(ex.map(f, items))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build_dir")
    ap.add_argument("--out", default=os.path.join(ROOT, "models", "kick_regions.yaml"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="parallel kick_sim runs (default: every core)")
    ap.add_argument("--seed", type=int, default=1, help="seed of the interior probes")
    ap.add_argument("--modes", default="precise,strong")
    ap.add_argument("--step", type=float, default=15.0, help="calibrated bearings every STEP degrees (RegionSizeFor's gap is 15.5)")
    ap.add_argument("--max-error", type=float, default=10.0, help="largest direction error of a passing probe [deg]")
    ap.add_argument("--levels", default="0.01,0.015,0.02,0.025,0.03,0.04,0.055,0.07",
                    help="half-axis probe offsets [m], growing")
    ap.add_argument("--random", type=int, default=8, help="seeded interior probes per round")
    ap.add_argument("--rounds", type=int, default=4, help="corner+interior rounds at most")
    ap.add_argument("--cut", type=float, default=0.005, help="a failing probe cuts the rectangle this far inside it [m]")
    ap.add_argument("--margin", type=float, default=0.8, help="the claim is the fully passing rectangle times this")
    ap.add_argument("--min-half", type=float, default=MIN_HALF_M,
                    help="smallest claimed half-size [m] (default 0.02: the claim holds the 2 cm disk around the placement)")
    ap.add_argument("--min-area", type=float, default=MIN_AREA_M2 * 1e4, help="smallest claimed area [cm^2]")
    ap.add_argument("--duration", type=float, default=0.0,
                    help="simulated seconds per run (default 0: kick_sim's, until 2 s after the kick, so a fall after it counts)")
    ap.add_argument("--kick-sim-arg", action="append", help="one more kick_sim argument (repeatable), e.g. --kick-sim-arg=--distance-model=F")
    a = ap.parse_args()
    tool = Tool(a)
    n = int(round(360.0 / a.step))
    bearings = sorted({round(math.remainder(-180.0 + a.step * i, 360.0), 6) for i in range(n)})
    bearings = [180.0 if abs(b + 180.0) < 1e-9 else b for b in bearings]
    bearings.sort()
    start = time.time()
    cases = []
    for mode in a.modes.split(","):
        for b in bearings:
            q = region_query(tool.region, f"{b:g}", mode)
            if q is None:
                print(f"{mode} {b:g} deg: naokick_region names no placement", file=sys.stderr)
                continue
            cases.append(Case(tool, mode, b, q["placement"], q["leg"]))
    with ThreadPoolExecutor(len(cases)) as ex:
        found = list(ex.map(lambda c: c.search(), cases))
    wall = time.time() - start

    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    # local changes to what the runs depend on (not the table being written, not the docs)
    out_rel = os.path.relpath(os.path.abspath(a.out), ROOT)
    dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no", "--",
                            "src", "include", "sim", "models", "config", "tools", "CMakeLists.txt", f":!{out_rel}"],
                           capture_output=True, text=True).stdout.strip()
    with open(os.path.join(ROOT, "models", "kick_scene.xml"), "rb") as f:
        scene_sha = hashlib.sha256(f.read()).hexdigest()[:16]
    args = (f"--modes {a.modes} --step {a.step:g} --max-error {a.max_error:g} --levels {a.levels} --random {a.random} "
            f"--rounds {a.rounds} --cut {a.cut:g} --margin {a.margin:g} --min-half {a.min_half:g} --min-area {a.min_area:g} "
            f"--seed {a.seed} --jobs {a.jobs}" + (f" --duration {a.duration:g}" if a.duration else "")
            + "".join(f" --kick-sim-arg={x}" for x in tool.extra))
    lines = [
        "# naokick placement regions, per strength and bearing: the rectangle around KickEngine::Placement()'s",
        "# ball position (kick frame: u along the kick direction, v to its left; u in [-back, front],",
        f"# v in [-right, left] [m]) inside which every kick_sim probe stayed up and went within {a.max_error:g} deg",
        f"# of a target 2 m away, times {a.margin:g} (see KickRegionTable). Zero sizes: measured, no region (the",
        "# placement or the 2 cm disk around it failed). Generated by tools/calibrate_regions.py; do not edit",
        "# by hand: re-run it after a change to the kick, the plant, the scene or the placement query.",
        "provenance:",
        f"  tool: tools/calibrate_regions.py BUILD {args}",
        f"  date: {datetime.date.today().isoformat()}",
        f"  commit: {commit}{' (with local changes)' if dirty else ''}",
        f"  scene_sha256_16: {scene_sha}",
        f"  runs: {tool.runs}",
        f"  wall_time_s: {wall:.0f}",
    ]
    summary = []
    for mode in a.modes.split(","):
        rows = [(c, h) for c, h in zip(cases, found) if c.mode == mode]
        lines.append(f"{mode}:")
        for c, h in rows:
            claim = {s: (round(h[s] * a.margin, 4) if h else 0.0) for s in SIDES}
            area = (claim["back"] + claim["front"]) * (claim["right"] + claim["left"])
            ok = h is not None and min(claim.values()) >= a.min_half - 1e-9 and area >= a.min_area * 1e-4 - 1e-12
            if not ok:
                claim = {s: 0.0 for s in SIDES}
                area = 0.0
                c.note = c.note or "the claim is under the 2 cm disk or 16 cm^2"
            fails = sum(1 for r in c.probes.values() if not c.passed(r))
            note = f"{area * 1e4:.0f} cm^2" if ok else f"no region: {c.note}"
            lines.append(f"  - {{bearing_deg: {c.bearing:g}, back_m: {claim['back']:g}, front_m: {claim['front']:g}, "
                         f"right_m: {claim['right']:g}, left_m: {claim['left']:g}}}  # {note}; {len(c.probes)} probes, {fails} failed")
            summary.append(f"{mode:7} {c.bearing:7g} deg: {note}; {len(c.probes)} probes ({fails} failed), {c.rounds} rounds")
    with open(a.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(summary))
    print(f"wrote {a.out}: {tool.runs} kick_sim runs in {wall:.0f} s")


if __name__ == "__main__":
    main()

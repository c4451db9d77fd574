#!/usr/bin/python3
"""Calibrates the placement regions (KickRegionTable, include/naokick/kick_placement.h) in kick_sim
and writes models/kick_regions.yaml.

For each strength and each bearing (every --step degrees over the full circle) the ball is put on a
grid around the geometric placement (naokick_region --regions none: where the planner's best face
meets the ball) and kicked by kick_sim with the placement's leg to a target --distance metres from
the ball along the bearing. The grid lies in the kick's own frame (u along the kick direction, v to
its left): u from --u-min to --u-max, v from -v-max to --v-max, every --grid metres. A sample passes
when the robot stays up (status ok) and the ball goes within --max-error of the target direction.
With --foot-speeds MODE:V1/V2/... every sample of that strength is kicked once at each fixed speed command (config
distance.foot_speed_mps, the axis of the distance table) instead of the speed distance control
gives for --distance, and passes only when every one of them passes: the claim then holds for
any requested distance whose speed lies between them, and it does not depend on the distance
table, which tools/calibrate_distance.py --in-region measures afterwards at the new placements.
With --distances MODE:D1/D2/... every sample is also kicked under distance control to targets at
each of these distances (the speeds the shipped distance model would command there, up to its
fastest for a distance beyond its range).

With --fallback-speeds MODE:V1/V2/... a bearing of that strength that claims no region at its
--foot-speeds is calibrated once more with only these speed commands (e.g. the fastest, 0.9/1.05:
the backward heel kicks aim better the faster they go); a region found there is claimed for kicks
between the slowest and the fastest of them only, written as the entry's foot_speeds_mps [lo, hi]
(the library then claims nothing between it and a neighbour of another band, and
tools/calibrate_distance.py --regions keeps the distance tables a claimed kick there uses within
it). Such a region is not claimed within 30 deg of a region of the --foot-speeds band: kicks at both
would share distance tables, which cannot lie in both bands.

With --aim-modes MODE[,MODE] a bearing of that strength that still claims no region, and whose
kicks went short of the target on one side (the median signed error of its samples that ran, at
least --aim-min-deg), is calibrated again at --foot-speeds with the face turned (kick_sim's aim:
{fixed: true, fixed_offset_rad}; at most --aim-max-deg, in steps of 0.5 deg) by a secant search
for the turn at which that median is zero: first by the negative of the unturned median, then
--aim-steps - 1 times by the secant through the last two turns (the ball turns by more than the
face: turned by the first step's 9 deg, the 60 deg kicks went 5 deg past the target). It stops
where the median lies within 1 deg or the turn repeats. Of the turns that claim a region (and the
unturned kick, if it claims one) the one with the largest region is claimed, ties to the median
closest to zero, written as the entry's aim_offset_deg: the library turns the face by it for kicks
at that bearing (KickPlan::aim_offset_rad). With --aim-claimed the pass also searches the bearings
that already claim a region unturned, for a larger one or one better centred. A bearing whose search
claims none (or a smaller region than its mirror bearing's turned claim: -bearing, the other leg; the
robot is mirror-symmetric) tries once more the negated turn of the mirror bearing's claim.

The claim starts from the largest rectangle of grid samples that all pass (sides through the
outermost passing samples, so no part of it lies beyond a measured pass), among those that hold the
2 cm disk around their middle (half-sizes >= --min-half) and cover --min-area; ties go to the
smaller mean error. With --shape polygon (the default) it then grows into a convex polygon: one
passing sample at a time, the one that enlarges it most, as long as every failing sample stays at
least --fail-margin (half the grid: the rectangle's sides lie a grid step from the nearest failure)
outside it; at most --max-vertices vertices (KickRegionEntry::kMaxVertices). The calibrated placement,
the entry's shift from the geometric placement, is the rectangle's middle (it lies 2 cm inside the
polygon, which holds the rectangle). A bearing
without such a rectangle claims no region (an empty region_uv) and keeps the shift of the best
passing sample nearest the geometric placement (zero shift where none passes).

Usage: tools/calibrate_regions.py BUILD_DIR [--out models/kick_regions.yaml] [--modes precise,strong]
                                  [--jobs N] [--runs RUNS.jsonl] [--fallback-speeds MODE:V1/V2]
"""
import argparse
import datetime
import hashlib
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from kick_run import config_file, outcome, per_mode, run_kick, signed_error  # noqa: E402
from placements import region_query  # noqa: E402
import region_polygon  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# a region of another speed band closer than this [deg] would share distance tables with it
CONFLICT_DEG = 30.0


def kick(kick_sim, mode, leg, ball, bearing_deg, distance, extra):
    """One kick_sim run with the placement's leg: (status, signed direction error [deg],
    counter-clockwise positive, or None)."""
    code, s, _ = run_kick(kick_sim, ball, bearing_deg, distance, mode, leg, extra)
    return outcome(code, s), signed_error(s)


# Every pass measures the kick without the distance model's bias trim (aim.correct_bias): the trim
# is measured (tools/calibrate_distance.py) at the placements this table gives, with its turns,
# and the engine adds it on top (tools/region_suite.py checks the claims with it).
UNTRIMMED = "correct_bias: false"


def untrimmed_config(directory):
    """A kick_sim --config file in `directory` that only switches the bias trim off (config_file)."""
    return config_file(directory, "untrimmed.yaml", f"aim: {{{UNTRIMMED}}}\n")


def speed_config(directory, speed_mps):
    """A kick_sim --config file in `directory` that fixes the speed command [m/s], untrimmed."""
    return config_file(directory, f"untrimmed_speed_{speed_mps:g}.yaml",
                       f"distance: {{foot_speed_mps: {speed_mps:g}}}\naim: {{{UNTRIMMED}}}\n")


def aim_config(directory, speed_mps, aim_deg):
    """A kick_sim --config file in `directory` that fixes the speed command [m/s] and turns every
    kick's face by aim_deg [deg] (AimConfig; config_file), untrimmed."""
    return config_file(directory, f"aim_{aim_deg:g}_speed_{speed_mps:g}.yaml",
                       f"distance: {{foot_speed_mps: {speed_mps:g}}}\n"
                       f"aim: {{fixed: true, fixed_offset_rad: {math.radians(aim_deg):.9g}, {UNTRIMMED}}}\n")


def bias(results):
    """The median signed error [deg] of the samples that ran (status ok), and how many did."""
    e = [r[1] for r in results.values() if r[0] == "ok" and r[1] is not None]
    return (statistics.median(e) if e else 0.0), len(e)


def best_rectangle(passed, error, nu, nv, step, min_half, min_area):
    """The largest all-passing rectangle of samples [iu0, iu1] x [iv0, iv1] (inclusive) with half-sizes
    >= min_half and area >= min_area (ties: smaller mean error), or None. passed/error: [iu][iv]."""
    # prefix sums of failures and errors
    fail = [[0] * (nv + 1) for _ in range(nu + 1)]
    err = [[0.0] * (nv + 1) for _ in range(nu + 1)]
    for i in range(nu):
        for j in range(nv):
            fail[i + 1][j + 1] = fail[i][j + 1] + fail[i + 1][j] - fail[i][j] + (0 if passed[i][j] else 1)
            e = error[i][j] if passed[i][j] else 0.0
            err[i + 1][j + 1] = err[i][j + 1] + err[i + 1][j] - err[i][j] + e

    def box(a, i0, i1, j0, j1):
        return a[i1 + 1][j1 + 1] - a[i0][j1 + 1] - a[i1 + 1][j0] + a[i0][j0]

    need = int(math.ceil(2.0 * min_half / step - 1e-9))  # spans of at least 2 min_half
    best, key = None, None
    for i0 in range(nu):
        for i1 in range(i0 + need, nu):
            for j0 in range(nv):
                for j1 in range(j0 + need, nv):
                    area = (i1 - i0) * (j1 - j0) * step * step
                    if area < min_area - 1e-12 or box(fail, i0, i1, j0, j1):
                        continue
                    mean = box(err, i0, i1, j0, j1) / ((i1 - i0 + 1) * (j1 - j0 + 1))
                    k = (round(area, 10), -mean)
                    if key is None or k > key:
                        best, key = (i0, i1, j0, j1, mean), k
    return best


class Case:
    """One strength and bearing: its grid around the geometric placement and the claim."""

    def __init__(self, a, mode, bearing_deg, geometric, leg, band=None, aim_deg=0.0):
        self.a, self.mode, self.bearing, self.geometric, self.leg = a, mode, bearing_deg, geometric, leg
        self.band = band  # the fallback pass's speed commands [m/s], or None: the main pass
        self.aim_deg = aim_deg  # the aim pass's turn of the face [deg] (0: along the target)
        b = math.radians(bearing_deg)
        self.d = (math.cos(b), math.sin(b))
        self.n = (-self.d[1], self.d[0])
        self.us = [a.u_min + i * a.grid for i in range(int(round((a.u_max - a.u_min) / a.grid)) + 1)]
        self.vs = [-a.v_max + j * a.grid for j in range(int(round(2 * a.v_max / a.grid)) + 1)]
        self.results = {}
        self._claim = None  # (len(results) it was made from, claim())

    def ball(self, u, v):
        return (self.geometric[0] + u * self.d[0] + v * self.n[0], self.geometric[1] + u * self.d[1] + v * self.n[1])

    def cells(self):
        return [(i, j) for i in range(len(self.us)) for j in range(len(self.vs))]

    def passed(self, r):
        return r[0] == "ok" and r[1] is not None and abs(r[1]) <= self.a.max_error

    def area(self):
        """The claimed region's area [m^2] (0: none)."""
        poly = self.claim()[1]
        return region_polygon.area(poly) if poly else 0.0

    def claim(self):
        """(shift, polygon (u, v) counter-clockwise or None, failed samples, mean |error| inside [deg])."""
        if self._claim is not None and self._claim[0] == len(self.results):
            return self._claim[1]
        nu, nv = len(self.us), len(self.vs)
        passed = [[self.passed(self.results[(i, j)]) for j in range(nv)] for i in range(nu)]
        error = [[abs(self.results[(i, j)][1] or 0.0) for j in range(nv)] for i in range(nu)]
        r = best_rectangle(passed, error, nu, nv, self.a.grid, self.a.min_half, self.a.min_area * 1e-4)
        fails = sum(1 for i in range(nu) for j in range(nv) if not passed[i][j])
        if r is None:
            near = [(math.hypot(self.us[i], self.vs[j]), i, j) for i in range(nu) for j in range(nv) if passed[i][j]]
            if near:
                _, i, j = min(near)
                shift = (self.us[i], self.vs[j])
            else:
                shift = (0.0, 0.0)
            out = (shift, None, fails, None)
        else:
            i0, i1, j0, j1, _ = r
            u0, u1, v0, v1 = self.us[i0], self.us[i1], self.vs[j0], self.vs[j1]
            # the placement stays the rectangle's middle, 2 cm from its sides and so from the polygon's:
            # the point deepest in the polygon moved it up to 3.5 cm (-90 deg) and kicked worse from
            # there (0 deg: 3 more of 80 straight kicks missed their distance, tools/distance_suite.py)
            shift = (0.5 * (u0 + u1), 0.5 * (v0 + v1))
            poly = [(u0, v0), (u1, v0), (u1, v1), (u0, v1)]
            if self.a.shape == "polygon":
                cells = [(self.us[i], self.vs[j], passed[i][j]) for i in range(nu) for j in range(nv)]
                poly = region_polygon.grow(poly, [(u, v) for u, v, ok in cells if ok], [(u, v) for u, v, ok in cells if not ok],
                                           self.a.fail_margin)
                poly = region_polygon.reduce(poly, self.a.max_vertices)
            inner = [error[i][j] for i in range(nu) for j in range(nv) if region_polygon.inside(poly, (self.us[i], self.vs[j]))]
            out = (shift, poly, fails, sum(inner) / len(inner))
        self._claim = (len(self.results), out)
        return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build_dir")
    ap.add_argument("--out", default=os.path.join(ROOT, "models", "kick_regions.yaml"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="parallel kick_sim runs (default: every core)")
    ap.add_argument("--modes", default="precise,strong")
    ap.add_argument("--step", type=float, default=15.0, help="calibrated bearings every STEP degrees (RegionFor's gap is 15.5)")
    ap.add_argument("--distance", default="precise:2,strong:6",
                    help="target distance from the ball per strength [m] (default precise:2,strong:6: inside each one's range)")
    ap.add_argument("--grid", type=float, default=0.01, help="grid spacing [m]")
    ap.add_argument("--u-min", type=float, default=-0.02, help="grid along the kick direction from [m]")
    ap.add_argument("--u-max", type=float, default=0.08, help="grid along the kick direction to [m]")
    ap.add_argument("--v-max", type=float, default=0.06, help="grid across the kick direction to +-V [m]")
    ap.add_argument("--max-error", type=float, default=7.0,
                    help="largest direction error of a passing sample [deg] (below the claim's 10: between the samples it may be larger)")
    ap.add_argument("--min-half", type=float, default=0.02,
                    help="smallest claimed half-size [m] (default 0.02: the claim holds the 2 cm disk around the placement)")
    ap.add_argument("--min-area", type=float, default=16.0, help="smallest claimed area [cm^2]")
    ap.add_argument("--shape", choices=("polygon", "rectangle"), default="polygon",
                    help="the claim: the all-passing rectangle grown into a convex polygon, or the rectangle only")
    ap.add_argument("--fail-margin", type=float, help="smallest distance of a failing sample to a polygon claim [m] "
                    "(default: half the grid)")
    ap.add_argument("--max-vertices", type=int, default=16, help="most vertices of a polygon claim (KickRegionEntry::kMaxVertices)")
    ap.add_argument("--foot-speeds", help="MODE:V1/V2/...[,MODE:...]: kick every sample of the strength at each of these fixed "
                    "speed commands [m/s]; it passes when all pass (default, and a strength not named: distance control for --distance)")
    ap.add_argument("--distances", help="MODE:D1/D2/...[,MODE:...]: kick every sample of the strength also under distance control "
                    "to targets at each of these distances [m] (after any --foot-speeds); a distance beyond the placement's range "
                    "commands the face's fastest kick, one below it the slowest, so together they cover every speed the distance "
                    "model commands there")
    ap.add_argument("--fallback-speeds", help="MODE:V1/V2/...[,MODE:...]: a bearing of the strength without a region at "
                    "--foot-speeds is calibrated again at these speed commands only, and a region found is claimed for "
                    "them (the entry's foot_speeds_mps)")
    ap.add_argument("--aim-modes", default="", help="MODE[,MODE]: a bearing of the strength without a region whose kicks "
                    "went short on one side is calibrated again with the face turned against that bias (aim_offset_deg)")
    ap.add_argument("--aim-min-deg", type=float, default=2.0, help="smallest |median signed error| the aim pass turns against [deg]")
    ap.add_argument("--aim-max-deg", type=float, default=15.0, help="largest turn of the face [deg]")
    ap.add_argument("--aim-claimed", action="store_true", help="the aim pass also searches the bearings that "
                    "already claim a region (a turn is kept where its region is larger, or as large with the median closer to zero; "
                    "the library claims nothing between entries of different turns, so on the shipped grid it cut the 1-deg "
                    "bearings with a claim from 92 to 22 while ±90 deg grew from 40 to 48 cm^2: not used for the shipped table)")
    ap.add_argument("--aim-steps", type=int, default=3, help="turns the aim pass tries per bearing, at most (secant search)")
    ap.add_argument("--runs", help="append every sample's result as a JSON line to this file (mode, bearing, u, v, ball, "
                    "status, error, pass); results already in it for the same strength, bearing, sample and pass are "
                    "reused, not run again (the file must come from the same build, arguments and version of this tool: since the aim pass it holds signed errors)")
    ap.add_argument("--kick-sim-arg", action="append", help="one more kick_sim argument (repeatable), e.g. --kick-sim-arg=--distance-model=F")
    a = ap.parse_args()
    if a.fail_margin is None:
        a.fail_margin = 0.5 * a.grid
    if not 3 <= a.max_vertices <= 16:
        sys.exit(f"calibrate_regions.py: --max-vertices {a.max_vertices}; accepted: 3 to 16 (KickRegionEntry::kMaxVertices)")
    kick_sim = os.path.join(a.build_dir, "sim", "kick_sim")
    region = os.path.join(a.build_dir, "src", "naokick_region")
    # the engine without a region table: the passes measure the face along the target (the aim
    # pass turns it by aim.fixed), not the table being replaced
    extra = ["--regions", "none"] + (a.kick_sim_arg or [])
    # per strength: the kick_sim arguments of each run of a sample
    speeds = per_mode(a.foot_speeds)
    if speeds and any(x.startswith("--config") for x in extra):
        sys.exit("calibrate_regions.py: --foot-speeds writes its own kick_sim --config; accepted: one or the other")
    tmp = tempfile.TemporaryDirectory()
    distance = {k: float(v) for k, v in (x.split(":") for x in a.distance.split(","))}
    controlled = per_mode(a.distances)
    variants = {}  # per strength: (target distance [m], kick_sim arguments) of each run of a sample
    for mode in a.modes.split(","):
        variants[mode] = []
        for v in speeds.get(mode, []):
            variants[mode].append((distance[mode], extra + ["--config", speed_config(tmp.name, v)]))
        # (a --kick-sim-arg=--config F of the caller's stands: it says what to measure)
        plain = extra if any(x.startswith("--config") for x in extra) else extra + ["--config", untrimmed_config(tmp.name)]
        variants[mode] += [(dist, plain) for dist in controlled.get(mode, [])]
        variants[mode] = variants[mode] or [(distance[mode], plain)]
    fallback = per_mode(a.fallback_speeds)
    fallback_variants = {}
    for mode, values in fallback.items():
        if mode not in variants:
            sys.exit(f"calibrate_regions.py: --fallback-speeds: '{mode}' is not in --modes; accepted: one of {a.modes}")
        fallback_variants[mode] = [(distance[mode], extra + ["--config", speed_config(tmp.name, v)]) for v in values]
    n = int(round(360.0 / a.step))
    bearings = sorted({round(math.remainder(-180.0 + a.step * i, 360.0), 6) for i in range(n)})
    bearings = sorted(180.0 if abs(b + 180.0) < 1e-9 else b for b in bearings)
    start = time.time()
    cases = []
    for mode in a.modes.split(","):
        for b in bearings:
            q = region_query(region, f"{b:g}", mode, regions="none")
            if q is None:
                print(f"{mode} {b:g} deg: naokick_region names no placement", file=sys.stderr)
                continue
            cases.append(Case(a, mode, b, q["geometric_placement"], q["leg"]))
    def key(mode, bearing, u, v, pass_name):
        return (mode, round(bearing, 6), round(u, 6), round(v, 6), pass_name)

    known = {}  # results of an earlier run of this tool (--runs)
    if a.runs and os.path.exists(a.runs):
        with open(a.runs) as f:
            for line in f:
                if line.strip():
                    r = json.loads(line)
                    known[key(r["mode"], r["bearing_deg"], r["u"], r["v"], r.get("pass", "main"))] = (r["status"], r["error_deg"])

    aim_modes = [m for m in a.aim_modes.split(",") if m]
    for mode in aim_modes:
        if mode not in variants or not speeds.get(mode):
            sys.exit(f"calibrate_regions.py: --aim-modes: '{mode}' is not in --modes with --foot-speeds; accepted: one of "
                     f"{','.join(m for m in variants if speeds.get(m))}")

    def case_variants(c):
        if c.band:
            return fallback_variants[c.mode]
        if c.aim_deg:
            return [(distance[c.mode], extra + ["--config", aim_config(tmp.name, v, c.aim_deg)]) for v in speeds[c.mode]]
        return variants[c.mode]

    def run(job):
        c, (i, j) = job
        ball = c.ball(c.us[i], c.vs[j])
        worst = None
        for dist, args in case_variants(c):
            r = kick(kick_sim, c.mode, c.leg, ball, c.bearing, dist, args)
            if not c.passed(r):  # the sample's result: the first failure, else the largest error
                return r
            worst = r if worst is None or abs(r[1]) > abs(worst[1]) else worst
        return worst

    def calibrate(batch, pass_name):
        """Runs (or reuses) every sample of the cases: (samples run, samples in all)."""
        jobs = [(c, cell) for c in batch for cell in c.cells()]
        todo = [(c, (i, j)) for c, (i, j) in jobs if key(c.mode, c.bearing, c.us[i], c.vs[j], pass_name) not in known]
        with ThreadPoolExecutor(a.jobs) as ex:
            fresh = list(ex.map(run, todo))
        for (c, (i, j)), r in zip(todo, fresh):
            known[key(c.mode, c.bearing, c.us[i], c.vs[j], pass_name)] = r
        if a.runs:
            with open(a.runs, "a") as f:
                for (c, (i, j)), r in zip(todo, fresh):
                    f.write(json.dumps({"mode": c.mode, "bearing_deg": c.bearing, "u": c.us[i], "v": c.vs[j],
                                        "ball": c.ball(c.us[i], c.vs[j]), "status": r[0], "error_deg": r[1],
                                        "pass": pass_name}) + "\n")
        for c, (i, j) in jobs:
            c.results[(i, j)] = known[key(c.mode, c.bearing, c.us[i], c.vs[j], pass_name)]
        return len(todo), len(jobs)

    ran, total = calibrate(cases, "main")
    # the fallback pass: the strength's bearings without a region at --foot-speeds, at the fallback speeds only
    retry = [Case(a, c.mode, c.bearing, c.geometric, c.leg, fallback[c.mode])
             for c in cases if c.mode in fallback and c.claim()[1] is None]
    ran_fb, total_fb = calibrate(retry, "fallback")
    main_claims = [c for c in cases if c.claim()[1] is not None]
    for r in retry:
        # the fallback's region replaces the case without one, unless a region of the main band lies
        # within CONFLICT_DEG: kicks there and here would share distance tables (every 15 deg,
        # blended, or the nearest within 20 deg), which cannot lie in both bands
        near = sorted((c for c in main_claims if c.mode == r.mode and abs(math.remainder(c.bearing - r.bearing, 360.0)) < CONFLICT_DEG),
                      key=lambda c: abs(math.remainder(c.bearing - r.bearing, 360.0)))
        if r.claim()[1] is not None and not near:
            cases[next(k for k, c in enumerate(cases) if c.mode == r.mode and c.bearing == r.bearing)] = r
        elif r.claim()[1] is not None:
            print(f"{r.mode} {r.bearing:g} deg: the region at --fallback-speeds is not claimed: {near[0].bearing:g} deg, "
                  f"{abs(math.remainder(near[0].bearing - r.bearing, 360.0)):g} deg away, claims one at --foot-speeds",
                  file=sys.stderr)
    ran, total = ran + ran_fb, total + total_fb
    # the aim pass: a bearing still without a region whose kicks went short on one side, again with
    # the face turned, by a secant search for the turn at which its samples' median signed error is 0
    def rounded(turn):
        return round(2.0 * max(-a.aim_max_deg, min(a.aim_max_deg, turn))) / 2.0

    searches = []  # per bearing: [(turn [deg], median [deg], case)], the unturned main-pass case first
    for c in cases:
        if c.mode not in aim_modes or c.band or (c.claim()[1] is not None and not a.aim_claimed):
            continue
        median, count = bias(c.results)
        if count >= 5 and abs(median) >= a.aim_min_deg:
            searches.append([(0.0, median, c)])
    ran_aim = total_aim = 0
    for step in range(1, max(1, a.aim_steps) + 1):
        batch = []
        for s_ in searches:
            (t0, m0, _), (t1, m1, _) = (s_[-2], s_[-1]) if len(s_) > 1 else ((None, None, None), s_[-1])
            if len(s_) > 1 and (abs(m1) < 1.0 or m1 == m0):
                continue  # centred, or the secant is flat
            turn = rounded(-m1 if t0 is None else t1 - m1 * (t1 - t0) / (m1 - m0))
            if any(abs(turn - t) < 1e-9 for t, _, _ in s_):
                continue  # the turn repeats
            c = s_[0][2]
            batch.append((s_, Case(a, c.mode, c.bearing, c.geometric, c.leg, aim_deg=turn)))
        if not batch:
            break
        r_, t_ = calibrate([case for _, case in batch], "aim" if step == 1 else f"aim{step}")
        ran_aim, total_aim = ran_aim + r_, total_aim + t_
        for s_, case in batch:
            s_.append((case.aim_deg, bias(case.results)[0], case))
    # the mirror step: the robot and its stance are mirror-symmetric about the sagittal plane, so a
    # bearing whose search claims no region, or a smaller one than its mirror bearing's (the other
    # leg, -bearing) turned claim, tries the negated turn of that claim if it was not tried here. The
    # median is a poor guide where it jumps with the turn (60 deg: 9 deg -> +5.1, 6.5 deg -> +2.4,
    # 5.5 deg -> -2.3), and the searches of a bearing and its mirror need not land on the same turns.
    def best_claim(s_, turned_only=True):
        """The search's case (turned only, or the unturned one too) that claims the largest region,
        ties to the median closest to zero and then to the smaller turn; None if none claims."""
        claiming = [(-case.area(), abs(m), abs(t), case) for t, m, case in (s_[1:] if turned_only else s_)
                    if case.claim()[1] is not None]
        return min(claiming, key=lambda x: x[:3])[3] if claiming else None

    by_bearing = {(s_[0][2].mode, round(s_[0][2].bearing, 6)): s_ for s_ in searches}
    batch = []
    for s_ in searches:
        c = s_[0][2]
        mirror = by_bearing.get((c.mode, round(math.remainder(-c.bearing, 360.0), 6)))
        if mirror is None or mirror is s_:
            continue
        mine, theirs = best_claim(s_, turned_only=False), best_claim(mirror, turned_only=False)
        if theirs is None or theirs.aim_deg == 0.0 or (mine is not None and mine.area() >= theirs.area()):
            continue
        turn = -theirs.aim_deg
        if not any(abs(turn - t) < 1e-9 for t, _, _ in s_):
            batch.append((s_, Case(a, c.mode, c.bearing, c.geometric, c.leg, aim_deg=turn)))
    if batch:
        r_, t_ = calibrate([case for _, case in batch], "aim-mirror")
        ran_aim, total_aim = ran_aim + r_, total_aim + t_
        for s_, case in batch:
            s_.append((case.aim_deg, bias(case.results)[0], case))
    for s_ in searches:
        c = s_[0][2]
        print(f"{c.mode} {c.bearing:g} deg: aim pass: " + ", ".join(
            f"{t:g} deg -> median {m:+.1f} deg{' (a region)' if case.claim()[1] is not None else ''}" for t, m, case in s_),
            file=sys.stderr)
        best = best_claim(s_, turned_only=False)
        if best is not None and best is not c:
            cases[next(k for k, x in enumerate(cases) if x.mode == c.mode and x.bearing == c.bearing)] = best
    ran, total = ran + ran_aim, total + total_aim
    wall = time.time() - start

    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    # local changes to what the runs depend on (not the table being written, not the docs)
    out_rel = os.path.relpath(os.path.abspath(a.out), ROOT)
    exclude = [] if out_rel.startswith("..") else [f":!{out_rel}"]  # (a table written outside the repository)
    dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no", "--",
                            "src", "include", "sim", "models", "config", "tools", "CMakeLists.txt"] + exclude,
                           capture_output=True, text=True).stdout.strip()
    with open(os.path.join(ROOT, "models", "kick_scene.xml"), "rb") as f:
        scene_sha = hashlib.sha256(f.read()).hexdigest()[:16]
    args = (f"--modes {a.modes} --step {a.step:g} --distance {a.distance} --grid {a.grid:g} --u-min {a.u_min:g} "
            f"--u-max {a.u_max:g} --v-max {a.v_max:g} --max-error {a.max_error:g} --min-half {a.min_half:g} "
            f"--min-area {a.min_area:g} --shape {a.shape}"
            + (f" --fail-margin {a.fail_margin:g} --max-vertices {a.max_vertices}" if a.shape == "polygon" else "")
            + f" --jobs {a.jobs}" + (f" --foot-speeds {a.foot_speeds}" if speeds else "")
            + (f" --fallback-speeds {a.fallback_speeds}" if fallback else "")
            + (f" --aim-modes {a.aim_modes} --aim-min-deg {a.aim_min_deg:g} --aim-max-deg {a.aim_max_deg:g} "
               f"--aim-steps {a.aim_steps}" + (" --aim-claimed" if a.aim_claimed else "") if aim_modes else "") + (f" --distances {a.distances}" if controlled else "") + "".join(f" --kick-sim-arg={x}" for x in (a.kick_sim_arg or [])))
    shape = ("the convex polygon grown from the largest rectangle of passing samples (no failing sample "
             f"within {a.fail_margin * 100:g} cm)" if a.shape == "polygon" else "the largest rectangle of passing samples")
    lines = [
        "# naokick placement regions, per strength and bearing (kick frame: u along the kick direction, v to",
        "# its left [m]): the placement lies at (shift_u, shift_v) from the geometric placement, and the region",
        f"# region_uv (counter-clockwise, from the geometric placement too) is {shape}",
        f"# of a {a.grid * 100:g} cm grid of kick_sim samples; a sample passes when the robot stayed up and the ball went within",
        f"# {a.max_error:g} deg of the target (see KickRegionTable)"
        + (f", at each speed command of --foot-speeds {a.foot_speeds} [m/s]" if speeds else "")
        + (f", and under distance control to each target distance of --distances {a.distances} [m]" if controlled else "") + ".",
        "# An empty region_uv: measured, no region. Generated by",
        "# tools/calibrate_regions.py; do not edit by hand: re-run it after a change to the kick, the plant,",
        "# the scene or the placement query.",
        "provenance:",
        f"  tool: tools/calibrate_regions.py BUILD {args}",
        f"  date: {datetime.date.today().isoformat()}",
        f"  commit: {commit}{' (with local changes)' if dirty else ''}",
        f"  scene_sha256_16: {scene_sha}",
        f"  runs: {total} samples ({total - ran} of them reused from an earlier run, {os.path.basename(a.runs)})" if ran < total else f"  runs: {total}",
        f"  wall_time_s: {wall:.0f}" + (" (for the samples run here)" if ran < total else ""),
    ]
    summary = []
    for mode in a.modes.split(","):
        lines.append(f"{mode}:")
        for c in (c for c in cases if c.mode == mode):
            shift, poly, fails, mean = c.claim()
            if poly:
                note = (f"{region_polygon.area(poly) * 1e4:.0f} cm^2" + (f" ({len(poly)} vertices)" if a.shape == "polygon" else "")
                        + f", samples inside {mean:.1f} deg mean")
                if c.band:
                    note += f", at {'/'.join(f'{v:g}' for v in c.band)} m/s only (--fallback-speeds)"
                if c.aim_deg:
                    note += f", the face turned {c.aim_deg:g} deg (--aim-modes)"
            else:
                poly = []
                note = "no region: no passing rectangle holds the 2 cm disk and 16 cm^2"
            lines.append(f"  - {{bearing_deg: {c.bearing:g}, shift_u_m: {shift[0]:.4g}, shift_v_m: {shift[1]:.4g}, "
                         "region_uv: [" + ", ".join(f"[{u:.4g}, {v:.4g}]" for u, v in poly) + "]"
                         + (f", foot_speeds_mps: [{min(c.band):g}, {max(c.band):g}]" if c.band else "")
                         + (f", aim_offset_deg: {c.aim_deg:g}" if c.aim_deg else "")
                         + f"}}  # {note}; {fails} of {len(c.results)} samples failed")
            summary.append(f"{mode:7} {c.bearing:7g} deg: {note}; {fails} of {len(c.results)} failed")
    with open(a.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(summary))
    print(f"wrote {a.out}: {total} samples ({ran} run here) in {wall:.0f} s")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Calibrates the kick distance model (include/naokick/kick_distance.h) in kick_sim and writes
models/kick_distance.yaml.

For each strength and each bearing (balls drawn within --jitter of naokick_region's placement) kick_sim kicks
with the foot speed at contact fixed (config distance.foot_speed_mps) at every speed of the
grid. The runs are grouped by bearing and striking face (toe, inside, outside, heel): one table
per strength, face and bearing, which the library blends between calibrated bearings
(KickDistanceModel::Select). Per table and speed, the runs that stayed up and went within
--max-error of the target direction give the median planned foot speed and the median launch
speed (one table point; the table's foot speed is the time law's command,
distance.foot_speed_mps, which the joints' velocity limits cap sample by sample, so a faster
command still drives more of the curve at the joints' limit until the launch saturates); a speed where fewer than --min-share of the runs are good (they aim
badly or fall) ends a run of points, and the table is the longest run. The rolling fraction kappa is the median of sqrt(2 a D) / v_launch over the good
runs, with a the carpet's rolling deceleration (models/nao_facts.yaml, checked against the
scene by test/sim_ball_roll_test.cc). The launch also depends on where along the kick the ball
lies (u, its offset along the kick direction from the geometric placement of the plan's face,
kick_sim's ball_along_kick_m): per
table, the least-squares slope g of launch / L(v) - 1 over u around the runs' mean u0 is stored
(launch_gain_per_m, reference_u_m), and the library scales the launch by 1 + g (u - u0).

--mode-speeds gives one strength its own speed grid (the precise one limited to the speeds the
regions were checked at, tools/calibrations_agree.py). With --regions REGIONS the speeds follow the
region table instead: at a bearing whose tables a kick inside a claimed region uses
(tools/region_claims.py; with its mirror's), the strength's speeds (--mode-speeds and --speeds)
within the band every such claim was checked at; at the others all of them. --keep copies one
strength's tables unmeasured from an earlier model; --merge FILE measures --bearings only (with
their mirrors, as always) and takes every other bearing's tables from FILE, e.g. after the
placements at some bearings moved (tools/centre_placements.py). Each run's ball is drawn from its own seed
(--seed, strength, bearing, speed), so a run does not depend on which others are planned, and
--runs FILE reuses the runs of FILE that match a planned run and runs only the rest.

Usage: tools/calibrate_distance.py BUILD_DIR [--out models/kick_distance.yaml] [--jobs N]
                                   [--mode-speeds MODE:V1/V2/...] [--regions REGIONS]
                                   [--keep MODE:FILE] [--merge FILE] [--runs FILE]
"""
import argparse
import datetime
import hashlib
import json
import math
import os
import random
import statistics
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from kick_run import per_mode, run_kick, signed_error, speed_config  # noqa: E402
from placements import around, region_query  # noqa: E402
from region_claims import claimed_bearings, used_tables, wrap  # noqa: E402
from calibrations_agree import checked_speeds  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FACES = ("toe", "inside", "outside", "heel")
# a (fitted) launch speed not 2 % faster than the last point's is no point: the time law caps
# every sample at the joints' speed, so the launch rises in steps and plateaus
SATURATION = 1.02
# the launch gain's bounds [1/m] and the factor 1 + g (u - u0)'s (KickDistanceTable)
GAIN_LIMIT = 40.0
FACTOR_MIN, FACTOR_MAX = 0.5, 1.5
BIAS_GRADIENT_LIMIT = 500.0  # [deg/m], KickDistanceTable::kMaxBiasGradientDegPerM



def inside(poly, rng):
    """A point drawn uniformly inside the convex counter-clockwise polygon (rejection from its box)."""
    xs, ys = [p[0] for p in poly], [p[1] for p in poly]
    while True:
        p = (rng.uniform(min(xs), max(xs)), rng.uniform(min(ys), max(ys)))
        if all((poly[(i + 1) % len(poly)][0] - poly[i][0]) * (p[1] - poly[i][1]) -
               (poly[(i + 1) % len(poly)][1] - poly[i][1]) * (p[0] - poly[i][0]) >= 0.0 for i in range(len(poly))):
            return p

def rolling_deceleration():
    """spl_ball.rolling_deceleration_bhuman_m_s2 of models/nao_facts.yaml."""
    import yaml  # python3-yaml (tools/setup.sh)
    with open(os.path.join(ROOT, "models", "nao_facts.yaml")) as f:
        facts = yaml.safe_load(f)
    return float(facts["spl_ball"]["rolling_deceleration_bhuman_m_s2"])


def run(kick_sim, tmp, duration, mode, bearing, ball, speed, u):
    cfg = speed_config(tmp, speed)
    _, s, _ = run_kick(kick_sim, ball, bearing, 2.0, mode, digits=4,
                       extra=["--config", cfg, "--distance-model", "none", "--duration", f"{duration:g}"])
    if s is None:
        return None
    # u: the planner's own (its plan's face and yaw), else from the query's geometric placement
    u = s["ball"].get("ball_along_kick_m", u)
    return {"mode": mode, "bearing": bearing, "speed": speed, "ball": list(ball), "u": u, "status": s["status"],
            "face": s["ball"]["face"], "vf": s["ball"]["planned_foot_speed_mps"],
            "launch": s["ball"]["launch_speed_mps"], "distance": s["ball"]["distance_m"],
            "error": s["ball"]["direction_error_deg"], "signed_error": signed_error(s), "at_rest": s["ball"]["at_rest"]}


def good(r, max_error):
    return (r is not None and r["status"] == "ok" and r["at_rest"] and r["error"] is not None
            and r["error"] <= max_error)


def monotone(points):
    """The launch speeds made non-decreasing in the speed command (pool-adjacent-violators,
    weighted by the runs per point: the least-squares non-decreasing fit of the medians), cut
    after the first point that reaches the fit's top (beyond it the joints cap the kick, and a
    faster command launches the ball no faster), and without repeated launch speeds."""
    blocks = []  # [sum of w*launch, sum of w, first index, last index]
    for i, (_, launch, ok) in enumerate(points):
        blocks.append([launch * len(ok), float(len(ok)), i, i])
        while len(blocks) > 1 and blocks[-2][0] / blocks[-2][1] > blocks[-1][0] / blocks[-1][1]:
            b = blocks.pop()
            blocks[-1][0] += b[0]
            blocks[-1][1] += b[1]
            blocks[-1][3] = b[3]
    out = []
    for total, weight, first, last in blocks:
        fit = total / weight
        if not out or fit > out[-1][1] * SATURATION:
            # a pooled block: its slowest command with the pooled runs
            out.append((points[first][0], fit, [r for p in points[first:last + 1] for r in p[2]]))
    return out


def launch_gain(used, launch_of):
    """The launch's linear sensitivity to where along the kick the ball lies: g [1/m] and the runs'
    mean u0 [m] in L(v, u) = L(v) (1 + g (u - u0)), u the ball's offset along the kick direction
    from the geometric placement; the least-squares slope of the runs' launch / L(v) - 1 over u.
    (0, u0) where the runs spread less than 5 mm along the kick (no slope to measure)."""
    us = [r["u"] for r in used]
    u0 = statistics.fmean(us)
    var = sum((u - u0) ** 2 for u in us)
    if len(used) < 6 or var < len(used) * 0.005 ** 2:
        return 0.0, u0
    g = sum((r["u"] - u0) * (r["launch"] / launch_of(r["speed"]) - 1.0) for r in used) / var
    return max(-GAIN_LIMIT, min(GAIN_LIMIT, g)), u0


def toward(run, b, geometric):
    """The run as seen by bearing b's table: its signed error ("toward") and its ball's offset from
    the geometric placement of its own bearing in that bearing's kick frame (bias_u, bias_v: along
    the target direction and to its left [m]); a run towards -b is b's mirror image, so its error
    and its v are counted negated."""
    sign = 1.0 if run["bearing"] == b else -1.0
    d = (math.cos(math.radians(run["bearing"])), math.sin(math.radians(run["bearing"])))
    off = (run["ball"][0] - geometric[0], run["ball"][1] - geometric[1]) if geometric else (0.0, 0.0)
    return dict(run, toward=sign * run["signed_error"], bias_u=off[0] * d[0] + off[1] * d[1],
                bias_v=sign * (-off[0] * d[1] + off[1] * d[0]))


def bias_fit(points):
    """The direction bias over the table's points: per point an intercept [deg] at the runs' mean
    offset (u0, v0) [m], and one gradient (g_u, g_v) [deg/m] over where the ball lay, the least-squares
    slope of the error within the points (each point's runs about their own means); the intercept is
    the median of the point's errors with the gradient taken out. (0, 0) where the runs spread less
    than 5 mm (no slope to measure). Also the largest distance of a run's offset from (u0, v0) [m]:
    the gradient holds within it only (beyond it the planner does not extrapolate it)."""
    used = [r for p in points for r in p[2]]
    u0 = statistics.fmean(r["bias_u"] for r in used)
    v0 = statistics.fmean(r["bias_v"] for r in used)
    suu = suv = svv = sue = sve = 0.0
    for p in points:
        mu = statistics.fmean(r["bias_u"] for r in p[2])
        mv = statistics.fmean(r["bias_v"] for r in p[2])
        me = statistics.fmean(r["toward"] for r in p[2])
        for r in p[2]:
            du, dv, de = r["bias_u"] - mu, r["bias_v"] - mv, r["toward"] - me
            suu, suv, svv, sue, sve = suu + du * du, suv + du * dv, svv + dv * dv, sue + du * de, sve + dv * de
    det = suu * svv - suv * suv
    gu = gv = 0.0
    if len(used) >= 6 and min(suu, svv) >= len(used) * 0.005 ** 2 and det > 1e-12:
        gu = max(-BIAS_GRADIENT_LIMIT, min(BIAS_GRADIENT_LIMIT, (svv * sue - suv * sve) / det))
        gv = max(-BIAS_GRADIENT_LIMIT, min(BIAS_GRADIENT_LIMIT, (suu * sve - suv * sue) / det))
    intercepts = [statistics.median(r["toward"] - gu * (r["bias_u"] - u0) - gv * (r["bias_v"] - v0) for r in p[2])
                  for p in points]
    radius = max(math.hypot(r["bias_u"] - u0, r["bias_v"] - v0) for r in used)
    return intercepts, gu, gv, u0, v0, radius


def table(runs, speeds, a, max_error, min_share, with_gain=True):
    """One face's table from its runs, or None when it has fewer than 2 points. The table comes
    from a run of consecutive good speeds (the one whose monotone fit spans the widest range of
    launch speeds): interpolating across a speed whose kicks aim badly would plan such kicks."""
    segments, current = [], []
    for v in speeds:
        at = [r for r in runs if abs(r["speed"] - v) < 1e-9]
        if not at:
            continue
        ok = [r for r in at if good(r, max_error)]
        if len(ok) < min_share * len(at):
            segments.append(current)  # kicks at this speed aim badly or fall
            current = []
            continue
        current.append((v, statistics.median(r["launch"] for r in ok), ok))
    segments.append(current)
    # the segment whose fitted table spans the widest range of launch speeds (ratio top / bottom)
    fits = [monotone(seg) for seg in segments if seg]
    points = max(fits, key=lambda f: f[-1][1] / max(f[0][1], 1e-6)) if fits else []
    if len(points) < 2:
        return None
    used = [r for p in points for r in p[2]]
    kappa = statistics.median(math.sqrt(2.0 * a * r["distance"]) / r["launch"] for r in used if r["launch"] > 0)

    def launch_of(vf):
        if vf <= points[0][0]:
            return points[0][1]
        if vf >= points[-1][0]:
            return points[-1][1]
        i = next(k for k in range(1, len(points)) if points[k][0] >= vf)
        w = (vf - points[i - 1][0]) / (points[i][0] - points[i - 1][0])
        return points[i - 1][1] + w * (points[i][1] - points[i - 1][1])

    gain, u0 = launch_gain(used, launch_of) if with_gain else (0.0, statistics.fmean(r["u"] for r in used))
    bias = bias_fit(points)

    def model(vf, u):
        factor = max(FACTOR_MIN, min(FACTOR_MAX, 1.0 + gain * (u - u0)))
        return (kappa * launch_of(vf) * factor) ** 2 / (2.0 * a)

    return {
        "foot_speed_mps": [round(p[0], 4) for p in points],
        "launch_speed_mps": [round(p[1], 4) for p in points],
        "roll_fraction": round(kappa, 4),
        "direction_spread_deg": round(statistics.median(r["error"] for r in used), 2),
        # per point (the bias changes with the speed) and over where the ball lay
        "direction_bias_deg": [round(x, 2) for x in bias[0]],
        "bias_gradient_deg_per_m": [round(bias[1], 1), round(bias[2], 1)],
        "bias_reference_uv_m": [round(bias[3], 4), round(bias[4], 4)],
        "bias_radius_m": round(bias[5], 4),
        "distance_spread": round(statistics.median(abs(r["distance"] / model(r["speed"], r["u"]) - 1.0) for r in used), 3),
        "launch_gain_per_m": round(gain, 3),
        "reference_u_m": round(u0, 4),
        "runs": len(used),
    }


def table_lines(b, t):
    """The YAML lines of table t at bearing b (one entry of a face's list)."""
    lines = [f"    - bearing_deg: {b}  # {t['runs']} runs"]
    for k in ("foot_speed_mps", "launch_speed_mps", "direction_bias_deg", "bias_gradient_deg_per_m", "bias_reference_uv_m"):
        lines.append(f"      {k}: [{', '.join(f'{x:g}' for x in t[k])}]")
    for k in ("bias_radius_m", "roll_fraction", "direction_spread_deg", "distance_spread", "launch_gain_per_m", "reference_u_m"):
        lines.append(f"      {k}: {t[k]:g}")
    return lines


def merged_tables(path):
    """A model this tool wrote, as {"tables": {strength: {face: [(bearing, its YAML lines)]}}, "origin": text}."""
    with open(path) as f:
        text = f.read().splitlines()
    tables, mode, face = {}, None, None
    for line in text:
        if line and not line[0].isspace():
            mode = line[:-1] if line in ("precise:", "strong:") else None
            face = None
        elif mode and line.startswith("  ") and not line.startswith("   ") and line.strip().endswith(":"):
            face = line.strip()[:-1]
            tables.setdefault(mode, {}).setdefault(face, [])
        elif mode and face and line.startswith("    - bearing_deg: "):
            b = int(line.split(":", 1)[1].split("#")[0].strip())
            tables[mode][face].append((b, [line]))
        elif mode and face and line.startswith("      ") and tables[mode][face]:
            tables[mode][face][-1][1].append(line)
    meta = {k: next((line.split(":", 1)[1].strip() for line in text if line.startswith(f"  {k}:")), "?") for k in ("commit", "date")}
    origin = f"{os.path.relpath(os.path.abspath(path), ROOT)} (commit {meta['commit']}, {meta['date']}"
    # a FILE that was itself merged: its own provenance names where its other tables came from
    earlier = next((line.split(": ", 1)[1] for line in text if line.startswith("  merged: ")), None)
    return {"tables": tables, "origin": origin + (f"; there {earlier})" if earlier else ")")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build_dir")
    ap.add_argument("--out", default=os.path.join(ROOT, "models", "kick_distance.yaml"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--bearings", default=",".join(str(b) for b in range(-165, 181, 15)),
                    help="calibrated kick directions [deg] (default: every 15 deg)")
    ap.add_argument("--speeds", default="0.2,0.25,0.3,0.35,0.4,0.5,0.6,0.7,0.8,0.9,1.0,1.05,1.1,1.2,1.3,1.4,1.6,1.8,2.0",
                    help="foot speed commands [m/s], increasing")
    ap.add_argument("--mode-speeds", help="MODE:V1/V2/...[,MODE:...]: this strength's speed commands instead of --speeds, e.g. the "
                    "precise kick's limited to the speeds tools/calibrate_regions.py --foot-speeds checked its regions at "
                    "(the table's ends bound every command the distance model gives)")
    ap.add_argument("--regions", metavar="REGIONS",
                    help="the speeds per bearing from this region table: where a claimed kick uses the bearing's tables "
                         "(with the mirror's, tools/region_claims.py), the strength's --mode-speeds and --speeds within the "
                         "band the claims were checked at; elsewhere all of them")
    ap.add_argument("--keep", metavar="MODE:FILE", help="do not measure this strength: copy its tables verbatim from FILE "
                    "(a model this tool wrote), e.g. strong:models/kick_distance.yaml to re-measure the precise tables only")
    ap.add_argument("--merge", metavar="FILE", help="measure --bearings only and copy the tables of every other bearing "
                    "verbatim from FILE (a model this tool wrote): the measured strengths' tables at |b| for each "
                    "measured b replace FILE's")
    ap.add_argument("--max-error", type=float, default=10.0, help="largest direction error of a good run [deg]")
    ap.add_argument("--jitter", type=float, default=0.02, help="balls drawn within this radius of the placement [m]")
    ap.add_argument("--samples", type=int, default=2, help="random balls per bearing, strength and speed")
    ap.add_argument("--in-region", action="store_true",
                    help="draw the balls uniformly inside the placement's region where it claims one "
                         "(the launch per command depends on where in it the ball lies), else within --jitter")
    ap.add_argument("--no-launch-gain", dest="launch_gain", action="store_false",
                    help="write g = 0: the launch does not depend on where along the kick the ball lies (the shipped "
                         "table: with the gain, side kicks from a region's far part get faster commands, which aim worse)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--duration", type=float, default=15.0,
                    help="simulated seconds per run [s]: long enough for the slowest ball to come to rest")
    ap.add_argument("--runs", help="reuse the runs of this JSONL file that match a planned run (strength, bearing, speed "
                                   "and ball), run the rest, and write them all there")
    ap.add_argument("--no-mirror", dest="mirror", action="store_false",
                    help="one table per bearing from its own runs only (default: b and -b pooled)")
    ap.add_argument("--min-share", type=float, default=0.75,
                    help="a speed is a table point when at least this share of the face's runs at it are good")
    a = ap.parse_args()
    kick_sim = os.path.join(a.build_dir, "sim", "kick_sim")
    region = os.path.join(a.build_dir, "src", "naokick_region")
    bearings = [int(b) for b in a.bearings.split(",")]
    speeds = [float(v) for v in a.speeds.split(",")]
    speeds_for = {m: speeds for m in ("precise", "strong")}
    for m, values in per_mode(a.mode_speeds).items():
        if m not in speeds_for:
            sys.exit(f"calibrate_distance.py: --mode-speeds: '{m}' is no strength; accepted: precise:V1/V2/... or strong:V1/V2/...")
        speeds_for[m] = values
    # per strength and bearing: the speed commands (--regions: from the claims using its tables)
    grid_for = {(m, b): speeds_for[m] for m in speeds_for for b in bearings}
    if a.regions:
        import yaml  # python3-yaml (tools/setup.sh)
        with open(a.regions) as f:
            region_table = yaml.safe_load(f)
        default = checked_speeds(region_table)
        for m in speeds_for:
            every = sorted(set(speeds_for[m]) | set(speeds))
            lo_hi = (min(default[m]), max(default[m])) if m in default else (0.0, 0.0)
            used = used_tables(claimed_bearings(region_table.get(m), lo_hi), bearings)
            for b in bearings:
                bands = [used[x] for x in {b, wrap(-b)} if x in used and (x == b or a.mirror)]
                lo = max([bd[0] for bd in bands], default=-math.inf)
                hi = min([bd[1] for bd in bands], default=math.inf)
                grid_for[(m, b)] = [v for v in every if lo - 1e-9 <= v <= hi + 1e-9]
    kept_mode, kept_lines, kept_from = None, [], ""
    if a.keep:
        kept_mode, _, kept_file = a.keep.partition(":")
        if kept_mode not in speeds_for or not kept_file:
            sys.exit(f"calibrate_distance.py: --keep '{a.keep}': accepted: precise:FILE or strong:FILE")
        with open(kept_file) as f:
            text = f.read().splitlines()
        if f"{kept_mode}:" not in text:
            sys.exit(f"calibrate_distance.py: --keep: {kept_file} has no '{kept_mode}:' section; accepted: a model this tool wrote")
        start = text.index(f"{kept_mode}:")
        end = next((i for i in range(start + 1, len(text)) if text[i] and not text[i][0].isspace()), len(text))
        kept_lines = text[start:end]
        # where the tables were measured: the file's own provenance, or, when it kept them too, its origin
        origin = f"  kept: {kept_mode} tables copied unmeasured from "
        meta = {k: next((line.split(":", 1)[1].strip() for line in text if line.startswith(f"  {k}:")), "?")
                for k in ("commit", "date")}
        kept_from = next((line[len(origin):] for line in text if line.startswith(origin)),
                         f"{os.path.relpath(os.path.abspath(kept_file), ROOT)} (commit {meta['commit']}, {meta['date']})")
    merged = merged_tables(a.merge) if a.merge else None
    decel = rolling_deceleration()
    jobs = []
    geometric = {}  # per (strength, bearing): the query's geometric placement (the bias's frame)
    for mode in ("precise", "strong"):
        if mode == kept_mode:
            continue
        for b in bearings:
            q = region_query(region, b, mode)
            if q is None:
                print(f"{mode} {b} deg: no placement", file=sys.stderr)
                continue
            poly = q["region"] if a.in_region else []
            g, d = q["geometric_placement"], (math.cos(math.radians(b)), math.sin(math.radians(b)))
            geometric[(mode, b)] = g
            for v in grid_for[(mode, b)]:
                rng = random.Random(f"{a.seed}:{mode}:{b}:{v:g}")  # this run's own draws
                for _ in range(a.samples):
                    ball = inside(poly, rng) if poly else around(q["placement"], a.jitter, rng)
                    # u: its offset along the kick from the geometric placement
                    jobs.append((mode, b, ball, v, (ball[0] - g[0]) * d[0] + (ball[1] - g[1]) * d[1]))

    def key(mode, b, ball, v):
        return (mode, b, round(v, 6), round(ball[0], 9), round(ball[1], 9))

    done = {}
    if a.runs and os.path.exists(a.runs):
        with open(a.runs) as f:
            for line in f:
                if line.strip():
                    r = json.loads(line)
                    done[key(r["mode"], r["bearing"], r["ball"], r["speed"])] = r
    todo = [j for j in jobs if key(*j[:4]) not in done]
    with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(a.jobs) as ex:
        fresh = list(ex.map(lambda j: run(kick_sim, tmp, a.duration, *j), todo))
    for j, r in zip(todo, fresh):
        if r is not None:
            done[key(*j[:4])] = r
    runs = [done[key(*j[:4])] for j in jobs if key(*j[:4]) in done]
    print(f"{len(jobs)} runs planned, {len(jobs) - len(todo)} reused from {a.runs}, {len(todo)} run", file=sys.stderr)
    if a.runs:
        with open(a.runs, "w") as f:
            f.writelines(json.dumps(r) + "\n" for r in runs)
    runs = [r for r in runs if r["mode"] != kept_mode]  # (a --runs file may hold the kept strength's too)
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    with open(os.path.join(ROOT, "models", "kick_scene.xml"), "rb") as f:
        scene_sha = hashlib.sha256(f.read()).hexdigest()[:16]
    lines = [
        "# Kick distance model of naokick (include/naokick/kick_distance.h), measured in kick_sim.",
        "# Generated by tools/calibrate_distance.py; do not edit by hand: re-run it after a change",
        "# to the kick, the plant or the scene. Per strength, striking face and kick bearing: the time",
        "# law's foot speed command [m/s] -> the ball's measured launch speed [m/s] (monotone fit of the",
        f"# medians of the runs within {a.max_error:g} deg of the target direction), the rolling fraction kappa, and the",
        "# measured spreads (median |direction error| [deg], median |D / D_model - 1|), the direction bias per point",
        "# (median signed error [deg], counter-clockwise positive, at the runs' mean ball offset from the geometric",
        "# placement (u0, v0) [m], u along the target direction, v to its left) and its gradient over that offset",
        "# [deg/m], within the runs' largest offset from (u0, v0) (the planner turns the face against it), and the launch's",
        "# gain over the ball's offset u along the kick from the geometric placement: x (1 + g (u - u0)).",
        "provenance:",
        f"  tool: tools/calibrate_distance.py --bearings {a.bearings} --speeds {a.speeds}{f' --mode-speeds {a.mode_speeds}' if a.mode_speeds else ''}{f' --regions {os.path.relpath(os.path.abspath(a.regions), ROOT)}' if a.regions else ''}{f' --keep {a.keep}' if a.keep else ''}{f' --merge {os.path.relpath(os.path.abspath(a.merge), ROOT)}' if a.merge else ''} --max-error {a.max_error:g}"
        f"{'' if a.mirror else ' --no-mirror'} "
        f"--min-share {a.min_share:g} --jitter {a.jitter:g}{' --in-region' if a.in_region else ''}{'' if a.launch_gain else ' --no-launch-gain'} --samples {a.samples} --seed {a.seed} --duration {a.duration:g}",
        f"  date: {datetime.date.today().isoformat()}",
        f"  commit: {commit}",
        f"  scene_sha256_16: {scene_sha}",
        f"  runs: {len(runs)}",
    ] + ([f"  kept: {kept_mode} tables copied unmeasured from {kept_from}"] if kept_mode else []) + (
        [f"  merged: the tables at bearings other than +-({', '.join(str(abs(b)) for b in sorted({abs(b) for b in bearings}))}) "
         f"copied from {merged['origin']}"] if merged else []) + [
        "ball:",
        f"  rolling_deceleration_m_s2: {decel}  # models/nao_facts.yaml spl_ball; the scene's carpet (sim_ball_roll_test)",
    ]
    for mode in ("precise", "strong"):
        if mode == kept_mode:
            lines.extend(kept_lines)
            continue
        faces = {}
        for face in FACES:
            for b in bearings:
                # the robot and the scene are mirror images about the robot's x-z plane: a kick
                # towards -b is the mirror of one towards b (a face keeps its name), so both
                # directions' runs make the table of each (twice the runs per point)
                same = (lambda r: abs(r["bearing"]) == abs(b)) if a.mirror else (lambda r: r["bearing"] == b)
                t = table([toward(r, b, geometric.get((mode, r["bearing"])))
                           for r in runs if r["mode"] == mode and r["face"] == face and same(r)],
                          grid_for[(mode, b)], decel, a.max_error, a.min_share, a.launch_gain)
                if t is not None:
                    faces.setdefault(face, []).append((b, table_lines(b, t)))
        if merged:
            # FILE's tables at the bearings not measured here, in bearing order with the new ones
            measured = {abs(b) for b in bearings}
            for face, entries in merged["tables"].get(mode, {}).items():
                kept = [(b, block) for b, block in entries if abs(b) not in measured]
                faces[face] = sorted(kept + faces.get(face, []), key=lambda e: e[0])
        if not faces:
            continue
        lines.append(f"{mode}:")
        for face in [f for f in FACES if f in faces] + [f for f in faces if f not in FACES]:
            lines.append(f"  {face}:")
            for _, block in faces[face]:
                lines.extend(block)
    with open(a.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {a.out} from {len(runs)} runs")
    for r in sorted(runs, key=lambda r: (r["mode"], r["face"], r["bearing"], r["speed"])):
        print(f"{r['mode']:7} {r['face']:7} {r['bearing']:5d} v={r['speed']:.2f} vf={r['vf']:.3f} "
              f"launch={r['launch']:.3f} D={r['distance']:.2f} err={r['error'] if r['error'] is None else round(r['error'], 1)} {r['status']}")


if __name__ == "__main__":
    main()

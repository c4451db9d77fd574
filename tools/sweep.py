#!/usr/bin/python3
"""Parameter sweeps of kick_sim, one JSON line per run, parallel, resumable and shardable.

    tools/sweep.py kick    --out kick.jsonl    [--ball-x 0.12:0.22:3] [--ball-y -0.1:0.1:5]
                                               [--bearing -40:40:5] [--target-distance 2]
    tools/sweep.py balance --out balance.jsonl [--force 20:120:6] [--direction 0:315:8]
                                               [--phase stand,lean,lift,swing_back,kick]
    tools/sweep.py bisect  --out bisect.jsonl  [--direction 0:315:8] [--scenario stand,lean]
                                               [--max-force 400] [--tolerance 2]
  common: [--jobs N] [--shard I/N] [--sample N [--seed S]] [--kick-sim build/sim/kick_sim] [--dry-run]
          [-- extra kick_sim flags]

kick:    a grid of ball positions x target bearings; the target is --target-distance metres from the
         ball along the bearing (docs/method.md, Conventions: bearing = atan2(y, x), 0 ahead, +90 left).
balance: 20 ms torso pushes of each force [N] and direction [deg] (0 = +x, 90 = +y), applied on
         both feet (phase "stand", at 1 s) or in the middle of a phase of the default kick (the
         phase times come from one nominal kick run).
bisect:  per scenario (stand = both feet, lean = CoM over the left foot) and direction, the largest
         survived push force by bisection on [0, --max-force] to --tolerance N, reported as a
         fraction of the capture-point bound J = M d_edge sqrt(g / z_c) that kick_sim puts under
         "pushes" (docs/method.md, capture-point bound).

Each run appends one line {"mode", "params", "key", "exit", "stderr", "summary"} to --out, so an
interrupted sweep resumes where it stopped (parameter sets already in the file are skipped; a
bisection replays its stored probes). --shard I/N (0 <= I < N) runs every N-th parameter set
starting at I, so N machines can split one sweep and `cat` their files together. --jobs defaults
to every core. The progress line (stderr) is python3-tqdm's; otherwise the standard library
(tools/sweep_maps.py draws the maps).
"""
import argparse
import concurrent.futures as futures
import json
import math
import os
import random
import subprocess
import sys
import threading

from tqdm import tqdm

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_SIM = os.path.join(HERE, "..", "build", "sim", "kick_sim")


def grid(text):
    """'a:b:n' → n values from a to b; 'a,b,c' → those values; 'a' → [a]."""
    if ":" in text:
        a, b, n = text.split(":")
        a, b, n = float(a), float(b), int(n)
        if n < 1:
            raise argparse.ArgumentTypeError(f"{text!r}: n must be >= 1")
        return [a] if n == 1 else [round(a + (b - a) * i / (n - 1), 9) for i in range(n)]
    return [float(v) for v in text.split(",")]


def shard(text):
    try:
        i, n = (int(v) for v in text.split("/"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not I/N")
    if not (n >= 1 and 0 <= i < n):
        raise argparse.ArgumentTypeError(f"{text!r}: need 0 <= I < N")
    return i, n


def key_of(mode, params):
    return json.dumps({"mode": mode, **params}, sort_keys=True)


class Store:
    """The .jsonl file: completed runs by key, and a lock-protected append of whole lines."""

    def __init__(self, path):
        self.path = path
        self.done = {}
        self.lock = threading.Lock()
        if os.path.exists(path):
            with open(path, "rb") as f:
                data = f.read()
            for line in data.splitlines():
                try:
                    rec = json.loads(line)
                    self.done[rec["key"]] = rec
                except (ValueError, KeyError, TypeError):
                    pass  # a line cut short by an interruption: that run is redone
            if data and not data.endswith(b"\n"):
                with open(path, "ab") as f:
                    f.write(b"\n")

    def append(self, rec):
        line = (json.dumps(rec, sort_keys=True) + "\n").encode()
        with self.lock:
            with open(self.path, "ab") as f:
                f.write(line)
                f.flush()
                os.fsync(f.fileno())
            self.done[rec["key"]] = rec


def progress_bar(total, label):
    """Progress line on stderr: runs done of total, elapsed, rate and remaining time (tqdm's
    update() is thread-safe, so the worker threads report to one bar)."""
    return tqdm(total=total, desc=label, unit="run", file=sys.stderr, dynamic_ncols=True, smoothing=0.1)


def report(progress, note):
    if progress is not None:
        progress.set_postfix_str(note, refresh=False)
        progress.update()


def run_sim(sim, args):
    """kick_sim ... --json - → (exit code, summary dict or None, last stderr line)."""
    p = subprocess.run([sim, *args, "--json", "-"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    summary = None
    if p.stdout.strip():
        try:
            summary = json.loads(p.stdout)
        except ValueError:
            summary = None
    err = p.stderr.strip().splitlines()
    return p.returncode, summary, (err[-1] if err else "")


def one_run(a, store, mode, params, sim_args, progress=None):
    key = key_of(mode, params)
    if key in store.done:
        return store.done[key]
    code, summary, err = run_sim(a.kick_sim, sim_args + a.extra)
    rec = {"mode": mode, "params": params, "key": key, "exit": code, "stderr": err, "summary": summary}
    store.append(rec)
    report(progress, f"{params} exit {code}")
    return rec


def fmt(v):
    return format(v, ".12g")


# ---- kick ------------------------------------------------------------------------------------
def kick_jobs(a):
    jobs = []
    for bx in a.ball_x:
        for by in a.ball_y:
            for br in a.bearing:
                tx = bx + a.target_distance * math.cos(math.radians(br))
                ty = by + a.target_distance * math.sin(math.radians(br))
                params = {"ball_x": bx, "ball_y": by, "bearing_deg": br, "target_distance_m": a.target_distance,
                          "kick": a.kick}
                args = ["--ball", f"{fmt(bx)},{fmt(by)}", "--target", f"{fmt(tx)},{fmt(ty)}", "--kick", a.kick]
                jobs.append((params, args))
    return jobs


# ---- balance ---------------------------------------------------------------------------------
def kick_phase_times(a):
    code, summary, err = run_sim(a.kick_sim, a.extra)
    if summary is None:
        sys.exit(f"sweep: the nominal kick run failed (exit {code}): {err}")
    return {p["name"]: 0.5 * (p["start_s"] + p["end_s"]) for p in summary["phases"]}


def balance_jobs(a):
    mids = kick_phase_times(a) if any(p != "stand" for p in a.phase) else {}
    jobs = []
    for phase in a.phase:
        if phase == "stand":
            t, base = 1.0, ["--scenario", "stand", "--duration", "3"]
        elif phase in mids:
            t, base = round(mids[phase], 3), []
        else:
            sys.exit(f"sweep: --phase {phase!r}: not stand or a phase of the default kick ({', '.join(mids)})")
        for f in a.force:
            for d in a.direction:
                fx, fy = f * math.cos(math.radians(d)), f * math.sin(math.radians(d))
                params = {"phase": phase, "push_t_s": t, "force_n": f, "direction_deg": d}
                jobs.append((params, base + ["--push", f"{fmt(t)}:{fmt(fx)},{fmt(fy)}"]))
    return jobs


# ---- bisect ----------------------------------------------------------------------------------
SCENARIOS = {
    "stand": ["--scenario", "stand", "--duration", "3"],
    "lean": ["--scenario", "lean", "--support", "left", "--duration", "4"],
    "lift": ["--scenario", "lift", "--support", "left", "--duration", "4"],
}
PUSH_T = {"stand": 1.0, "lean": 2.0, "lift": 2.0}


def bisect_one(a, store, scenario, d, progress):
    t = PUSH_T[scenario]

    def probe(f):
        fx, fy = f * math.cos(math.radians(d)), f * math.sin(math.radians(d))
        params = {"scenario": scenario, "direction_deg": d, "force_n": round(f, 6), "push_t_s": t}
        rec = one_run(a, store, "bisect_probe", params,
                      SCENARIOS[scenario] + ["--push", f"{fmt(t)}:{fmt(fx)},{fmt(fy)}"])
        s = rec["summary"] or {}
        return rec["exit"] == 0 and not s.get("fell", True), s

    lo, hi = 0.0, a.max_force
    ok_hi, s_hi = probe(hi)
    if ok_hi:
        lo = hi
    else:
        while hi - lo > a.tolerance:
            mid = 0.5 * (lo + hi)
            ok, _ = probe(mid)
            if ok:
                lo = mid
            else:
                hi = mid
    # the bound depends on the stance at the push's start only, so any probe's echo carries it
    pushes = (s_hi or {}).get("pushes") or [{}]
    bound = pushes[0].get("capture_point_bound_ns")
    duration = 0.02
    impulse = lo * duration
    params = {"scenario": scenario, "direction_deg": d, "max_force": a.max_force, "tolerance": a.tolerance}
    rec = {"mode": "bisect_result", "params": params, "key": key_of("bisect_result", params),
           "max_survived_force_n": lo, "first_fall_force_n": None if ok_hi else hi,
           "max_survived_impulse_ns": impulse, "capture_point_bound_ns": bound,
           "fraction_of_bound": (impulse / bound) if bound else None}
    if rec["key"] not in store.done:
        store.append(rec)
    report(progress, f"{scenario} {d:g} deg: {lo:.0f} N")
    return rec


GRID_OPTIONS = ("--ball-x", "--ball-y", "--bearing", "--force", "--direction")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("mode", choices=["kick", "balance", "bisect"])
    ap.add_argument("--out", required=True, help="the .jsonl file (appended; resumed)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                    help="parallel kick_sim processes (default: every core, %(default)s here)")
    ap.add_argument("--shard", type=shard, default=(0, 1), help="I/N: run parameter sets I, I+N, I+2N, ...")
    ap.add_argument("--kick-sim", default=os.environ.get("KICK_SIM", DEFAULT_SIM))
    ap.add_argument("--dry-run", action="store_true", help="print the parameter sets still to run")
    ap.add_argument("--ball-x", type=grid, default=grid("0.12:0.22:3"), help="[m] a:b:n or list")
    ap.add_argument("--ball-y", type=grid, default=grid("-0.1:0.1:5"), help="[m]")
    ap.add_argument("--bearing", type=grid, default=grid("-40:40:5"), help="target bearing from the ball [deg]")
    ap.add_argument("--target-distance", type=float, default=2.0, help="[m] (default 2)")
    ap.add_argument("--kick", default="auto", choices=["auto", "precise", "strong"])
    ap.add_argument("--force", type=grid, default=grid("20:120:6"), help="push force [N]")
    ap.add_argument("--direction", type=grid, default=grid("0:315:8"), help="push direction [deg], 0 = +x")
    ap.add_argument("--phase", type=lambda s: s.split(","), default=["stand", "lean", "lift", "swing_back", "kick"])
    ap.add_argument("--scenario", type=lambda s: s.split(","), default=["stand", "lean"])
    ap.add_argument("--max-force", type=float, default=400.0, help="bisect upper end [N] (kick_sim accepts <= 500)")
    ap.add_argument("--tolerance", type=float, default=2.0, help="bisect resolution [N]")
    ap.add_argument("--sample", type=int, default=0, help="kick/balance: run only N parameter sets drawn from the grid")
    ap.add_argument("--seed", type=int, default=1, help="seed of --sample (default 1)")
    ap.add_argument("extra", nargs="*", help="after --: more kick_sim flags for every run")
    # let grids start with a minus sign: "--ball-y -0.1:0.1:5" (argparse takes it for an option)
    argv = sys.argv[1:]
    for k in range(len(argv) - 1):
        if argv[k] in GRID_OPTIONS and len(argv[k + 1]) > 1 and argv[k + 1][0] == "-" and \
                (argv[k + 1][1].isdigit() or argv[k + 1][1] == "."):
            argv[k], argv[k + 1] = f"{argv[k]}={argv[k + 1]}", None
    a = ap.parse_args([v for v in argv if v is not None])
    if a.jobs < 1:
        ap.error("--jobs must be >= 1")
    if not os.access(a.kick_sim, os.X_OK):
        sys.exit(f"sweep: kick_sim not found at {a.kick_sim} (build it, or pass --kick-sim)")
    for s in a.scenario:
        if s not in SCENARIOS:
            ap.error(f"--scenario {s!r}: accepted {', '.join(SCENARIOS)}")
    if not (0 < a.max_force <= 500 and 0 < a.tolerance < a.max_force):
        ap.error("need 0 < --tolerance < --max-force <= 500")
    store = Store(a.out)
    i, n = a.shard

    if a.mode == "bisect":
        cases = [(s, d) for s in a.scenario for d in a.direction][i::n]
        todo = [c for c in cases if key_of("bisect_result", {"scenario": c[0], "direction_deg": c[1],
                                                              "max_force": a.max_force, "tolerance": a.tolerance})
                not in store.done]
        if a.dry_run:
            for c in todo:
                print(json.dumps({"scenario": c[0], "direction_deg": c[1]}))
            return
        sys.stderr.write(f"sweep bisect: {len(cases)} cases in shard {i}/{n}, {len(cases) - len(todo)} already done\n")
        with progress_bar(len(todo), "bisect") as progress, futures.ThreadPoolExecutor(a.jobs) as pool:
            results = list(pool.map(lambda c: bisect_one(a, store, c[0], c[1], progress), todo))
        for r in results:
            p = r["params"]
            frac = r["fraction_of_bound"]
            print(f"{p['scenario']:>6} {p['direction_deg']:6.1f} deg: {r['max_survived_force_n']:6.1f} N "
                  f"({r['max_survived_impulse_ns']:.2f} N s, "
                  f"{'n/a' if frac is None else format(frac, '.2f')} of the capture-point bound)")
        return

    jobs = kick_jobs(a) if a.mode == "kick" else balance_jobs(a)
    if a.sample:  # a seeded random sample of the grid (the same for a seed, whatever the shard)
        jobs = random.Random(a.seed).sample(jobs, min(a.sample, len(jobs)))
    jobs = jobs[i::n]
    todo = [(p, args) for p, args in jobs if key_of(a.mode, p) not in store.done]
    if a.dry_run:
        for p, _ in todo:
            print(json.dumps(p))
        return
    sys.stderr.write(f"sweep {a.mode}: {len(jobs)} runs in shard {i}/{n}, {len(jobs) - len(todo)} already in {a.out}\n")
    with progress_bar(len(todo), a.mode) as progress, futures.ThreadPoolExecutor(a.jobs) as pool:
        list(pool.map(lambda j: one_run(a, store, a.mode, j[0], j[1], progress), todo))
    recs = [store.done[key_of(a.mode, p)] for p, _ in jobs]
    ok = sum(1 for r in recs if r["exit"] == 0)
    print(f"sweep {a.mode}: {len(recs)} runs, {ok} ok, {len(recs) - ok} fell/failed/refused -> {a.out}")


if __name__ == "__main__":
    try:
        main()
    except KeyboardInterrupt:
        sys.stderr.write("\nsweep: interrupted; run the same command again to resume\n")
        sys.exit(130)

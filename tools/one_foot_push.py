#!/usr/bin/python3
"""Side pushes on one foot (the lift hold): the closed loop against --no-feedback and against the
pendulum bound (issue 12).

For each push (time, direction) kick_sim runs the lift hold on the left foot twice, with the
engine's feedback and with --no-feedback, and reports the true CoM's largest deviation from where
it was when the push began (com_max_deviation_m). The bound is the linear inverted pendulum's
least travel with the ZMP held at the sole's edge from the first instant:
v0^2 / (2 (g / z_c) d_edge), v0 = impulse / M, d_edge from the run's `pushes` echo, z_c the
engine's CoM height, M the URDF's total mass.

    tools/one_foot_push.py build/sim/kick_sim [--times 1.5] [--random 6 --seed 1] [--check]

--check exits 1 unless every closed-loop deviation is below its --no-feedback one and within
--max-over-bound of the bound, and, at the --ratio-time push, both directions are at least
--min-ratio times smaller than --no-feedback -- or, where the bound itself rules that ratio out
(no controller beats the bound, so the best ratio is no-fb / bound), at least --share-of-best of
that best ratio. (The --no-feedback baseline swings with the hold's ringing, so the best ratio
differs from push to push: 1.37-1.91 over seeds 1-5.)
"""
import argparse
import json
import os
import random
import subprocess
import sys
import xml.etree.ElementTree as ET

G = 9.81
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def total_mass(urdf):
    return sum(float(m.get("value")) for m in ET.parse(urdf).getroot().iter("mass"))


def run(kick_sim, t, fy, force, extra):
    args = [kick_sim, "--scenario", "lift", "--support", "left", "--push", f"{t:.3f}:0,{fy * force:g}",
            "--duration", "4", *extra, "--json", "-"]
    p = subprocess.run(args, capture_output=True, text=True, cwd=ROOT)
    s = json.loads(p.stdout)
    return s


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("kick_sim")
    ap.add_argument("--force", type=float, default=30.0, help="push force [N] (20 ms)")
    ap.add_argument("--times", type=float, nargs="*", default=[1.5], help="push times [s] in the hold")
    ap.add_argument("--random", type=int, default=0, help="this many more push times, uniform in [1.2, 2.2] s")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--model", help="kick_sim --model: the MuJoCo scene (default kick_sim's)")
    ap.add_argument("--max-over-bound", type=float, default=1.25)
    ap.add_argument("--ratio-time", type=float, default=1.5)
    ap.add_argument("--min-ratio", type=float, default=1.5)
    ap.add_argument("--share-of-best", type=float, default=0.9)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    times = list(a.times) + [round(rng.uniform(1.2, 2.2), 2) for _ in range(a.random)]
    mass = total_mass(os.path.join(ROOT, "models", "nao.urdf"))
    failed = []
    print(f"{'t [s]':>6} {'dir':>9} {'closed mm':>10} {'no-fb mm':>9} {'ratio':>6} {'bound mm':>9} {'closed/bound':>12} "
          f"{'best ratio':>10}")
    for t in times:
        for fy, name in ((1.0, "outwards"), (-1.0, "inwards")):
            scene = ["--model", a.model] if a.model else []
            c = run(a.kick_sim, t, fy, a.force, scene)
            n = run(a.kick_sim, t, fy, a.force, scene + ["--no-feedback"])
            if c["status"] != "ok" or n["status"] != "ok":
                failed.append(f"t {t} {name}: status {c['status']} / {n['status']}")
                continue
            push = c["pushes"][0]
            v0 = push["impulse_ns"] / mass
            bound = v0 * v0 / (2.0 * (G / c["com_height_m"]) * push["d_edge_m"])
            dc, dn = c["com_max_deviation_m"], n["com_max_deviation_m"]
            best = dn / bound
            need = min(a.min_ratio, a.share_of_best * best)
            print(f"{t:6.2f} {name:>9} {1000 * dc:10.2f} {1000 * dn:9.2f} {dn / dc:6.2f} {1000 * bound:9.2f} "
                  f"{dc / bound:12.2f} {best:10.2f}")
            if dc >= dn:
                failed.append(f"t {t} {name}: closed loop {dc:.4f} m not below --no-feedback {dn:.4f} m")
            if dc > a.max_over_bound * bound:
                failed.append(f"t {t} {name}: closed loop {dc:.4f} m over {a.max_over_bound} x the bound {bound:.4f} m")
            if abs(t - a.ratio_time) < 1e-9 and dn / dc < need:
                failed.append(f"t {t} {name}: ratio {dn / dc:.2f} < {need:.2f} (min({a.min_ratio}, "
                              f"{a.share_of_best} x the best ratio {best:.2f}))")
    for f in failed:
        print("FAILED:", f)
    return 1 if (a.check and failed) else 0


if __name__ == "__main__":
    sys.exit(main())

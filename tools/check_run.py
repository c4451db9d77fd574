#!/usr/bin/python3
"""Runs kick_sim once and checks its summary against expected outcomes (for ctest).

    tools/check_run.py KICK_SIM [checks...] -- [kick_sim args...]

Checks: --status S, --leg L, --max-error DEG, --min-distance M, --distance-within REL, --max-duration S,
--max-com-deviation M (the true CoM from where it was when the push or kick began),
--max-com-tracking-error M (from the engine's own CoM reference), --min-launch-speed MPS,
--outcome O and --kick-id N (the done signal), --min-wait S, --max-wait S and --wait-reason R
(the start gate: seconds waited, a reason named while waiting), --motion-stable-at-end (and
stable again after the action ended), --phases-of CONFIG_YAML (the kick's phases last what CONFIG_YAML's phases.durations say, follow
each other without gap, and kick_duration_s is their sum; the kick phase, which the engine may
stretch for the joints' velocity limits, lasts at least its configured kick_precise_s / kick_strong_s). Prints the measured figures; exits 1 on a failed check, 2 if kick_sim did
not produce a summary.
"""
import argparse
import json
import os
import re
import subprocess
import sys

import yaml

PHASES = ["lean", "lift", "swing_back", "kick", "return", "put_down", "center"]
DEFAULT_CONFIG = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                              "config", "default.yaml")


def configured_phases(path):
    """phases.durations (the kick phase's too) of a config file, over config/default.yaml."""
    merged = {}
    for p in (DEFAULT_CONFIG, path):
        with open(p) as f:
            ph = (yaml.safe_load(f) or {}).get("phases", {})
        merged.update(ph.get("durations", {}))
    return merged


def check_phases(s, config_path, check):
    tick = 0.01
    conf = configured_phases(config_path)
    got = {p["name"]: p for p in s["phases"]}
    missing = [n for n in PHASES if n not in got]
    check(not missing, f"phases {missing} not in the summary")
    if missing:
        return
    ordered = [got[n] for n in PHASES]
    for prev, cur in zip(ordered, ordered[1:]):
        check(abs(cur["start_s"] - prev["end_s"]) < tick / 2,
              f"{cur['name']} starts at {cur['start_s']}, {prev['name']} ended at {prev['end_s']}")
    for p in ordered:
        length = p["end_s"] - p["start_s"]
        if p["name"] == "kick":
            want = conf["kick_strong_s" if s["kick_mode"] == "strong" else "kick_precise_s"]
            check(length >= want - tick / 2, f"kick phase {length:.3f} s shorter than its configured {want} s")
        else:
            want = conf[p["name"] + "_s"]
            check(abs(length - want) < tick / 2, f"{p['name']} lasted {length:.3f} s, configured {want} s")
    kick_len = got["kick"]["end_s"] - got["kick"]["start_s"]
    want_total = sum(conf[n + "_s"] for n in PHASES if n != "kick") + kick_len
    d = s["kick_duration_s"]
    check(d is not None and abs(d - want_total) < tick / 2,
          f"kick_duration_s {d} != configured phases {want_total - kick_len:.3f} s + kick {kick_len:.3f} s")
    print(f"phases as configured in {os.path.basename(config_path)}: kick {kick_len:.2f} s, "
          f"whole kick {d} s")


def main():
    argv = sys.argv[1:]
    if "--" not in argv:
        sys.exit("check_run: usage: check_run.py KICK_SIM [checks] -- [kick_sim args]")
    split = argv.index("--")
    ap = argparse.ArgumentParser()
    ap.add_argument("kick_sim")
    ap.add_argument("--status")
    ap.add_argument("--leg")
    ap.add_argument("--mode", choices=["precise", "strong"], help="the strength the engine chose")
    ap.add_argument("--distance-limit", choices=["none", "longest", "shortest", "uncontrolled"])
    ap.add_argument("--max-error", type=float)
    ap.add_argument("--min-distance", type=float)
    ap.add_argument("--distance-within", type=float, metavar="REL",
                    help="the ball came to rest within REL x the requested distance of it (at least 0.15 m)")
    ap.add_argument("--max-duration", type=float)
    ap.add_argument("--max-com-deviation", type=float)
    ap.add_argument("--max-com-tracking-error", type=float)
    ap.add_argument("--min-launch-speed", type=float)
    ap.add_argument("--phases-of", metavar="CONFIG_YAML")
    ap.add_argument("--outcome")
    ap.add_argument("--kick-id", type=int)
    ap.add_argument("--min-wait", type=float)
    ap.add_argument("--max-wait", type=float)
    ap.add_argument("--wait-reason", choices=["robot_swaying", "ball_rolling"])
    ap.add_argument("--motion-stable-at-end", action="store_true")
    ap.add_argument("--reason", metavar="REGEX", help="the summary's reason matches this (re.search)")
    ap.add_argument("--untouched", action="store_true", help="the ball was not touched")
    ap.add_argument("--max-leg-contact-ticks", type=int, help="at most this many ticks with the legs touching each other")
    ap.add_argument("--min-leg-contact-ticks", type=int, help="at least this many (the plant shows a collision)")
    ap.add_argument("--max-kick-foot-floor-ticks", type=int,
                    help="at most this many ticks with the kicking foot on the floor in the swing back, kick or return")
    ap.add_argument("--min-kick-foot-floor-ticks", type=int, help="at least this many (the ablation scuffs)")
    ap.add_argument("--max-kick-foot-yaw-error", type=float, metavar="DEG",
                    help="largest yaw of the real kicking foot off its commanded one in the kick phase (kick_foot_tracking)")
    ap.add_argument("--max-edge-share", type=float,
                    help="largest share of post-kick ticks with the true ZMP within 7 mm of a toe/heel edge")
    a = ap.parse_args(argv[:split])
    run = subprocess.run([a.kick_sim, *argv[split + 1:], "--json", "-"], capture_output=True, text=True)
    try:
        s = json.loads(run.stdout)
    except json.JSONDecodeError:
        print(f"kick_sim exit {run.returncode}, no summary: {run.stderr.strip()}")
        return 2
    b = s["ball"]
    print(f"status {s['status']} leg {s['kick_leg']} mode {s['kick_mode']} fell {s['fell']} "
          f"distance {b['distance_m']:.3f} m direction {b['direction_deg']} target {b['target_direction_deg']:.1f} "
          f"error {b['direction_error_deg']} launch {b['launch_speed_mps']:.3f} m/s "
          f"kick {s['kick_duration_s']} s com_dev {s['com_max_deviation_m']:.4f} m "
          f"com_track {s['com_max_tracking_error_m']:.4f} m")
    g, done = s["gate"], s["done"]
    print(f"gate waited {g['waited_s']:.2f} s reasons {g['reasons']} gave_up {g['gave_up']}; done {done}; "
          f"motion_stable_at_end {s['motion_stable_at_end']} after {s['motion_stable_after_end_s']} s")
    failed = []

    def check(ok, what):
        if not ok:
            failed.append(what)

    if a.status:
        check(s["status"] == a.status, f"status {s['status']} != {a.status}")
    if a.leg:
        check(s["kick_leg"] == a.leg, f"kick_leg {s['kick_leg']} != {a.leg}")
    if a.mode:
        check(s["kick_mode"] == a.mode, f"kick_mode {s['kick_mode']} != {a.mode}")
    if a.distance_limit:
        check(b["distance_limit"] == a.distance_limit, f"distance_limit {b['distance_limit']} != {a.distance_limit}")
    if a.max_error is not None:
        e = b["direction_error_deg"]
        check(e is not None and e <= a.max_error, f"direction error {e} > {a.max_error}")
    if a.min_distance is not None:
        check(b["distance_m"] >= a.min_distance, f"distance {b['distance_m']} < {a.min_distance}")
    if a.distance_within is not None:
        want = b["requested_distance_m"]
        tol = max(a.distance_within * want, 0.15)
        check(b["at_rest"], "the ball is still rolling at the run's end (give kick_sim a longer --duration)")
        check(abs(b["distance_m"] - want) <= tol,
              f"rest distance {b['distance_m']:.3f} m is not within {tol:.3f} m of the requested {want:.3f} m")
    if a.max_duration is not None:
        d = s["kick_duration_s"]
        check(d is not None and d <= a.max_duration, f"kick duration {d} > {a.max_duration}")
    if a.max_com_deviation is not None:
        check(s["com_max_deviation_m"] <= a.max_com_deviation,
              f"CoM deviation {s['com_max_deviation_m']} > {a.max_com_deviation}")
    if a.max_com_tracking_error is not None:
        check(s["com_max_tracking_error_m"] <= a.max_com_tracking_error,
              f"CoM tracking error {s['com_max_tracking_error_m']} > {a.max_com_tracking_error}")
    if a.min_launch_speed is not None:
        check(b["launch_speed_mps"] >= a.min_launch_speed,
              f"launch speed {b['launch_speed_mps']} < {a.min_launch_speed}")
    if a.phases_of:
        check_phases(s, a.phases_of, check)
    if a.outcome:
        check(done["outcome"] == a.outcome, f"outcome {done['outcome']} != {a.outcome}")
        check((done["end_time_s"] is None) == (a.outcome in ("running", "waiting", "none")),
              f"end_time_s {done['end_time_s']} for outcome {done['outcome']}")
    if a.kick_id is not None:
        check(done["kick_id"] == a.kick_id, f"kick_id {done['kick_id']} != {a.kick_id}")
    if a.min_wait is not None:
        check(g["waited_s"] >= a.min_wait - 1e-9, f"waited {g['waited_s']} s < {a.min_wait} s")
    if a.max_wait is not None:
        check(g["waited_s"] <= a.max_wait + 1e-9, f"waited {g['waited_s']} s > {a.max_wait} s")
    if a.wait_reason:
        check(a.wait_reason in g["reasons"], f"wait reasons {g['reasons']} lack {a.wait_reason}")
    if a.motion_stable_at_end:
        check(s["motion_stable_at_end"], "motion_stable is false at the end")
        check(s["motion_stable_after_end_s"] is not None, "motion_stable never came after the end")
    if a.reason:
        check(re.search(a.reason, s.get("reason") or "") is not None, f"reason {s.get('reason')!r} does not match {a.reason!r}")
    if a.untouched:
        check(not b["touched"], "the ball was touched")
    def ticks_within(key, most, least, what):
        """The summary's tick count `key` within [least, most] (either bound None: unchecked)."""
        if most is not None:
            check(s[key] <= most, f"{what} in {s[key]} ticks > {most}")
        if least is not None:
            check(s[key] >= least, f"{what} in {s[key]} ticks < {least}")

    ticks_within("leg_contact_ticks", a.max_leg_contact_ticks, a.min_leg_contact_ticks,
                 f"the legs touched (deepest {s['leg_contact_max_depth_m']:.4f} m)")
    ticks_within("kick_foot_floor_ticks", a.max_kick_foot_floor_ticks, a.min_kick_foot_floor_ticks,
                 "the kicking foot touched the floor")
    if a.max_edge_share is not None:
        n, edge = s["post_kick_ticks"], s["post_kick_edge_ticks"]
        check(n is not None and n > 0 and edge / n <= a.max_edge_share,
              f"post-kick edge ticks {edge} of {n} > {a.max_edge_share}")
    if a.max_kick_foot_yaw_error is not None:
        t = s["kick_foot_tracking"]
        check(t["max_yaw_error_deg"] is not None and t["max_yaw_error_deg"] <= a.max_kick_foot_yaw_error,
              f"the kicking foot's yaw {t['max_yaw_error_deg']} deg off its command > {a.max_kick_foot_yaw_error} "
              f"(position {t['max_position_error_m']} m)")
    for f in failed:
        print("FAILED:", f)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

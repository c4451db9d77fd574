#!/usr/bin/python3
"""The straight-ahead kick from a ball in front of the robot's centre: kicked within 10 deg, or refused
for a reason that independent geometry confirms.

Balls on a grid x in [0.17, 0.25], |y| <= 0.04 (every 2 cm), target 2 m straight ahead of the ball,
kick_sim with the engine's own leg choice. A run passes when
- the kick is accepted, stays up and goes within --max-error of straight ahead; or
- it is refused and the reason holds in this script's own geometry (models/nao_facts.yaml's foot
  outline, config/default.yaml's stance and margin), for BOTH legs, since either could kick:
  - "the ball touches a foot": the ball's circle reaches a standing foot's rectangle;
  - "the kicking foot would pass too close to the support foot": the only face the foot yaw can
    turn straight ahead is the toe (the side faces need 90 deg, the heel 180, beyond the yaw limit),
    and the unturned kicking foot with its toe at the contact point (ball - r x) is closer than the
    support margin to the support foot;
  - "out of the kicking leg's reach": the contact point lies further from the hip than the leg's
    length allows (horizontal reach sqrt(L^2 - h^2), L thigh + tibia, h hip height above the
    lifted sole).

    tools/central_ball.py BUILD/sim/kick_sim [--max-error 10] [--jobs N]

Exits 1 when a run fails.
"""
import argparse
import math
import os
import sys
from concurrent.futures import ThreadPoolExecutor

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from kick_run import run_kick  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def facts():
    with open(os.path.join(ROOT, "config", "default.yaml")) as f:
        config = yaml.safe_load(f)
    bez = config["bezier"]
    stance = config["stance"]
    return {
        "r": bez["ball_radius_m"],
        "margin": bez["support_margin_m"],
        "center": bez["foot_center_m"],  # left foot, sole frame
        "size": bez["foot_size_m"],
        "foot_y": stance["foot_y_m"],
        "hip_height": stance["torso_height_m"] - 0.085,  # NAO hip offset z (models/nao_facts.yaml)
        "lift": stance["lift_height_m"],
        "leg": 0.1 + 0.1029,  # thigh + tibia (models/nao_facts.yaml)
    }


def rect(f, sole_x, sole_y, left):
    cx = sole_x + f["center"][0]
    cy = sole_y + (f["center"][1] if left else -f["center"][1])
    hx, hy = 0.5 * f["size"][0], 0.5 * f["size"][1]
    return (cx - hx, cx + hx, cy - hy, cy + hy)


def rect_gap(a, b):
    """Distance between two axis-aligned rectangles (0 when they touch or overlap)."""
    dx = max(0.0, max(a[0], b[0]) - min(a[1], b[1]))
    dy = max(0.0, max(a[2], b[2]) - min(a[3], b[3]))
    return math.hypot(dx, dy)


def point_rect(p, a):
    dx = max(a[0] - p[0], 0.0, p[0] - a[1])
    dy = max(a[2] - p[1], 0.0, p[1] - a[3])
    return math.hypot(dx, dy)


def reason_holds(f, reason, ball):
    standing = {True: rect(f, 0.0, f["foot_y"], True), False: rect(f, 0.0, -f["foot_y"], False)}
    if reason == "ball_on_foot":
        return any(point_rect(ball, r) < f["r"] + 1e-9 for r in standing.values())
    contact = (ball[0] - f["r"], ball[1])
    if reason == "feet_too_close":
        for left in (True, False):
            # the toe face's middle at the contact point: the sole origin lies half a foot behind it
            toe_x = f["center"][0] + 0.5 * f["size"][0]
            toe_y = f["center"][1] if left else -f["center"][1]
            kicking = rect(f, contact[0] - toe_x, contact[1] - toe_y, left)
            if rect_gap(kicking, standing[not left]) >= f["margin"]:
                return False
        return True
    if reason == "out_of_reach":
        h = f["hip_height"] - f["lift"]
        reach = math.sqrt(max(0.0, f["leg"] ** 2 - h * h))
        return all(math.hypot(contact[0], contact[1] - (f["foot_y"] if left else -f["foot_y"])) > reach
                   for left in (True, False))
    return False


REASONS = {"touches a foot": "ball_on_foot", "out of the kicking leg's reach": "out_of_reach",
           "too close to the support foot": "feet_too_close", "push the ball while swinging back": "ball_in_swing_path"}


def run(kick_sim, ball):
    code, s, err = run_kick(kick_sim, ball, 0.0, 2.0, digits=4)
    if code == 2:
        reason = next((v for k, v in REASONS.items() if k in err), "none named")
        return {"refused": reason, "stderr": err.strip()}
    if s is None:
        return {"error": f"exit {code}: {err.strip()[:200]}"}
    return {"status": s["status"], "fell": s["fell"], "error_deg": s["ball"]["direction_error_deg"],
            "leg": s["kick_leg"], "face": s["ball"].get("face")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("kick_sim")
    ap.add_argument("--max-error", type=float, default=10.0)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = ap.parse_args()
    f = facts()
    balls = [(0.17 + 0.02 * i, -0.04 + 0.02 * j) for i in range(5) for j in range(5)]
    with ThreadPoolExecutor(a.jobs) as ex:
        results = list(ex.map(lambda b: run(a.kick_sim, b), balls))
    failed = 0
    for ball, r in zip(balls, results):
        if "refused" in r:
            ok = reason_holds(f, r["refused"], ball)
            what = f"refused: {r['refused']} ({'holds' if ok else 'NOT confirmed by the geometry'})"
        elif "error" in r:
            ok, what = False, r["error"]
        else:
            ok = r["status"] == "ok" and not r["fell"] and r["error_deg"] <= a.max_error
            what = f"{r['status']}{' fell' if r['fell'] else ''}, {r['leg']} {r['face']}, error {r['error_deg']:.1f} deg"
        failed += not ok
        print(f"ball ({ball[0]:.2f}, {ball[1]:+.2f}): {what}{'' if ok else '  <- FAILED'}")
    print(f"{len(balls) - failed} of {len(balls)} pass")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

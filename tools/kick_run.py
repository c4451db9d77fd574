"""One kick_sim kick for the tools: the target a distance from the ball along a bearing, the run,
and what became of it (the JSON summary, or the refusal or failure without one)."""
import json
import math
import os
import subprocess
import threading


def per_mode(text):
    """A per-strength list option, "MODE:V1/V2/...[,MODE:...]" (e.g. --foot-speeds
    precise:0.25/0.9,strong:0.7/0.9), as {mode: [V1, V2, ...]} (floats); {} for an empty text."""
    return {mode: [float(v) for v in values.split("/")] for mode, values in (x.split(":") for x in text.split(","))} if text else {}


def config_file(directory, name, text):
    """The path of the kick_sim --config file `name` in `directory` holding `text`; written once,
    atomically (runs in parallel threads may ask for it at the same time)."""
    path = os.path.join(directory, name)
    if not os.path.exists(path):
        part = f"{path}.{os.getpid()}.{threading.get_ident()}"
        with open(part, "w") as f:
            f.write(text)
        os.replace(part, path)
    return path


def speed_config(directory, speed_mps):
    """The path of a kick_sim --config file in `directory` that fixes the time law's speed command
    (distance.foot_speed_mps) to speed_mps [m/s] (config_file)."""
    return config_file(directory, f"foot_speed_{speed_mps:g}.yaml", f"distance:\n  foot_speed_mps: {speed_mps:g}\n")


def signed_error(summary):
    """The ball's direction error of a run's summary [deg], counter-clockwise positive, in
    (-180, 180]; None without a summary or a direction (the ball did not move)."""
    b = summary["ball"] if summary else None
    if b is None or b.get("direction_deg") is None:
        return None
    return math.remainder(b["direction_deg"] - b["target_direction_deg"], 360.0)


def target_from(ball, bearing_deg, distance_m):
    """The point distance_m [m] from ball along bearing_deg [deg] (robot frame)."""
    b = math.radians(bearing_deg)
    return (ball[0] + distance_m * math.cos(b), ball[1] + distance_m * math.sin(b))


def run_kick(kick_sim, ball, bearing_deg, distance_m, mode=None, leg=None, extra=(), digits=5):
    """kick_sim kicks from ball towards the target distance_m along bearing_deg (--kick mode and --leg
    leg where given, then the extra arguments; coordinates printed with `digits` decimals):
    (exit code, the JSON summary or None, stderr)."""
    target = target_from(ball, bearing_deg, distance_m)
    cmd = [kick_sim]
    if mode:
        cmd += ["--kick", mode]
    if leg:
        cmd += ["--leg", leg]
    cmd += ["--ball", f"{ball[0]:.{digits}f},{ball[1]:.{digits}f}",
            "--target", f"{target[0]:.{digits}f},{target[1]:.{digits}f}", "--json", "-"] + list(extra)
    p = subprocess.run(cmd, capture_output=True, text=True)
    try:
        summary = json.loads(p.stdout)
    except json.JSONDecodeError:
        summary = None
    return p.returncode, summary, p.stderr


def outcome(returncode, summary):
    """The run's status: the summary's ("ok", "aborted", ...), "fell", or without a summary
    "refused" (exit 2: kick_sim's one-line refusal) or "exit N"."""
    if summary is None:
        return "refused" if returncode == 2 else f"exit {returncode}"
    return "fell" if summary.get("fell") else summary["status"]

"""Ball positions for the kick tools: where the engine says the ball should lie (naokick_region),
and seeded random positions around it (a walking robot places the ball within about 2 cm)."""
import json
import math
import subprocess


def region_query(region_bin, bearing_deg, mode="precise", regions=None, distance_model=None, extra=()):
    """naokick_region's answer (placement, leg, region, ...) for the bearing and strength, or None
    where it names no placement; regions: its --regions (None: the default calibration);
    distance_model: its --distance-model (None: the default; "none": a kick at full speed, for
    which the region table does not apply: the geometric placement); extra: more arguments."""
    cmd = [region_bin, "--bearing", str(bearing_deg), "--mode", mode, "--json", "-"] + list(extra)
    if regions:
        cmd += ["--regions", regions]
    if distance_model:
        cmd += ["--distance-model", distance_model]
    p = subprocess.run(cmd, capture_output=True, text=True)
    return json.loads(p.stdout) if p.returncode == 0 else None


def region_placement(region_bin, bearing_deg, mode="precise", distance_model=None):
    """naokick_region's placement [x, y] for the bearing and strength (distance_model as in
    region_query), or None where it names none."""
    q = region_query(region_bin, bearing_deg, mode, distance_model=distance_model)
    return q["placement"] if q else None


def region_range(region_bin, bearing_deg, mode, distance_model):
    """naokick_region's distance range [min, max] [m] for the bearing and strength with this
    distance calibration ([0, 0] where it has none)."""
    p = subprocess.run([region_bin, "--bearing", str(bearing_deg), "--mode", mode, "--distance-model", distance_model,
                        "--json", "-"], capture_output=True, text=True)
    return json.loads(p.stdout)["distance_range_m"] if p.returncode == 0 else [0.0, 0.0]


def around(ball, radius_m, rng):
    """A position drawn uniformly from the disk of radius_m around ball (rng: random.Random)."""
    r = radius_m * math.sqrt(rng.random())
    a = 2.0 * math.pi * rng.random()
    return (ball[0] + r * math.cos(a), ball[1] + r * math.sin(a))

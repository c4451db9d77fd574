"""Which distance tables the placement regions' claims use, for the calibration tools.

A region table (models/kick_regions.yaml) claims a region at each calibrated bearing with a region
(a non-empty region_uv, or non-zero rectangle sizes) and, between two neighbouring calibrated
bearings that both claim one checked at the same speed band, at every bearing between them (the
library intersects their polygons, RegionFor; where the intersection is too small it claims none
there, so this may name more bearings than the library claims, never fewer). A claim holds for the speed commands its entry was checked at: its
foot_speeds_mps [lo, hi] where given (calibrate_regions.py --fallback-speeds), else the table's
--foot-speeds range. A kick there gets its speed
command from the distance tables KickDistanceModel::Select picks for its face and bearing: the
nearest table at or clockwise of the bearing and the nearest counter-clockwise of it, blended when
they span at most 45 deg, else the nearer one when within 20 deg. The distance model's speeds
matter for a claim only at those tables (tools/calibrations_agree.py, calibrate_distance.py
--regions).
"""
import math

MAX_BLEND_SPAN_DEG = 0.79 * 180.0 / math.pi  # KickDistanceModel::kMaxBlendSpanRad
MAX_NEAREST_DEG = 0.35 * 180.0 / math.pi     # KickDistanceModel::kMaxNearestRad
STEP_DEG = 0.5                               # how finely a claimed interval is sampled


def wrap(deg):
    """deg in (-180, 180]."""
    d = math.fmod(deg, 360.0)
    if d > 180.0:
        d -= 360.0
    if d <= -180.0:
        d += 360.0
    return d


def has_region(entry):
    if "region_uv" in entry:
        return len(entry["region_uv"] or []) >= 3
    return all(entry.get(k, 0) > 0 for k in ("back_m", "front_m", "right_m", "left_m"))


def band_of(entry, default_band):
    """The speed band [lo, hi] [m/s] an entry's region was checked at."""
    band = entry.get("foot_speeds_mps")
    return (float(band[0]), float(band[1])) if band else tuple(default_band)


def claimed_bearings(entries, default_band=(0.0, 0.0)):
    """The (bearing [deg], speed band [lo, hi] [m/s]) a strength's region entries claim a region
    at: the calibrated ones with one, and every STEP_DEG between two neighbouring calibrated
    bearings that both have one, checked at the same band."""
    cal = sorted((e["bearing_deg"], has_region(e), band_of(e, default_band)) for e in entries or [])
    out = [(b, band) for b, ok, band in cal if ok]
    for i, (b, ok, band) in enumerate(cal):
        b2, ok2, band2 = cal[(i + 1) % len(cal)]
        gap = (b2 - b) % 360.0
        if ok and ok2 and band == band2 and 0 < gap <= 15.5:
            n = int(gap / STEP_DEG)
            out += [(wrap(b + k * STEP_DEG), band) for k in range(1, n)]
    return out


def selected(table_bearings, bearing):
    """The table bearings [deg] KickDistanceModel::Select uses for a kick at `bearing` [deg], from
    one face's calibrated table bearings: both bracketing ones, or the nearest, or none."""
    below = above = None
    d_below, d_above = -1e9, 1e9
    for t in table_bearings:
        d = wrap(t - bearing)
        if d <= 0.0 and d > d_below:
            d_below, below = d, t
        if d > 0.0 and d < d_above:
            d_above, above = d, t
    if below is not None and above is not None and d_above - d_below <= MAX_BLEND_SPAN_DEG:
        return [below, above]
    nearest = below if -d_below <= d_above else above
    if nearest is None:
        nearest = below if below is not None else above
    if nearest is not None and abs(wrap(nearest - bearing)) <= MAX_NEAREST_DEG:
        return [nearest]
    return []


def used_tables(claims, table_bearings):
    """For the table bearings [deg] (one face's) that a kick at a claimed bearing uses: the speed
    band [lo, hi] [m/s] every claim using it holds for (their intersection; lo > hi: none does)."""
    used = {}
    for c, band in claims:
        for t in selected(table_bearings, c):
            lo, hi = used.get(t, (-math.inf, math.inf))
            used[t] = (max(lo, band[0]), min(hi, band[1]))
    return used

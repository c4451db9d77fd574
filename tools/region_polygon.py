"""Convex polygons of the placement regions (the calibration's claims, their checks in kick_sim).

Points are (u, v) or (x, y) tuples [m]; polygons are lists of them, counter-clockwise.
"""
import math


def cross(o, a, b):
    """> 0: o -> a -> b turns left."""
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


# a turn below this [m^2] counts as straight (grid coordinates such as 0.06 and 0.07 are not exact
# in binary: three collinear samples give cross products of +-1e-19)
STRAIGHT = 1e-12


def hull(points):
    """The convex hull (Andrew's monotone chain), counter-clockwise, collinear points dropped."""
    pts = sorted(set(points))
    if len(pts) < 3:
        return pts
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= STRAIGHT:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= STRAIGHT:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def area(poly):
    """Shoelace area [m^2] (> 0 counter-clockwise)."""
    n = len(poly)
    return 0.5 * sum(poly[i][0] * poly[(i + 1) % n][1] - poly[(i + 1) % n][0] * poly[i][1] for i in range(n)) if n >= 3 else 0.0


def depth(poly, p):
    """How far p lies inside the convex polygon [m]: the smallest distance to an edge's line,
    negative outside (where it is the largest violation, not the distance)."""
    if len(poly) < 3:
        return -math.inf
    d = math.inf
    for i in range(len(poly)):
        a, b = poly[i], poly[(i + 1) % len(poly)]
        d = min(d, cross(a, b, p) / math.hypot(b[0] - a[0], b[1] - a[1]))
    return d


def distance(poly, p):
    """Distance of p to the convex polygon [m] (0 inside or on it)."""
    if depth(poly, p) >= 0.0:
        return 0.0
    best = math.inf
    for i in range(len(poly)):
        a, b = poly[i], poly[(i + 1) % len(poly)]
        ex, ey = b[0] - a[0], b[1] - a[1]
        t = max(0.0, min(1.0, ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / (ex * ex + ey * ey)))
        best = min(best, math.hypot(p[0] - a[0] - t * ex, p[1] - a[1] - t * ey))
    return best


def inside(poly, p, tol=1e-12):
    """p inside the counter-clockwise convex polygon (or on its edge, within tol)."""
    return all(cross(poly[i], poly[(i + 1) % len(poly)], p) >= -tol for i in range(len(poly)))


def disk_inside(poly, c, r, tol=1e-5):
    """The disk of radius r around c lies inside the convex counter-clockwise polygon (tol [m]:
    naokick_region prints 1 um)."""
    return depth(poly, c) >= r - tol


def reduce(poly, max_vertices):
    """Removes vertices one by one, each time the one whose removal loses the least area (as
    RegionFor does), until at most max_vertices remain: the rest lies inside the polygon."""
    poly = list(poly)
    while len(poly) > max(3, max_vertices):
        n = len(poly)
        loss = [cross(poly[i - 1], poly[i], poly[(i + 1) % n]) for i in range(n)]
        del poly[loss.index(min(loss))]
    return poly


def grow(start, passing, failing, margin):
    """The convex polygon grown greedily from the polygon `start` by adding passing samples: each
    step adds the sample that enlarges it most (ties: the first in `passing`) while every failing
    sample stays at least `margin` [m] away from it. Returns the polygon (counter-clockwise)."""
    poly = hull(start)
    while True:
        best, best_area = None, area(poly)
        for p in passing:
            if inside(poly, p):
                continue
            cand = hull(poly + [p])
            a = area(cand)
            if a <= best_area + 1e-12:
                continue
            u0, u1 = min(q[0] for q in cand) - margin, max(q[0] for q in cand) + margin
            v0, v1 = min(q[1] for q in cand) - margin, max(q[1] for q in cand) + margin
            if any(u0 <= f[0] <= u1 and v0 <= f[1] <= v1 and distance(cand, f) < max(margin, 1e-9) for f in failing):
                continue
            best, best_area = cand, a
        if best is None:
            return poly
        poly = best

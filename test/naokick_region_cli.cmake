# ctest cases for the naokick_region CLI (src/naokick_region_main.cc): the placement JSON for a
# good request, exit 2 and one stderr line naming the flag for bad ones.
if(TARGET naokick_region)
  set(_region $<TARGET_FILE:naokick_region>)

  # every 30° bearing: a placement the planner accepts, on the kick's side of the robot, not on a
  # foot, with the kicking leg on the side of the bearing; a region, where claimed, around the placement
  add_test(NAME naokick_region_json
    COMMAND /bin/sh -c [=[
for b in -180 -150 -120 -90 -60 -30 0 30 60 90 120 150; do "$0" --bearing $b --json - || exit 1; done | /usr/bin/python3 -c '
import json, math, sys
rows = [json.loads(line) for line in sys.stdin]
assert len(rows) == 12, len(rows)
for d in rows:
    x, y = d["placement"]
    assert all(math.isfinite(v) for v in (x, y)), d
    assert math.hypot(x, y) < 0.35, d                  # within the legs reach around the feet
    assert abs(y) > 0.05 or abs(x) > 0.11, d           # not on a foot (the soles lie within |x| < 0.11)
    b = d["bearing_deg"]
    if 0 < b < 180: assert d["leg"] == "left", d
    if -180 < b < 0: assert d["leg"] == "right", d
    r = d["region"]                                    # none, or a convex polygon around the placement
    assert len(r) == 0 or 3 <= len(r) <= 16, d
    for i in range(len(r)):
        (ax, ay), (bx, by), (cx, cy) = r[i], r[(i + 1) % len(r)], r[(i + 2) % len(r)]
        assert (bx - ax) * (y - ay) - (by - ay) * (x - ax) > 0, d   # counter-clockwise, placement inside
        assert (bx - ax) * (cy - by) - (by - ay) * (cx - bx) > 0, d  # every turn to the left: convex
    assert d["mode"] == "precise"
print("ok", [tuple(round(v, 3) for v in d["placement"]) for d in rows])
']=] ${_region})

  # --room: the planner's room; straight ahead, where a region is claimed, the placement has room
  # for the region's 2 cm disk
  add_test(NAME naokick_region_room
    COMMAND /bin/sh -c [=[
"$0" --bearing 0 --room --json - | /usr/bin/python3 -c '
import json, sys
d = json.load(sys.stdin)
r = d["room"]
assert d["region"], d
assert r["grid_m"] == 0.004 and r["extent_m"] == 0.12, r
assert r["radius_at_placement_m"] >= 0.02 - 1e-9, r
print("ok", r)
']=] ${_region})

  function(naokick_region_bad_case name pattern)
    naokick_cli_bad_case(naokick_region_bad_${name} "${pattern}" ${_region} ${ARGN})
  endfunction()
  naokick_region_bad_case(no_bearing "--bearing" --json -)
  naokick_region_bad_case(bearing_range "--bearing.*\\[-180, 180\\]" --bearing 200 --json -)
  naokick_region_bad_case(bearing_nan "--bearing" --bearing nan --json -)
  naokick_region_bad_case(mode "--mode.*precise\\|strong" --bearing 0 --mode fast --json -)
  naokick_region_bad_case(leg "--leg.*auto\\|left\\|right" --bearing 0 --leg both --json -)
  naokick_region_bad_case(no_json "--json" --bearing 0)
  naokick_region_bad_case(regions_missing "region table" --bearing 0 --regions /nonexistent.yaml --json -)
  naokick_region_bad_case(json_unwritable "--json" --bearing 0 --json /nonexistent/dir/out.json)
endif()

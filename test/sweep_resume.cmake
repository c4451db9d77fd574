# tools/sweep.py (label "sweep"): a 2-run kick sweep writes 2 JSON lines carrying their parameters
# and kick_sim summaries; a second identical call runs nothing (resume); a cut-off last line is
# redone; shards 0/2 and 1/2 split the grid; sweep_maps.py draws the kick map from the file.
if(TARGET kick_sim)
  set(_sweep_out ${CMAKE_CURRENT_BINARY_DIR}/sweep)
  file(MAKE_DIRECTORY ${_sweep_out})
  add_test(NAME sweep_kick_resume_shard
    COMMAND /bin/sh -c [=[
sim=$1; src=$2; out=$3; j=$out/kick.jsonl; rm -f "$out"/*.jsonl "$out"/*.png
sweep() { /usr/bin/python3 "$src/tools/sweep.py" kick --kick-sim "$sim" --ball-x 0.17 --ball-y -0.05 --bearing 0,10 --jobs 2 "$@"; }
sweep --out "$j" || { echo "CHECK FAILED: sweep exit"; exit 1; }
/usr/bin/python3 - "$j" <<'PY' || exit 1
import json, sys
recs = [json.loads(l) for l in open(sys.argv[1])]
b = sorted(r["params"]["bearing_deg"] for r in recs)
if len(recs) != 2 or b != [0.0, 10.0]:
    sys.exit("CHECK FAILED: expected 2 lines with bearings 0 and 10, got %s" % b)
for r in recs:
    s = r["summary"]
    if s is None or "ball" not in s or r["params"]["ball_x"] != 0.17:
        sys.exit("CHECK FAILED: a line without its parameters or summary")
    # the target kick_sim was given lies along the swept bearing from the ball
    if abs(s["ball"]["target_direction_deg"] - r["params"]["bearing_deg"]) > 1e-6:
        sys.exit("CHECK FAILED: target bearing %s != %s" % (s["ball"]["target_direction_deg"], r["params"]["bearing_deg"]))
print("2 lines ok")
PY
again=$(sweep --out "$j" --dry-run | wc -l)
[ "$again" -eq 0 ] || { echo "CHECK FAILED: resume would rerun $again"; exit 1; }
sweep --out "$j" 2>&1 | grep -q "2 already in" || { echo "CHECK FAILED: resume did not skip"; exit 1; }
[ "$(wc -l < "$j")" -eq 2 ] || { echo "CHECK FAILED: resume appended lines"; exit 1; }
head -n 1 "$j" > "$j.cut"; tail -n 1 "$j" | head -c 100 >> "$j.cut"; mv "$j.cut" "$j"
[ "$(sweep --out "$j" --dry-run | wc -l)" -eq 1 ] || { echo "CHECK FAILED: a cut line is not redone"; exit 1; }
s0=$(sweep --out "$out/none.jsonl" --shard 0/2 --dry-run); s1=$(sweep --out "$out/none.jsonl" --shard 1/2 --dry-run)
[ "$(printf '%s\n%s\n' "$s0" "$s1" | sort -u | wc -l)" -eq 2 ] || { echo "CHECK FAILED: shards do not split the grid"; exit 1; }
sweep --out "$j" >/dev/null 2>&1 && /usr/bin/python3 "$src/tools/sweep_maps.py" "$j" --out-dir "$out" >/dev/null || { echo "CHECK FAILED: maps"; exit 1; }
[ -s "$out/kick_map.png" ] || { echo "CHECK FAILED: no kick_map.png"; exit 1; }
echo "sweep ok"
]=] sh $<TARGET_FILE:kick_sim> ${PROJECT_SOURCE_DIR} ${_sweep_out})
  set_tests_properties(sweep_kick_resume_shard PROPERTIES LABELS sweep TIMEOUT 180
    PASS_REGULAR_EXPRESSION "sweep ok" FAIL_REGULAR_EXPRESSION "CHECK FAILED")
endif()

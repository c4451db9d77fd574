# Fault regression cases for kick_sim (issue 7), label "faults": plant faults the engine is not
# told about (30 ms actuator delay, seeded sensor noise, ±10 % link masses, a shifted torso CoM),
# a joint whose actuator stops following, a ball that vanishes from the request, and runs that
# really fall. Every case checks that the summary JSON and the per-tick CSV are complete and
# consistent, whatever the outcome, and then the outcome itself.
if(TARGET kick_sim)
  set(_faults_out ${CMAKE_CURRENT_BINARY_DIR}/kick_sim_faults)
  file(MAKE_DIRECTORY ${_faults_out})

  # the checker: check_run.py JSON CSV RC [expectations]
  file(WRITE ${_faults_out}/check_run.py [=[
import argparse, csv, json, math, sys

ap = argparse.ArgumentParser()
ap.add_argument("json"); ap.add_argument("csv"); ap.add_argument("rc", type=int)
ap.add_argument("--rc", dest="rcs", type=int, nargs="+", required=True, help="accepted exit codes")
ap.add_argument("--status", nargs="+", required=True, help="accepted summary status")
ap.add_argument("--kicked", type=float, help="the ball went at least this far [m]")
ap.add_argument("--max-dir-error", type=float, help="direction error at most [deg]")
ap.add_argument("--engine-reacted", nargs="+", help="one of these engine statuses appears in the log")
ap.add_argument("--before", type=float, default=0.0, help="... at least this long before the end [s]")
ap.add_argument("--safe-stance", action="store_true", help="ends on both feet, CoM centred")
ap.add_argument("--com-over", choices=["l", "r"], help="ends standing with the CoM over this sole")
ap.add_argument("--reason", help="the summary's reason contains this text")
a = ap.parse_args()

def fail(msg):
    print("CHECK FAILED: " + msg)
    sys.exit(1)

try:
    d = json.load(open(a.json))
except Exception as e:
    fail("summary is not valid JSON: %s" % e)
keys = ["status", "fell", "scenario", "kick_leg", "kick_mode", "phases", "kick_duration_s", "ball",
        "com_max_deviation_m", "zmp_max_outside_support_m", "pushes", "engine_tick_us", "mj_step_us",
        "ticks", "realtime_factor"]
missing = [k for k in keys if k not in d]
if missing: fail("summary lacks %s" % missing)
if d["status"] not in ("ok", "fell", "aborted", "error"): fail("status %r" % d["status"])
if (a.rc == 0) != (d["status"] == "ok"): fail("exit %d with status %s" % (a.rc, d["status"]))
if d["fell"] != (d["status"] == "fell"): fail("fell %s with status %s" % (d["fell"], d["status"]))

with open(a.csv, newline="") as f:
    rows = list(csv.reader(f))
if len(rows) < 2: fail("CSV has no data rows")
header, body = rows[0], rows[1:]
if len(body) != d["ticks"]: fail("CSV has %d rows, summary %d ticks" % (len(body), d["ticks"]))
col = {name: i for i, name in enumerate(header)}
for k, r in enumerate(body):
    if len(r) != len(header): fail("CSV row %d has %d fields, header %d" % (k, len(r), len(header)))
    if abs(float(r[col["t"]]) - 0.01 * k) > 1e-9: fail("CSV row %d has t = %s" % (k, r[col["t"]]))
    for name in header[3:]:
        v = float(r[col[name]])
        # the true ZMP is undefined (nan) while no robot geom touches the floor
        if not math.isfinite(v) and not name.startswith("zmp_true"):
            fail("CSV row %d: %s = %s" % (k, name, r[col[name]]))
end = 0.01 * d["ticks"]
ph = d["phases"]
if not ph or ph[0]["start_s"] != 0.0: fail("phases do not start at 0: %s" % ph)
for p, q in zip(ph, ph[1:]):
    if p["end_s"] != q["start_s"]: fail("phases not contiguous: %s" % ph)
if abs(ph[-1]["end_s"] - end) > 1e-9: fail("phases end at %s, the run at %s" % (ph[-1]["end_s"], end))

if a.rc not in a.rcs: fail("exit %d, expected one of %s (%s)" % (a.rc, a.rcs, d.get("reason", "")))
if d["status"] not in a.status: fail("status %s, expected %s (%s)" % (d["status"], a.status, d.get("reason", "")))
b = d["ball"]
if a.kicked is not None and not (b["touched"] and b["distance_m"] >= a.kicked):
    fail("ball touched %s, went %.3f m, expected >= %.2f m" % (b["touched"], b["distance_m"], a.kicked))
if a.max_dir_error is not None and not (b["direction_error_deg"] is not None and b["direction_error_deg"] <= a.max_dir_error):
    fail("direction error %s deg, expected <= %s" % (b["direction_error_deg"], a.max_dir_error))
reacted = None
if a.engine_reacted:
    for k, r in enumerate(body):
        if r[col["status"]] in a.engine_reacted:
            reacted = (0.01 * k, r[col["status"]], r[col["phase"]])
            break
    if reacted is None: fail("the engine never reported %s" % a.engine_reacted)
    if end - reacted[0] < a.before - 1e-9:
        fail("the engine reported %s only %.2f s before the end" % (reacted[1], end - reacted[0]))
if a.safe_stance:
    last = body[-1]
    feet = [float(last[col[c]]) for c in ("l_sole_z", "r_sole_z")]
    com = [float(last[col[c]]) for c in ("com_true_x", "com_true_y")]
    mid = [0.5 * (float(last[col["l_sole_" + c]]) + float(last[col["r_sole_" + c]])) for c in ("x", "y")]
    if max(feet) > 0.005: fail("a foot is still up at the end: sole z %s" % feet)
    if math.hypot(com[0] - mid[0], com[1] - mid[1]) > 0.03:
        fail("CoM %s is not centred between the feet %s at the end" % (com, mid))
if a.com_over:
    last = body[-1]
    com = [float(last[col[c]]) for c in ("com_true_x", "com_true_y")]
    sole = [float(last[col[a.com_over + "_sole_" + c]]) for c in ("x", "y")]
    if float(last[col[a.com_over + "_sole_z"]]) > 0.005: fail("the %s foot is not down at the end" % a.com_over)
    if math.hypot(com[0] - sole[0], com[1] - sole[1]) > 0.03:
        fail("CoM %s is not over the %s sole %s at the end" % (com, a.com_over, sole))
if a.reason is not None and a.reason not in d.get("reason", ""):
    fail("reason %r does not contain %r" % (d.get("reason", ""), a.reason))
print("ok: status %s, %d ticks, ball %.2f m (dir err %s), CoM dev %.3f m%s" % (
    d["status"], d["ticks"], b["distance_m"], b["direction_error_deg"], d["com_max_deviation_m"],
    "" if reacted is None else ", engine %s at %.2f s in %s" % (reacted[1], reacted[0], reacted[2])))
]=])

  # kick_sim_fault(NAME ARGS <kick_sim args> EXPECT <check_run.py expectations>)
  function(kick_sim_fault name)
    cmake_parse_arguments(PARSE_ARGV 1 F "" "" "ARGS;EXPECT")
    set(_json ${_faults_out}/${name}.json)
    set(_log ${_faults_out}/${name}.csv)
    add_test(NAME kick_sim_fault_${name}
      COMMAND /bin/sh -c [=[
bin=$1; dir=$2; json=$3; log=$4; shift 4
args=""; while [ "$1" != "--" ]; do args="$args $1"; shift; done; shift
rm -f "$json" "$log"
# shellcheck disable=SC2086
"$bin" $args --json "$json" --log "$log" 2>"$json.err"; rc=$?
cat "$json.err"
[ -s "$json" ] && [ -s "$log" ] || { echo "CHECK FAILED: exit $rc and a result file is missing"; exit 1; }
exec /usr/bin/python3 "$dir/check_run.py" "$json" "$log" "$rc" "$@"
]=] sh $<TARGET_FILE:kick_sim> ${_faults_out} ${_json} ${_log} ${F_ARGS} -- ${F_EXPECT})
    set_tests_properties(kick_sim_fault_${name} PROPERTIES LABELS "faults;sim" TIMEOUT 300
      PASS_REGULAR_EXPRESSION "ok: status" FAIL_REGULAR_EXPRESSION "CHECK FAILED")
  endfunction()

  set(_noise --noise-seed 7 --joint-noise 0.002 --imu-noise 0.005 --fsr-noise 1)
  set(_kick_ok --rc 0 --status ok --kicked 1.0 --max-dir-error 10)

  # the default kick survives each fault alone and all of them together
  kick_sim_fault(delay_30ms ARGS --delay-ticks 3 EXPECT ${_kick_ok})
  kick_sim_fault(noise ARGS ${_noise} EXPECT ${_kick_ok})
  # IMU angle noise 0.02 rad and gyro noise 0.02 rad/s, 5 seeds: no false fall (the estimator's
  # filtered capture point; the raw one declared falls in the swing back, issue 12)
  foreach(_seed 1 2 3 4 5)
    kick_sim_fault(imu_gyro_noise_seed${_seed} ARGS --noise-seed ${_seed} --imu-noise 0.02 --gyro-noise 0.02
                   EXPECT ${_kick_ok})
  endforeach()
  kick_sim_fault(mass_plus_10 ARGS --mass-error 0.1 EXPECT ${_kick_ok})
  kick_sim_fault(mass_minus_10 ARGS --mass-error -0.1 EXPECT ${_kick_ok})
  kick_sim_fault(com_shift_front_left ARGS --com-shift 0.05,0.05 EXPECT ${_kick_ok})
  kick_sim_fault(com_shift_back_right ARGS --com-shift -0.05,-0.05 EXPECT ${_kick_ok})
  kick_sim_fault(all_plus ARGS --delay-ticks 3 ${_noise} --mass-error 0.1 --com-shift 0.05,0.05 EXPECT ${_kick_ok})
  kick_sim_fault(all_minus ARGS --delay-ticks 3 ${_noise} --mass-error -0.1 --com-shift -0.05,-0.05
                 EXPECT ${_kick_ok})
  kick_sim_fault(all_left_leg ARGS --ball 0.17,0.05 --delay-ticks 3 ${_noise} --mass-error 0.1 --com-shift 0.05,-0.05
                 EXPECT ${_kick_ok})

  # the balance scenarios with every fault at once
  foreach(_sc stand lean_left lean_right lift_left lift_right)
    string(REPLACE "_" ";" _parts ${_sc})
    list(GET _parts 0 _scenario)
    set(_support)
    list(LENGTH _parts _n)
    if(_n GREATER 1)
      list(GET _parts 1 _side)
      set(_support --support ${_side})
    endif()
    kick_sim_fault(balance_${_sc} ARGS --scenario ${_scenario} ${_support} --duration 4 --delay-ticks 3 ${_noise}
                   --mass-error 0.1 --com-shift 0.05,0.05 EXPECT --rc 0 --status ok)
  endforeach()

  # the support knee (left, for the default right kick) goes limp in the lift phase: the robot
  # falls, and the engine switches to its protective pose before the plant's 45° fall rule ends
  # the run; the summary says "fell" and both files are complete.
  kick_sim_fault(broken_support_knee ARGS --broken-joint LKneePitch:0.6
                 EXPECT --rc 1 --status fell aborted --engine-reacted falling aborted)
  # the kicking knee goes limp in the lift phase: the engine sees the knee not following its
  # commands (JointFollowMonitor), aborts, lowers the foot and keeps the CoM over the healthy
  # left leg (the limp leg hangs a few mm to cm above the ground: unloaded, the knee stays bent);
  # the summary names the joint.
  kick_sim_fault(broken_kick_knee ARGS --broken-joint RKneePitch:0.6
                 EXPECT --rc 1 --status aborted --engine-reacted aborted --com-over l
                        --reason "joint RKneePitch stopped following")
  # the same while holding on one foot (lift scenario): aborted, still up (the limp leg, lowered,
  # touches the ground bent and pushes the robot 3 cm sideways, so no stance check here)
  kick_sim_fault(broken_lifted_knee_hold ARGS --scenario lift --support left --broken-joint RKneePitch:1 --duration 4
                 EXPECT --rc 1 --status aborted --engine-reacted aborted
                        --reason "joint RKneePitch stopped following")
  # the kicking hip pitch goes limp in the swing back: the leg drops, the robot cannot be held;
  # the engine reacts (capture point outside the support foot, or the joint check) before the fall
  kick_sim_fault(broken_kick_hip_pitch ARGS --broken-joint RHipPitch:0.8
                 EXPECT --rc 1 --status aborted fell --engine-reacted aborted falling)
  # a limp shoulder must not cost the robot: the arms' reaction drives the shoulders on one foot,
  # and whether the limp arm leaves its command by more than the monitor's arm threshold (0.3 rad,
  # the kick aborts) or not (the kick goes on) depends on how far the reaction moves it; either
  # way the robot ends up in a safe stance (at zmp_gain 0.6 it aborts, at 0.45 it kicks)
  kick_sim_fault(broken_shoulder ARGS --broken-joint LShoulderPitch:0.6
                 EXPECT --rc 0 1 --status ok aborted --safe-stance)
  # the ball vanishes (NaN in the request) before the kick: abort into a safe stance
  kick_sim_fault(ball_vanish_lift ARGS --ball-vanish 0.6
                 EXPECT --rc 1 --status aborted --engine-reacted aborted --safe-stance)
  kick_sim_fault(ball_vanish_lean ARGS --ball-vanish 0.2
                 EXPECT --rc 1 --status aborted --engine-reacted aborted --safe-stance)
  # from the start: the kick never begins, the robot keeps standing
  kick_sim_fault(ball_vanish_start ARGS --ball-vanish 0 --duration 2
                 EXPECT --rc 1 --status aborted --engine-reacted invalid_input --safe-stance)
  # runs that really fall: the IMU fall detection must fire before the plant ends the run
  kick_sim_fault(fall_push_on_one_foot ARGS --scenario lift --support left --push 1:0,-200:0.1 --duration 3
                 EXPECT --rc 1 --status fell --engine-reacted falling)
  kick_sim_fault(fall_push_during_kick ARGS --push 1.05:-250,0:0.1
                 EXPECT --rc 1 --status fell --engine-reacted falling)
endif()

# a push in each phase of the kick (tools/push_phases.py bisects the force of a 20 ms push to the
# left at mid-phase): every phase survives at least 20 N, 300 N topples the robot in every phase
# (the push is felt), no survived impulse exceeds twice kick_sim's capture-point bound, and the
# largest survived push moved the true CoM away from the unpushed kick's (issue 12's measures).
if(TARGET kick_sim)
  add_test(NAME kick_sim_fault_push_per_phase
    COMMAND /bin/sh -c [=[
/usr/bin/python3 "$1/tools/push_phases.py" --kick-sim "$0" --directions left --tol 20 --max-force 300 --json "$2/push_phases.json" || { echo "CHECK FAILED: push_phases exit $?"; exit 1; }
/usr/bin/python3 - "$2/push_phases.json" <<'PY' || echo "CHECK FAILED: results"
import json, sys
r = json.load(open(sys.argv[1]))["results"]
assert [x["phase"] for x in r] == ["lean", "lift", "swing_back", "kick", "return", "put_down", "center"], r
for x in r:
    assert x["max_survived_n"] >= 20, x
    assert x["toppled_n"] is not None, x
    assert x["max_survived_impulse_ns"] <= 2 * x["capture_point_bound_ns"], x
    assert abs(x["fraction_of_bound"] - x["max_survived_impulse_ns"] / x["capture_point_bound_ns"]) < 1e-9, x
    # the survived push moved the CoM away from the unpushed kick's, by less than a foot length
    assert 0.001 < x["push_effect_m"] < 0.3, x
    assert x["cop_min_margin_m"] is not None and x["capture_point_min_margin_m"] is not None, x
print("ok: status per phase " + ", ".join("%s %.0f N" % (x["phase"], x["max_survived_n"]) for x in r))
PY
]=] $<TARGET_FILE:kick_sim> ${PROJECT_SOURCE_DIR} ${_faults_out})
  set_tests_properties(kick_sim_fault_push_per_phase PROPERTIES LABELS "faults;sim" TIMEOUT 900
    PASS_REGULAR_EXPRESSION "ok: status per phase" FAIL_REGULAR_EXPRESSION "CHECK FAILED|Traceback")
endif()

# ctest cases for the kick_sim CLI (sim/kick_sim_main.cc, DESIGN §4): bad input exits with 2 and
# one stderr line naming the flag and leaves no result files; a stand run prints valid JSON with
# every DESIGN §4 key; identical arguments give an identical CSV and JSON (timing fields aside).
if(TARGET kick_sim)
  set(_kick_sim $<TARGET_FILE:kick_sim>)
  set(_cli_out ${CMAKE_CURRENT_BINARY_DIR}/kick_sim_cli)
  file(MAKE_DIRECTORY ${_cli_out})

  # bad input: exit status exactly 2 (a crash or exit 1 fails), exactly one stderr line matching
  # `pattern`, nothing on stdout, and neither the --json nor the --log file exists afterwards.
  function(kick_sim_bad_case name pattern)
    set(_json ${_cli_out}/bad_${name}.json)
    set(_log ${_cli_out}/bad_${name}.csv)
    add_test(NAME kick_sim_bad_${name}
      COMMAND /bin/sh -c [=[
bin=$1; json=$2; log=$3; shift 3
rm -f "$json" "$log"
"$bin" --json "$json" --log "$log" "$@" >stdout.$$ 2>stderr.$$; rc=$?
err=$(cat stderr.$$); out=$(cat stdout.$$); rm -f stdout.$$ stderr.$$
printf '%s\n' "$err"
[ "$rc" -eq 2 ] || { echo "CHECK FAILED: exit $rc, expected 2"; exit 1; }
[ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || { echo "CHECK FAILED: expected one stderr line"; exit 1; }
case "$err" in "kick_sim: "*"; accepted: "*) ;; *) echo "CHECK FAILED: not 'kick_sim: ...; accepted: ...'"; exit 1;; esac
[ -z "$out" ] || { echo "CHECK FAILED: stdout not empty"; exit 1; }
[ ! -e "$json" ] && [ ! -e "$log" ] || { echo "CHECK FAILED: a result file was left"; exit 1; }
]=] sh ${_kick_sim} ${_json} ${_log} ${ARGN})
    set_tests_properties(kick_sim_bad_${name} PROPERTIES LABELS sim TIMEOUT 60
      WORKING_DIRECTORY ${_cli_out}
      PASS_REGULAR_EXPRESSION "${pattern}" FAIL_REGULAR_EXPRESSION "CHECK FAILED")
  endfunction()

  kick_sim_bad_case(ball_malformed "--ball: 'abc'" --ball abc)
  kick_sim_bad_case(ball_nan "--ball: 'nan'" --ball 0.2,nan)
  kick_sim_bad_case(ball_inf "--ball: 'inf'" --ball inf,0)
  kick_sim_bad_case(ball_outside "--ball: .*outside the field.*10 m" --ball 10.5,0)
  kick_sim_bad_case(target_outside "--target: .*outside the field" --target 0,-11)
  kick_sim_bad_case(target_on_ball "--target: .*within 0.05 m of the ball" --ball 0.17,-0.05 --target 0.2,-0.05)
  kick_sim_bad_case(kick_mode "--kick: unknown value 'hard'.*auto\\|precise\\|strong" --kick hard)
  kick_sim_bad_case(leg "--leg: unknown value 'both'.*auto\\|left\\|right" --leg both)
  kick_sim_bad_case(scenario "--scenario: unknown value 'walk'.*kick\\|stand\\|lean\\|lift" --scenario walk)
  kick_sim_bad_case(support "--support: unknown value 'none'.*left\\|right" --scenario lean --support none)
  kick_sim_bad_case(push_force "--push: force .* 600 N is too large.*500 N" --push 1:600,0)
  kick_sim_bad_case(push_force_norm "--push: force .*too large" --push 1:400,400)
  kick_sim_bad_case(push_negative_time "--push: time '-1' is negative" --push=-1:10,0)
  kick_sim_bad_case(push_zero_duration "--push: duration '0' is out of range.*0 < DUR <= 1" --push 1:10,0:0)
  kick_sim_bad_case(push_long_duration "--push: duration '1.5' is out of range" --push 1:10,0:1.5)
  kick_sim_bad_case(push_malformed "--push: '1:10' is not T:FX,FY" --push 1:10)
  kick_sim_bad_case(push_nan "--push: 'nan'" --push 1:nan,0)
  kick_sim_bad_case(move_ball_outside "--move-ball: .*outside the field" --move-ball 1:0,12)
  kick_sim_bad_case(move_ball_malformed "--move-ball: .*not T:X,Y" --move-ball 1)
  kick_sim_bad_case(duration_negative "--duration: '-2' is out of range" --duration=-2)
  kick_sim_bad_case(duration_nan "--duration: 'nan'" --duration nan)
  kick_sim_bad_case(delay_ticks "--delay-ticks: '11' is out of range.*\\[0, 10\\]" --delay-ticks 11)
  kick_sim_bad_case(delay_ticks_fraction "--delay-ticks: '0.5' is not an integer" --delay-ticks 0.5)
  kick_sim_bad_case(noise_seed "--noise-seed: 'x'" --noise-seed x)
  kick_sim_bad_case(joint_noise "--joint-noise: '-0.1' is out of range" --joint-noise=-0.1)
  kick_sim_bad_case(imu_noise "--imu-noise: '0.5' is out of range" --imu-noise 0.5)
  kick_sim_bad_case(fsr_noise "--fsr-noise: 'inf'" --fsr-noise inf)
  kick_sim_bad_case(config_missing "--config: '/nonexistent/kick.yaml' is not a readable file" --config /nonexistent/kick.yaml)
  kick_sim_bad_case(config_invalid "--config: " --config ${PROJECT_SOURCE_DIR}/models/kick_scene.xml)
  kick_sim_bad_case(model_missing "--model: '/nonexistent/scene.xml'" --model /nonexistent/scene.xml)
  kick_sim_bad_case(model_invalid "--model: cannot load MuJoCo model" --model ${PROJECT_SOURCE_DIR}/CMakeLists.txt)
  kick_sim_bad_case(urdf_missing "--urdf: '/nonexistent/nao.urdf'" --urdf /nonexistent/nao.urdf)
  kick_sim_bad_case(urdf_invalid "--urdf: " --urdf ${PROJECT_SOURCE_DIR}/CMakeLists.txt)
  kick_sim_bad_case(unknown_flag "--bogus" --bogus 1)
  kick_sim_bad_case(missing_value "--ball" --ball)
  # the engine refuses the ball on the first tick: exit 2 and the CSV begun for it is removed
  kick_sim_bad_case(ball_unreachable "--ball: .*out of the kicking leg's reach" --ball 0.6,0)

  # output paths are checked before the run (these cases cannot also pass --json/--log files)
  add_test(NAME kick_sim_bad_json_dir
    COMMAND /bin/sh -c [=[
err=$("$0" --scenario stand --duration 0.1 --json /nonexistent/dir/run.json 2>&1 >/dev/null); rc=$?
printf '%s\n' "$err"
[ "$rc" -eq 2 ] || { echo "CHECK FAILED: exit $rc, expected 2"; exit 1; }
[ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || { echo "CHECK FAILED: expected one stderr line"; exit 1; }
]=] ${_kick_sim})
  set_tests_properties(kick_sim_bad_json_dir PROPERTIES LABELS sim TIMEOUT 60
    PASS_REGULAR_EXPRESSION "--json: directory '/nonexistent/dir' does not exist" FAIL_REGULAR_EXPRESSION "CHECK FAILED")

  # a stand run: exit 0 and a summary with every DESIGN §4 key, values of the right kind
  add_test(NAME kick_sim_stand_json
    COMMAND /bin/sh -c [=[
"$0" --scenario stand --duration 2 --push 1:20,0 --json - >"$1/stand.json"; rc=$?
[ "$rc" -eq 0 ] || { echo "CHECK FAILED: exit $rc, expected 0"; exit 1; }
/usr/bin/python3 - "$1/stand.json" <<'EOF' || { echo "CHECK FAILED: summary"; exit 1; }
import json, math, sys
d = json.load(open(sys.argv[1]))
keys = ["status", "fell", "scenario", "kick_leg", "kick_mode", "phases", "kick_duration_s", "ball",
        "com_max_deviation_m", "zmp_max_outside_support_m", "pushes", "engine_tick_us", "mj_step_us",
        "ticks", "realtime_factor"]
missing = [k for k in keys if k not in d]
assert not missing, missing
assert list(d)[:len(keys)] == keys, list(d)
ball = ["start", "final", "distance_m", "launch_speed_mps", "direction_deg", "target_direction_deg",
        "direction_error_deg", "touched"]
assert all(k in d["ball"] for k in ball), d["ball"]
assert d["status"] == "ok" and d["fell"] is False and d["scenario"] == "stand", d["status"]
assert d["ticks"] == 200, d["ticks"]
assert [p["name"] for p in d["phases"]] == ["stand"] and d["phases"][0]["end_s"] == 2.0, d["phases"]
assert d["kick_duration_s"] is None
assert d["ball"]["touched"] is False and d["ball"]["distance_m"] < 1e-3, d["ball"]
assert abs(d["ball"]["target_direction_deg"] - math.degrees(math.atan2(0.05, 2 - 0.17))) < 1e-9
p = d["pushes"]
assert len(p) == 1 and p[0]["t_s"] == 1 and p[0]["fx_n"] == 20 and p[0]["duration_s"] == 0.02, p
assert abs(p[0]["impulse_ns"] - 0.4) < 1e-12, p
assert p[0]["capture_point_bound_ns"] > p[0]["impulse_ns"], p
for k in ("median", "p99", "max"):
    assert d["engine_tick_us"][k] > 0, d["engine_tick_us"]
assert d["engine_tick_us"]["median"] <= d["engine_tick_us"]["p99"] <= d["engine_tick_us"]["max"]
assert d["mj_step_us"]["median"] > 0 and d["realtime_factor"] > 0
assert 0 <= d["com_max_deviation_m"] < 0.05 and d["zmp_max_outside_support_m"] >= 0
print("ok: rtf %.1f, engine tick median %.1f us, mj_step median %.1f us, CoM deviation %.4f m" % (
    d["realtime_factor"], d["engine_tick_us"]["median"], d["mj_step_us"]["median"], d["com_max_deviation_m"]))
EOF
]=] ${_kick_sim} ${_cli_out})
  set_tests_properties(kick_sim_stand_json PROPERTIES LABELS sim TIMEOUT 120
    PASS_REGULAR_EXPRESSION "ok: rtf" FAIL_REGULAR_EXPRESSION "CHECK FAILED")

  # --log -: the CSV on stdout, byte-identical to --log FILE of the same run (also for a run that
  # falls, exit 1), and no file named '-' or temporary file left behind
  add_test(NAME kick_sim_log_stdout
    COMMAND /bin/sh -c [=[
bin=$0; dir=$1; tmp=$dir/log_stdout_tmp; rm -rf "$tmp" "$dir/-"; mkdir -p "$tmp"; cd "$dir" || exit 1
for args in "--scenario stand --duration 0.5" "--scenario stand --duration 1 --push 0.2:300,0:0.2"; do
  TMPDIR=$tmp "$bin" $args --log - >log_stdout.csv 2>/dev/null; rc_a=$?
  "$bin" $args --log log_file.csv >/dev/null 2>&1; rc_b=$?
  [ "$rc_a" -eq "$rc_b" ] || { echo "CHECK FAILED: exit $rc_a with --log -, $rc_b with a file"; exit 1; }
  [ "$(head -c 9 log_stdout.csv)" = "t,phase,s" ] || { echo "CHECK FAILED: no CSV header on stdout"; exit 1; }
  cmp log_stdout.csv log_file.csv || { echo "CHECK FAILED: stdout CSV differs from the file ($args)"; exit 1; }
  echo "ok: $args: exit $rc_a, $(wc -l <log_stdout.csv) lines"
done
[ ! -e ./- ] || { echo "CHECK FAILED: a file named '-' was written"; exit 1; }
[ -z "$(ls -A "$tmp")" ] || { echo "CHECK FAILED: temporary file left: $(ls -A "$tmp")"; exit 1; }
]=] ${_kick_sim} ${_cli_out})
  set_tests_properties(kick_sim_log_stdout PROPERTIES LABELS sim TIMEOUT 120
    PASS_REGULAR_EXPRESSION "ok: .*exit 1" FAIL_REGULAR_EXPRESSION "CHECK FAILED")

  # determinism: a kick with noise, a push and a ball move, twice → byte-identical CSV, and the
  # same JSON apart from the wall-clock fields. The kick's outcome may be 0 or 1, never 2 or a crash.
  add_test(NAME kick_sim_deterministic
    COMMAND /bin/sh -c [=[
bin=$0; dir=$1
for run in a b; do
  "$bin" --duration 3 --push 1.2:15,10 --move-ball 0.4:0.18,-0.05 --noise-seed 3 --joint-noise 0.002 \
         --imu-noise 0.002 --fsr-noise 0.5 --log "$dir/det_$run.csv" --json "$dir/det_$run.json" 2>/dev/null
  rc=$?
  [ "$rc" -eq 0 ] || [ "$rc" -eq 1 ] || { echo "CHECK FAILED: exit $rc"; exit 1; }
done
cmp "$dir/det_a.csv" "$dir/det_b.csv" || { echo "CHECK FAILED: CSVs differ"; exit 1; }
/usr/bin/python3 - "$dir/det_a.json" "$dir/det_b.json" "$dir/det_a.csv" <<'EOF'
import csv, json, sys
timing = {"engine_tick_us", "mj_step_us", "realtime_factor", "wall_time_s"}
a, b = (json.load(open(p)) for p in sys.argv[1:3])
strip = lambda d: {k: v for k, v in d.items() if k not in timing}
assert strip(a) == strip(b), [k for k in a if a.get(k) != b.get(k)]
rows = list(csv.DictReader(open(sys.argv[3])))
assert len(rows) == a["ticks"] == 300, (len(rows), a["ticks"])
for col in ("t", "phase", "status", "com_true_z", "zmp_true_x", "cp3_z", "num_control_points", "RAnkleRoll"):
    assert col in rows[0], col
assert rows[-1]["t"] == "2.990", rows[-1]["t"]
print("ok: %d rows, status %s" % (len(rows), a["status"]))
EOF
]=] ${_kick_sim} ${_cli_out})
  set_tests_properties(kick_sim_deterministic PROPERTIES LABELS sim TIMEOUT 180
    PASS_REGULAR_EXPRESSION "ok: " FAIL_REGULAR_EXPRESSION "CHECK FAILED")
endif()

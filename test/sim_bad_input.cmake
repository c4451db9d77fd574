# More bad input for kick_sim (issue 7), on top of sim_kick_sim_cli.cmake: the fault flags, more
# malformed numbers and lists for every flag, and broken files for --model (MJCF: truncated,
# empty, binary, a scene without the robot, a non-finite timestep), --urdf and --config. Each case:
# exit status exactly 2, one stderr line "kick_sim: <flag>: <problem>; accepted: <range>" naming
# the flag, nothing on stdout, and no --json/--log file left behind.
if(TARGET kick_sim)
  set(_bad_out ${CMAKE_CURRENT_BINARY_DIR}/kick_sim_bad_input)
  file(MAKE_DIRECTORY ${_bad_out})

  function(kick_sim_bad_input name pattern)
    set(_json ${_bad_out}/${name}.json)
    set(_log ${_bad_out}/${name}.csv)
    add_test(NAME kick_sim_bad_input_${name}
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
]=] sh $<TARGET_FILE:kick_sim> ${_json} ${_log} ${ARGN})
    set_tests_properties(kick_sim_bad_input_${name} PROPERTIES LABELS sim TIMEOUT 60
      WORKING_DIRECTORY ${_bad_out}
      PASS_REGULAR_EXPRESSION "${pattern}" FAIL_REGULAR_EXPRESSION "CHECK FAILED")
  endfunction()

  # ---- the fault flags ----
  kick_sim_bad_input(mass_error_word "--mass-error: 'abc' is not a finite number" --mass-error abc)
  kick_sim_bad_input(mass_error_nan "--mass-error: 'nan'" --mass-error nan)
  kick_sim_bad_input(mass_error_high "--mass-error: '0.6' is out of range.*\\[-0.5, 0.5\\]" --mass-error 0.6)
  kick_sim_bad_input(mass_error_low "--mass-error: '-0.51' is out of range" --mass-error=-0.51)
  kick_sim_bad_input(mass_error_empty "--mass-error: 1 required TEXT missing" --mass-error=)
  kick_sim_bad_input(com_shift_far "--com-shift: '0.2,0' is out of range.*0.1 m" --com-shift 0.2,0)
  kick_sim_bad_input(com_shift_nan "--com-shift: 'nan'" --com-shift 0,nan)
  kick_sim_bad_input(com_shift_one "--com-shift: '0.01' is not X,Y" --com-shift 0.01)
  kick_sim_bad_input(com_shift_three "--com-shift: '0,0,0' is not X,Y" --com-shift 0,0,0)
  kick_sim_bad_input(broken_joint_unknown "--broken-joint: unknown joint 'LKnee'.*NAME:T" --broken-joint LKnee:1)
  kick_sim_bad_input(broken_joint_no_time "--broken-joint: 'RKneePitch' is not NAME:T" --broken-joint RKneePitch)
  kick_sim_bad_input(broken_joint_negative "--broken-joint: time '-1' is negative" --broken-joint=RKneePitch:-1)
  kick_sim_bad_input(broken_joint_nan "--broken-joint: 'nan'" --broken-joint RKneePitch:nan)
  kick_sim_bad_input(broken_joint_coupled "--broken-joint: RHipYawPitch has no actuator" --broken-joint RHipYawPitch:1)
  kick_sim_bad_input(broken_joint_empty_name "--broken-joint: unknown joint ''" --broken-joint :1)
  kick_sim_bad_input(ball_vanish_negative "--ball-vanish: time '-1' is negative" --ball-vanish=-1)
  kick_sim_bad_input(ball_vanish_inf "--ball-vanish: 'inf'" --ball-vanish inf)
  kick_sim_bad_input(ball_vanish_word "--ball-vanish: 'soon'" --ball-vanish soon)

  # ---- more malformed values for the other flags ----
  kick_sim_bad_input(ball_three "--ball: '0.17,-0.05,0' is not X,Y" --ball 0.17,-0.05,0)
  kick_sim_bad_input(ball_comma "--ball: ',' is not a finite number|--ball: '' is not a finite number" --ball ,)
  kick_sim_bad_input(ball_overflow "--ball: '1e400' is not a finite number" --ball 1e400,0)
  kick_sim_bad_input(ball_trailing "--ball: '0.2x'" --ball 0.2x,0)
  kick_sim_bad_input(ball_space "--ball: ' 0.2' is not a finite number" "--ball= 0.2,0")
  kick_sim_bad_input(target_half "--target: '' is not a finite number" --target 2,)
  kick_sim_bad_input(push_four_parts "--push: '1:10,0:0.02:5' is not T:FX,FY" --push 1:10,0:0.02:5)
  kick_sim_bad_input(push_colons "--push: .*is not" --push ::)
  kick_sim_bad_input(push_time_overflow "--push: '1e400'" --push 1e400:10,0)
  kick_sim_bad_input(push_force_overflow "--push: '1e400'" --push 1:1e400,0)
  kick_sim_bad_input(push_second_bad "--push: 'x' is not a finite number" --push 1:10,0 --push x:1,0)
  kick_sim_bad_input(move_ball_nan_time "--move-ball: 'nan'" --move-ball nan:0.2,0)
  kick_sim_bad_input(move_ball_nan_y "--move-ball: 'nan'" --move-ball 1:0.2,nan)
  kick_sim_bad_input(move_ball_negative "--move-ball: time '-1' is negative" --move-ball=-1:0.2,0)
  kick_sim_bad_input(kick_case "--kick: unknown value 'Precise'" --kick Precise)
  kick_sim_bad_input(kick_empty "--kick: unknown value ''|command line: " --kick=)
  kick_sim_bad_input(leg_case "--leg: unknown value 'LEFT'" --leg LEFT)
  kick_sim_bad_input(scenario_empty "--scenario: unknown value ''|command line: " --scenario=)
  kick_sim_bad_input(duration_zero "--duration: '0' is out of range" --duration 0)
  kick_sim_bad_input(duration_long "--duration: '601' is out of range.*600" --duration 601)
  kick_sim_bad_input(duration_inf "--duration: 'inf'" --duration inf)
  kick_sim_bad_input(duration_unit "--duration: '1s'" --duration 1s)
  kick_sim_bad_input(delay_negative "--delay-ticks: '-1' is out of range" --delay-ticks=-1)
  kick_sim_bad_input(delay_exponent "--delay-ticks: '1e1' is not an integer" --delay-ticks 1e1)
  kick_sim_bad_input(delay_trailing_space "--delay-ticks: '3 ' is not an integer" "--delay-ticks=3 ")
  kick_sim_bad_input(delay_empty "--delay-ticks: 1 required TEXT missing" --delay-ticks=)
  kick_sim_bad_input(seed_negative "--noise-seed: '-1' is out of range" --noise-seed=-1)
  kick_sim_bad_input(seed_too_big "--noise-seed: '4294967296' is out of range" --noise-seed 4294967296)
  kick_sim_bad_input(seed_huge "--noise-seed: '99999999999999999999' is not an integer" --noise-seed 99999999999999999999)
  kick_sim_bad_input(joint_noise_nan "--joint-noise: 'nan'" --joint-noise nan)
  kick_sim_bad_input(imu_noise_negative "--imu-noise: '-0.01' is out of range" --imu-noise=-0.01)
  kick_sim_bad_input(fsr_noise_high "--fsr-noise: '21' is out of range" --fsr-noise 21)
  kick_sim_bad_input(positional "command line: .*" stray)

  # ---- output paths (no --json/--log of the helper can be combined with these) ----
  add_test(NAME kick_sim_bad_input_json_empty
    COMMAND /bin/sh -c [=[
err=$("$0" --scenario stand --duration 0.1 --json= 2>&1 >/dev/null); rc=$?
printf '%s\n' "$err"; [ "$rc" -eq 2 ] || { echo "CHECK FAILED: exit $rc"; exit 1; }
]=] $<TARGET_FILE:kick_sim>)
  set_tests_properties(kick_sim_bad_input_json_empty PROPERTIES LABELS sim TIMEOUT 60
    PASS_REGULAR_EXPRESSION "kick_sim: --json: empty path; accepted" FAIL_REGULAR_EXPRESSION "CHECK FAILED")

  # --log - and --json - cannot both have stdout
  add_test(NAME kick_sim_bad_input_log_json_both_stdout
    COMMAND /bin/sh -c [=[
"$0" --scenario stand --duration 0.1 --json - --log - >stdout.$$ 2>stderr.$$; rc=$?
err=$(cat stderr.$$); out=$(cat stdout.$$); rm -f stdout.$$ stderr.$$
printf '%s\n' "$err"
[ "$rc" -eq 2 ] || { echo "CHECK FAILED: exit $rc, expected 2"; exit 1; }
[ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || { echo "CHECK FAILED: expected one stderr line"; exit 1; }
[ -z "$out" ] || { echo "CHECK FAILED: stdout not empty"; exit 1; }
[ ! -e ./- ] || { echo "CHECK FAILED: a file named '-' was written"; exit 1; }
]=] $<TARGET_FILE:kick_sim>)
  set_tests_properties(kick_sim_bad_input_log_json_both_stdout PROPERTIES LABELS sim TIMEOUT 60
    WORKING_DIRECTORY ${_bad_out}
    PASS_REGULAR_EXPRESSION "kick_sim: --log: '-' \\(stdout\\) is already taken by --json -; accepted: "
    FAIL_REGULAR_EXPRESSION "CHECK FAILED")

  # --log - refused mid-run (the engine refuses the ball on its first tick): exit 2, nothing on
  # stdout, and the temporary file the CSV was spooled to is gone
  add_test(NAME kick_sim_bad_input_log_stdout_unreachable
    COMMAND /bin/sh -c [=[
tmp=$1/log_stdout_tmp; rm -rf "$tmp"; mkdir -p "$tmp"
TMPDIR=$tmp "$0" --ball 0.6,0 --log - >stdout.$$ 2>stderr.$$; rc=$?
err=$(cat stderr.$$); out=$(cat stdout.$$); rm -f stdout.$$ stderr.$$
printf '%s\n' "$err"
[ "$rc" -eq 2 ] || { echo "CHECK FAILED: exit $rc, expected 2"; exit 1; }
[ -z "$out" ] || { echo "CHECK FAILED: stdout not empty"; exit 1; }
[ -z "$(ls -A "$tmp")" ] || { echo "CHECK FAILED: temporary file left: $(ls -A "$tmp")"; exit 1; }
[ ! -e ./- ] || { echo "CHECK FAILED: a file named '-' was written"; exit 1; }
]=] $<TARGET_FILE:kick_sim> ${_bad_out})
  set_tests_properties(kick_sim_bad_input_log_stdout_unreachable PROPERTIES LABELS sim TIMEOUT 60
    WORKING_DIRECTORY ${_bad_out}
    PASS_REGULAR_EXPRESSION "kick_sim: --ball: .*out of the kicking leg's reach" FAIL_REGULAR_EXPRESSION "CHECK FAILED")

  # ---- broken files, made at configure time from the real ones ----
  file(READ ${PROJECT_SOURCE_DIR}/models/kick_scene.xml _scene)
  string(LENGTH "${_scene}" _scene_len)
  math(EXPR _half "${_scene_len} / 2")
  string(SUBSTRING "${_scene}" 0 ${_half} _scene_half)
  file(WRITE ${_bad_out}/scene_truncated.xml "${_scene_half}")
  file(WRITE ${_bad_out}/scene_empty.xml "")
  string(ASCII 1 127 60 38 62 34 255 _junk_unit)
  string(REPEAT "${_junk_unit}" 200 _junk)
  file(WRITE ${_bad_out}/scene_binary.xml "${_junk}")
  file(WRITE ${_bad_out}/scene_no_robot.xml
       "<mujoco><worldbody><body name='box'><freejoint/><geom size='0.1'/></body></worldbody></mujoco>\n")
  string(REPLACE "timestep=\"0.002\"" "timestep=\"nan\"" _scene_nan "${_scene}")
  file(WRITE ${_bad_out}/scene_nan_timestep.xml "${_scene_nan}")
  string(REPLACE "name=\"RKneePitch\" joint=\"RKneePitch\"" "name=\"RKneeMotor\" joint=\"RKneePitch\"" _scene_act "${_scene}")
  file(WRITE ${_bad_out}/scene_no_actuator.xml "${_scene_act}")
  # non-finite / out-of-range numbers the plant reads or MuJoCo integrates with (kp="nan" used to
  # load and blow up in the first mj_step: exit 1)
  function(kick_sim_bad_scene name from to)
    string(FIND "${_scene}" "${from}" _at)
    if(_at LESS 0)
      message(FATAL_ERROR "sim_bad_input.cmake: '${from}' is not in models/kick_scene.xml")
    endif()
    string(REPLACE "${from}" "${to}" _text "${_scene}")
    file(WRITE ${_bad_out}/scene_${name}.xml "${_text}")
  endfunction()
  kick_sim_bad_scene(nan_kp "<position kp=\"150\"/>" "<position kp=\"nan\"/>")
  kick_sim_bad_scene(negative_kp "<position kp=\"30\"/>" "<position kp=\"-30\"/>")
  kick_sim_bad_scene(inf_timestep "timestep=\"0.002\"" "timestep=\"inf\"")
  kick_sim_bad_scene(nan_damping "damping=\"1.084\"" "damping=\"nan\"")
  kick_sim_bad_scene(inf_armature "armature=\"0.045\"" "armature=\"inf\"")
  kick_sim_bad_scene(nan_forcerange "forcerange=\"-8.505 8.505\"" "forcerange=\"-8.505 nan\"")
  kick_sim_bad_scene(nan_fsr_site "<site name=\"LFsrFL\" pos=\"0.07025" "<site name=\"LFsrFL\" pos=\"nan")
  kick_sim_bad_scene(nan_ball_radius "<geom name=\"ball\" type=\"sphere\" size=\"0.05\""
                     "<geom name=\"ball\" type=\"sphere\" size=\"nan\"")
  kick_sim_bad_scene(nan_foot_size "size=\"0.08 0.045 0.0175\"" "size=\"0.08 nan 0.0175\"")
  kick_sim_bad_scene(nan_gravity "gravity=\"0 0 -9.81\"" "gravity=\"0 0 nan\"")
  file(READ ${PROJECT_SOURCE_DIR}/models/nao.urdf _urdf)
  string(LENGTH "${_urdf}" _urdf_len)
  math(EXPR _urdf_cut "${_urdf_len} * 2 / 3")
  string(SUBSTRING "${_urdf}" 0 ${_urdf_cut} _urdf_part)
  file(WRITE ${_bad_out}/nao_truncated.urdf "${_urdf_part}")
  file(WRITE ${_bad_out}/config_truncated.yaml "stance: {torso_height_m: 0.3\nphases: [")
  file(WRITE ${_bad_out}/config_out_of_range.yaml "dt_s: 5\n")
  file(WRITE ${_bad_out}/config_nan.yaml "preview: {q: .nan}\n")

  kick_sim_bad_input(model_truncated "--model: cannot load MuJoCo model" --model ${_bad_out}/scene_truncated.xml)
  kick_sim_bad_input(model_empty "--model: cannot load MuJoCo model" --model ${_bad_out}/scene_empty.xml)
  kick_sim_bad_input(model_binary "--model: cannot load MuJoCo model" --model ${_bad_out}/scene_binary.xml)
  kick_sim_bad_input(model_no_robot "--model: scene has no body 'torso'" --model ${_bad_out}/scene_no_robot.xml)
  kick_sim_bad_input(model_nan_timestep "--model: .*timestep" --model ${_bad_out}/scene_nan_timestep.xml)
  kick_sim_bad_input(model_no_actuator "--model: scene has no actuator 'RKneePitch'" --model ${_bad_out}/scene_no_actuator.xml)
  kick_sim_bad_input(model_nan_kp "--model: '.*scene_nan_kp.xml': actuator 'LHipYawPitch' kp \\(gainprm\\[0\\]\\) = nan; accepted: .*finite kp > 0"
                     --model ${_bad_out}/scene_nan_kp.xml)
  kick_sim_bad_input(model_negative_kp "--model: .*actuator 'LShoulderPitch' kp \\(gainprm\\[0\\]\\) = -30; accepted: .*finite kp > 0"
                     --model ${_bad_out}/scene_negative_kp.xml)
  kick_sim_bad_input(model_inf_timestep "--model: '.*scene_inf_timestep.xml': option timestep = inf s; accepted: a timestep > 0 s"
                     --model ${_bad_out}/scene_inf_timestep.xml)
  kick_sim_bad_input(model_nan_damping "--model: .*dof_damping of joint 'LHipYawPitch' .* = nan; accepted: finite numbers"
                     --model ${_bad_out}/scene_nan_damping.xml)
  kick_sim_bad_input(model_inf_armature "--model: .*dof_armature of joint .* = inf; accepted: finite numbers"
                     --model ${_bad_out}/scene_inf_armature.xml)
  kick_sim_bad_input(model_nan_forcerange "--model: .*actuator_forcerange of actuator '.*' \\(row [0-9]+, column 1\\) = nan"
                     --model ${_bad_out}/scene_nan_forcerange.xml)
  kick_sim_bad_input(model_nan_fsr_site "--model: .*site_pos of site 'LFsrFL' \\(row [0-9]+, column 0\\) = nan"
                     --model ${_bad_out}/scene_nan_fsr_site.xml)
  kick_sim_bad_input(model_nan_ball_radius "--model: .*geom 'ball' radius \\(size\\[0\\]\\) = nan m; accepted: .*radius > 0 m"
                     --model ${_bad_out}/scene_nan_ball_radius.xml)
  kick_sim_bad_input(model_nan_foot_size "--model: .*geom 'l_foot' size\\[1\\] = nan m; accepted: box feet"
                     --model ${_bad_out}/scene_nan_foot_size.xml)
  kick_sim_bad_input(model_nan_gravity "--model: .*option gravity\\[2\\] = nan; accepted: finite numbers"
                     --model ${_bad_out}/scene_nan_gravity.xml)
  kick_sim_bad_input(model_directory "--model: .* is not a readable file" --model ${_bad_out})
  kick_sim_bad_input(urdf_truncated "--urdf: .*nao_truncated.urdf" --urdf ${_bad_out}/nao_truncated.urdf)
  kick_sim_bad_input(urdf_scene "--urdf: " --urdf ${PROJECT_SOURCE_DIR}/models/kick_scene.xml)
  kick_sim_bad_input(config_truncated "--config: .*not valid YAML" --config ${_bad_out}/config_truncated.yaml)
  kick_sim_bad_input(config_out_of_range "--config: .*dt_s = 5.*accepted" --config ${_bad_out}/config_out_of_range.yaml)
  kick_sim_bad_input(config_nan "--config: .*q = nan" --config ${_bad_out}/config_nan.yaml)
  kick_sim_bad_input(config_directory "--config: .* is not a readable file" --config ${_bad_out})
endif()

# ctest cases for the kick_sim CLI (sim/kick_sim_main.cc, README, "kick_sim"; issue 7).
# Bad input (label bad_input): every flag with malformed, non-finite and out-of-range values, the
# fault flags, output paths, and broken --model (truncated, empty, binary, no robot, missing
# actuator, a non-finite or out-of-range number), --urdf and --config files. Each case: exit
# status exactly 2 (a crash or exit 1 fails), one stderr line "kick_sim: <flag>: <problem>;
# accepted: <range>" matching the case's pattern, nothing on stdout, and no --json/--log file (nor
# a temporary file of --log -) left behind.
# Good input: a stand run prints valid JSON with every summary key of the README; --log - gives the same CSV on
# stdout as --log FILE; identical arguments give an identical CSV and JSON (timing fields aside).
if(TARGET kick_sim)
  set(_kick_sim $<TARGET_FILE:kick_sim>)
  set(_cli_out ${CMAKE_CURRENT_BINARY_DIR}/kick_sim_cli)
  file(MAKE_DIRECTORY ${_cli_out})
  set_property(GLOBAL PROPERTY NAOKICK_KICK_SIM_BAD_CASES "")

  # kick_sim_bad_case(name pattern args...): kick_sim --json F --log F args... must fail as above.
  # kick_sim_bad_output(name pattern args...): the same without the helper's --json/--log (for
  # cases about the output paths themselves).
  function(_kick_sim_bad_test name pattern with_outputs)
    get_property(_seen GLOBAL PROPERTY NAOKICK_KICK_SIM_BAD_CASES)
    if(name IN_LIST _seen)
      message(FATAL_ERROR "sim_kick_sim_cli.cmake: kick_sim_bad_${name} is registered twice")
    endif()
    set_property(GLOBAL APPEND PROPERTY NAOKICK_KICK_SIM_BAD_CASES ${name})
    add_test(NAME kick_sim_bad_${name}
      COMMAND /bin/sh -c [=[
bin=$1; name=$2; with_outputs=$3; shift 3
json=bad_$name.json; log=bad_$name.csv; tmp=bad_$name.tmp
rm -rf "$json" "$log" "$tmp" ./-; mkdir "$tmp"
if [ "$with_outputs" = 1 ]; then set -- --json "$json" --log "$log" "$@"; fi
TMPDIR=$PWD/$tmp "$bin" "$@" >stdout.$$ 2>stderr.$$; rc=$?
err=$(cat stderr.$$); out=$(cat stdout.$$); rm -f stdout.$$ stderr.$$
left=$(ls -A "$tmp"); rmdir "$tmp" 2>/dev/null
printf '%s\n' "$err"
[ "$rc" -eq 2 ] || { echo "CHECK FAILED: exit $rc, expected 2"; exit 1; }
[ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || { echo "CHECK FAILED: expected one stderr line"; exit 1; }
case "$err" in "kick_sim: "*"; accepted: "*) ;; *) echo "CHECK FAILED: not 'kick_sim: ...; accepted: ...'"; exit 1;; esac
[ -z "$out" ] || { echo "CHECK FAILED: stdout not empty"; exit 1; }
[ ! -e "$json" ] && [ ! -e "$log" ] && [ ! -e ./- ] || { echo "CHECK FAILED: a result file was left"; exit 1; }
[ -z "$left" ] || { echo "CHECK FAILED: a temporary file was left: $left"; exit 1; }
]=] sh ${_kick_sim} ${name} ${with_outputs} ${ARGN})
    set_tests_properties(kick_sim_bad_${name} PROPERTIES LABELS "sim;bad_input" TIMEOUT 60
      WORKING_DIRECTORY ${_cli_out}
      PASS_REGULAR_EXPRESSION "${pattern}" FAIL_REGULAR_EXPRESSION "CHECK FAILED")
  endfunction()
  function(kick_sim_bad_case name pattern)
    _kick_sim_bad_test(${name} "${pattern}" 1 ${ARGN})
  endfunction()
  function(kick_sim_bad_output name pattern)
    _kick_sim_bad_test(${name} "${pattern}" 0 ${ARGN})
  endfunction()

  # ---- the ablations configure the engine: refused when it runs in another process ----
  kick_sim_bad_case(no_feedback_with_lcm "--no-feedback: configures the engine.*naokick_bridge.*feedback_enabled"
                    --no-feedback --lcm memq://)
  kick_sim_bad_case(no_preview_with_lcm "--no-preview: configures the engine.*preview_enabled" --no-preview --lcm memq://)
  kick_sim_bad_case(no_arms_with_lcm "--no-arms: configures the engine.*arms_enabled" --no-arms --lcm memq://)
  kick_sim_bad_case(lcm_period_range "--lcm-period: '2' is out of range; accepted: a number in \\[0, 1\\] s"
                    --lcm-period 2 --lcm memq://)
  kick_sim_bad_case(distance_model_with_lcm "--distance-model: configures the engine.*naokick_bridge"
                    --distance-model ${PROJECT_SOURCE_DIR}/config/default.yaml --lcm memq://)
  kick_sim_bad_case(distance_model_missing "--distance-model: distance model '/nonexistent/d.yaml'"
                    --distance-model /nonexistent/d.yaml)
  kick_sim_bad_case(distance_model_not_a_model "--distance-model: .*dt_s is not a known key"
                    --distance-model ${PROJECT_SOURCE_DIR}/config/default.yaml)
  kick_sim_bad_case(regions_with_lcm "--regions: configures the engine.*naokick_bridge --regions"
                    --regions ${PROJECT_SOURCE_DIR}/models/kick_regions.yaml --lcm memq://)
  kick_sim_bad_case(regions_missing "--regions: region table '/nonexistent/r.yaml'.*accepted: a region table"
                    --regions /nonexistent/r.yaml)
  kick_sim_bad_case(regions_not_a_table "--regions: .*precise.0..back_m"
                    --regions ${PROJECT_SOURCE_DIR}/test/config/regions_bad_entry.yaml)

  # ---- positions, choices, pushes, numbers ----
  # issue 13: a rolling start, a later request, the perceived ball
  kick_sim_bad_case(ball_velocity_one "--ball-velocity: '0.1' is not VX,VY; accepted: .*3 m/s" --ball-velocity 0.1)
  kick_sim_bad_case(ball_velocity_high "--ball-velocity: '0,4' is out of range; accepted: .*<= 3 m/s" --ball-velocity 0,4)
  kick_sim_bad_case(ball_velocity_nan "--ball-velocity: 'nan' is not a finite number" --ball-velocity nan,0)
  kick_sim_bad_case(request_at_negative "--request-at: '-1' is out of range; accepted: a number in \\[0, 600\\] s" --request-at=-1)
  kick_sim_bad_case(request_at_word "--request-at: 'soon' is not a finite number" --request-at soon)
  kick_sim_bad_case(ball_latency_high "--ball-latency: '101' is out of range; accepted: an integer in \\[0, 100\\]" --ball-latency 101)
  kick_sim_bad_case(ball_latency_negative "--ball-latency: '-1' is out of range" --ball-latency=-1)
  kick_sim_bad_case(ball_latency_fraction "--ball-latency: '1.5' is not an integer" --ball-latency 1.5)
  kick_sim_bad_case(ball_noise_high "--ball-noise: '0.2' is out of range; accepted: a number in \\[0, 0.1\\] m" --ball-noise 0.2)
  kick_sim_bad_case(ball_noise_negative "--ball-noise: '-0.01' is out of range" --ball-noise=-0.01)
  kick_sim_bad_case(ball_noise_inf "--ball-noise: 'inf' is not a finite number" --ball-noise inf)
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
  kick_sim_bad_case(ball_on_foot "--ball: .*refused: the ball touches a foot" --ball 0.05,-0.05)
  kick_sim_bad_case(ball_feet_too_close "--ball: .*refused: the kicking foot would pass too close to the support foot.*the nearest ball for this kick .target moved with it. is 0.166[0-9]*,-0.043[0-9]*, 5 mm away"
                    --ball 0.17,-0.04 --target 2.17,-0.04)
  # the ball in front of the left foot, kicked 65° to the left: the right foot's inside (the only
  # face the foot yaw turns there) would pass too close to the left foot; refused with the nearest
  # ball for the same kick (experiment_cross_kick kicks from there)
  kick_sim_bad_case(cross_kick_feet_too_close "--ball: .*refused: the kicking foot would pass too close to the support foot.*the nearest ball for this kick .target moved with it. is 0.152[0-9]*,-0.017[0-9]*, 70 mm away"
                    --ball 0.17,0.05 --target 1.0,1.8)
  # the ball beside the left foot's outside, kicked 30° to the left with the toe: turning the foot
  # on the swing back swept its toe into the ball, which went 98° off; refused, with the nearest
  # ball for the same kick (0.7° off from there)
  kick_sim_bad_case(ball_in_swing_path "--ball: .*refused: the kicking foot would push the ball while swinging back.*the nearest ball for this kick .target moved with it. is 0.043[0-9]*,0.163[0-9]*, 5 mm away"
                    --ball 0.04,0.16 --target 1.7721,1.16)

  # ---- the fault flags ----
  kick_sim_bad_case(mass_error_word "--mass-error: 'abc' is not a finite number" --mass-error abc)
  kick_sim_bad_case(mass_error_nan "--mass-error: 'nan'" --mass-error nan)
  kick_sim_bad_case(mass_error_high "--mass-error: '0.6' is out of range.*\\[-0.5, 0.5\\]" --mass-error 0.6)
  kick_sim_bad_case(mass_error_low "--mass-error: '-0.51' is out of range" --mass-error=-0.51)
  kick_sim_bad_case(mass_error_empty "--mass-error: 1 required TEXT missing" --mass-error=)
  kick_sim_bad_case(com_shift_far "--com-shift: '0.2,0' is out of range.*0.1 m" --com-shift 0.2,0)
  kick_sim_bad_case(com_shift_nan "--com-shift: 'nan'" --com-shift 0,nan)
  kick_sim_bad_case(com_shift_one "--com-shift: '0.01' is not X,Y" --com-shift 0.01)
  kick_sim_bad_case(com_shift_three "--com-shift: '0,0,0' is not X,Y" --com-shift 0,0,0)
  kick_sim_bad_case(broken_joint_unknown "--broken-joint: unknown joint 'LKnee'.*NAME:T" --broken-joint LKnee:1)
  kick_sim_bad_case(broken_joint_no_time "--broken-joint: 'RKneePitch' is not NAME:T" --broken-joint RKneePitch)
  kick_sim_bad_case(broken_joint_negative "--broken-joint: time '-1' is negative" --broken-joint=RKneePitch:-1)
  kick_sim_bad_case(broken_joint_nan "--broken-joint: 'nan'" --broken-joint RKneePitch:nan)
  kick_sim_bad_case(broken_joint_coupled "--broken-joint: RHipYawPitch has no actuator" --broken-joint RHipYawPitch:1)
  kick_sim_bad_case(broken_joint_empty_name "--broken-joint: unknown joint ''" --broken-joint :1)
  kick_sim_bad_case(ball_vanish_negative "--ball-vanish: time '-1' is negative" --ball-vanish=-1)
  kick_sim_bad_case(ball_vanish_inf "--ball-vanish: 'inf'" --ball-vanish inf)
  kick_sim_bad_case(ball_vanish_word "--ball-vanish: 'soon'" --ball-vanish soon)

  # ---- more malformed values for the other flags ----
  kick_sim_bad_case(ball_three "--ball: '0.17,-0.05,0' is not X,Y" --ball 0.17,-0.05,0)
  kick_sim_bad_case(ball_comma "--ball: ',' is not a finite number|--ball: '' is not a finite number" --ball ,)
  kick_sim_bad_case(ball_overflow "--ball: '1e400' is not a finite number" --ball 1e400,0)
  kick_sim_bad_case(ball_trailing "--ball: '0.2x'" --ball 0.2x,0)
  kick_sim_bad_case(ball_space "--ball: ' 0.2' is not a finite number" "--ball= 0.2,0")
  kick_sim_bad_case(target_half "--target: '' is not a finite number" --target 2,)
  kick_sim_bad_case(push_four_parts "--push: '1:10,0:0.02:5' is not T:FX,FY" --push 1:10,0:0.02:5)
  kick_sim_bad_case(push_colons "--push: .*is not" --push ::)
  kick_sim_bad_case(push_time_overflow "--push: '1e400'" --push 1e400:10,0)
  kick_sim_bad_case(push_force_overflow "--push: '1e400'" --push 1:1e400,0)
  kick_sim_bad_case(push_second_bad "--push: 'x' is not a finite number" --push 1:10,0 --push x:1,0)
  kick_sim_bad_case(move_ball_nan_time "--move-ball: 'nan'" --move-ball nan:0.2,0)
  kick_sim_bad_case(move_ball_nan_y "--move-ball: 'nan'" --move-ball 1:0.2,nan)
  kick_sim_bad_case(move_ball_negative "--move-ball: time '-1' is negative" --move-ball=-1:0.2,0)
  kick_sim_bad_case(kick_case "--kick: unknown value 'Precise'" --kick Precise)
  kick_sim_bad_case(kick_empty "--kick: unknown value ''|command line: " --kick=)
  kick_sim_bad_case(leg_case "--leg: unknown value 'LEFT'" --leg LEFT)
  kick_sim_bad_case(scenario_empty "--scenario: unknown value ''|command line: " --scenario=)
  kick_sim_bad_case(duration_zero "--duration: '0' is out of range" --duration 0)
  kick_sim_bad_case(duration_long "--duration: '601' is out of range.*600" --duration 601)
  kick_sim_bad_case(duration_inf "--duration: 'inf'" --duration inf)
  kick_sim_bad_case(duration_unit "--duration: '1s'" --duration 1s)
  kick_sim_bad_case(delay_negative "--delay-ticks: '-1' is out of range" --delay-ticks=-1)
  kick_sim_bad_case(delay_exponent "--delay-ticks: '1e1' is not an integer" --delay-ticks 1e1)
  kick_sim_bad_case(delay_trailing_space "--delay-ticks: '3 ' is not an integer" "--delay-ticks=3 ")
  kick_sim_bad_case(delay_empty "--delay-ticks: 1 required TEXT missing" --delay-ticks=)
  kick_sim_bad_case(seed_negative "--noise-seed: '-1' is out of range" --noise-seed=-1)
  kick_sim_bad_case(seed_too_big "--noise-seed: '4294967296' is out of range" --noise-seed 4294967296)
  kick_sim_bad_case(seed_huge "--noise-seed: '99999999999999999999' is not an integer" --noise-seed 99999999999999999999)
  kick_sim_bad_case(joint_noise_nan "--joint-noise: 'nan'" --joint-noise nan)
  kick_sim_bad_case(imu_noise_negative "--imu-noise: '-0.01' is out of range" --imu-noise=-0.01)
  kick_sim_bad_case(fsr_noise_high "--fsr-noise: '21' is out of range" --fsr-noise 21)
  kick_sim_bad_case(positional "command line: .*" stray)

  # ---- plant realism and ablation flags (issue 12) ----
  kick_sim_bad_case(gyro_noise_negative "--gyro-noise: '-0.1' is out of range.*\\[0, 1\\] rad/s" --gyro-noise=-0.1)
  kick_sim_bad_case(gyro_noise_high "--gyro-noise: '2' is out of range" --gyro-noise 2)
  kick_sim_bad_case(gyro_noise_nan "--gyro-noise: 'nan' is not a finite number" --gyro-noise nan)
  kick_sim_bad_case(gyro_noise_empty "--gyro-noise: 1 required TEXT missing" --gyro-noise=)
  kick_sim_bad_case(gyro_bias_two "--gyro-bias: '0.1,0' is not X,Y,Z.*1 rad/s" --gyro-bias 0.1,0)
  kick_sim_bad_case(gyro_bias_four "--gyro-bias: '0,0,0,0' is not X,Y,Z" --gyro-bias 0,0,0,0)
  kick_sim_bad_case(gyro_bias_nan "--gyro-bias: 'nan' is not a finite number" --gyro-bias 0,nan,0)
  kick_sim_bad_case(gyro_bias_high "--gyro-bias: '0,0,-1.5' is out of range.*<= 1 rad/s" --gyro-bias 0,0,-1.5)
  kick_sim_bad_case(gyro_bias_word "--gyro-bias: 'x' is not a finite number" --gyro-bias x,0,0)
  kick_sim_bad_case(kp_scale_low "--actuator-kp-scale: '0.1' is out of range.*\\[0.2, 5\\]" --actuator-kp-scale 0.1)
  kick_sim_bad_case(kp_scale_high "--actuator-kp-scale: '5.5' is out of range.*\\[0.2, 5\\]" --actuator-kp-scale 5.5)
  kick_sim_bad_case(kp_scale_zero "--actuator-kp-scale: '0' is out of range" --actuator-kp-scale 0)
  kick_sim_bad_case(kp_scale_negative "--actuator-kp-scale: '-1' is out of range" --actuator-kp-scale=-1)
  kick_sim_bad_case(kp_scale_nan "--actuator-kp-scale: 'nan' is not a finite number" --actuator-kp-scale nan)
  kick_sim_bad_case(kp_scale_word "--actuator-kp-scale: 'stiff' is not a finite number" --actuator-kp-scale stiff)
  kick_sim_bad_case(no_feedback_value "command line: " --no-feedback yes)

  # ---- output paths, checked before the run ----
  kick_sim_bad_output(json_dir "--json: directory '/nonexistent/dir' does not exist"
                      --scenario stand --duration 0.1 --json /nonexistent/dir/run.json)
  kick_sim_bad_output(json_empty "kick_sim: --json: empty path; accepted" --scenario stand --duration 0.1 --json=)
  # --log - and --json - cannot both have stdout
  kick_sim_bad_output(log_json_both_stdout "kick_sim: --log: '-' \\(stdout\\) is already taken by --json -; accepted: "
                      --scenario stand --duration 0.1 --json - --log -)
  # --log - refused mid-run (the engine refuses the ball on its first tick): nothing on stdout and
  # the temporary file the CSV was spooled to is gone
  kick_sim_bad_output(log_stdout_unreachable "kick_sim: --ball: .*out of the kicking leg's reach" --ball 0.6,0 --log -)

  # ---- broken files, made at configure time from the real ones ----
  file(READ ${PROJECT_SOURCE_DIR}/models/kick_scene.xml _scene)
  string(LENGTH "${_scene}" _scene_len)
  math(EXPR _half "${_scene_len} / 2")
  string(SUBSTRING "${_scene}" 0 ${_half} _scene_half)
  file(WRITE ${_cli_out}/scene_truncated.xml "${_scene_half}")
  file(WRITE ${_cli_out}/scene_empty.xml "")
  string(ASCII 1 127 60 38 62 34 255 _junk_unit)
  string(REPEAT "${_junk_unit}" 200 _junk)
  file(WRITE ${_cli_out}/scene_binary.xml "${_junk}")
  file(WRITE ${_cli_out}/scene_no_robot.xml
       "<mujoco><worldbody><body name='box'><freejoint/><geom size='0.1'/></body></worldbody></mujoco>\n")
  string(REPLACE "timestep=\"0.002\"" "timestep=\"nan\"" _scene_nan "${_scene}")
  file(WRITE ${_cli_out}/scene_nan_timestep.xml "${_scene_nan}")
  string(REPLACE "name=\"RKneePitch\" joint=\"RKneePitch\"" "name=\"RKneeMotor\" joint=\"RKneePitch\"" _scene_act "${_scene}")
  file(WRITE ${_cli_out}/scene_no_actuator.xml "${_scene_act}")
  # non-finite / out-of-range numbers the plant reads or MuJoCo integrates with (kp="nan" used to
  # load and blow up in the first mj_step: exit 1)
  function(kick_sim_bad_scene name from to)
    string(FIND "${_scene}" "${from}" _at)
    if(_at LESS 0)
      message(FATAL_ERROR "sim_kick_sim_cli.cmake: '${from}' is not in models/kick_scene.xml")
    endif()
    string(REPLACE "${from}" "${to}" _text "${_scene}")
    file(WRITE ${_cli_out}/scene_${name}.xml "${_text}")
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
  file(WRITE ${_cli_out}/nao_truncated.urdf "${_urdf_part}")
  file(WRITE ${_cli_out}/config_truncated.yaml "stance: {torso_height_m: 0.3\nphases: [")
  file(WRITE ${_cli_out}/config_out_of_range.yaml "dt_s: 5\n")
  file(WRITE ${_cli_out}/config_nan.yaml "preview: {q: .nan}\n")
  file(WRITE ${_cli_out}/config_feedback_word.yaml "balance: {feedback_enabled: maybe}\n")

  kick_sim_bad_case(model_truncated "--model: cannot load MuJoCo model" --model ${_cli_out}/scene_truncated.xml)
  kick_sim_bad_case(model_empty "--model: cannot load MuJoCo model" --model ${_cli_out}/scene_empty.xml)
  kick_sim_bad_case(model_binary "--model: cannot load MuJoCo model" --model ${_cli_out}/scene_binary.xml)
  kick_sim_bad_case(model_no_robot "--model: scene has no body 'torso'" --model ${_cli_out}/scene_no_robot.xml)
  kick_sim_bad_case(model_nan_timestep "--model: .*timestep" --model ${_cli_out}/scene_nan_timestep.xml)
  kick_sim_bad_case(model_no_actuator "--model: scene has no actuator 'RKneePitch'" --model ${_cli_out}/scene_no_actuator.xml)
  kick_sim_bad_case(model_nan_kp "--model: '.*scene_nan_kp.xml': actuator 'LHipYawPitch' kp \\(gainprm\\[0\\]\\) = nan; accepted: .*finite kp > 0"
                     --model ${_cli_out}/scene_nan_kp.xml)
  kick_sim_bad_case(model_negative_kp "--model: .*actuator 'LShoulderPitch' kp \\(gainprm\\[0\\]\\) = -30; accepted: .*finite kp > 0"
                     --model ${_cli_out}/scene_negative_kp.xml)
  kick_sim_bad_case(model_inf_timestep "--model: '.*scene_inf_timestep.xml': option timestep = inf s; accepted: a timestep > 0 s"
                     --model ${_cli_out}/scene_inf_timestep.xml)
  kick_sim_bad_case(model_nan_damping "--model: .*dof_damping of joint 'LHipYawPitch' .* = nan; accepted: finite numbers"
                     --model ${_cli_out}/scene_nan_damping.xml)
  kick_sim_bad_case(model_inf_armature "--model: .*dof_armature of joint .* = inf; accepted: finite numbers"
                     --model ${_cli_out}/scene_inf_armature.xml)
  kick_sim_bad_case(model_nan_forcerange "--model: .*actuator_forcerange of actuator '.*' \\(row [0-9]+, column 1\\) = nan"
                     --model ${_cli_out}/scene_nan_forcerange.xml)
  kick_sim_bad_case(model_nan_fsr_site "--model: .*site_pos of site 'LFsrFL' \\(row [0-9]+, column 0\\) = nan"
                     --model ${_cli_out}/scene_nan_fsr_site.xml)
  kick_sim_bad_case(model_nan_ball_radius "--model: .*geom 'ball' radius \\(size\\[0\\]\\) = nan m; accepted: .*radius > 0 m"
                     --model ${_cli_out}/scene_nan_ball_radius.xml)
  kick_sim_bad_case(model_nan_foot_size "--model: .*geom 'l_foot' size\\[1\\] = nan m; accepted: box feet"
                     --model ${_cli_out}/scene_nan_foot_size.xml)
  kick_sim_bad_case(model_nan_gravity "--model: .*option gravity\\[2\\] = nan; accepted: finite numbers"
                     --model ${_cli_out}/scene_nan_gravity.xml)
  kick_sim_bad_case(model_directory "--model: .* is not a readable file" --model ${_cli_out})
  kick_sim_bad_case(urdf_truncated "--urdf: .*nao_truncated.urdf" --urdf ${_cli_out}/nao_truncated.urdf)
  kick_sim_bad_case(urdf_scene "--urdf: " --urdf ${PROJECT_SOURCE_DIR}/models/kick_scene.xml)
  kick_sim_bad_case(config_truncated "--config: .*not valid YAML" --config ${_cli_out}/config_truncated.yaml)
  kick_sim_bad_case(config_out_of_range "--config: .*dt_s = 5.*accepted" --config ${_cli_out}/config_out_of_range.yaml)
  kick_sim_bad_case(config_nan "--config: .*q = nan" --config ${_cli_out}/config_nan.yaml)
  kick_sim_bad_case(config_directory "--config: .* is not a readable file" --config ${_cli_out})
  kick_sim_bad_case(config_feedback_word "--config: .*balance.feedback_enabled" --config ${_cli_out}/config_feedback_word.yaml)

  # a stand run: exit 0 and a summary with every summary key of the README, values of the right kind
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

  # the balance measures of issue 12 (sim/run_summary.h), on runs whose answer is known:
  # - standing, no push: the true CoP well inside the feet, the capture point too; the CoM barely
  #   moves from its start;
  # - 20 N and 60 N side pushes: the deviation is counted from the push, grows with the force (the
  #   impulse triples, the deviation more than doubles) and the capture-point margin shrinks;
  # - the default kick: deviation from the lean start (it includes the CoM's planned shift over the
  #   support foot, about 5 cm), margins per phase that add up to the run's ticks, a CoP never
  #   outside the soles, the post-put-down ticks counted;
  # - the flags and the YAML key are echoed: --no-feedback, --no-preview, --no-arms,
  #   --actuator-kp-scale, --gyro-noise, --gyro-bias, balance.feedback_enabled: false.
  file(WRITE ${_cli_out}/config_no_feedback.yaml "balance: {feedback_enabled: false}\n")
  add_test(NAME kick_sim_balance_measures
    COMMAND /bin/sh -c [=[
bin=$0; dir=$1
run() { out=$1; shift; "$bin" "$@" --json "$dir/$out" 2>/dev/null; echo $? >"$dir/$out.rc"; }
run bm_stand.json --scenario stand --duration 2
run bm_push20.json --scenario stand --duration 2.5 --push 1:0,20
run bm_push60.json --scenario stand --duration 2.5 --push 1:0,60
run bm_kick.json
run bm_echo.json --scenario stand --duration 0.3 --no-feedback --no-preview --no-arms --actuator-kp-scale 2 \
    --gyro-noise 0.01 --gyro-bias 0.01,-0.02,0.03
run bm_yaml.json --scenario stand --duration 0.3 --config "$dir/config_no_feedback.yaml"
/usr/bin/python3 - "$dir" <<'EOF' || { echo "CHECK FAILED: measures"; exit 1; }
import json, os, sys
dir = sys.argv[1]
def load(name):
    rc = int(open(os.path.join(dir, name + ".rc")).read())
    assert rc == 0, (name, rc)
    return json.load(open(os.path.join(dir, name)))
new_keys = ["com_deviation_from", "com_deviation_from_s", "com_max_tracking_error_m", "cop_min_margin_m",
            "capture_point_min_margin_m", "post_kick_ticks", "post_kick_edge_ticks", "ablations",
            "actuator_kp_scale", "gyro_noise_rad_s", "gyro_bias_rad_s", "one_foot_com_max_deviation_m"]
stand, p20, p60, kick = (load(n) for n in ("bm_stand.json", "bm_push20.json", "bm_push60.json", "bm_kick.json"))
for d in (stand, p20, p60, kick):
    missing = [k for k in new_keys if k not in d]
    assert not missing, missing
    assert d["ablations"] == {"preview_enabled": True, "feedback_enabled": True, "arms_enabled": True}, d["ablations"]
    assert d["actuator_kp_scale"] == 1 and d["gyro_noise_rad_s"] == 0 and d["gyro_bias_rad_s"] == [0, 0, 0]
    assert sum(p["ticks"] for p in d["phases"]) == d["ticks"], d["phases"]
    for p in d["phases"]:
        assert 0 <= p["sole_edge_ticks"] <= p["contact_ticks"] <= p["ticks"], p
        # the CoP is a mean of contact points on the soles: never outside their hull
        assert p["cop_min_margin_m"] is None or p["cop_min_margin_m"] > -1e-6, p
# standing still
assert stand["com_deviation_from"] == "start" and stand["com_deviation_from_s"] == 0
assert stand["com_max_deviation_m"] < 0.003, stand["com_max_deviation_m"]
assert 0.02 < stand["cop_min_margin_m"] < 0.11, stand["cop_min_margin_m"]
assert 0.02 < stand["capture_point_min_margin_m"] < 0.11, stand["capture_point_min_margin_m"]
assert stand["post_kick_ticks"] == 0 and stand["post_kick_edge_ticks"] == 0
# pushes: measured from the push, more force more deviation and less capture margin
for d in (p20, p60):
    assert d["com_deviation_from"] == "push" and d["com_deviation_from_s"] == 1.0, d["com_deviation_from_s"]
d20, d60 = p20["com_max_deviation_m"], p60["com_max_deviation_m"]
assert 0.0005 < d20 and d60 > 2 * d20, (d20, d60)
assert p60["capture_point_min_margin_m"] < p20["capture_point_min_margin_m"] - 0.02, (
    p20["capture_point_min_margin_m"], p60["capture_point_min_margin_m"])
assert p20["cop_min_margin_m"] > 0.01, p20["cop_min_margin_m"]
# the default kick
assert kick["com_deviation_from"] == "kick", kick["com_deviation_from"]
lean = [p for p in kick["phases"] if p["name"] == "lean"][0]
assert kick["com_deviation_from_s"] == lean["start_s"]
assert 0.03 < kick["com_max_deviation_m"] < 0.12, kick["com_max_deviation_m"]
names = [p["name"] for p in kick["phases"]]
i = names.index("put_down")
after = sum(p["ticks"] for p in kick["phases"][i + 1:])
assert kick["post_kick_ticks"] == after and after >= 200, (kick["post_kick_ticks"], after)
assert kick["post_kick_edge_ticks"] == sum(p["sole_edge_ticks"] for p in kick["phases"][i + 1:])
assert 0 <= kick["post_kick_edge_ticks"] <= kick["post_kick_ticks"]
assert all(p["cop_min_margin_m"] is not None for p in kick["phases"])
# on one foot the CoM sways by some mm, less than its planned shift over the support foot
assert 0.002 < kick["one_foot_com_max_deviation_m"] < kick["com_max_deviation_m"], kick["one_foot_com_max_deviation_m"]
assert stand["one_foot_com_max_deviation_m"] is None
# echo
e = load("bm_echo.json")
assert e["ablations"] == {"preview_enabled": False, "feedback_enabled": False, "arms_enabled": False}, e["ablations"]
assert e["actuator_kp_scale"] == 2 and e["gyro_noise_rad_s"] == 0.01 and e["gyro_bias_rad_s"] == [0.01, -0.02, 0.03], e
y = load("bm_yaml.json")
assert y["ablations"]["feedback_enabled"] is False and y["ablations"]["preview_enabled"] is True, y["ablations"]
print("ok: stand cop %.4f cp %.4f; push 20 N dev %.4f cp %.4f, 60 N dev %.4f cp %.4f; kick dev %.4f, post-kick edge %d/%d" % (
    stand["cop_min_margin_m"], stand["capture_point_min_margin_m"], d20, p20["capture_point_min_margin_m"], d60,
    p60["capture_point_min_margin_m"], kick["com_max_deviation_m"], kick["post_kick_edge_ticks"], kick["post_kick_ticks"]))
EOF
]=] ${_kick_sim} ${_cli_out})
  set_tests_properties(kick_sim_balance_measures PROPERTIES LABELS sim TIMEOUT 180
    PASS_REGULAR_EXPRESSION "ok: stand" FAIL_REGULAR_EXPRESSION "CHECK FAILED")
endif()

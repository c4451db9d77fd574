# naokick_lola (issue 14). lola_closed_loop_kick: kick_sim --lola + naokick_lola --kick reach the
# in-process ball within 1 cm; lola_sigterm: SIGTERM ramps the stiffness down and exits 0 (both in
# test/lola_closed_loop.sh). lola_bad_*: bad command-line input is one stderr line
# "naokick_lola: <flag>: <problem>; accepted: <range>", exit 2, nothing on stdout;
# kick_sim_lola_*: the same for kick_sim's --lola and a config dt_s the plant cannot tick at.
# lola_lcm_link_test: naokick_lola --lcm's link on memq:// (a skip without LCM)
if(TARGET lola_lcm_link_test AND TARGET naokick_lola_lcm)
  target_link_libraries(lola_lcm_link_test PRIVATE naokick_lola_lcm)
  target_compile_definitions(lola_lcm_link_test PRIVATE NAOKICK_HAVE_LCM)
endif()

# lola_process_test: naokick_lola as a process against a scripted LoLA in the test
if(TARGET lola_process_test AND TARGET naokick_lola)
  add_dependencies(lola_process_test naokick_lola)
  target_compile_definitions(lola_process_test PRIVATE NAOKICK_LOLA_BIN="$<TARGET_FILE:naokick_lola>")
endif()

# lola_lcm_cross_process: naokick_lola --lcm with a host (test/lola_request_pub.cc) in a private
# network namespace, driving kick_sim --lola (test/lola_lcm_cross_process.sh)
if(TARGET naokick_lola AND TARGET kick_sim AND TARGET naokick_lola_lcm)
  add_executable(lola_request_pub ${CMAKE_CURRENT_SOURCE_DIR}/lola_request_pub.cc)
  target_link_libraries(lola_request_pub PRIVATE naokick_bridge_core)
  naokick_warnings(lola_request_pub)
  add_test(NAME lola_lcm_cross_process
    COMMAND /bin/sh ${CMAKE_CURRENT_SOURCE_DIR}/lola_lcm_cross_process.sh $<TARGET_FILE:kick_sim>
            $<TARGET_FILE:naokick_lola> $<TARGET_FILE:lola_request_pub> ${PROJECT_SOURCE_DIR}/config/lola.yaml
            ${CMAKE_CURRENT_BINARY_DIR}/lola_lcm_cross_process)
  set_tests_properties(lola_lcm_cross_process PROPERTIES LABELS "lola;lcm;sim" TIMEOUT 120 SKIP_RETURN_CODE 77
    FAIL_REGULAR_EXPRESSION "CHECK FAILED" PASS_REGULAR_EXPRESSION "lola_lcm_cross_process: passed")
endif()

if(TARGET naokick_lola AND TARGET kick_sim)
  set(_lola_out ${CMAKE_CURRENT_BINARY_DIR}/lola_closed_loop)
  file(MAKE_DIRECTORY ${_lola_out})
  foreach(_mode kick sigterm)
    add_test(NAME lola_closed_loop_${_mode}
      COMMAND /bin/sh ${CMAKE_CURRENT_SOURCE_DIR}/lola_closed_loop.sh ${_mode} $<TARGET_FILE:kick_sim>
              $<TARGET_FILE:naokick_lola> ${PROJECT_SOURCE_DIR}/config/lola.yaml ${_lola_out})
    set_tests_properties(lola_closed_loop_${_mode} PROPERTIES LABELS "lola;sim" TIMEOUT 120
      FAIL_REGULAR_EXPRESSION "CHECK FAILED" PASS_REGULAR_EXPRESSION "lola_closed_loop ${_mode}: passed")
  endforeach()
endif()

# _lola_bad_test(name target pattern args...): `target args...` must exit 2 with one stderr line
# "<target>: <flag>: ...; accepted: ..." matching `pattern`, and nothing on stdout.
function(_lola_bad_test name target pattern)
  add_test(NAME ${name}
    COMMAND /bin/sh -c [=[
bin=$1; prog=$2; shift 2
"$bin" "$@" >stdout.$$ 2>stderr.$$; rc=$?
err=$(cat stderr.$$); out=$(cat stdout.$$); rm -f stdout.$$ stderr.$$
printf '%s\n' "$err"
[ "$rc" -eq 2 ] || { echo "CHECK FAILED: exit $rc, expected 2"; exit 1; }
[ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || { echo "CHECK FAILED: expected one stderr line"; exit 1; }
case "$err" in "$prog: "*"; accepted: "*) ;; *) echo "CHECK FAILED: not '$prog: ...; accepted: ...'"; exit 1;; esac
[ -z "$out" ] || { echo "CHECK FAILED: stdout not empty"; exit 1; }
]=] sh $<TARGET_FILE:${target}> ${target} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "lola;bad_input" TIMEOUT 30
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PASS_REGULAR_EXPRESSION "${pattern}" FAIL_REGULAR_EXPRESSION "CHECK FAILED")
endfunction()

if(TARGET kick_sim AND TARGET naokick_lola_core)
  _lola_bad_test(kick_sim_lola_with_lcm kick_sim "--lola: cannot be combined with --lcm"
                 --lola /tmp/naokick_never --lcm memq://)
  _lola_bad_test(kick_sim_lola_not_a_socket kick_sim "--lola: '${PROJECT_SOURCE_DIR}/config/lola.yaml' exists and is not a socket"
                 --lola ${PROJECT_SOURCE_DIR}/config/lola.yaml)
  _lola_bad_test(kick_sim_lola_bad_dt kick_sim "--config: dt_s: tick 0.015 s is not 1..50 model timesteps of 0.002 s"
                 --config ${CMAKE_CURRENT_SOURCE_DIR}/lola_dt015.yaml)
endif()

if(TARGET naokick_lola)
  function(lola_bad_case name pattern)
    _lola_bad_test(lola_bad_${name} naokick_lola "${pattern}" ${ARGN})
  endfunction()
  lola_bad_case(ball_nan "--ball: 'nan,0' is not X,Y" --kick --ball nan,0)
  lola_bad_case(ball_outside "--ball: .*accepted: X,Y finite with \\|X\\|, \\|Y\\| <= 10 m" --ball 11,0)
  lola_bad_case(target_on_ball "--target: .*within 0.05 m of the ball" --kick --ball 0.17,-0.05 --target 0.18,-0.05)
  lola_bad_case(mode "--mode: unknown value 'hard'; accepted: auto\\|precise\\|strong" --mode hard)
  lola_bad_case(leg "--leg: unknown value 'both'; accepted: auto\\|left\\|right" --leg both)
  lola_bad_case(ramp_in "--ramp-in: 20 is out of range; accepted: \\[0, 10\\] s" --ramp-in 20)
  lola_bad_case(ramp_out_nan "--ramp-out: nan is out of range" --ramp-out nan)
  lola_bad_case(unknown_flag "command line: .*--walk" --walk)
  lola_bad_case(config_missing "--config: '/nonexistent.yaml' cannot be read" --config /nonexistent.yaml)
  lola_bad_case(config_dt "--config: dt_s = 0.01 s .*accepted: dt_s: 0.012" --config ${PROJECT_SOURCE_DIR}/config/default.yaml)
  lola_bad_case(no_lola "--socket: cannot connect: '/nonexistent/robocup'.*accepted: the socket LoLA"
                --socket /nonexistent/robocup --connect-timeout 0.1)
  lola_bad_case(socket_path_long "--socket: cannot connect: .* is not a socket path"
                --socket /tmp/${_long_name}aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa
                --connect-timeout 0)
  if(TARGET naokick_bridge_core)
    lola_bad_case(kick_with_lcm "--kick: cannot be combined with --lcm" --kick --lcm memq://)
  endif()
endif()

# a distance calibration that cannot be read: exit 2, one line naming the flag
if(TARGET naokick_lola)
  naokick_cli_bad_case(naokick_lola_bad_distance_model "naokick_lola: --distance-model: distance model '/nonexistent/d.yaml'"
                       $<TARGET_FILE:naokick_lola> --distance-model /nonexistent/d.yaml)
  naokick_cli_bad_case(naokick_lola_bad_regions "naokick_lola: --regions: region table '/nonexistent/r.yaml'"
                       $<TARGET_FILE:naokick_lola> --regions /nonexistent/r.yaml)
endif()

# naokick_experiment(NAME CHECKS <check_run.py checks> ARGS <kick_sim args>): a closed-loop
# regression case, kick_sim's summary checked by tools/check_run.py (label "experiments").
include_guard(GLOBAL)

function(naokick_experiment name)
  cmake_parse_arguments(E "" "" "CHECKS;ARGS" ${ARGN})
  add_test(NAME experiment_${name}
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/check_run.py $<TARGET_FILE:kick_sim> ${E_CHECKS} -- ${E_ARGS})
  set_tests_properties(experiment_${name} PROPERTIES LABELS "sim;experiments" TIMEOUT 120)
endfunction()

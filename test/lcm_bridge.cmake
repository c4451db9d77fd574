# LCM bridge tests (issue 5). The unit test lcm_bridge_test (memq://) links the bridge core;
# lcm_cross_process runs naokick_bridge and kick_sim --lcm as two processes in a private network
# namespace and compares the outcome with the in-process run; lcm_logger records such a run and
# decodes the log with the generated Python types.
if(TARGET lcm_bridge_test AND TARGET naokick_bridge_core)
  target_link_libraries(lcm_bridge_test PRIVATE naokick_bridge_core)
  target_compile_definitions(lcm_bridge_test PRIVATE NAOKICK_HAVE_LCM)
endif()

if(TARGET naokick_bridge AND TARGET kick_sim)
  set(_lcm_out ${CMAKE_CURRENT_BINARY_DIR}/lcm_cross_process)
  file(MAKE_DIRECTORY ${_lcm_out})
  add_test(NAME lcm_cross_process
    COMMAND /bin/sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_cross_process.sh
            $<TARGET_FILE:naokick_bridge> $<TARGET_FILE:kick_sim> ${_lcm_out} ${NAOKICK_LCM_PYTHON_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/lcm_log_decode.py)
  set_tests_properties(lcm_cross_process PROPERTIES LABELS "lcm;sim" TIMEOUT 300 SKIP_RETURN_CODE 77
    FAIL_REGULAR_EXPRESSION "CHECK FAILED" RESOURCE_LOCK lcm_netns)
endif()

# lcm_bad_input_test drives the LCM bridge (bridge/lcm_bridge.h) on memq://: it needs the bridge
# core; without LCM (NAOKICK_BUILD_LCM=OFF) the test compiles to a skip.
if(TARGET lcm_bad_input_test AND TARGET naokick_bridge_core)
  target_link_libraries(lcm_bad_input_test PRIVATE naokick_bridge_core)
  target_compile_definitions(lcm_bad_input_test PRIVATE NAOKICK_HAVE_LCM)
endif()

# naokick_bridge: a distance calibration that cannot be read: exit 2, one line naming the flag
if(TARGET naokick_bridge)
  naokick_cli_bad_case(naokick_bridge_bad_distance_model "naokick_bridge: --distance-model: distance model '/nonexistent/d.yaml'"
                       $<TARGET_FILE:naokick_bridge> --distance-model /nonexistent/d.yaml)
  naokick_cli_bad_case(naokick_bridge_bad_regions "naokick_bridge: --regions: region table '/nonexistent/r.yaml'"
                       $<TARGET_FILE:naokick_bridge> --regions /nonexistent/r.yaml)
endif()

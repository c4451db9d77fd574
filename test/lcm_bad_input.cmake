# lcm_bad_input_test drives the LCM bridge (bridge/lcm_bridge.h) on memq://: it needs the bridge
# core; without LCM (NAOKICK_BUILD_LCM=OFF) the test compiles to a skip.
if(TARGET lcm_bad_input_test AND TARGET naokick_bridge_core)
  target_link_libraries(lcm_bad_input_test PRIVATE naokick_bridge_core)
  target_compile_definitions(lcm_bad_input_test PRIVATE NAOKICK_HAVE_LCM)
endif()

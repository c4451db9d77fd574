# lcm_bridge_alloc_test (issue 7): LcmBridge's per-message path allocates nothing after warm-up.
# It links the bridge core; without LCM (NAOKICK_BUILD_LCM=OFF) it compiles to a skip.
if(TARGET lcm_bridge_alloc_test AND TARGET naokick_bridge_core)
  target_link_libraries(lcm_bridge_alloc_test PRIVATE naokick_bridge_core)
  target_compile_definitions(lcm_bridge_alloc_test PRIVATE NAOKICK_HAVE_LCM)
endif()

# Google Benchmark binaries (Debian's libbenchmark-dev): the engine's per-tick cost over a full
# kick and its construction (model load + Riccati solves). Run: build/bench/engine_bench
add_executable(engine_bench engine_bench.cc)
target_link_libraries(engine_bench PRIVATE naokick benchmark::benchmark)
target_compile_definitions(engine_bench PRIVATE NAOKICK_MODEL_DIR="${NAOKICK_MODEL_DIR}")
naokick_warnings(engine_bench)

# Closed loop (plant + engine): ticks per second and realtime factor of kick_sim's loop, plus one
# mj_step alone. Needs the MuJoCo plant (NAOKICK_BUILD_SIM). Run: build/bench/closed_loop_bench
if(TARGET naokick_plant)
  add_executable(closed_loop_bench closed_loop_bench.cc)
  target_link_libraries(closed_loop_bench PRIVATE naokick_plant benchmark::benchmark)
  naokick_warnings(closed_loop_bench)
endif()

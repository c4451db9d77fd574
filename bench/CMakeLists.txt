# Google Benchmark binaries (Debian's libbenchmark-dev): the engine's per-tick cost over a full
# kick and its construction (model load + Riccati solves). Run: build/bench/engine_bench
add_executable(engine_bench engine_bench.cc)
target_link_libraries(engine_bench PRIVATE naokick benchmark::benchmark)
target_compile_definitions(engine_bench PRIVATE NAOKICK_MODEL_DIR="${NAOKICK_MODEL_DIR}")
naokick_warnings(engine_bench)

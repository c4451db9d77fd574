cmake_minimum_required(VERSION 3.25)
project(naokick VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Dynamic omnidirectional kick engine for the NAO humanoid")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NAOKICK_BUILD_TESTS "Build the ctest suite" ON)
option(NAOKICK_BUILD_SIM "Build kick_sim (needs MuJoCo 2.2)" ON)
option(NAOKICK_BUILD_LCM "Build the LCM bridge (needs LCM 1.3)" ON)
option(NAOKICK_BUILD_LOLA "Build naokick_lola, the engine on a real NAO V6 over LoLA (needs msgpack-c++ 4)" ON)
option(NAOKICK_BUILD_BENCHMARKS "Build Google Benchmark binaries" ON)
option(NAOKICK_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(NAOKICK_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only; instruments the whole build)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
# before the subdirectories: src/ uses CMAKE_INSTALL_INCLUDEDIR in its INSTALL_INTERFACE.
include(GNUInstallDirs)
include(NaokickDependencies)
include(NaokickWarnings)

if(NAOKICK_SANITIZE)
  # -fno-sanitize=vptr: UBSan's dynamic-type check rejects every callback of Debian's LCM 1.3.1
  # (lcm-cpp-impl.hpp:108, LCMMHUntypedSubscription::cb_func, "possibly invalid vptr"), a header we
  # cannot change; all other UBSan checks stay on and fatal.
  # -O1 (after the build type's -O3, so it wins), the level ASan is documented for: CI's sanitizer
  # stage (build and tests of the whole suite) took 531 s instead of 807 s on the 2-core machine,
  # its tests 134 s instead of 125 s.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

if(NAOKICK_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "naokick: NAOKICK_BUILD_FUZZERS needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}. "
                        "Configure a separate build dir with CXX=clang++ (Debian: clang, libclang-rt-14-dev).")
  endif()
  # coverage for libFuzzer plus ASan/UBSan in every target, so a finding anywhere is caught.
  # Edge counters only: the comparison tracing of -fsanitize=fuzzer-no-link (trace-cmp) took 60 %
  # of a Tick in the engine's numeric loops and guides nothing useful on doubles.
  add_compile_options(-fsanitize=address,undefined -fsanitize-coverage=inline-8bit-counters,pc-table
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

set(NAOKICK_MODEL_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models")

add_subdirectory(src)

# command-line helpers shared by kick_sim and naokick_bridge (header only, not installed)
add_library(naokick_cli INTERFACE)
target_include_directories(naokick_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/cli)

if(NAOKICK_BUILD_LCM)
  add_subdirectory(bridge)
endif()

if(NAOKICK_BUILD_LOLA)
  add_subdirectory(lola)
endif()

if(NAOKICK_BUILD_SIM)
  add_subdirectory(sim)
endif()

if(NAOKICK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

if(NAOKICK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# fuzz targets: libFuzzer binaries with NAOKICK_BUILD_FUZZERS, else seed-corpus replays in ctest
if(NAOKICK_BUILD_FUZZERS OR NAOKICK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(fuzz)
endif()

# ---- install and export: find_package(naokick) + naokick::naokick --------------------------
include(CMakePackageConfigHelpers)
install(DIRECTORY include/naokick DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES models/nao.urdf models/kick_regions.yaml models/kick_distance.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/naokick/models)
install(TARGETS naokick EXPORT naokickTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT naokickTargets NAMESPACE naokick::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/naokick)
configure_package_config_file(cmake/naokickConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/naokickConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/naokick)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/naokickConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/naokickConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/naokickConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/naokick)

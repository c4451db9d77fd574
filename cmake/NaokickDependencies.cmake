# Every dependency comes from a Debian 12 package. A missing one stops configuration with a
# message naming the package and the command that installs it (tools/setup.sh does it for you).
function(naokick_require found pkg)
  if(NOT ${found})
    message(FATAL_ERROR "naokick: missing dependency '${pkg}'. Install it with:\n"
                        "  sudo apt-get install -y ${pkg}\n"
                        "or run tools/setup.sh, which installs everything naokick needs.")
  endif()
endfunction()

find_package(Eigen3 3.3 QUIET NO_MODULE)
naokick_require(Eigen3_FOUND libeigen3-dev)
find_package(urdfdom QUIET)
naokick_require(urdfdom_FOUND liburdfdom-dev)
find_package(yaml-cpp QUIET)
naokick_require(yaml-cpp_FOUND libyaml-cpp-dev)
find_package(CLI11 QUIET)
naokick_require(CLI11_FOUND libcli11-dev)

if(NAOKICK_BUILD_SIM)
  find_package(mujoco 2.2 QUIET)
  naokick_require(mujoco_FOUND libmujoco-dev)
  find_package(nlohmann_json 3 QUIET)
  naokick_require(nlohmann_json_FOUND nlohmann-json3-dev)
endif()

if(NAOKICK_BUILD_LCM)
  # lcm.pc requires glib's .pc files; link -llcm through an imported target instead.
  find_library(NAOKICK_LCM_LIBRARY lcm)
  find_path(NAOKICK_LCM_INCLUDE lcm/lcm-cpp.hpp)
  find_program(NAOKICK_LCM_GEN lcm-gen PATHS /usr/bin NO_DEFAULT_PATH)
  set(_lcm_ok FALSE)
  if(NAOKICK_LCM_LIBRARY AND NAOKICK_LCM_INCLUDE)
    set(_lcm_ok TRUE)
  endif()
  naokick_require(_lcm_ok liblcm-dev)
  naokick_require(NAOKICK_LCM_GEN liblcm-bin)
  if(NOT TARGET naokick_lcm::lcm)
    add_library(naokick_lcm::lcm UNKNOWN IMPORTED)
    set_target_properties(naokick_lcm::lcm PROPERTIES
      IMPORTED_LOCATION "${NAOKICK_LCM_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${NAOKICK_LCM_INCLUDE}")
  endif()
endif()

if(NAOKICK_BUILD_TESTS)
  find_package(GTest QUIET)
  naokick_require(GTest_FOUND libgtest-dev)
endif()

if(NAOKICK_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  naokick_require(benchmark_FOUND libbenchmark-dev)
endif()

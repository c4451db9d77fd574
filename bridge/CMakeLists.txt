# The LCM side of naokick: message types generated from lcm/*.lcm at build time, the bridge
# logic (naokick_bridge_core), and the naokick_bridge executable. Depends on the library and on
# LCM; the library never depends on this directory (STYLE.md).

set(NAOKICK_LCM_TYPES robot_state_t kick_request_t kick_diagnostics_t joint_command_t kick_status_t)
set(_lcm_dir ${PROJECT_SOURCE_DIR}/lcm)
set(_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/lcm_gen)
set(NAOKICK_LCM_CPP_DIR ${_gen_dir}/cpp CACHE INTERNAL "generated LCM C++ headers")
set(NAOKICK_LCM_PYTHON_DIR ${_gen_dir}/python CACHE INTERNAL "generated LCM Python package")
set(_lcm_files "")
set(_cpp_out "")
set(_java_src "")
set(_py_out ${NAOKICK_LCM_PYTHON_DIR}/naokick_lcm/__init__.py)
foreach(_t ${NAOKICK_LCM_TYPES})
  list(APPEND _lcm_files ${_lcm_dir}/${_t}.lcm)
  list(APPEND _cpp_out ${NAOKICK_LCM_CPP_DIR}/naokick_lcm/${_t}.hpp)
  list(APPEND _java_src ${_gen_dir}/java/naokick_lcm/${_t}.java)
  list(APPEND _py_out ${NAOKICK_LCM_PYTHON_DIR}/naokick_lcm/${_t}.py)
endforeach()

add_custom_command(OUTPUT ${_cpp_out}
  COMMAND ${NAOKICK_LCM_GEN} --cpp --cpp-hpath ${NAOKICK_LCM_CPP_DIR} ${_lcm_files}
  DEPENDS ${_lcm_files}
  COMMENT "lcm-gen: C++ types of lcm/*.lcm" VERBATIM)
add_custom_command(OUTPUT ${_py_out}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${NAOKICK_LCM_PYTHON_DIR}/naokick_lcm
  COMMAND ${NAOKICK_LCM_GEN} --python --ppath ${NAOKICK_LCM_PYTHON_DIR} ${_lcm_files}
  DEPENDS ${_lcm_files}
  COMMENT "lcm-gen: Python types of lcm/*.lcm" VERBATIM)
add_custom_target(naokick_lcm_gen ALL DEPENDS ${_cpp_out} ${_py_out})

# Header-only interface to the generated C++ types (SYSTEM: lcm-gen's code is not warning-clean).
add_library(naokick_lcm_types INTERFACE)
add_dependencies(naokick_lcm_types naokick_lcm_gen)
target_include_directories(naokick_lcm_types SYSTEM INTERFACE ${NAOKICK_LCM_CPP_DIR})
target_link_libraries(naokick_lcm_types INTERFACE naokick_lcm::lcm)

# Java classes for lcm-spy (tools/lcm_spy.sh puts the jar on its CLASSPATH).
find_program(NAOKICK_JAVAC javac)
find_program(NAOKICK_JAR jar)
set(NAOKICK_LCM_JAVA_JAR /usr/share/java/lcm.jar)
if(NAOKICK_JAVAC AND NAOKICK_JAR AND EXISTS ${NAOKICK_LCM_JAVA_JAR})
  set(NAOKICK_LCM_TYPES_JAR ${CMAKE_CURRENT_BINARY_DIR}/naokick_lcm_types.jar CACHE INTERNAL "lcm-spy jar")
  add_custom_command(OUTPUT ${NAOKICK_LCM_TYPES_JAR}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${_gen_dir}/java ${_gen_dir}/classes
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen_dir}/classes
    COMMAND ${NAOKICK_LCM_GEN} --java --jpath ${_gen_dir}/java ${_lcm_files}
    COMMAND ${NAOKICK_JAVAC} -nowarn -Xlint:-options -source 8 -target 8 -cp ${NAOKICK_LCM_JAVA_JAR}
            -d ${_gen_dir}/classes ${_java_src}
    COMMAND ${NAOKICK_JAR} cf ${NAOKICK_LCM_TYPES_JAR} -C ${_gen_dir}/classes .
    DEPENDS ${_lcm_files}
    COMMENT "lcm-gen + javac: naokick_lcm_types.jar for lcm-spy" VERBATIM)
  add_custom_target(naokick_lcm_jar ALL DEPENDS ${NAOKICK_LCM_TYPES_JAR})
else()
  message(STATUS "naokick: javac/jar or ${NAOKICK_LCM_JAVA_JAR} not found; skipping the Java "
                 "types for lcm-spy (install default-jdk-headless and liblcm-java)")
endif()

# The bridge logic: conversions naokick <-> naokick_lcm and the socket-free LcmBridge class.
add_library(naokick_bridge_core STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/lcm_convert.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/lcm_bridge.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/remote_engine.cc)
target_include_directories(naokick_bridge_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(naokick_bridge_core PUBLIC naokick naokick_lcm_types)
naokick_warnings(naokick_bridge_core)

add_executable(naokick_bridge ${CMAKE_CURRENT_SOURCE_DIR}/naokick_bridge_main.cc)
target_link_libraries(naokick_bridge PRIVATE naokick_bridge_core naokick_cli CLI11::CLI11)
target_compile_definitions(naokick_bridge PRIVATE NAOKICK_MODEL_DIR="${NAOKICK_MODEL_DIR}")
naokick_warnings(naokick_bridge)
install(TARGETS naokick_bridge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

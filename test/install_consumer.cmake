# find_package(naokick) from a downstream project against an installed copy.
add_test(NAME install_and_consume
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer_test -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${PROJECT_SOURCE_DIR}/test/consumer/run.cmake)
set_tests_properties(install_and_consume PROPERTIES LABELS install TIMEOUT 300)

# every public header compiles on its own.
file(GLOB _public_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/naokick/*.h)
set(_header_sources "")
foreach(h ${_public_headers})
  get_filename_component(name ${h} NAME_WE)
  set(src ${CMAKE_CURRENT_BINARY_DIR}/header_check/${name}.cc)
  file(WRITE ${src}.in "#include \"naokick/${name}.h\"\n#include \"naokick/${name}.h\"\n")
  configure_file(${src}.in ${src} COPYONLY)
  list(APPEND _header_sources ${src})
endforeach()
add_library(naokick_header_check OBJECT ${_header_sources})
target_link_libraries(naokick_header_check PRIVATE naokick)
naokick_warnings(naokick_header_check)

# Tests mirror the source tree: tests/<module>/*_test.cpp -> one executable per module.
find_package(GTest REQUIRED)
include(GoogleTest)

set(FORESIGHT_FIXTURES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
set(FORESIGHT_HAVE_SHARED_MAPS 0)
if(EXISTS ${FORESIGHT_SHARED_MAPS_DIR}/README.md)
  set(FORESIGHT_HAVE_SHARED_MAPS 1)
else()
  message(STATUS "foresight: ${FORESIGHT_SHARED_MAPS_DIR} not found; real-map tests report as skipped")
endif()

function(foresight_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${module}_tests ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/test_paths.cpp)
  target_include_directories(${module}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${module}_tests PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${module}_tests PRIVATE
    FORESIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FORESIGHT_FIXTURES_DIR="${FORESIGHT_FIXTURES_DIR}"
    FORESIGHT_SHARED_MAPS_DIR="${FORESIGHT_SHARED_MAPS_DIR}"
    FORESIGHT_HAVE_SHARED_MAPS=${FORESIGHT_HAVE_SHARED_MAPS}
    FORESIGHT_BINARY="$<TARGET_FILE:foresight>")
  foresight_set_warnings(${module}_tests)
  if(module STREQUAL "tools")
    add_dependencies(${module}_tests foresight)  # the CLI tests run the binary
  endif()
  gtest_discover_tests(${module}_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endfunction()

# runtime tests link the runtime alone: proof that it needs no CGAL/OMPL/OctoMap.
foresight_module_tests(runtime foresight_runtime)
foresight_module_tests(planning foresight_planning)
foresight_module_tests(preprocess foresight_preprocess)
foresight_module_tests(tools foresight_cli)

add_subdirectory(consumer)

# Tests mirror the source tree: tests/<module>/**/*_test.cpp -> one executable per
# module (runtime, planning/routes, planning/learning, ...), linking that module alone.
find_package(GTest REQUIRED)
include(GoogleTest)

set(FORESIGHT_FIXTURES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)

function(foresight_module_tests module)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  string(REPLACE "/" "_" target ${module})
  set(target ${target}_tests)
  add_executable(${target} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/test_paths.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    FORESIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FORESIGHT_FIXTURES_DIR="${FORESIGHT_FIXTURES_DIR}"
    FORESIGHT_REAL_MAPS_DIR="${FORESIGHT_REAL_MAPS_DIR}"
    FORESIGHT_BINARY="$<TARGET_FILE:foresight>")
  foresight_set_warnings(${target})
  if(module STREQUAL "tools")
    add_dependencies(${target} foresight)  # the CLI tests run the binary
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endfunction()

# runtime tests link the runtime alone: proof that it needs no CGAL/OMPL/OctoMap.
foresight_module_tests(runtime foresight_runtime)
foresight_module_tests(planning/routes foresight_routes)
foresight_module_tests(planning/learning foresight_learning)
foresight_module_tests(planning/evaluation foresight_evaluation foresight_routes)  # tests build maps with distance tables
foresight_module_tests(preprocess foresight_preprocess foresight_routes)
target_include_directories(preprocess_tests PRIVATE ${PROJECT_SOURCE_DIR}/preprocess/src)  # unit tests of the private CGAL-layer headers (free_space_geometry.hpp, graph_builder.hpp)
foresight_module_tests(render foresight_render PkgConfig::CAIRO)
# The format tests write copies of maps (PNG, BMP, TIFF, GIF, JPEG) with the library that reads them.
# The OctoMap tests write .bt/.ot files with OctoMap itself (with shared
# libraries nothing comes along through foresight_preprocess).
find_package(octomap REQUIRED)
find_package(ZLIB REQUIRED)  # a valid 8000 x 8000 PNG for the pixel-limit test
target_link_libraries(preprocess_tests PRIVATE PkgConfig::GRAPHICSMAGICK ZLIB::ZLIB ${OCTOMAP_LIBRARIES})
foresight_module_tests(tools foresight_cli)

# The layering of docs/design.md ("Layout"): allowed arrows between modules,
# no third-party headers in the runtime but Eigen, no include cycles, and no
# statistics in the front ends (tools/ includes no Boost.Math and calls no
# test or interval function); the self-test checks that last check.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME architecture.layers
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME architecture.layers_self_test
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.py --self-test)

# The bash completion against the built CLI (tools/completion/foresight.bash).
add_test(NAME tools.bash_completion
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/bash_completion_test.sh $<TARGET_FILE:foresight>
                 ${PROJECT_SOURCE_DIR}/tools/completion/foresight.bash ${PROJECT_SOURCE_DIR}/data/find1)

add_subdirectory(consumer)

# scripts/pick_destinations.py (follow-real-map.sh's destinations) against the
# built CLI: no destination in an uncharted margin that the map's thresholds
# read as free. Debian's Python has python3-yaml and python3-pil.
set(FORESIGHT_SCRIPTS_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python with python3-yaml and python3-pil for the scripts' tests (scripts/install-deps.sh)")
add_test(NAME scripts.pick_destinations
         COMMAND ${FORESIGHT_SCRIPTS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/pick_destinations_test.py
                 --foresight $<TARGET_FILE:foresight> --source-dir ${PROJECT_SOURCE_DIR}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/pick_destinations)
set_tests_properties(scripts.pick_destinations PROPERTIES TIMEOUT 300 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# The viewer's pages (`foresight view`) in headless Chromium through Selenium:
# window.foresight against the JSON export, episode playback, no console
# error, no request but the page. Skipped (exit 77) where Chromium or
# chromedriver is missing; Debian's Python has python3-selenium.
set(FORESIGHT_BROWSER_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python with python3-selenium for the viewer's browser test (scripts/install-deps.sh)")
add_test(NAME render.viewer_browser
         COMMAND ${FORESIGHT_BROWSER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/render/web/viewer_browser_test.py
                 --foresight $<TARGET_FILE:foresight> --source-dir ${PROJECT_SOURCE_DIR}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/viewer_browser)
set_tests_properties(render.viewer_browser PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
# The same pages drawn by headless Firefox (no geckodriver in Debian 12, so no
# driver: Firefox's own --screenshot, read back): walls, destinations, an episode.
add_test(NAME render.viewer_firefox
         COMMAND ${FORESIGHT_BROWSER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/render/web/viewer_firefox_test.py
                 --foresight $<TARGET_FILE:foresight> --source-dir ${PROJECT_SOURCE_DIR}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/viewer_firefox)
set_tests_properties(render.viewer_firefox PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
# Sharded benches on the tools that schedule them (docs/cluster.md): GNU
# parallel here; each script exits 77 (skipped) only when its tool is missing.
add_test(NAME cluster.gnu_parallel
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/parallel_shards_test.sh $<TARGET_FILE:foresight>
                 ${PROJECT_SOURCE_DIR}/data/find1/scenario.yaml)
set_tests_properties(cluster.gnu_parallel PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
add_test(NAME cluster.slurm
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh $<TARGET_FILE:foresight> ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster.slurm PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# The Python module (python/): the pytest suite in tests/python, one ctest
# per file so ctest runs them side by side, against the built package and CLI.
if(FORESIGHT_PYTHON_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE pytest_missing OUTPUT_QUIET
                  ERROR_QUIET)
  if(pytest_missing)
    message(STATUS "foresight: the Python tests are not registered (${Python3_EXECUTABLE} has no pytest; "
                   "scripts/install-deps.sh installs python3-pytest)")
  else()
    file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
    foreach(test_file IN LISTS python_tests)
      get_filename_component(name ${test_file} NAME_WE)
      string(REPLACE "test_" "" name ${name})
      add_test(NAME python.${name}
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
               WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
      set_tests_properties(python.${name} PROPERTIES TIMEOUT 900 ENVIRONMENT
        "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FORESIGHT_BINARY=$<TARGET_FILE:foresight>;FORESIGHT_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
    endforeach()
    add_test(NAME python.install
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python/check_install.sh ${PROJECT_BINARY_DIR} ${Python3_EXECUTABLE}
                     ${PROJECT_SOURCE_DIR}/data/find1/scenario.yaml)
    set_tests_properties(python.install PROPERTIES TIMEOUT 300 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
  endif()
endif()

# The ROS 1 node (ros/, docs/ros.md): against a real roscore on 127.0.0.1 at a
# free port, the node started by roslaunch on sim time and a rospy client
# running the clock at 15x (ros/test/run_node_test.sh). Registered always:
# without ROS (or without the node, when roscpp was not found) they report
# as skipped and say what is missing.
find_program(FORESIGHT_BASH bash)
if(FORESIGHT_BASH)
  foreach(mode search follow parameters)
    add_test(NAME ros.${mode}
             COMMAND ${FORESIGHT_BASH} ${PROJECT_SOURCE_DIR}/ros/test/run_node_test.sh ${mode} ${PROJECT_BINARY_DIR}
                     ${PROJECT_SOURCE_DIR})
    set_tests_properties(ros.${mode} PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
  endforeach()
endif()

cmake_minimum_required(VERSION 3.20)
project(foresight VERSION 0.1.0 DESCRIPTION "Foresighted people finding and following" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

option(FORESIGHT_BUILD_TESTS "Build the test suite" ON)
option(FORESIGHT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FORESIGHT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FORESIGHT_BUILD_PYTHON "Build the Python module (python/) when pybind11, Python's headers and NumPy are found" ON)
# Real building maps shipped with the sources (data/maps/README.md), for the
# real-map tests and benchmarks.
set(FORESIGHT_REAL_MAPS_DIR "${PROJECT_SOURCE_DIR}/data/maps")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(ForesightWarnings)
include(GNUInstallDirs)
include(ForesightPackaging)
include(foresightCompileMap)  # foresight_compile_map(), also installed with the package

add_subdirectory(runtime)
add_subdirectory(planning)
add_subdirectory(preprocess)
add_subdirectory(render)
add_subdirectory(tools)
if(FORESIGHT_BUILD_PYTHON)
  add_subdirectory(python)  # sets FORESIGHT_PYTHON_FOUND
endif()
option(FORESIGHT_BUILD_ROS "Build the ROS 1 node (ros/) when Debian's roscpp and message packages are found" ON)
if(FORESIGHT_BUILD_ROS)
  add_subdirectory(ros)  # sets FORESIGHT_ROS_FOUND and says whether foresight_node is built
else()
  message(STATUS "foresight: the ROS node is not built (FORESIGHT_BUILD_ROS=OFF)")
endif()

# Examples are docs: the programs in docs/examples are built with everything else.
if(EXISTS ${PROJECT_SOURCE_DIR}/docs/examples/CMakeLists.txt)
  add_subdirectory(docs/examples)
endif()

if(FORESIGHT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(fuzz)  # fuzz targets of the file readers, replayed by ctest (fuzz/CMakeLists.txt)
endif()
if(FORESIGHT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# Install and export: find_package(foresight [COMPONENTS runtime planning
# preprocess]) gives foresight::runtime, foresight::planning (routes,
# learning, evaluation), foresight::preprocess and the foresight::foresight
# CLI; pkg-config foresight-runtime gives the runtime (cmake/ForesightPackaging.cmake).
foresight_install_package()

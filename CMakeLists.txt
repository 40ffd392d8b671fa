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
set(FORESIGHT_SHARED_MAPS_DIR "${PROJECT_SOURCE_DIR}/../shared/maps" CACHE PATH
    "Real building maps used by the smoke tests (skipped when absent)")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(ForesightWarnings)
include(GNUInstallDirs)

add_subdirectory(runtime)
add_subdirectory(planning)
add_subdirectory(preprocess)
add_subdirectory(tools)
if(FORESIGHT_BUILD_PYTHON)
  add_subdirectory(python)  # sets FORESIGHT_PYTHON_FOUND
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

# Install and export: find_package(foresight) gives foresight::runtime,
# foresight::planning and foresight::preprocess.
include(CMakePackageConfigHelpers)
install(EXPORT foresightTargets NAMESPACE foresight:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/foresight)
configure_package_config_file(cmake/foresightConfig.cmake.in
  ${PROJECT_BINARY_DIR}/foresightConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/foresight)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/foresightConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/foresightConfig.cmake ${PROJECT_BINARY_DIR}/foresightConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/foresight)

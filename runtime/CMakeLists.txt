# The lightweight library a robot links: Eigen and the standard library only.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# One folder per feature, the same in include/, src/ and tests/: core, search,
# follow, known, sim (docs/design.md, "Layout").
file(GLOB_RECURSE FORESIGHT_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(foresight_runtime ${FORESIGHT_RUNTIME_SOURCES})  # shared unless -DBUILD_SHARED_LIBS=OFF
add_library(foresight::runtime ALIAS foresight_runtime)
set_target_properties(foresight_runtime PROPERTIES EXPORT_NAME runtime OUTPUT_NAME foresight_runtime)
target_include_directories(foresight_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Private headers (byte streams, executors) are included as "<feature>/<name>.hpp".
target_include_directories(foresight_runtime PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)  # parallel_for_indexed
target_link_libraries(foresight_runtime PUBLIC Eigen3::Eigen Threads::Threads)
foresight_set_warnings(foresight_runtime)
foresight_library(foresight_runtime)
foresight_install_library(foresight_runtime foresightRuntimeTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

cmake_minimum_required(VERSION 3.20)
project(foresight_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(foresight 0.1 REQUIRED)
# A robot-side program links the runtime only.
add_executable(consumer_runtime main.cpp)
target_link_libraries(consumer_runtime PRIVATE foresight::runtime)
# The runtime must not drag CGAL, OMPL or OctoMap into a robot's link line.
get_target_property(runtime_deps foresight::runtime INTERFACE_LINK_LIBRARIES)
foreach(dep IN LISTS runtime_deps)
  if(dep MATCHES "CGAL|ompl|octo|yaml|boost|Boost")
    message(FATAL_ERROR "foresight::runtime links ${dep}; it must link Eigen and std only")
  endif()
endforeach()

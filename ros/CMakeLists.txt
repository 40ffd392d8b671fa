# The ROS 1 node (docs/ros.md): a thin roscpp shell over foresight::robot's
# RobotLoop, built into the build tree whenever Debian's ROS 1 development
# packages are found (scripts/install-deps.sh installs them).
#
# The packages are found through their pkg-config files, not their
# catkin-generated CMake configs: those run catkin inside this project,
# which forces BUILD_SHARED_LIBS=ON into the cache, calls enable_testing()
# with its own run_tests targets, and needs Debian's Python
# (-DPYTHON_EXECUTABLE=/usr/bin/python3, a default set below for anyone who
# adds catkin-based packages here).
set(FORESIGHT_ROS_FOUND OFF PARENT_SCOPE)

# The calibration of the loop's default detection range needs no ROS
# (scripts/calibrate-detection-range.sh); built always, so it cannot rot.
add_executable(detection_range_calibration tools/detection_range_calibration.cpp)
target_link_libraries(detection_range_calibration PRIVATE foresight_runtime)
foresight_set_warnings(detection_range_calibration)

if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python catkin-based CMake configs run (Debian's)")
endif()
set(FORESIGHT_ROS_PACKAGES roscpp tf2_ros tf2 geometry_msgs nav_msgs visualization_msgs std_msgs std_srvs
    actionlib move_base_msgs)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FORESIGHT_ROS QUIET IMPORTED_TARGET ${FORESIGHT_ROS_PACKAGES})
endif()
if(NOT FORESIGHT_ROS_FOUND)
  set(missing "")
  foreach(pkg IN LISTS FORESIGHT_ROS_PACKAGES)
    if(PkgConfig_FOUND)
      pkg_check_modules(FORESIGHT_ROS_ONE_${pkg} QUIET ${pkg})
    endif()
    if(NOT FORESIGHT_ROS_ONE_${pkg}_FOUND)
      list(APPEND missing ${pkg})
    endif()
  endforeach()
  string(REPLACE ";" ", " missing "${missing}")
  message(STATUS "foresight: the ROS node is not built (not found: ${missing}; scripts/install-deps.sh installs "
                 "Debian's ROS 1 packages)")
  return()
endif()
message(STATUS "foresight: building the ROS 1 node foresight_node (roscpp ${FORESIGHT_ROS_roscpp_VERSION})")
set(FORESIGHT_ROS_FOUND ON PARENT_SCOPE)

# roslaunch finds `<node pkg="foresight" type="foresight_node">` in a catkin-
# style package folder: package.xml, the launch files and the node under
# ${FORESIGHT_ROS_PACKAGE_DIR} (ROS_PACKAGE_PATH=<that folder's parent>).
set(FORESIGHT_ROS_PACKAGE_DIR ${PROJECT_BINARY_DIR}/ros/package/foresight)
set(FORESIGHT_ROS_PACKAGE_DIR ${FORESIGHT_ROS_PACKAGE_DIR} PARENT_SCOPE)

file(GLOB FORESIGHT_ROS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(foresight_node ${FORESIGHT_ROS_SOURCES})
# Third-party headers as system headers: their warnings are not ours.
target_link_libraries(foresight_node PRIVATE foresight_runtime PkgConfig::FORESIGHT_ROS)
get_target_property(ros_includes PkgConfig::FORESIGHT_ROS INTERFACE_INCLUDE_DIRECTORIES)
if(ros_includes)
  target_include_directories(foresight_node SYSTEM PRIVATE ${ros_includes})
endif()
foresight_set_warnings(foresight_node)
set_target_properties(foresight_node PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${FORESIGHT_ROS_PACKAGE_DIR})
foreach(f package.xml launch/search.launch launch/follow.launch rviz/foresight.rviz)
  configure_file(${f} ${FORESIGHT_ROS_PACKAGE_DIR}/${f} COPYONLY)
endforeach()

# cmake --install: the catkin layout roslaunch knows (lib/<pkg>/, share/<pkg>/).
install(TARGETS foresight_node RUNTIME DESTINATION lib/foresight)  # where roslaunch looks, multiarch or not
install(FILES package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/foresight)
install(DIRECTORY launch rviz DESTINATION ${CMAKE_INSTALL_DATADIR}/foresight)

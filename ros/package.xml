<?xml version="1.0"?>
<!-- For roslaunch and rospack only: foresight is built with plain CMake (docs/ros.md). -->
<package format="2">
  <name>foresight</name>
  <version>0.1.0</version>
  <description>Foresighted people finding and following: the foresight_node ROS 1 shell over foresight::robot::RobotLoop.</description>
  <maintainer email="foresight@localhost">the foresight developers</maintainer>
  <license>unspecified (the repository states no licence)</license>
  <depend>roscpp</depend>
  <depend>tf2_ros</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>actionlib</depend>
  <depend>move_base_msgs</depend>
</package>

<?xml version="1.0"?>
<!-- foresight_node following a person (docs/ros.md):
       ROS_PACKAGE_PATH=build/ros/package roslaunch foresight follow.launch artifact:=$PWD/map.fsm policy:=$PWD/policy.fsq
     Without a policy it follows by the heuristic rule. It starts at the first detection and gives up
     (reason person_lost) after lost_after_s without one; mode:=assist searches again instead. -->
<launch>
  <arg name="artifact" doc="the compiled map (.fsm) from `foresight compile`"/>
  <arg name="policy" default="" doc="Q-tables (.fsq) from `foresight follow-train`; empty: the heuristic rule"/>
  <arg name="mode" default="follow" doc="follow, or assist (find, follow, find again; needs a policy)"/>
  <arg name="selector" default="" doc="assist: the searches' selector (greedy, one-step, limited, full, pomcp); empty: full"/>
  <arg name="ns" default="/" doc="the namespace of the node's topics"/>
  <arg name="map_frame" default="map"/>
  <arg name="base_frame" default="base_link"/>
  <arg name="rate_hz" default="10"/>
  <arg name="lost_after_s" default="10" doc="follow: give up after this long unseen; assist: search again"/>
  <arg name="max_duration_s" default="3600" doc="give up after this long (reason time_limit)"/>
  <arg name="standoff_m" default="1.0" doc="the path ends this far from the person"/>
  <arg name="detection_range_m" default="" doc="how far the detector sees (at most the map's robot.range_m); empty: 2 m"/>
  <arg name="seed" default="1" doc="the particle filter's random streams"/>
  <arg name="no_detections_means_nobody" default="true"
       doc="a step without any detections message counts as 'looked, saw nobody' (false: 'did not look')"/>
  <arg name="rotate_with_cmd_vel" default="false" doc="turn in place on cmd_vel for observe steps"/>
  <arg name="use_move_base" default="false" doc="send goals to move_base's action"/>
  <arg name="use_sim_time" default="false" doc="follow /clock (a bag, a simulator)"/>
  <arg name="detections" default="detections" doc="the detector's geometry_msgs/PoseArray topic"/>
  <arg name="person" default="person" doc="a tracker's geometry_msgs/PoseStamped topic"/>
  <arg name="rviz" default="false" doc="also start RViz with ros/rviz/foresight.rviz"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="foresight" type="foresight_node" name="foresight" ns="$(arg ns)" output="screen" required="true">
    <remap from="detections" to="$(arg detections)"/>
    <remap from="person" to="$(arg person)"/>
    <param name="artifact" value="$(arg artifact)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="policy" value="$(arg policy)"/>
    <param name="selector" value="$(arg selector)"/>
    <param name="map_frame" value="$(arg map_frame)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="rate_hz" value="$(arg rate_hz)"/>
    <param name="lost_after_s" value="$(arg lost_after_s)"/>
    <param name="max_duration_s" value="$(arg max_duration_s)"/>
    <param name="standoff_m" value="$(arg standoff_m)"/>
    <param if="$(eval arg('detection_range_m') != '')" name="detection_range_m" type="double"
           value="$(arg detection_range_m)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="no_detections_means_nobody" value="$(arg no_detections_means_nobody)"/>
    <param name="rotate_with_cmd_vel" value="$(arg rotate_with_cmd_vel)"/>
    <param name="use_move_base" value="$(arg use_move_base)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find foresight)/rviz/foresight.rviz"/>
</launch>

#pragma once
// foresight values as ROS messages: the path, poses, the map's grid, the
// graph and the belief as RViz markers. Plain functions, no node state.
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Quaternion.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/decision.hpp"
#include "foresight/runtime/core/robot_pose.hpp"
#include "foresight/runtime/robot/robot_loop.hpp"

namespace foresight::ros_node {

// Rotation about +z by yaw_rad, and back (REP 103: counter-clockwise positive).
geometry_msgs::Quaternion yaw_to_quaternion(double yaw_rad);
double quaternion_to_yaw(double x, double y, double z, double w);

geometry_msgs::PoseStamped to_pose_msg(const RobotPose& pose, const std_msgs::Header& header);
// Each pose faces the next point; the last one keeps the last segment's
// heading (`heading_rad` for a path of one point).
nav_msgs::Path to_path_msg(const std::vector<Point2>& path, double heading_rad, const std_msgs::Header& header);
// The compiled map's grid: free 0, occupied 100, unknown -1, rows bottom-up.
nav_msgs::OccupancyGrid to_grid_msg(const OccupancyGrid& grid, const std_msgs::Header& header);
// The graph: robot-passable edges green, human-only ones orange, nodes grey,
// destinations named.
visualization_msgs::MarkerArray graph_markers(const CompiledMap& map, const std_msgs::Header& header);
// The belief: the nodes coloured by probability (blue to red, scaled to the
// most likely node) while searching, the particles while following, the
// decision's target and the last detection. A marker without data is sent
// as DELETE, so RViz drops what no longer applies.
visualization_msgs::MarkerArray belief_markers(const CompiledMap& map, const robot::BeliefSnapshot& belief,
                                               const Decision& decision, const std_msgs::Header& header);

}  // namespace foresight::ros_node

#pragma once
// The node's private parameters (docs/ros.md, "Parameters"): read once at
// start, checked, and turned into the RobotLoop's options. A missing or
// malformed one is a ParameterError naming it; main() prints it as one fatal
// line and exits with code 2.
#include <stdexcept>
#include <string>

#include <ros/node_handle.h>

#include "foresight/runtime/robot/loop_options.hpp"

namespace foresight::ros_node {

class ParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NodeParameters {
  robot::RobotLoopOptions loop;  // ~artifact, ~mode, ~policy, ~selector, ~lost_after_s, ~max_duration_s, ...
  std::string map_frame = "map";
  std::string base_frame = "base_link";
  std::string person_frame;  // optional: a tracker's TF frame of the person
  double rate_hz = 10.0;
  bool rotate_with_cmd_vel = false;
  bool use_move_base = false;
  std::string move_base_action = "move_base";
};

// Reads the private parameters of `private_handle` ("~"). Throws
// ParameterError ("~name: problem") for a missing ~artifact, an unknown
// ~mode or ~selector, a value of the wrong type or out of range.
NodeParameters read_parameters(const ros::NodeHandle& private_handle);

}  // namespace foresight::ros_node

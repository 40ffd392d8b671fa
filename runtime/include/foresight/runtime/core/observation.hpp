#pragma once
// What the robot reports to a session once per step. One type for every
// session (search::SearchSession, follow::FollowSession,
// assist::AssistSession), so a ROS node wraps them all the same way.
#include <optional>
#include <vector>

#include "foresight/runtime/core/ids.hpp"
#include "foresight/runtime/core/point2.hpp"
#include "foresight/runtime/core/robot_pose.hpp"

namespace foresight {

struct Observation {
  RobotPose pose;          // map frame
  double elapsed_s = 0.0;  // since the session started (first step: 0); never goes backwards
  bool rotating = false;   // this step was spent turning 360° (the view was all round)
  // The detector confirmed the person this step, at this map position. No
  // value: not detected.
  std::optional<Point2> person;
  // The graph nodes the robot's perception really looked at this step (e.g.
  // from its obstacle layer). Default: the compiled visibility set of the
  // robot's node within range and, unless rotating, inside the camera cone
  // (sim::nodes_in_view without obstacles).
  std::optional<std::vector<NodeId>> observed_nodes;
};

}  // namespace foresight

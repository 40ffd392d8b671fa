#pragma once
// What the robot reports to a session once per step. One type for every
// session (search::SearchSession, follow::FollowSession,
// assist::AssistSession), so a ROS node or a Python loop wraps them all the
// same way (docs/api.md).
#include <optional>
#include <string>
#include <vector>

#include "foresight/runtime/core/ids.hpp"
#include "foresight/runtime/core/point2.hpp"
#include "foresight/runtime/core/robot_pose.hpp"

namespace foresight {

struct CompiledMap;

struct Observation {
  RobotPose pose;          // map frame, metres and radians
  double elapsed_s = 0.0;  // since the session started (first step: 0); never goes backwards
  // The step before this observation was spent turning 360° in place (the
  // robot carried out a kObserve decision), so the view was all round.
  bool rotated_last_step = false;
  // The detector confirmed the person this step, at this map position. No
  // value: looked, and did not see them.
  std::optional<Point2> person;
  // The graph nodes the robot's perception really looked at this step (e.g.
  // from its obstacle layer). Default: the compiled visibility set of the
  // robot's node within range and, unless rotated_last_step, inside the
  // camera cone (sim::nodes_in_view without obstacles).
  std::optional<std::vector<NodeId>> observed_nodes;
};

// The checks every session runs before it acts on an observation. Throws
// SessionError (core/session_error.hpp), naming `session`, the field and its
// value, for a pose or elapsed_s that is not finite, a negative elapsed_s, an
// elapsed_s before `previous_elapsed_s` (when given, by more than 1 ns: time
// ran backwards), a person position that is not finite or lies outside the
// map's grid, and an observed node that is not a node of the map.
void check_observation(const Observation& observation, const CompiledMap& map, const std::string& session,
                       std::optional<double> previous_elapsed_s);

}  // namespace foresight

#pragma once
// What a following policy knows when it decides (dissertation 5.4): where the
// robot is, whether the person is in view now and where they were last seen,
// and the particle filter's prediction i steps ahead (Eq. 30) with the
// predicted final destination (5.5.2's heuristic).
#include <cstdint>

#include "foresight/runtime/follow/follow_actions.hpp"
#include "foresight/runtime/ids.hpp"
#include "foresight/runtime/particle_filter.hpp"
#include "foresight/runtime/point2.hpp"

namespace foresight {

struct FollowContext {
  std::int64_t step = 0;
  NodeId robot_node;
  Point2 robot_position;
  bool person_visible = false;   // detected in this step
  NodeId person_node;            // node of the detection; invalid when not visible
  NodeId last_seen_node;         // node of the last detection (the start node before any)
  ParticlePrediction prediction; // node i steps ahead, predicted final destination
  FollowAction previous;         // the last executed action (wait before the first)
};

}  // namespace foresight

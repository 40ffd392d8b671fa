#pragma once
// What a following policy knows when it decides (dissertation 5.4): where the
// robot is, whether the person is in view now and where they were last seen,
// and the particle filter's prediction i steps ahead (Eq. 30) with the
// predicted final destination (5.5.2's heuristic).
#include <cstdint>
#include <vector>

#include "foresight/runtime/core/ids.hpp"
#include "foresight/runtime/core/point2.hpp"
#include "foresight/runtime/follow/follow_actions.hpp"
#include "foresight/runtime/follow/particle_filter.hpp"

namespace foresight::follow {

struct FollowContext {
  std::int64_t step = 0;
  NodeId robot_node;
  Point2 robot_position;
  bool person_visible = false;    // detected in this step
  NodeId person_node;             // node of the detection; invalid when not visible
  NodeId last_seen_node;          // node of the last detection (the start node before any)
  NodeId previous_person_node;    // person_node of the step before (invalid when not visible then)
  ParticlePrediction prediction;  // node i steps ahead, predicted final destination
  // The metres the person has still to walk to the predicted destination on
  // their typical path, by the filter (GraphParticleFilter::remaining_walk_m).
  double remaining_walk_m = 0.0;
  FollowAction previous;  // the last executed action (wait before the first)
  // Steps in a row, up to this one, without the person in view.
  int unseen_steps = 0;
  // The robot has stood on the last-seen node (or as near as it can get, its
  // robot proxy) since that detection: the person is not there any more.
  bool last_seen_visited = false;
  // The robot has stood on the predicted final destination (its robot proxy)
  // since the last detection without meeting the person there: the belief
  // points at a place already searched (a filter whose particles all sit
  // there cannot learn otherwise from not seeing them).
  bool predicted_destination_searched = false;
  // Of the destinations not stood on since the last detection, the one
  // nearest (person's shortest path) to the last-seen node; invalid when
  // none is left (the tracker then starts a new round).
  NodeId next_unsearched_destination;
  // Per destination (map.destinations): stood on since the last detection.
  std::vector<std::uint8_t> searched_destinations;
  // The tracker's live filter, for rules that plan on its particles
  // (follow_meeting.hpp); null in a context made by hand.
  const GraphParticleFilter* filter = nullptr;
  // Steps in a row, up to this one, in which the robot stood still (its last
  // action was no move) and the prediction (node and final destination) did
  // not change: the belief no longer moves.
  int still_steps = 0;
  // The same, with the person out of view in every one of those steps.
  int still_unseen_steps = 0;
};

}  // namespace foresight::follow

#pragma once
// From a decision on the graph ("drive to node v next") to metric waypoints
// for the robot's own navigation stack, using the routes the compiler stored
// per edge (edge_route.hpp). No planner at run time.
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/edge_route.hpp"
#include "foresight/runtime/core/ids.hpp"

namespace foresight {

// The stored route of `edge` driven from `from` (one of its end nodes) to
// the other end: the same poses, reversed when from == edge.v (the body
// takes the same collision-free poses; it drives them backwards or the
// navigation stack turns where it can). Empty when the edge is not
// robot-passable, `from` is not an end node, or the map carries no routes.
std::vector<Waypoint> edge_waypoints(const CompiledMap& map, EdgeId edge, NodeId from);

// Waypoints from node `current` to its neighbour `next` over the shortest
// robot-passable edge joining them (robot_edge_between); empty when there is none.
std::vector<Waypoint> waypoints_to_next_node(const CompiledMap& map, NodeId current, NodeId next);

// The waypoints along a node route (e.g. robot_route()), shared poses at the
// nodes written once; empty when any step has no route.
std::vector<Waypoint> waypoints_along(const CompiledMap& map, const std::vector<NodeId>& route);

// Sum of the (x, y) distances between consecutive waypoints.
double waypoints_length_m(const std::vector<Waypoint>& waypoints);

}  // namespace foresight

#include "foresight/runtime/core/waypoints.hpp"

#include <algorithm>
#include <cmath>

#include "foresight/runtime/core/graph_route.hpp"

namespace foresight {

std::vector<Waypoint> edge_waypoints(const CompiledMap& map, EdgeId edge, NodeId from) {
  if (!edge.valid() || edge.index() >= map.edges.size() || map.edge_routes.size() != map.edges.size()) return {};
  const GraphEdge& e = map.edges[edge.index()];
  if (!e.robot_passable || (from != e.u && from != e.v)) return {};
  std::vector<Waypoint> out = map.edge_routes[edge.index()].waypoints;
  if (from == e.v && from != e.u) std::reverse(out.begin(), out.end());
  return out;
}

std::vector<Waypoint> waypoints_to_next_node(const CompiledMap& map, NodeId current, NodeId next) {
  const EdgeId edge = robot_edge_between(map, current, next);
  if (!edge.valid()) return {};
  return edge_waypoints(map, edge, current);
}

std::vector<Waypoint> waypoints_along(const CompiledMap& map, const std::vector<NodeId>& route) {
  std::vector<Waypoint> out;
  for (std::size_t i = 0; i + 1 < route.size(); ++i) {
    std::vector<Waypoint> step = waypoints_to_next_node(map, route[i], route[i + 1]);
    if (step.empty()) return {};
    // The last pose of one edge and the first of the next sit on the same
    // node; keep both when the headings differ (the robot turns there).
    const bool same = !out.empty() && out.back().x_m == step.front().x_m && out.back().y_m == step.front().y_m &&
                      out.back().yaw_rad == step.front().yaw_rad;
    out.insert(out.end(), step.begin() + (same ? 1 : 0), step.end());
  }
  return out;
}

double waypoints_length_m(const std::vector<Waypoint>& waypoints) {
  double length = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    length += std::hypot(waypoints[i].x_m - waypoints[i - 1].x_m, waypoints[i].y_m - waypoints[i - 1].y_m);
  }
  return length;
}

}  // namespace foresight

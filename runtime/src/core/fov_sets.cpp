#include "foresight/runtime/core/fov_sets.hpp"

#include <cmath>

#include "foresight/runtime/core/math.hpp"

namespace foresight {

std::vector<std::vector<NodeId>> fov_sets_from_visibility(const CompiledMap& map) {
  const double half_fov_rad = degrees_to_rad(0.5 * map.parameters.robot.fov_deg);
  std::vector<std::vector<NodeId>> sets(2 * map.edges.size());
  for (std::size_t e = 0; e < map.edges.size(); ++e) {
    for (int dir = 0; dir < 2; ++dir) {
      const NodeId from = dir == 0 ? map.edges[e].u : map.edges[e].v;
      const NodeId to = dir == 0 ? map.edges[e].v : map.edges[e].u;
      // The camera faces where the robot leaves `from`: along the first
      // piece of the edge's path (the straight segment for hand-built edges).
      const Point2 a = map.nodes[from.index()].position;
      const std::vector<Point2>& path = map.edges[e].path;
      const Point2 b = path.size() >= 2 ? (dir == 0 ? path[1] : path[path.size() - 2]) : map.nodes[to.index()].position;
      const double heading = std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
      for (NodeId j : map.visible_nodes[from.index()]) {
        const Point2 c = map.nodes[j.index()].position;
        const double diff = wrap_angle_atan2_rad(std::atan2(c.y_m - a.y_m, c.x_m - a.x_m) - heading);
        const bool at_robot = j == from || (c.x_m == a.x_m && c.y_m == a.y_m);
        // The tolerance keeps a node exactly on the cone's edge inside despite rounding.
        if (at_robot || std::abs(diff) <= half_fov_rad + 1e-12) sets[2 * e + dir].push_back(j);
      }
    }
  }
  return sets;
}

}  // namespace foresight

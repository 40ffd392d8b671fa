#include "foresight/runtime/core/map_validation.hpp"

#include <algorithm>
#include <cmath>

namespace foresight {
namespace {

void require(bool ok, const std::string& rule) {
  if (!ok) throw MapInvariantError(rule);
}

bool finite_non_negative(double x) { return std::isfinite(x) && x >= 0.0; }

template <typename Lists>
void require_ids_in_range(const Lists& lists, std::size_t n, const char* what) {
  for (const auto& list : lists) {
    for (NodeId id : list) require(id.valid() && id.index() < n, std::string(what) + ": node id out of range");
  }
}

// Through the adjacency lists when present (every loaded or from_parts map),
// so the check costs the node's degree: filters are created per episode.
bool joined_by_human_edge(const CompiledMap& map, NodeId a, NodeId b) {
  if (map.adjacency.size() == map.nodes.size()) {
    for (const Neighbor& nb : map.adjacency[a.index()]) {
      if (nb.node == b && map.edges[nb.edge.index()].human_passable) return true;
    }
    return false;
  }
  for (const GraphEdge& e : map.edges) {
    if (e.human_passable && ((e.u == a && e.v == b) || (e.u == b && e.v == a))) return true;
  }
  return false;
}

}  // namespace

void validate(const CompiledMap& map) {
  const std::size_t n = map.nodes.size();
  const OccupancyGrid& g = map.grid;
  require(g.width_cells >= 0 && g.height_cells >= 0, "negative grid size");
  require(g.cells.size() == static_cast<std::size_t>(g.width_cells) * static_cast<std::size_t>(g.height_cells),
          "grid size mismatch");
  require(g.cells.empty() || g.resolution_m > 0.0, "bad grid header");
  require(map.cell_node_count() == 0 || map.cell_node_count() == g.cells.size(), "cell table size mismatch");
  require(map.cell_to_node.empty() || map.cell_to_node_runs.empty(), "cell table given twice (dense and runs)");
  auto in_range = [&](std::int32_t id) { return id == -1 || (id >= 0 && static_cast<std::size_t>(id) < n); };
  for (auto id : map.cell_to_node) require(in_range(id), "cell table node out of range");
  for (std::size_t r = 0; r < map.cell_to_node_runs.run_count(); ++r) {
    require(in_range(map.cell_to_node_runs.value(r)), "cell table node out of range");
  }
  for (std::size_t e = 0; e < map.edges.size(); ++e) {
    const GraphEdge& edge = map.edges[e];
    require(edge.u.valid() && edge.v.valid() && edge.u.index() < n && edge.v.index() < n, "edge node out of range");
    require(std::isfinite(edge.length_m) && edge.length_m >= 0.0, "bad edge length");
    if (edge.path.empty()) continue;
    require(edge.path.size() >= 2, "edge path with one point");
    double length = 0.0;
    for (std::size_t k = 0; k < edge.path.size(); ++k) {
      require(std::isfinite(edge.path[k].x_m) && std::isfinite(edge.path[k].y_m), "bad edge path point");
      if (k > 0) length += std::hypot(edge.path[k].x_m - edge.path[k - 1].x_m, edge.path[k].y_m - edge.path[k - 1].y_m);
    }
    const Point2 a = map.nodes[edge.u.index()].position, b = map.nodes[edge.v.index()].position;
    require(edge.path.front().x_m == a.x_m && edge.path.front().y_m == a.y_m && edge.path.back().x_m == b.x_m &&
                edge.path.back().y_m == b.y_m,
            "edge path does not join its nodes");
    require(std::abs(length - edge.length_m) <= 1e-6 * std::max(1.0, length), "edge length differs from its path");
  }
  require(map.adjacency.empty() || map.adjacency.size() == n, "adjacency size mismatch");
  for (const Destination& d : map.destinations) {
    require(d.node.valid() && d.node.index() < n, "destination '" + d.name + "' has no graph node");
  }
  require(map.node_component.empty() || map.node_component.size() == n, "component table size mismatch");
  for (auto c : map.node_component)
    require(c >= 0 && c < std::max(map.component_count, 1), "component id out of range");
  require(map.visible_nodes.empty() || map.visible_nodes.size() == n, "visibility table size mismatch");
  require_ids_in_range(map.visible_nodes, n, "visibility table");
  require(map.visibility_polygons.empty() || map.visibility_polygons.size() == n, "visibility polygon count mismatch");
  require(map.fov_nodes.empty() || map.fov_nodes.size() == 2 * map.edges.size(), "FOV table size mismatch");
  require_ids_in_range(map.fov_nodes, n, "FOV table");
  require(map.edge_routes.empty() || map.edge_routes.size() == map.edges.size(), "edge route count mismatch");
  for (std::size_t e = 0; e < map.edge_routes.size(); ++e) {
    const EdgeRoute& route = map.edge_routes[e];
    require(std::isfinite(route.length_m) && route.length_m >= 0.0, "bad edge route length");
    for (const auto& p : route.waypoints) {
      require(std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad), "bad edge route waypoint");
    }
    require(route.waypoints.empty() || route.waypoints.size() >= 2, "edge route with one waypoint");
    require(route.waypoints.empty() || !route.footprint_blocked, "footprint-blocked edge with a route");
    require(route.waypoints.empty() != map.edges[e].robot_passable, "edge route does not match robot passability");
  }
  const std::size_t pairs = n * n;
  require(map.robot_distance_m.empty() || map.robot_distance_m.size() == pairs, "distance table size mismatch");
  require(map.human_distance_m.empty() || map.human_distance_m.size() == pairs, "distance table size mismatch");
  if (!map.person.transition.empty() || !map.person.paths.empty()) validate_person_model(map, map.person);
}

void validate_person_model(const CompiledMap& map, const PersonModel& person) {
  const std::size_t n = map.nodes.size();
  const std::size_t d = map.destinations.size();
  for (const Destination& dest : map.destinations) {
    require(dest.node.valid() && dest.node.index() < n, "destination '" + dest.name + "' has no graph node");
  }
  require(person.transition.size() == d, "destination transition matrix has " +
                                             std::to_string(person.transition.size()) + " rows for " +
                                             std::to_string(d) + " destinations");
  for (std::size_t a = 0; a < d; ++a) {
    require(person.transition[a].size() == d,
            "destination transition row " + std::to_string(a) + " has the wrong size");
    for (double t : person.transition[a]) {
      require(finite_non_negative(t), "destination transition probability is negative or not finite");
    }
  }
  for (std::size_t p = 0; p < person.paths.size(); ++p) {
    const TypicalPath& path = person.paths[p];
    const std::string name = "typical path " + std::to_string(p);
    require(path.from >= 0 && path.to >= 0 && static_cast<std::size_t>(path.from) < d &&
                static_cast<std::size_t>(path.to) < d,
            name + " names a destination that does not exist");
    require(finite_non_negative(path.weight), name + " has a negative or non-finite weight");
    require(!path.nodes.empty(), name + " has no graph nodes");
    for (NodeId node : path.nodes)
      require(node.valid() && node.index() < n, name + " visits a node that is not in the graph");
    require(path.nodes.front() == map.destinations[static_cast<std::size_t>(path.from)].node &&
                path.nodes.back() == map.destinations[static_cast<std::size_t>(path.to)].node,
            name + " does not start and end at its destinations' nodes");
    for (std::size_t k = 1; k < path.nodes.size(); ++k) {
      const NodeId a = path.nodes[k - 1], b = path.nodes[k];
      require(a == b || joined_by_human_edge(map, a, b), name + ": nodes " + std::to_string(a.value) + " and " +
                                                             std::to_string(b.value) +
                                                             " are not joined by a human-passable edge");
    }
  }
}

CompiledMap CompiledMap::from_parts(CompiledMap parts) {
  parts.rebuild_adjacency();
  validate(parts);
  return parts;
}

}  // namespace foresight

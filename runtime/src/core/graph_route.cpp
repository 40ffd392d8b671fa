// Route reconstruction from the distance tables (see graph_route.hpp).
//
// The table is float (about 7 significant digits) and was summed by the map
// compiler, so the equality length + dist(v, to) == dist(node, to) is tested
// with a tolerance of 1 mm plus 1e-6 of the distance: far below any real
// difference between two graph routes (node spacing is metres), far above
// float rounding. The fast path also demands dist(v, to) < dist(node, to),
// which rules out cycles without bookkeeping; only when that fails (an edge
// of (almost) zero length on the way) the walk is repeated with a visited
// set instead. If no neighbour satisfies the equality (a table that does not
// belong to these edges) the result is empty rather than a wrong route.
#include "foresight/runtime/core/graph_route.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace foresight {
namespace {

double tolerance_m(double distance_m) { return 1e-3 + 1e-6 * distance_m; }

bool valid_node(const CompiledMap& map, NodeId n) { return n.valid() && n.index() < map.node_count(); }

// Whose edges and table a walk uses.
enum class Mover { kRobot, kHuman };

// Distances to the route's end, read from the end's row: the graph is
// undirected and the compiler's tables are symmetric bit for bit
// (tests/preprocess/compile_map_test.cpp), so this is d(node, to), and a map
// without dense tables computes one row per route, not one per node walked.
DistanceRow distances_to(const CompiledMap& map, Mover mover, NodeId to) {
  return mover == Mover::kRobot ? map.robot_distances_from(to) : map.human_distances_from(to);
}

bool passable(const GraphEdge& e, Mover mover) { return mover == Mover::kRobot ? e.robot_passable : e.human_passable; }

// The walk's step from `current`; `on_route` null = fast path (strict
// decrease), else a visited set. Invalid when no neighbour fits.
Neighbor step(const CompiledMap& map, Mover mover, const DistanceRow& to_row, NodeId current,
              const std::vector<char>* on_route) {
  const double here = to_row[current];
  const double tol = tolerance_m(here);
  Neighbor next{NodeId(), EdgeId()};
  for (const Neighbor& nb : map.adjacency[current.index()]) {
    const GraphEdge& e = map.edges[nb.edge.index()];
    if (!passable(e, mover)) continue;
    const double there = to_row[nb.node];
    if (on_route ? (*on_route)[nb.node.index()] != 0 : !(there < here)) continue;
    if (!(std::abs(e.length_m + there - here) <= tol)) continue;  // also drops +inf
    if (!next.node.valid() || nb.node < next.node ||
        (nb.node == next.node && e.length_m < map.edges[next.edge.index()].length_m)) {
      next = nb;
    }
  }
  return next;
}

// One walk; `on_route` null = fast path (strict decrease), else a visited set.
bool walk(const CompiledMap& map, Mover mover, const DistanceRow& to_row, NodeId from, NodeId to,
          std::vector<NodeId>& nodes, std::vector<EdgeId>& edges, std::vector<char>* on_route) {
  nodes.clear();
  edges.clear();
  nodes.push_back(from);
  if (on_route) (*on_route)[from.index()] = 1;
  NodeId current = from;
  const std::size_t max_nodes = map.node_count();
  while (current != to) {
    if (nodes.size() >= max_nodes) return false;
    const Neighbor next = step(map, mover, to_row, current, on_route);
    if (!next.node.valid()) return false;
    nodes.push_back(next.node);
    edges.push_back(next.edge);
    if (on_route) (*on_route)[next.node.index()] = 1;
    current = next.node;
  }
  return true;
}

bool shortest_route(const CompiledMap& map, Mover mover, NodeId from, NodeId to, std::vector<NodeId>& nodes,
                    std::vector<EdgeId>& edges) {
  nodes.clear();
  edges.clear();
  const std::size_t n = map.node_count();
  if (!valid_node(map, from) || !valid_node(map, to)) return false;
  if (map.adjacency.size() != n) return false;
  if (from == to) {
    nodes.push_back(from);
    return true;
  }
  const DistanceRow to_row = distances_to(map, mover, to);
  if (!std::isfinite(to_row[from])) return false;
  if (walk(map, mover, to_row, from, to, nodes, edges, nullptr)) return true;
  std::vector<char> on_route(n, 0);
  if (walk(map, mover, to_row, from, to, nodes, edges, &on_route)) return true;
  nodes.clear();
  edges.clear();
  return false;
}

}  // namespace

Neighbor robot_route_step(const CompiledMap& map, const DistanceRow& to_row, NodeId at) {
  return step(map, Mover::kRobot, to_row, at, nullptr);
}

bool robot_route(const CompiledMap& map, NodeId from, NodeId to, std::vector<NodeId>& nodes,
                 std::vector<EdgeId>& edges) {
  return shortest_route(map, Mover::kRobot, from, to, nodes, edges);
}

bool human_route(const CompiledMap& map, NodeId from, NodeId to, std::vector<NodeId>& nodes,
                 std::vector<EdgeId>& edges) {
  return shortest_route(map, Mover::kHuman, from, to, nodes, edges);
}

std::vector<NodeId> robot_route(const CompiledMap& map, NodeId from, NodeId to) {
  std::vector<NodeId> nodes;
  std::vector<EdgeId> edges;
  robot_route(map, from, to, nodes, edges);
  return nodes;
}

EdgeId robot_edge_between(const CompiledMap& map, NodeId a, NodeId b) {
  if (!valid_node(map, a) || !valid_node(map, b) || map.adjacency.size() != map.node_count()) return EdgeId();
  EdgeId best;
  for (const Neighbor& nb : map.adjacency[a.index()]) {
    if (nb.node != b) continue;
    const GraphEdge& e = map.edges[nb.edge.index()];
    if (!e.robot_passable) continue;
    if (!best.valid() || e.length_m < map.edges[best.index()].length_m) best = nb.edge;
  }
  return best;
}

double route_length_m(const CompiledMap& map, const std::vector<NodeId>& route) {
  double sum = 0.0;
  for (std::size_t i = 1; i < route.size(); ++i) {
    const EdgeId e = robot_edge_between(map, route[i - 1], route[i]);
    if (!e.valid()) return std::numeric_limits<double>::infinity();
    sum += map.edges[e.index()].length_m;
  }
  return sum;
}

std::vector<NodeId> largest_robot_component(const CompiledMap& map) {
  const std::size_t n = map.node_count();
  std::vector<char> seen(n, 0);
  std::vector<NodeId> best, current, stack;
  for (std::size_t s = 0; s < n; ++s) {
    if (seen[s]) continue;
    current.clear();
    stack.assign(1, NodeId(static_cast<std::int32_t>(s)));
    seen[s] = 1;
    while (!stack.empty()) {
      const NodeId u = stack.back();
      stack.pop_back();
      current.push_back(u);
      for (const Neighbor& nb : map.adjacency[u.index()]) {
        if (!map.edges[nb.edge.index()].robot_passable || seen[nb.node.index()]) continue;
        seen[nb.node.index()] = 1;
        stack.push_back(nb.node);
      }
    }
    if (current.size() > best.size()) best = current;
  }
  std::sort(best.begin(), best.end());
  return best;
}

}  // namespace foresight

#include "foresight/runtime/core/edge_path.hpp"

#include <algorithm>

#include "foresight/runtime/core/graph_route.hpp"

namespace foresight {

std::vector<Point2> edge_polyline(const CompiledMap& map, EdgeId edge, NodeId from) {
  if (!edge.valid() || edge.index() >= map.edges.size()) return {};
  const GraphEdge& e = map.edges[edge.index()];
  if (from != e.u && from != e.v) return {};
  std::vector<Point2> out;
  if (e.path.size() >= 2) {
    out = e.path;
  } else {
    out = {map.nodes[e.u.index()].position, map.nodes[e.v.index()].position};
  }
  if (from == e.v && from != e.u) std::reverse(out.begin(), out.end());
  return out;
}

void append_edge_polyline(const CompiledMap& map, EdgeId edge, NodeId from, std::vector<Point2>& out) {
  const std::vector<Point2> points = edge_polyline(map, edge, from);
  if (points.size() > 1) out.insert(out.end(), points.begin() + 1, points.end());
}

EdgeId human_edge_between(const CompiledMap& map, NodeId a, NodeId b) {
  if (!a.valid() || !b.valid() || a.index() >= map.adjacency.size()) return EdgeId();
  EdgeId best;
  for (const Neighbor& nb : map.adjacency[a.index()]) {
    if (nb.node != b || !map.edges[nb.edge.index()].human_passable) continue;
    if (!best.valid() || map.edges[nb.edge.index()].length_m < map.edges[best.index()].length_m) best = nb.edge;
  }
  return best;
}

double hop_length_m(const CompiledMap& map, NodeId a, NodeId b) {
  if (a == b) return 0.0;
  const EdgeId e = human_edge_between(map, a, b);
  if (e.valid()) return map.edges[e.index()].length_m;
  return distance_m(map.nodes[a.index()].position, map.nodes[b.index()].position);
}

std::vector<Point2> node_route_polyline(const CompiledMap& map, const std::vector<NodeId>& nodes, bool robot) {
  std::vector<Point2> out;
  if (nodes.empty()) return out;
  out.push_back(map.nodes[nodes.front().index()].position);
  for (std::size_t k = 1; k < nodes.size(); ++k) {
    const NodeId a = nodes[k - 1], b = nodes[k];
    if (a == b) continue;
    const EdgeId e = robot ? robot_edge_between(map, a, b) : human_edge_between(map, a, b);
    if (e.valid()) {
      append_edge_polyline(map, e, a, out);
    } else {
      out.push_back(map.nodes[b.index()].position);
    }
  }
  return out;
}

}  // namespace foresight

#pragma once
// Pieces for hand-made graphs in the runtime tests (graph route, search
// selector): node and edge helpers, and distance tables from a plain
// Floyd–Warshall over the edges each traveller may use.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <utility>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::test {

inline std::vector<NodeId> ids(std::initializer_list<int> v) {
  std::vector<NodeId> out;
  for (int i : v) out.emplace_back(i);
  return out;
}

// Appends a node at (x, y), all else default; returns its index.
inline int add_node(CompiledMap& map, double x, double y) {
  GraphNode n;
  n.position = {x, y};
  map.nodes.push_back(n);
  return static_cast<int>(map.nodes.size()) - 1;
}

// An edge u-v, as long as the straight line between the nodes unless
// `length_m` >= 0 says otherwise (not appended).
inline GraphEdge make_edge(const CompiledMap& map, int u, int v, bool robot, bool human, double length_m = -1.0) {
  GraphEdge e;
  e.u = NodeId(u);
  e.v = NodeId(v);
  const Point2 a = map.nodes[static_cast<std::size_t>(u)].position;
  const Point2 b = map.nodes[static_cast<std::size_t>(v)].position;
  e.length_m = length_m >= 0.0 ? length_m : std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
  e.robot_passable = robot;
  e.human_passable = human;
  return e;
}

// All-pairs shortest path lengths over the robot- (or human-) passable edges.
inline std::vector<float> floyd_warshall(const CompiledMap& m, bool robot) {
  const std::size_t n = m.nodes.size();
  std::vector<double> d(n * n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) d[i * n + i] = 0.0;
  for (const GraphEdge& e : m.edges) {
    if (robot ? !e.robot_passable : !e.human_passable) continue;
    const std::size_t u = e.u.index(), v = e.v.index();
    d[u * n + v] = std::min(d[u * n + v], e.length_m);
    d[v * n + u] = std::min(d[v * n + u], e.length_m);
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) d[i * n + j] = std::min(d[i * n + j], d[i * n + k] + d[k * n + j]);
  return std::vector<float>(d.begin(), d.end());
}

// Adjacency and both distance tables from the nodes and edges.
// Checked as every hand-built map is (CompiledMap::from_parts).
inline void finish_graph(CompiledMap& m) {
  m.robot_distance_m = floyd_warshall(m, true);
  m.human_distance_m = floyd_warshall(m, false);
  m = CompiledMap::from_parts(std::move(m));
}

}  // namespace foresight::test

#include "foresight/runtime/core/route_tree.hpp"

#include <algorithm>
#include <cmath>

namespace foresight {

std::vector<NodeId> RouteTree::route_to(NodeId to) const {
  if (!to.valid() || to.index() >= parent.size() || !reached(to)) return {};
  std::vector<NodeId> route;
  for (NodeId n = to; n.valid(); n = n == root ? NodeId() : parent[n.index()]) route.push_back(n);
  std::reverse(route.begin(), route.end());
  return route;
}

RouteTree robot_route_tree(const CompiledMap& map, NodeId root) {
  const std::size_t n = map.node_count();
  RouteTree t;
  t.root = root;
  t.parent.assign(n, NodeId());
  t.parent_edge.assign(n, EdgeId());
  t.child_offset.assign(n + 1, 0);
  if (!root.valid() || root.index() >= n || map.adjacency.size() != n) return t;
  const DistanceRow from_root = map.robot_distances_from(root);
  for (std::size_t k = 0; k < n; ++k) {
    const NodeId node(static_cast<std::int32_t>(k));
    const double here = from_root[node];
    if (node == root || !std::isfinite(here)) continue;
    const double tol = 1e-3 + 1e-6 * here;  // graph_route.cpp's tolerance
    Neighbor best{NodeId(), EdgeId()};
    for (const Neighbor& nb : map.adjacency[k]) {
      const GraphEdge& e = map.edges[nb.edge.index()];
      if (!e.robot_passable) continue;
      const double there = from_root[nb.node];
      if (!(there < here) || !(std::abs(e.length_m + there - here) <= tol)) continue;
      if (!best.node.valid() || nb.node < best.node ||
          (nb.node == best.node && e.length_m < map.edges[best.edge.index()].length_m)) {
        best = nb;
      }
    }
    t.parent[k] = best.node;
    t.parent_edge[k] = best.edge;
  }
  // A node whose parent chain does not reach the root (a row that does not
  // belong to these edges) is not reached: cut it and what hangs below it.
  std::vector<char> state(n, 0);  // 0 unknown, 1 reaches the root, 2 does not
  state[root.index()] = 1;
  std::vector<std::size_t> chain;
  for (std::size_t k = 0; k < n; ++k) {
    chain.clear();
    std::size_t x = k;
    while (state[x] == 0 && t.parent[x].valid() && chain.size() <= n) {
      chain.push_back(x);
      x = t.parent[x].index();
    }
    const char verdict = state[x] == 1 ? 1 : 2;
    for (std::size_t c : chain) state[c] = verdict;
    if (state[k] == 0) state[k] = 2;
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (state[k] != 1 || k == root.index()) {
      if (k != root.index()) t.parent[k] = NodeId(), t.parent_edge[k] = EdgeId();
      continue;
    }
    ++t.child_offset[t.parent[k].index() + 1];
  }
  for (std::size_t k = 0; k < n; ++k) t.child_offset[k + 1] += t.child_offset[k];
  t.children.assign(t.child_offset[n], NodeId());
  std::vector<std::size_t> fill(t.child_offset.begin(), t.child_offset.end() - 1);
  for (std::size_t k = 0; k < n; ++k) {  // ascending k: children come out sorted
    if (t.parent[k].valid()) t.children[fill[t.parent[k].index()]++] = NodeId(static_cast<std::int32_t>(k));
  }
  return t;
}

}  // namespace foresight

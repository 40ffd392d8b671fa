#include "foresight/render/graph_facts.hpp"

#include <algorithm>

namespace foresight::render {

NodeComponents human_components(const CompiledMap& map) {
  const std::size_t n = map.nodes.size();
  std::vector<int> label(n, -1);
  std::vector<std::size_t> size;
  for (std::size_t start = 0; start < n; ++start) {
    if (label[start] >= 0) continue;
    const int id = static_cast<int>(size.size());
    std::vector<std::size_t> stack{start};
    label[start] = id;
    std::size_t count = 0;
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      ++count;
      if (k >= map.adjacency.size()) continue;
      for (const Neighbor& nb : map.adjacency[k]) {
        if (!map.edges[nb.edge.index()].human_passable || label[nb.node.index()] >= 0) continue;
        label[nb.node.index()] = id;
        stack.push_back(nb.node.index());
      }
    }
    size.push_back(count);
  }
  std::vector<int> order(size.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return size[a] > size[b]; });
  std::vector<int> rank_of(size.size());
  for (std::size_t r = 0; r < order.size(); ++r) rank_of[static_cast<std::size_t>(order[r])] = static_cast<int>(r);
  NodeComponents out;
  out.count = static_cast<int>(size.size());
  out.rank.resize(n);
  for (std::size_t k = 0; k < n; ++k) out.rank[k] = rank_of[static_cast<std::size_t>(label[k])];
  out.largest_share = n ? static_cast<double>(size[static_cast<std::size_t>(order[0])]) / static_cast<double>(n) : 0.0;
  return out;
}

bool shape_blocked(const CompiledMap& map, std::size_t edge) {
  return map.edge_routes.size() == map.edges.size() && map.edge_routes[edge].footprint_blocked;
}

EdgeCounts count_edges(const CompiledMap& map) {
  EdgeCounts c;
  for (std::size_t i = 0; i < map.edges.size(); ++i) {
    const GraphEdge& e = map.edges[i];
    if (shape_blocked(map, i)) ++c.shape_blocked;
    if (e.robot_passable) {
      ++c.robot;
    } else if (e.human_passable) {
      ++c.human_only;
    } else {
      ++c.impassable;
    }
  }
  return c;
}

}  // namespace foresight::render

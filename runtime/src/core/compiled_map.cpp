#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight {

const char* to_string(NodeKind kind) {
  switch (kind) {
    case NodeKind::kCorridor: return "corridor";
    case NodeKind::kJunction: return "junction";
    case NodeKind::kRoom: return "room";
    case NodeKind::kDestination: return "destination";
  }
  return "unknown";
}

NodeId CompiledMap::node_at(double x_m, double y_m) const {
  const int x = grid.world_to_cell_x(x_m);
  const int y = grid.world_to_cell_y(y_m);
  if (!grid.in_bounds(x, y)) return NodeId();
  return NodeId(cell_to_node[grid.index(x, y)]);
}

void CompiledMap::rebuild_adjacency() {
  adjacency.assign(nodes.size(), {});
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const EdgeId id(static_cast<std::int32_t>(e));
    adjacency[edges[e].u.index()].push_back({edges[e].v, id});
    adjacency[edges[e].v.index()].push_back({edges[e].u, id});
  }
}

}  // namespace foresight

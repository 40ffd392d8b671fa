#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight {

const char* to_string(NodeKind kind) {
  switch (kind) {
    case NodeKind::kCorridor:
      return "corridor";
    case NodeKind::kJunction:
      return "junction";
    case NodeKind::kRoom:
      return "room";
    case NodeKind::kDestination:
      return "destination";
  }
  return "unknown";
}

NodeId CompiledMap::node_at(double x_m, double y_m) const {
  const CellCoord c = grid.cell_of({x_m, y_m});
  if (!grid.in_bounds(c.x, c.y)) return NodeId();
  return NodeId(cell_node(grid.index(c.x, c.y)));
}

std::size_t CompiledMap::mapped_cell_count() const {
  std::size_t mapped = 0;
  if (!cell_to_node.empty()) {
    for (auto id : cell_to_node) mapped += id >= 0 ? 1 : 0;
    return mapped;
  }
  for (std::size_t r = 0; r < cell_to_node_runs.run_count(); ++r) {
    if (cell_to_node_runs.value(r) >= 0) mapped += cell_to_node_runs.length(r);
  }
  return mapped;
}

void CompiledMap::rebuild_adjacency() {
  adjacency.assign(nodes.size(), {});
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const EdgeId id(static_cast<std::int32_t>(e));
    adjacency[edges[e].u.index()].push_back({edges[e].v, id});
    adjacency[edges[e].v.index()].push_back({edges[e].u, id});
  }
  robot_rows.rebuild(nodes.size(), edges, Traveller::kRobot);
  human_rows.rebuild(nodes.size(), edges, Traveller::kHuman);
}

}  // namespace foresight

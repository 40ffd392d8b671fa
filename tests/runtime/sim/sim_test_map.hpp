#pragma once
// The small corridor map (and the person model on it) shared by the
// simulator tests (person walker, world, dynamic obstacles).
//
// A 20 m x 3 m corridor at 0.25 m (walls on the border). Nodes 0..11 every
// 1.5 m along y = 1.5 from x = 1.5 to x = 18; destinations a = node 0 and
// b = node 11. Node 12 at (4.5, 2.5) hangs off node 2 by a human-impassable
// edge and lies on no typical path. dt = 1.5 m / 1 m/s = 1.5 s.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "foresight/runtime/core/agent_parameters.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/person_model.hpp"

namespace foresight::test {

inline CompiledMap corridor_map() {
  CompiledMap m;
  OccupancyGrid& g = m.grid;
  g.width_cells = 80;
  g.height_cells = 12;
  g.resolution_m = 0.25;
  g.cells.assign(static_cast<std::size_t>(g.width_cells * g.height_cells), CellState::kOccupied);
  for (int y = 1; y < g.height_cells - 1; ++y) {
    for (int x = 1; x < g.width_cells - 1; ++x) g.cells[g.index(x, y)] = CellState::kFree;
  }
  for (int i = 0; i < 12; ++i) {
    GraphNode n;
    n.position = {1.5 + 1.5 * i, 1.5};
    n.kind = (i == 0 || i == 11) ? NodeKind::kDestination : NodeKind::kCorridor;
    m.nodes.push_back(n);
  }
  m.nodes.push_back(GraphNode{{4.5, 2.5}, NodeKind::kRoom, 0.25, ""});
  for (int i = 0; i < 11; ++i) m.edges.push_back({NodeId(i), NodeId(i + 1), 1.5, 1.25, true, true, {}});
  m.edges.push_back({NodeId(2), NodeId(12), 1.0, 0.25, true, false, {}});
  m.destinations = {{"a", NodeId(0)}, {"b", NodeId(11)}};
  m.cell_to_node.assign(g.cell_count(), -1);
  for (int y = 1; y < g.height_cells - 1; ++y) {
    for (int x = 1; x < g.width_cells - 1; ++x) {
      const double cx = g.cell_center_x_m(x), cy = g.cell_center_y_m(y);
      int node = std::clamp(static_cast<int>(std::lround((cx - 1.5) / 1.5)), 0, 11);
      if (cy > 2.25 && cx > 3.75 && cx < 5.25) node = 12;
      m.cell_to_node[g.index(x, y)] = node;
    }
  }
  return CompiledMap::from_parts(std::move(m));  // the rules every hand-built map meets
}

// The straight walk along the corridor, a -> b (from 0) or b -> a (from 1).
inline TypicalPath straight_path(std::int32_t from, std::int32_t to) {
  TypicalPath p;
  p.from = from;
  p.to = to;
  for (int i = 0; i < 12; ++i) p.nodes.push_back(NodeId(from == 0 ? i : 11 - i));
  p.points = {{1.5, 1.5}, {18.0, 1.5}};
  if (from == 1) std::reverse(p.points.begin(), p.points.end());
  return p;
}

// Always walk to the other end, along the straight path.
inline PersonModel corridor_model() {
  PersonModel m;
  m.transition = {{0.0, 1.0}, {1.0, 0.0}};
  m.paths = {straight_path(0, 1), straight_path(1, 0)};
  m.human = HumanParameters{};  // 0.5-1.2 m/s, waits 10-60 s, 4 visits
  return m;
}

}  // namespace foresight::test

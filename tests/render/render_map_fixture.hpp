#pragma once
// A hand-built compiled map for the drawing tests (tests/render/ and the
// `render` / `view` CLI tests): small enough to check pixels and page data by hand.
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::test {

// 5 m x 3 m at 0.25 m (20 x 12 cells): an occupied border, an occupied block
// at the bottom (x 1.5-2.0 m, y 0.25-0.75 m) whose mirror image at the top is
// free, and an unknown patch top right. Four nodes along y = 1.5 m:
//   0 destination "desk" (1,1.5) -e0 robot- 1 junction (2,1.5) -e1 human-only-
//   2 corridor (3,1.5) -e2 impassable- 3 room (4,1.5)
inline CompiledMap render_map_fixture() {
  CompiledMap m;
  m.format_version = kArtifactFormatVersion;
  m.grid.width_cells = 20;
  m.grid.height_cells = 12;
  m.grid.resolution_m = 0.25;
  m.grid.cells.assign(20 * 12, CellState::kFree);
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 20; ++x) {
      CellState& c = m.grid.cells[m.grid.index(x, y)];
      if (x == 0 || y == 0 || x == 19 || y == 11) c = CellState::kOccupied;
      if (x >= 6 && x <= 7 && y >= 1 && y <= 2) c = CellState::kOccupied;
      if (x >= 16 && x <= 18 && y >= 8 && y <= 10) c = CellState::kUnknown;
    }
  }
  const NodeKind kinds[] = {NodeKind::kDestination, NodeKind::kJunction, NodeKind::kCorridor, NodeKind::kRoom};
  for (int i = 0; i < 4; ++i) {
    GraphNode n;
    n.position = {1.0 + i, 1.5};
    n.kind = kinds[i];
    n.clearance_m = 0.6;
    if (i == 0) n.name = "desk";
    m.nodes.push_back(n);
  }
  auto edge = [&](int u, int v, bool robot, bool human) {
    GraphEdge e;
    e.u = NodeId(u);
    e.v = NodeId(v);
    e.length_m = 1.0;
    e.clearance_m = robot ? 0.5 : human ? 0.22 : 0.1;
    e.robot_passable = robot;
    e.human_passable = human;
    m.edges.push_back(e);
  };
  edge(0, 1, true, true);
  edge(1, 2, false, true);
  edge(2, 3, false, false);
  m.destinations.push_back({"desk", NodeId(0)});
  m.cell_to_node.assign(m.grid.cells.size(), -1);
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 20; ++x) {
      if (m.grid.at(x, y) == CellState::kFree) m.cell_to_node[m.grid.index(x, y)] = std::min(3, x / 5);
    }
  }
  m.node_component.assign(4, 0);
  m.component_count = 1;
  m.visible_nodes = {{NodeId(0), NodeId(1)}, {NodeId(0), NodeId(1), NodeId(2)}, {NodeId(1), NodeId(2)}, {NodeId(3)}};
  // Node 0 sees the rectangle x 0.25-2.2, y 0.8-2.75 (CCW).
  m.visibility_polygons.assign(4, {});
  m.visibility_polygons[0] = {{0.25, 0.8}, {2.2, 0.8}, {2.2, 2.75}, {0.25, 2.75}};
  m.fov_nodes = {{NodeId(1)}, {NodeId(0)}, {NodeId(2)}, {NodeId(1)}, {}, {}};
  m.robot_distance_m.assign(16, kUnreachable);
  m.human_distance_m.assign(16, kUnreachable);
  m.free_space_rings = {
      {{0.25, 0.25}, {1.5, 0.25}, {1.5, 0.75}, {2.0, 0.75}, {2.0, 0.25}, {4.75, 0.25}, {4.75, 2.75}, {0.25, 2.75}}};
  m.rebuild_adjacency();
  return m;
}

}  // namespace foresight::test

// build_graph (graph_builder.cpp) on its own: hand-made skeletons on tiny
// grids with node positions, edge lengths and coverage worked out by hand,
// then the graph_checks.hpp invariants on the result.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "foresight/preprocess/walkable_regions.hpp"
#include "foresight/runtime/core/agent_parameters.hpp"
#include "foresight/runtime/core/clearance_field.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/occupancy_grid.hpp"
#include "foresight/runtime/core/robot_footprint.hpp"
#include "graph_builder.hpp"
#include "graph_checks.hpp"
#include "grid_builder.hpp"

namespace foresight::test {
namespace {

using detail::BuiltGraph;
using detail::FixedNode;
using detail::SkeletonSegment;

struct Built {
  OccupancyGrid grid;
  WalkableRegions regions;
  BuiltGraph graph;
  CompiledMap map;  // the graph as a CompiledMap, for graph_checks.hpp
};

Built build(const OccupancyGrid& grid, const std::vector<SkeletonSegment>& skeleton,
            const std::vector<FixedNode>& fixed = {}) {
  const AgentParameters params;  // spacing 1.5 m, person 0.2 m, robot 0.25 m
  Built b;
  b.grid = grid;
  b.regions = label_walkable_regions(grid, params.human.radius_m, inscribed_robot_radius_m(params.robot),
                                     params.cleanup.min_region_area_m2);
  const ClearanceField clearance(grid);
  b.graph = detail::build_graph(grid, b.regions, clearance, skeleton, fixed, params);
  b.map.parameters = params;
  b.map.grid = grid;
  b.map.nodes = b.graph.nodes;
  b.map.edges = b.graph.edges;
  b.map.cell_to_node = b.graph.cell_to_node;
  return b;
}

void expect_graph_invariants(const CompiledMap& m) {
  EXPECT_TRUE(nodes_on_walkable_cells(m));
  EXPECT_TRUE(edge_paths_follow_free_space(m));
  EXPECT_TRUE(one_human_component_per_walkable_region(m));
  EXPECT_TRUE(one_robot_component_per_robot_region(m));
  EXPECT_TRUE(walkable_cells_near_own_nodes(m));
  EXPECT_TRUE(no_clustered_nodes(m));
}

// A straight corridor [0.5, 9.5] x [0.5, 1.6] at 0.1 m (90 x 11 free cells)
// and its centre line y = 1.05 from x = 1.05 to 8.95 (half a width, 0.55 m,
// in from each end), as medial_axis gives it. A person (0.2 m) fits on
// cells whose centre is >= 0.2 m from every wall cell's centre: x centres
// 0.65..9.35, y 0.65..1.45, 88 x 9 = 792 walkable cells. The robot (0.25 m,
// exact): x 0.75..9.25, y 0.75..1.35, 86 x 7 cells.
OccupancyGrid corridor() {
  GridBuilder b(10.0, 2.1, 0.1);
  b.carve(0.5, 0.5, 9.5, 1.6);
  return b.map.grid;
}
const std::vector<SkeletonSegment> kCentreLine{{{1.05, 1.05}, {8.95, 1.05}}};

TEST(GraphBuilder, StraightCorridorIsAChainAlongItsCentreLine) {
  // The two skeleton ends are nodes; the 7.9 m between them splits into
  // round(7.9 / 1.5) = 5 pieces of 1.58 m: nodes at x = 1.05, 2.63, 4.21,
  // 5.79, 7.37, 8.95, in that order. Their cells' centres are 1.05, 2.65,
  // 4.25, 5.75, 7.35, 8.95; the farthest walkable cell is midway in a
  // 1.6 m gap on the outer row, 0.8 m along and 0.4 m across: geodesically
  // (octile) 0.4 + 0.4 sqrt2 = 0.966 m, under a spacing, so coverage adds
  // no node. Edges join neighbours only, along the straight centre line,
  // 1.58 m each, 7.9 m in all, and every one is drivable.
  const Built b = build(corridor(), kCentreLine);
  ASSERT_EQ(b.regions.count(), 1);
  ASSERT_EQ(b.regions.region_cells[0], 792);
  const BuiltGraph& g = b.graph;
  ASSERT_EQ(g.nodes.size(), 6u);
  const double xs[6] = {1.05, 2.63, 4.21, 5.79, 7.37, 8.95};
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR(g.nodes[k].position.x_m, xs[k], 1e-9) << k;
    EXPECT_NEAR(g.nodes[k].position.y_m, 1.05, 1e-9) << k;
    EXPECT_EQ(g.nodes[k].kind, NodeKind::kCorridor) << k;
    EXPECT_EQ(g.node_region[k], 0) << k;
  }
  EXPECT_EQ(g.coverage_nodes, 0u);
  EXPECT_EQ(g.robot_region_nodes, 0u);
  EXPECT_EQ(g.merged_nodes, 0u);
  EXPECT_NEAR(g.max_cell_to_node_m, 0.4 + 0.4 * std::sqrt(2.0), 1e-5);

  ASSERT_EQ(g.edges.size(), 5u);
  double total = 0.0;
  for (std::size_t i = 0; i < g.edges.size(); ++i) {
    const GraphEdge& e = g.edges[i];
    EXPECT_EQ(e.u.value, static_cast<std::int32_t>(i)) << "a chain 0-1-2-3-4-5";
    EXPECT_EQ(e.v.value, static_cast<std::int32_t>(i + 1));
    EXPECT_NEAR(e.length_m, 1.58, 1e-9) << i;
    EXPECT_TRUE(e.human_passable);
    EXPECT_TRUE(e.robot_passable);
    // 0.55 m from both walls along the centre line, stored capped at
    // max(robot, person radius) + 2 cells = 0.45 m (docs/artifact-format.md).
    EXPECT_NEAR(e.clearance_m, 0.45, 1e-6) << i;
    total += e.length_m;
  }
  EXPECT_NEAR(total, 7.9, 1e-9);

  // Every free cell maps to a node; a walkable cell to the node whose cell
  // is nearest along the corridor (octile distance grows with the distance
  // along it at a fixed offset across).
  const OccupancyGrid& grid = b.grid;
  const double node_cell_x[6] = {1.05, 2.65, 4.25, 5.75, 7.35, 8.95};
  for (int y = 0; y < grid.height_cells; ++y) {
    for (int x = 0; x < grid.width_cells; ++x) {
      const std::size_t c = grid.index(x, y);
      if (!grid.is_free(x, y)) {
        EXPECT_EQ(g.cell_to_node[c], -1);
        continue;
      }
      ASSERT_GE(g.cell_to_node[c], 0) << x << "," << y;
      if (!b.regions.walkable(c)) continue;
      const double cx = grid.cell_center_x_m(x);
      double best = 1e9;
      for (double nx : node_cell_x) best = std::min(best, std::abs(cx - nx));
      EXPECT_NEAR(std::abs(cx - node_cell_x[g.cell_to_node[c]]), best, 1e-9) << x << "," << y;
    }
  }
  // The narrow free cells at the two ends belong to the end nodes.
  EXPECT_EQ(g.cell_to_node[grid.index(grid.world_to_cell_x(0.55), grid.world_to_cell_y(1.05))], 0);
  EXPECT_EQ(g.cell_to_node[grid.index(grid.world_to_cell_x(9.45), grid.world_to_cell_y(1.05))], 5);
  expect_graph_invariants(b.map);
}

TEST(GraphBuilder, DestinationComesFirstAndDisplacesNearbySkeletonNodes) {
  // The corridor with a destination "desk" at (5.05, 1.05): node 0. The
  // skeleton samples at 4.21 and 5.79 lie 0.84 and 0.74 m from it, within
  // 0.6 spacing (0.9 m): dropped. Nodes: desk, then 1.05, 2.63, 7.37, 8.95.
  // Edges: 1.05-2.63 (1.58), 2.63-desk (2.42), desk-7.37 (2.32),
  // 7.37-8.95 (1.58), 7.9 m in all. The widest gap, 2.65 to 5.05 between
  // node cells, leaves a cell 1.2 m along and 0.4 m across: 0.8 + 0.4 sqrt2
  // = 1.366 m, still under a spacing.
  const Built b = build(corridor(), kCentreLine, {{"desk", {5.05, 1.05}}});
  const BuiltGraph& g = b.graph;
  ASSERT_EQ(g.nodes.size(), 5u);
  EXPECT_EQ(g.nodes[0].kind, NodeKind::kDestination);
  EXPECT_EQ(g.nodes[0].name, "desk");
  EXPECT_EQ(g.nodes[0].position.x_m, 5.05);
  EXPECT_EQ(g.nodes[0].position.y_m, 1.05);
  const double xs[5] = {5.05, 1.05, 2.63, 7.37, 8.95};
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(g.nodes[k].position.x_m, xs[k], 1e-9) << k;
  EXPECT_EQ(g.coverage_nodes, 0u);
  EXPECT_NEAR(g.max_cell_to_node_m, 0.8 + 0.4 * std::sqrt(2.0), 1e-5);

  std::set<std::pair<std::int32_t, std::int32_t>> pairs;
  double total = 0.0;
  for (const GraphEdge& e : g.edges) {
    pairs.insert({e.u.value, e.v.value});
    EXPECT_NEAR(e.length_m, std::abs(xs[e.u.index()] - xs[e.v.index()]), 1e-9);
    total += e.length_m;
  }
  EXPECT_EQ(pairs, (std::set<std::pair<std::int32_t, std::int32_t>>{{0, 2}, {0, 3}, {1, 2}, {3, 4}}));
  EXPECT_EQ(g.edges.size(), 4u);
  EXPECT_NEAR(total, 7.9, 1e-9);
  expect_graph_invariants(b.map);
}

TEST(GraphBuilder, RoomsWithoutSkeletonAreCoveredAndStayApart) {
  // Two 3 x 3 m rooms side by side, [0.5, 3.5] and [4.0, 7.0] x [0.5, 3.5]
  // at 0.1 m, a 0.5 m wall between them, and no skeleton at all: coverage
  // alone places the nodes (all `room` nodes). A room has 28 x 28 walkable
  // cells (centres 0.65..3.35 m), whose corner cells lie 1.35 sqrt2 = 1.91 m
  // from its centre, more than a spacing: each room needs at least two nodes. Every walkable cell
  // ends within a spacing of a node of its own room; no edge crosses the wall.
  GridBuilder gb(7.5, 4.0, 0.1);
  gb.carve(0.5, 0.5, 3.5, 3.5).carve(4.0, 0.5, 7.0, 3.5);
  const Built b = build(gb.map.grid, {});
  ASSERT_EQ(b.regions.count(), 2);
  EXPECT_EQ(b.regions.region_cells[0], 28 * 28);
  EXPECT_EQ(b.regions.region_cells[1], 28 * 28);
  const BuiltGraph& g = b.graph;
  EXPECT_EQ(g.coverage_nodes, g.nodes.size());
  std::size_t per_region[2] = {0, 0};
  for (std::size_t k = 0; k < g.nodes.size(); ++k) {
    EXPECT_EQ(g.nodes[k].kind, NodeKind::kRoom) << k;
    ASSERT_GE(g.node_region[k], 0);
    ASSERT_LT(g.node_region[k], 2);
    ++per_region[g.node_region[k]];
  }
  EXPECT_GE(per_region[0], 2u);
  EXPECT_GE(per_region[1], 2u);
  EXPECT_LE(g.max_cell_to_node_m, 1.5);
  for (const GraphEdge& e : g.edges) {
    EXPECT_EQ(g.node_region[e.u.index()], g.node_region[e.v.index()]) << "an edge through the wall";
  }
  expect_graph_invariants(b.map);
}

}  // namespace
}  // namespace foresight::test

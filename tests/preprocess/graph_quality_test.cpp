// measure_graph_quality on hand-built graphs whose answer is known.
#include "foresight/preprocess/graph_quality.hpp"

#include <gtest/gtest.h>

namespace foresight {
namespace {

// A 6 x 2 cell corridor at 0.5 m, one walkable region (every cell), four
// nodes; edges 0-1 and 2-3 only, so the region's graph is split in two.
struct SplitCorridor {
  CompiledMap map;
  WalkableRegions regions;
  SplitCorridor() {
    map.grid.width_cells = 6;
    map.grid.height_cells = 2;
    map.grid.resolution_m = 0.5;
    map.grid.cells.assign(12, CellState::kFree);
    for (int k = 0; k < 4; ++k) map.nodes.push_back({{0.25 + 0.75 * k, 0.5}, NodeKind::kCorridor, 0.5, ""});
    GraphEdge e;
    e.human_passable = e.robot_passable = true;
    e.u = NodeId(0), e.v = NodeId(1);
    map.edges.push_back(e);
    e.u = NodeId(2), e.v = NodeId(3), e.robot_passable = false;
    map.edges.push_back(e);
    regions.region.assign(12, 0);
    regions.region_cells = {12};
    regions.robot_region.assign(12, 0);
    regions.robot_region_count = 1;
  }
};

TEST(GraphQuality, CountsASplitRegionAndItsComponents) {
  SplitCorridor c;
  const GraphQuality q = measure_graph_quality(c.map, c.regions, 0.7);
  EXPECT_EQ(q.walkable_regions, 1);
  EXPECT_EQ(q.human_components, 2);
  EXPECT_EQ(q.regions_with_split_graph, 1);
  EXPECT_EQ(q.robot_components, 3) << "{0, 1}, {2}, {3} over robot-passable edges";
  EXPECT_EQ(q.robot_regions_with_split_graph, 1);
  EXPECT_DOUBLE_EQ(q.largest_component_node_share, 0.5);
  EXPECT_EQ(q.impassable_edges, 0u);
  EXPECT_EQ(q.nodes_outside_walkable, 0u);
  EXPECT_DOUBLE_EQ(q.max_cell_to_node_m, 0.7);
}

TEST(GraphQuality, JoinedRegionIsWholeAndNodesOffRegionsAreCounted) {
  SplitCorridor c;
  GraphEdge e = c.map.edges[0];
  e.u = NodeId(1), e.v = NodeId(2);
  c.map.edges.push_back(e);
  c.map.edges[1].human_passable = false;  // 2-3 now too narrow for both
  c.map.edges[1].robot_passable = false;
  c.regions.region[c.map.grid.index(5, 1)] = -1;  // node 3 at (2.5, 0.5): its cell leaves the region
  const GraphQuality q = measure_graph_quality(c.map, c.regions, 0.0);
  EXPECT_EQ(q.regions_with_split_graph, 0);
  EXPECT_EQ(q.impassable_edges, 1u);
  EXPECT_EQ(q.nodes_outside_walkable, 1u);
  const auto manifest = quality_manifest(q);
  ASSERT_FALSE(manifest.empty());
  for (const auto& [key, value] : manifest) EXPECT_EQ(key.rfind("quality.", 0), 0u) << key;
}

}  // namespace
}  // namespace foresight

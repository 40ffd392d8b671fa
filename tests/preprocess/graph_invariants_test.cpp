// Graph invariants on every shipped environment and every real map in
// data/maps (graph_checks.hpp): nodes on walkable cells, edge paths
// where the traveller fits, one graph component per walkable (and robot)
// region, every walkable cell near a node of its own region, no clusters of
// nodes, and the CGAL visibility sets agreeing with grid ray casting.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <queue>

#include "foresight/preprocess/compile_map.hpp"
#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/core/grid_line_of_sight.hpp"
#include "foresight/runtime/core/map_summary.hpp"
#include "foresight/runtime/core/route_tree.hpp"
#include "graph_checks.hpp"
#include "test_paths.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> map_inputs() {
  std::vector<std::string> inputs;
  const fs::path data = fs::path(test::source_dir()) / "data";
  for (const char* env : {"known_a", "known_b", "follow", "find1", "find2", "find3"}) {
    inputs.push_back((data / env / "scenario.yaml").string());
  }
  std::vector<std::string> real;
  for (const auto& dir : fs::directory_iterator(test::real_maps_dir())) {
    // nav2_fixtures is nav2_map_server's 1 x 1 m loader fixture: a map for
    // the image reader, too small for a person to fit, not a building.
    if (!dir.is_directory() || dir.path().filename() == "nav2_fixtures") continue;
    for (const auto& f : fs::directory_iterator(dir.path())) {
      if (f.path().extension() == ".yaml") real.push_back(f.path().string());
    }
  }
  std::sort(real.begin(), real.end());
  inputs.insert(inputs.end(), real.begin(), real.end());
  return inputs;
}

const CompiledMap& compiled(const std::string& input) {
  static std::map<std::string, std::unique_ptr<CompiledMap>> cache;
  auto& slot = cache[input];
  if (!slot) {
    NullProgress progress;
    slot = std::make_unique<CompiledMap>(compile_file(input, CompileOptions{}, progress));
  }
  return *slot;
}

std::string test_name(const testing::TestParamInfo<std::string>& info) {
  const fs::path p(info.param);
  std::string name = p.parent_path().filename().string() + "_" + p.stem().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

class GraphInvariants : public testing::TestWithParam<std::string> {};

TEST_P(GraphInvariants, NodesLieOnWalkableCells) {
  const CompiledMap& m = compiled(GetParam());
  ASSERT_GT(m.nodes.size(), 0u);
  EXPECT_TRUE(test::nodes_on_walkable_cells(m));
}

TEST_P(GraphInvariants, EdgePathsStayWhereTheTravellerFits) {
  EXPECT_TRUE(test::edge_paths_follow_free_space(compiled(GetParam())));
}

TEST_P(GraphInvariants, OneHumanComponentPerWalkableRegion) {
  const CompiledMap& m = compiled(GetParam());
  EXPECT_TRUE(test::one_human_component_per_walkable_region(m));
  EXPECT_EQ(manifest_value(m, "quality.regions_with_split_graph"), "0");
}

TEST_P(GraphInvariants, OneRobotComponentPerRobotRegion) {
  const CompiledMap& m = compiled(GetParam());
  EXPECT_TRUE(test::one_robot_component_per_robot_region(m));
  EXPECT_EQ(manifest_value(m, "quality.robot_regions_with_split_graph"), "0");
}

TEST_P(GraphInvariants, EveryWalkableCellIsNearANodeOfItsRegion) {
  const CompiledMap& m = compiled(GetParam());
  double worst_m = 0.0;
  EXPECT_TRUE(test::walkable_cells_near_own_nodes(m, &worst_m));
  RecordProperty("worst_cell_to_node_m", std::to_string(worst_m));
  // Free cells outside every walkable region still map to a node when a
  // free path leads to one.
  std::size_t free = 0, mapped = 0;
  for (std::size_t c = 0; c < m.grid.cell_count(); ++c) {
    if (m.grid.cells[c] != CellState::kFree) continue;
    ++free;
    mapped += m.cell_to_node[c] >= 0 ? 1 : 0;
  }
  EXPECT_GT(mapped, free / 2);
}

TEST_P(GraphInvariants, NoClusteredNodes) { EXPECT_TRUE(test::no_clustered_nodes(compiled(GetParam()))); }

TEST_P(GraphInvariants, VisibilityAgreesWithGridRayCasting) {
  const CompiledMap& m = compiled(GetParam());
  std::size_t pairs = 0, agree = 0;
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    std::vector<char> in_ok(m.nodes.size(), 0);
    for (NodeId j : m.visible_nodes[k]) in_ok[j.index()] = 1;
    EXPECT_TRUE(in_ok[k]) << "O_k must contain k";
    for (std::size_t j = 0; j < m.nodes.size(); ++j) {
      if (j == k) continue;
      const Point2 a = m.nodes[k].position, b = m.nodes[j].position;
      if (std::hypot(a.x_m - b.x_m, a.y_m - b.y_m) > m.parameters.robot.range_m) {
        EXPECT_FALSE(in_ok[j]) << "node " << j << " beyond range in O_" << k;
        continue;
      }
      ++pairs;
      agree += (grid_line_of_sight(m.grid, a, b) == static_cast<bool>(in_ok[j])) ? 1 : 0;
    }
  }
  ASSERT_GT(pairs, 0u);
  const double rate = static_cast<double>(agree) / pairs;
  RecordProperty("agreement", std::to_string(rate));
  EXPECT_GE(rate, 0.98) << agree << " of " << pairs << " pairs agree";
}

// The full selector takes robot_route()'s routes off the route tree where
// RobotRouteSteps says they are the tree's (route_tree.hpp): on every map
// with dense tables, for every pair (every 16th root above 600 nodes), the
// table's route is robot_route()'s and its verdict is the comparison's.
TEST_P(GraphInvariants, RobotRouteStepsGiveRobotRoutesAndTellTreeRoutes) {
  const CompiledMap& m = compiled(GetParam());
  if (!m.has_dense_distances()) GTEST_SKIP() << "no dense tables";
  const RobotArcs arcs = robot_arcs(m);
  const RobotRouteSteps steps = robot_route_steps(m, arcs);
  ASSERT_FALSE(steps.empty());
  const std::size_t n = m.node_count();
  const std::size_t stride = n > 600 ? 16 : 1;
  std::vector<NodeId> route, from_steps, tree_route;
  std::vector<EdgeId> edges, steps_edges;
  std::size_t pairs = 0, tree_routes = 0;
  RouteTree tree;
  for (std::size_t r = 0; r < n; r += stride) {
    const NodeId root(static_cast<std::int32_t>(r));
    robot_route_tree_into(m, arcs, root, tree);
    for (std::size_t k = 0; k < n; ++k) {
      const NodeId to(static_cast<std::int32_t>(k));
      const bool found = robot_route(m, root, to, route, edges);
      if (steps.route(arcs, root, to, from_steps, steps_edges)) {
        ASSERT_TRUE(found) << r << " -> " << k;
        ASSERT_EQ(from_steps, route) << r << " -> " << k;
        ASSERT_EQ(steps_edges, edges) << r << " -> " << k;
      }
      if (k == r || !tree.route_to(to, tree_route)) continue;
      ++pairs;
      const bool same = found && route == tree_route;
      tree_routes += same ? 1 : 0;
      ASSERT_EQ(steps.gives_tree_route(arcs, tree, to), same) << r << " -> " << k;
    }
  }
  RecordProperty("tree_routes", std::to_string(tree_routes) + " of " + std::to_string(pairs));
  EXPECT_GT(pairs, 0u);
}

INSTANTIATE_TEST_SUITE_P(Maps, GraphInvariants, testing::ValuesIn(map_inputs()), test_name);

}  // namespace
}  // namespace foresight

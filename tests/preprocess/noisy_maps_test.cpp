// The map compiler on what real maps bring (issue: real building maps):
// SLAM specks on a floor, a chair half-blocking a door, a corridor one cell
// wider than a person, a noisy OctoMap of an office, and find1 at coarse
// node spacings. Every map must give one human-graph component per walkable
// region, edge paths where the traveller fits, and nodes near every
// walkable cell (graph_checks.hpp).
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <random>

#include "foresight/preprocess/compile_map.hpp"
#include "foresight/preprocess/map_source.hpp"
#include "foresight/preprocess/scenario.hpp"
#include "foresight/runtime/core/grid_line_of_sight.hpp"
#include "foresight/runtime/core/map_summary.hpp"
#include "graph_checks.hpp"
#include "grid_builder.hpp"
#include "test_paths.hpp"

namespace foresight {
namespace {

using test::GridBuilder;

CompiledMap compile(const LoadedMap& map, const Scenario& scenario = {}) {
  NullProgress progress;
  return compile_map(map, scenario, CompileOptions{}, progress);
}

void expect_sound_graph(const CompiledMap& m) {
  EXPECT_TRUE(test::nodes_on_walkable_cells(m));
  EXPECT_TRUE(test::edge_paths_follow_free_space(m));
  EXPECT_TRUE(test::one_human_component_per_walkable_region(m));
  EXPECT_TRUE(test::one_robot_component_per_robot_region(m));
  EXPECT_TRUE(test::walkable_cells_near_own_nodes(m));
  EXPECT_TRUE(test::no_clustered_nodes(m));
}

std::size_t human_components(const CompiledMap& m) {
  const auto roots = test::graph_components(m, [](const GraphEdge& e) { return e.human_passable; });
  return std::set<std::size_t>(roots.begin(), roots.end()).size();
}

TEST(NoisyMaps, SaltAndPepperFloorIsOneComponent) {
  // A 14 x 9 m office: two rooms and a corridor, the floor sprinkled with
  // 1-4 cell occupied specks (SLAM noise) and the walls with free holes.
  GridBuilder b(14.0, 9.0, 0.05);
  b.carve(0.5, 0.5, 13.5, 3.0).carve(0.5, 4.0, 6.5, 8.5).carve(7.5, 4.0, 13.5, 8.5);
  b.carve(2.5, 2.9, 3.5, 4.1).carve(10.0, 2.9, 11.0, 4.1);  // doors
  std::mt19937 rng(7);
  auto& g = b.map.grid;
  for (int i = 0; i < 400; ++i) {
    const int x = static_cast<int>(rng() % static_cast<unsigned>(g.width_cells));
    const int y = static_cast<int>(rng() % static_cast<unsigned>(g.height_cells));
    const int size = 1 + static_cast<int>(rng() % 2u);
    const bool salt = g.at(x, y) == CellState::kFree;
    for (int dy = 0; dy < size; ++dy) {
      for (int dx = 0; dx < size; ++dx) {
        if (g.in_bounds(x + dx, y + dy))
          g.cells[g.index(x + dx, y + dy)] = salt ? CellState::kOccupied : CellState::kFree;
      }
    }
  }
  const CompiledMap m = compile(b.map);
  expect_sound_graph(m);
  EXPECT_EQ(human_components(m), 1u) << "the specks must not split the office";
  EXPECT_GT(std::stoi(manifest_value(m, "quality.cleanup.specks_ignored")), 100);
  EXPECT_EQ(manifest_value(m, "quality.impassable_edges"), "0");
  // Where a speck blocks the straight line between two nodes, the edge
  // walks round it instead of being dropped or declared impassable.
  std::size_t bent = 0;
  for (const auto& e : m.edges) {
    if (grid_line_of_sight(m.grid, m.nodes[e.u.index()].position, m.nodes[e.v.index()].position)) continue;
    ++bent;
    EXPECT_TRUE(e.human_passable);
    EXPECT_GT(e.path.size(), 2u);
  }
  EXPECT_GT(bent, 0u);
}

TEST(NoisyMaps, ChairHalfBlockingADoorLeavesItToThePerson) {
  // Two 4 x 4 m rooms, a 0.9 m door, a 0.45 m chair in one half of it: a
  // person (r 0.2 m) passes the 0.45 m gap, the robot (r 0.3 m) does not.
  GridBuilder b(10.0, 5.0, 0.05);
  b.carve(0.5, 0.5, 4.5, 4.5).carve(5.5, 0.5, 9.5, 4.5).carve(4.4, 2.05, 5.6, 2.95);
  b.block(4.8, 2.5, 5.25, 2.95);
  Scenario s;
  s.parameters.robot.radius_m = 0.3;
  s.parameters.human.radius_m = 0.2;
  const CompiledMap m = compile(b.map, s);
  expect_sound_graph(m);
  EXPECT_EQ(human_components(m), 1u);
  std::size_t human_only = 0;
  for (const auto& e : m.edges) human_only += e.human_passable && !e.robot_passable;
  EXPECT_GE(human_only, 1u);
  const NodeId left = m.node_at(2.5, 2.5), right = m.node_at(7.5, 2.5);
  ASSERT_TRUE(left.valid() && right.valid());
  EXPECT_EQ(m.robot_distance(left, right), kUnreachable);
  EXPECT_LT(m.human_distance(left, right), 7.0f);
}

TEST(NoisyMaps, CorridorOneCellWiderThanAPersonIsWalkable) {
  // Two rooms joined by a 4 m corridor 0.45 m wide: 2 x 0.2 m + one cell.
  GridBuilder b(13.0, 5.0, 0.05);
  b.carve(0.5, 0.5, 4.5, 4.5).carve(8.5, 0.5, 12.5, 4.5).carve(4.4, 2.275, 8.6, 2.725);
  Scenario s;
  s.parameters.human.radius_m = 0.2;
  const CompiledMap m = compile(b.map, s);
  expect_sound_graph(m);
  EXPECT_EQ(human_components(m), 1u);
  const NodeId left = m.node_at(2.5, 2.5), right = m.node_at(10.5, 2.5);
  ASSERT_TRUE(left.valid() && right.valid());
  EXPECT_LT(m.human_distance(left, right), 10.0f);
}

// An office floor as an OctoMap: walls, desks at 0.7-0.8 m, a door, and
// noise (stray occupied voxels in the 0.5-1.5 m band, unobserved columns).
TEST(NoisyMaps, NoisyOfficeOctomapKeepsOfficesJoinedToTheCorridor) {
  const std::string dir = test::make_temp_dir("office_octomap");
  constexpr double kRes = 0.1;
  octomap::OcTree tree(kRes);
  std::mt19937 rng(3);
  auto point = [](int ix, int iy, int iz) {
    return octomap::point3d(static_cast<float>((ix + 0.5) * kRes), static_cast<float>((iy + 0.5) * kRes),
                            static_cast<float>((iz + 0.5) * kRes));
  };
  // 16 x 10 m: a corridor y in [0, 3) and three offices y in [3.2, 10) joined by 1 m doors.
  for (int ix = 0; ix < 160; ++ix) {
    for (int iy = 0; iy < 100; ++iy) {
      const bool outer = ix == 0 || ix == 159 || iy == 0 || iy == 99;
      const bool corridor_wall =
          (iy == 30 || iy == 31) && !((ix >= 20 && ix < 30) || (ix >= 75 && ix < 85) || (ix >= 130 && ix < 140));
      const bool office_wall = iy > 31 && (ix == 53 || ix == 106);
      const bool desk =
          iy >= 70 && iy < 80 && ((ix >= 10 && ix < 40) || (ix >= 65 && ix < 95) || (ix >= 120 && ix < 150));
      const bool unobserved = rng() % 100u < 3;  // columns the sensor never saw in the band
      for (int iz = 0; iz < 20; ++iz) {
        const bool wall = outer || corridor_wall || office_wall;
        const bool desk_top = desk && (iz == 7);
        const bool stray = iz >= 5 && iz < 15 && rng() % 2000u == 0;
        if (wall || desk_top || stray) {
          tree.updateNode(point(ix, iy, iz), true);
        } else if (!unobserved) {
          tree.updateNode(point(ix, iy, iz), false);
        }
      }
    }
  }
  tree.updateInnerOccupancy();
  const std::string path = dir + "/office.bt";
  ASSERT_TRUE(tree.writeBinary(path));
  OctomapProjection band;
  band.z_min_m = 0.5;
  band.z_max_m = 1.5;
  const LoadedMap loaded = load_map(path, band);
  const CompiledMap m = compile(loaded, default_scenario(path));
  expect_sound_graph(m);
  EXPECT_EQ(human_components(m), 1u) << "offices must stay joined to the corridor";
  const NodeId corridor = m.node_at(8.0, 1.5), office = m.node_at(2.5, 5.0);
  ASSERT_TRUE(corridor.valid() && office.valid());
  EXPECT_LT(m.robot_distance(corridor, office), 15.0f) << "the robot fits through a 1 m door";
}

class Find1Spacing : public testing::TestWithParam<double> {};

TEST_P(Find1Spacing, CompilesIntoOneComponent) {
  Scenario s = load_scenario(test::source_dir() + "/data/find1/scenario.yaml");
  s.parameters.graph.node_spacing_m = GetParam();
  const LoadedMap map = load_map(s.map_path, OctomapProjection{});
  const CompiledMap m = compile(map, s);  // throws if the person model cannot join two destinations
  expect_sound_graph(m);
  EXPECT_EQ(human_components(m), 1u);
  EXPECT_EQ(m.person.paths.size() > 0, true);
}

INSTANTIATE_TEST_SUITE_P(NodeSpacing, Find1Spacing, testing::Values(1.0, 2.0, 3.0),
                         [](const testing::TestParamInfo<double>& spacing) {
                           return "m" + std::to_string(static_cast<int>(spacing.param));
                         });

}  // namespace
}  // namespace foresight

// compile_map on small synthetic maps with known answers: visibility around
// a corner, a slit only a person fits through, destinations as nodes.
#include "foresight/preprocess/compile_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "foresight/runtime/core/input_error.hpp"
#include "foresight/runtime/core/map_summary.hpp"
#include "grid_builder.hpp"
#include "test_paths.hpp"

namespace foresight {
namespace {

using MapBuilder = test::GridBuilder;

CompiledMap compile(const LoadedMap& map, Scenario scenario = {}) {
  NullProgress progress;
  return compile_map(map, scenario, CompileOptions{}, progress);
}

NodeId nearest_node(const CompiledMap& m, Point2 p) {
  std::size_t best = 0;
  double best_d = INFINITY;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const double d = std::hypot(m.nodes[i].position.x_m - p.x_m, m.nodes[i].position.y_m - p.y_m);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return NodeId(static_cast<std::int32_t>(best));
}

bool visible(const CompiledMap& m, NodeId from, NodeId to) {
  const auto& o = m.visible_nodes[from.index()];
  return std::find(o.begin(), o.end(), to) != o.end();
}

TEST(CompileMap, NodeAroundTheCornerOfAnLIsNotVisible) {
  // L-shaped corridor, 1.5 m wide: east leg along y in [1, 2.5], north leg along x in [9, 10.5].
  MapBuilder b(12.0, 12.0, 0.1);
  b.carve(1.0, 1.0, 10.5, 2.5).carve(9.0, 1.0, 10.5, 11.0);
  const CompiledMap m = compile(b.map);
  const NodeId west_end = nearest_node(m, {1.8, 1.75});
  const NodeId north_end = nearest_node(m, {9.75, 10.2});
  const NodeId corner = nearest_node(m, {9.75, 1.75});
  EXPECT_FALSE(visible(m, west_end, north_end));
  EXPECT_FALSE(visible(m, north_end, west_end));
  EXPECT_TRUE(visible(m, corner, west_end));
  EXPECT_TRUE(visible(m, corner, north_end));
  // Both legs and the corner are covered, and the path bends round the corner.
  const float d = m.robot_distance(west_end, north_end);
  EXPECT_GT(d, 14.0f);
  EXPECT_LT(d, 18.0f);
}

TEST(CompileMap, VisibilityRespectsRange) {
  MapBuilder b(30.0, 3.0, 0.1);
  b.carve(0.5, 0.5, 29.5, 2.5);
  Scenario s;
  s.parameters.robot.range_m = 5.0;
  const CompiledMap m = compile(b.map, s);
  const NodeId a = nearest_node(m, {1.0, 1.5});
  const NodeId near = nearest_node(m, {5.0, 1.5});
  const NodeId far = nearest_node(m, {20.0, 1.5});
  EXPECT_TRUE(visible(m, a, near));
  EXPECT_FALSE(visible(m, a, far));
}

TEST(CompileMap, SlitOnlyAPersonFitsGivesHumanOnlyEdges) {
  // Two 4 x 4 m rooms joined only by a 0.5 m wide, 2 m long slit.
  MapBuilder b(11.0, 5.0, 0.05);
  b.carve(0.5, 0.5, 4.5, 4.5).carve(6.5, 0.5, 10.5, 4.5).carve(4.4, 2.25, 6.6, 2.75);
  Scenario s;
  s.parameters.robot.radius_m = 0.3;
  s.parameters.human.radius_m = 0.2;
  const CompiledMap m = compile(b.map, s);
  std::size_t human_only = 0;
  for (const auto& e : m.edges) human_only += e.human_passable && !e.robot_passable;
  EXPECT_GE(human_only, 1u);
  const NodeId left = nearest_node(m, {2.5, 2.5});
  const NodeId right = nearest_node(m, {8.5, 2.5});
  EXPECT_EQ(m.robot_distance(left, right), kUnreachable) << "the robot cannot pass the slit";
  EXPECT_LT(m.human_distance(left, right), 9.0f) << "the person can";
  EXPECT_EQ(m.component_count, 1);
}

TEST(CompileMap, WideDoorIsRobotPassable) {
  MapBuilder b(11.0, 5.0, 0.05);
  b.carve(0.5, 0.5, 4.5, 4.5).carve(6.5, 0.5, 10.5, 4.5).carve(4.4, 2.0, 6.6, 3.0);
  Scenario s;
  s.parameters.robot.radius_m = 0.3;
  const CompiledMap m = compile(b.map, s);
  EXPECT_LT(m.robot_distance(nearest_node(m, {2.5, 2.5}), nearest_node(m, {8.5, 2.5})), 9.0f);
}

TEST(CompileMap, DestinationsBecomeNamedNodes) {
  MapBuilder b(10.0, 6.0, 0.1);
  b.carve(0.5, 0.5, 9.5, 5.5);
  Scenario s;
  s.destinations = {{"desk", {2.0, 2.0}}, {"coffee", {8.0, 4.5}}};
  const CompiledMap m = compile(b.map, s);
  ASSERT_EQ(m.destinations.size(), 2u);
  const GraphNode& coffee = m.nodes[m.destinations[1].node.index()];
  EXPECT_EQ(coffee.kind, NodeKind::kDestination);
  EXPECT_EQ(coffee.name, "coffee");
  EXPECT_DOUBLE_EQ(coffee.position.x_m, 8.0);
  EXPECT_EQ(m.node_at(8.0, 4.5), m.destinations[1].node);
}

TEST(CompileMap, DestinationInAWallOrOutsideIsAnInputError) {
  MapBuilder b(10.0, 6.0, 0.1);
  b.carve(0.5, 0.5, 9.5, 5.5);
  Scenario s;
  s.source_path = "scenario.yaml";
  s.destinations = {{"desk", {2.0, 2.0}}, {"wall", {0.2, 3.0}}};
  try {
    compile(b.map, s);
    FAIL() << "accepted a destination in a wall";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "scenario.yaml");
    EXPECT_EQ(e.field(), "destinations[1] (wall)");
    EXPECT_NE(e.problem().find("inside a wall"), std::string::npos);
  }
  s.destinations = {{"away", {20.0, 3.0}}};
  EXPECT_THROW(compile(b.map, s), InputError);
}

TEST(CompileMap, MapWithoutFreeSpaceIsAnInputError) {
  MapBuilder b(3.0, 3.0, 0.1);
  b.carve(1.0, 1.0, 1.3, 1.3);  // a 0.09 m2 pocket, below min_component_area_m2
  try {
    compile(b.map);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "image");
  }
}

TEST(CompileMap, DestinationAgainstAWallMovesOntoAWalkableCell) {
  // A 4 x 3 m room at 0.05 m; "desk" 5 cm from the wall, where no person's
  // centre fits, moves onto the nearest walkable cell (about 0.2 m out).
  MapBuilder b(5.0, 4.0, 0.05);
  b.carve(0.5, 0.5, 4.5, 3.5);
  Scenario s;
  s.destinations = {{"desk", {0.55, 2.0}}, {"door", {3.0, 2.0}}};
  const CompiledMap m = compile(b.map, s);
  const Point2 desk = m.nodes[m.destinations[0].node.index()].position;
  EXPECT_GT(desk.x_m, 0.6);
  EXPECT_LT(desk.x_m, 0.9);
  EXPECT_NEAR(desk.y_m, 2.0, 0.1);
  EXPECT_DOUBLE_EQ(m.nodes[m.destinations[1].node.index()].position.x_m, 3.0) << "a walkable one stays put";
  EXPECT_EQ(manifest_value(m, "quality.cleanup.destinations_moved"), "1");
}

TEST(CompileMap, DestinationDeepInANicheNoOneFitsIsAnInputError) {
  // A 0.3 m wide, 2 m deep niche off a room: no person fits there, and no
  // walkable cell is within 1 m of its end.
  MapBuilder b(6.0, 5.0, 0.05);
  b.carve(0.5, 0.5, 3.5, 4.5).carve(3.4, 2.35, 5.5, 2.65);
  Scenario s;
  s.source_path = "niche.yaml";
  s.destinations = {{"desk", {2.0, 2.5}}, {"niche", {5.3, 2.5}}};
  try {
    compile(b.map, s);
    FAIL() << "accepted a destination no person can stand at";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "destinations[1] (niche)");
    EXPECT_NE(std::string(e.what()).find("does not fit"), std::string::npos) << e.what();
  }
}

TEST(CompileMap, SimplificationReducesStaircaseBoundaries) {
  // A diagonal corridor: its pixel staircase must not survive as hundreds of corners.
  MapBuilder b(20.0, 20.0, 0.05);
  auto& g = b.map.grid;
  for (int y = 0; y < g.height_cells; ++y) {
    for (int x = 0; x < g.width_cells; ++x) {
      const double cx = g.cell_center_x_m(x), cy = g.cell_center_y_m(y);
      if (std::abs(cx - cy) < 1.0 && cx > 1 && cx < 19 && cy > 1 && cy < 19) g.cells[g.index(x, y)] = CellState::kFree;
    }
  }
  NullProgress progress;
  CompileReport report;
  compile_map(b.map, Scenario{}, CompileOptions{}, progress, &report);
  EXPECT_GT(report.traced_vertices, 500u);
  EXPECT_LT(report.simplified_vertices, report.traced_vertices / 10);
}

TEST(CompileMap, SameInputGivesIdenticalGraphAtAnyThreadCount) {
  MapBuilder b(12.0, 12.0, 0.1);
  b.carve(1.0, 1.0, 10.5, 2.5).carve(9.0, 1.0, 10.5, 11.0).carve(2, 4, 7, 10).carve(4, 2, 5, 4.5);
  NullProgress progress;
  CompileOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const CompiledMap a = compile_map(b.map, Scenario{}, one, progress);
  const CompiledMap c = compile_map(b.map, Scenario{}, two, progress);
  ASSERT_EQ(a.nodes.size(), c.nodes.size());
  EXPECT_EQ(a.robot_distance_m, c.robot_distance_m);
  EXPECT_EQ(a.visible_nodes, c.visible_nodes);
  EXPECT_EQ(a.cell_to_node, c.cell_to_node);
}

// Dense tables on small maps, none on large ones (or when asked): the
// on-demand rows must then give the same distances bit for bit, and the
// tables must be symmetric bit for bit, because routes read a distance to a
// node off that node's row (graph_route.cpp, particle_filter.cpp).
TEST(CompileMap, OnDemandDistancesEqualTheDenseTablesBitForBit) {
  const std::string input = std::string(FORESIGHT_SOURCE_DIR) + "/data/find1/scenario.yaml";
  NullProgress progress;
  CompileOptions rows;
  rows.distance_tables = DistanceStorage::kOnDemand;
  const CompiledMap dense = compile_file(input, CompileOptions{}, progress);
  const CompiledMap on_demand = compile_file(input, rows, progress);
  ASSERT_TRUE(dense.has_dense_distances());
  EXPECT_TRUE(on_demand.robot_distance_m.empty());
  EXPECT_TRUE(on_demand.human_distance_m.empty());
  EXPECT_EQ(dense.visible_nodes, on_demand.visible_nodes);
  const std::size_t n = dense.node_count();
  std::size_t asymmetric = 0, differing = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const NodeId na(static_cast<std::int32_t>(a));
    const DistanceRow robot = on_demand.robot_distances_from(na), human = on_demand.human_distances_from(na);
    for (std::size_t b = 0; b < n; ++b) {
      const NodeId nb(static_cast<std::int32_t>(b));
      differing += robot[nb] != dense.robot_distance(na, nb) || human[nb] != dense.human_distance(na, nb);
      asymmetric += dense.robot_distance(na, nb) != dense.robot_distance(nb, na) ||
                    dense.human_distance(na, nb) != dense.human_distance(nb, na);
    }
  }
  EXPECT_EQ(differing, 0U);
  EXPECT_EQ(asymmetric, 0U);
  auto manifest = [](const CompiledMap& m) {
    for (const auto& [key, value] : m.manifest)
      if (key == "distance_tables") return value;
    return std::string();
  };
  EXPECT_EQ(manifest(dense), "dense");
  EXPECT_EQ(manifest(on_demand), "on-demand");
  CompileOptions small_threshold;
  small_threshold.dense_distance_max_nodes = static_cast<std::int64_t>(n) - 1;
  EXPECT_FALSE(stores_dense_distances(n, small_threshold));
  EXPECT_TRUE(stores_dense_distances(n, CompileOptions{}));
}

TEST(CompileMap, RepeatedCompilesInOneProcessAreIdentical) {
  // A real laser map has many co-circular boundary sites, where CGAL's
  // randomised insertion order could pick a different (equally valid)
  // Delaunay triangulation on a second compile in the same process.
  const std::string input = test::real_maps_dir() + "/aws_hospital/hospital.yaml";
  NullProgress progress;
  const CompiledMap first = compile_file(input, CompileOptions{}, progress);
  const CompiledMap second = compile_file(input, CompileOptions{}, progress);
  ASSERT_EQ(first.nodes.size(), second.nodes.size());
  EXPECT_EQ(first.edges.size(), second.edges.size());
  EXPECT_EQ(first.cell_to_node, second.cell_to_node);
  EXPECT_EQ(first.visible_nodes, second.visible_nodes);
}

}  // namespace
}  // namespace foresight

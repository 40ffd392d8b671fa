// Rotated maps (nav2's origin yaw, map_frame.hpp): a map whose YAML turns
// it by a yaw compiles to the unrotated map's graph turned about the
// origin, with the same nodes, edges, cell table and visibility sets; world
// positions find the same cells and nodes; the artifact keeps the yaw.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "foresight/preprocess/compile_map.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/grid_line_of_sight.hpp"
#include "test_paths.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

constexpr double kYawRad = 1.0;

Point2 turned(Point2 p, Point2 origin, double yaw) {
  const double dx = p.x_m - origin.x_m, dy = p.y_m - origin.y_m;
  return {origin.x_m + std::cos(yaw) * dx - std::sin(yaw) * dy, origin.y_m + std::sin(yaw) * dx + std::cos(yaw) * dy};
}

// A copy of map `yaml` (image by absolute path) with origin yaw `yaw`.
std::string rotated_map(const std::string& yaml, double yaw, const std::string& dir) {
  std::string text = test::read_file_bytes(yaml);
  const std::string image_dir = fs::absolute(fs::path(yaml).parent_path()).string();
  text = std::regex_replace(text, std::regex(R"re(image:\s*"?([^"\n]+)"?)re"), "image: " + image_dir + "/$1");
  text = std::regex_replace(text, std::regex(R"re(origin:\s*\[\s*([^,\]]+),\s*([^,\]]+),\s*[^\]]+\])re"),
                            "origin: [$1, $2, " + std::to_string(yaw) + "]");
  const std::string out = dir + "/" + fs::path(yaml).filename().string();
  test::write_file_bytes(out, text);
  return out;
}

void expect_turned(const CompiledMap& flat, const CompiledMap& rotated, double yaw) {
  const OccupancyGrid& g = rotated.grid;
  const Point2 origin{g.origin_x_m, g.origin_y_m};
  EXPECT_EQ(g.origin_yaw_rad, yaw);
  EXPECT_EQ(flat.grid.origin_yaw_rad, 0.0);
  EXPECT_EQ(g.cells, flat.grid.cells);  // the grid stays axis-aligned in its own frame
  ASSERT_EQ(rotated.nodes.size(), flat.nodes.size());
  ASSERT_EQ(rotated.edges.size(), flat.edges.size());
  const double cell_m = g.resolution_m;
  double worst_m = 0.0;
  for (std::size_t k = 0; k < flat.nodes.size(); ++k) {
    const Point2 want = turned(flat.nodes[k].position, origin, yaw);
    worst_m = std::max(worst_m, distance_m(want, rotated.nodes[k].position));
    // A world position finds the same node on the rotated map.
    EXPECT_EQ(rotated.node_at(rotated.nodes[k].position.x_m, rotated.nodes[k].position.y_m),
              flat.node_at(flat.nodes[k].position.x_m, flat.nodes[k].position.y_m));
  }
  EXPECT_LT(worst_m, cell_m);
  std::ostringstream worst;
  worst << worst_m;
  testing::Test::RecordProperty("worst_node_offset_m", worst.str());
  for (std::size_t e = 0; e < flat.edges.size(); ++e) {
    EXPECT_EQ(rotated.edges[e].u, flat.edges[e].u);
    EXPECT_EQ(rotated.edges[e].v, flat.edges[e].v);
    EXPECT_EQ(rotated.edges[e].length_m, flat.edges[e].length_m);
    ASSERT_EQ(rotated.edges[e].path.size(), flat.edges[e].path.size());
    for (std::size_t i = 0; i < flat.edges[e].path.size(); ++i) {
      EXPECT_LT(distance_m(turned(flat.edges[e].path[i], origin, yaw), rotated.edges[e].path[i]), cell_m);
    }
  }
  EXPECT_EQ(rotated.cell_to_node, flat.cell_to_node);
  EXPECT_EQ(rotated.visible_nodes, flat.visible_nodes);
  EXPECT_EQ(rotated.fov_nodes, flat.fov_nodes);
  EXPECT_EQ(rotated.robot_distance_m, flat.robot_distance_m);
  // Grid line of sight between world positions agrees with the flat map's.
  std::size_t pairs = 0, agree = 0;
  for (std::size_t a = 0; a < flat.nodes.size(); a += 7) {
    for (std::size_t b = a + 1; b < flat.nodes.size(); b += 5) {
      ++pairs;
      agree += grid_line_of_sight(flat.grid, flat.nodes[a].position, flat.nodes[b].position) ==
                       grid_line_of_sight(rotated.grid, rotated.nodes[a].position, rotated.nodes[b].position)
                   ? 1
                   : 0;
    }
  }
  EXPECT_GE(static_cast<double>(agree), 0.99 * static_cast<double>(pairs)) << agree << " of " << pairs;
}

TEST(MapFrame, RotatedRealMapCompilesToTheTurnedGraph) {
  const std::string dir = test::make_temp_dir("map-frame-real");
  const std::string yaml = test::real_maps_dir() + "/aws_small_house/map.yaml";
  NullProgress progress;
  const CompiledMap flat = compile_file(yaml, CompileOptions{}, progress);
  const CompiledMap rotated = compile_file(rotated_map(yaml, kYawRad, dir), CompileOptions{}, progress);
  ASSERT_GT(flat.nodes.size(), 10u);
  expect_turned(flat, rotated, kYawRad);

  // The artifact keeps the yaw, and the loaded map answers in the world frame.
  const std::string path = dir + "/rotated.fsm";
  save_artifact(rotated, path);
  const CompiledMap loaded = load_artifact(path);
  EXPECT_EQ(loaded.grid.origin_yaw_rad, kYawRad);
  for (std::size_t k = 0; k < loaded.nodes.size(); ++k) {
    EXPECT_EQ(loaded.node_at(loaded.nodes[k].position.x_m, loaded.nodes[k].position.y_m),
              rotated.node_at(rotated.nodes[k].position.x_m, rotated.nodes[k].position.y_m));
  }
}

// A scenario with destinations and typical paths: the user gives them in the
// world frame, so on the rotated map they are the flat map's, turned.
TEST(MapFrame, RotatedScenarioKeepsItsDestinationsAndPaths) {
  const std::string dir = test::make_temp_dir("map-frame-scenario");
  const std::string source = test::source_dir() + "/data/find1";
  NullProgress progress;
  const Scenario flat_scenario = load_scenario(source + "/scenario.yaml");
  const LoadedMap flat_map = load_map(flat_scenario.map_path, {});
  const CompiledMap flat = compile_map(flat_map, flat_scenario, CompileOptions{}, progress);

  const LoadedMap rotated_grid = load_ros_map(rotated_map(source + "/map.yaml", kYawRad, dir));
  Scenario rotated_scenario = flat_scenario;
  const Point2 origin{rotated_grid.grid.origin_x_m, rotated_grid.grid.origin_y_m};
  for (auto& d : rotated_scenario.destinations) d.position = turned(d.position, origin, kYawRad);
  for (auto& p : rotated_scenario.paths) {
    for (auto& q : p.points) q = turned(q, origin, kYawRad);
  }
  const CompiledMap rotated = compile_map(rotated_grid, rotated_scenario, CompileOptions{}, progress);
  expect_turned(flat, rotated, kYawRad);
  ASSERT_EQ(rotated.destinations.size(), flat.destinations.size());
  for (std::size_t i = 0; i < flat.destinations.size(); ++i) {
    EXPECT_EQ(rotated.destinations[i].node, flat.destinations[i].node);
  }
  ASSERT_EQ(rotated.person.paths.size(), flat.person.paths.size());
  for (std::size_t i = 0; i < flat.person.paths.size(); ++i) {
    EXPECT_EQ(rotated.person.paths[i].nodes, flat.person.paths[i].nodes);
    ASSERT_EQ(rotated.person.paths[i].points.size(), flat.person.paths[i].points.size());
    for (std::size_t j = 0; j < flat.person.paths[i].points.size(); ++j) {
      EXPECT_LT(distance_m(turned(flat.person.paths[i].points[j], origin, kYawRad), rotated.person.paths[i].points[j]),
                rotated.grid.resolution_m);
    }
  }
  ASSERT_EQ(rotated.edge_routes.size(), flat.edge_routes.size());
  for (std::size_t e = 0; e < flat.edge_routes.size(); ++e) {
    ASSERT_EQ(rotated.edge_routes[e].waypoints.size(), flat.edge_routes[e].waypoints.size());
    for (std::size_t i = 0; i < flat.edge_routes[e].waypoints.size(); ++i) {
      const Waypoint& a = flat.edge_routes[e].waypoints[i];
      const Waypoint& b = rotated.edge_routes[e].waypoints[i];
      EXPECT_LT(distance_m(turned({a.x_m, a.y_m}, origin, kYawRad), {b.x_m, b.y_m}), rotated.grid.resolution_m);
      EXPECT_NEAR(std::remainder(b.yaw_rad - a.yaw_rad - kYawRad, 2.0 * M_PI), 0.0, 1e-9);
    }
  }
}

}  // namespace
}  // namespace foresight

// Edge routes in the artifact (ROUT section): round trip and the loader's
// consistency checks.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/edge_route.hpp"
#include "test_paths.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

// Three nodes in a row, edge 0 passable with a three-pose route, edge 1
// blocked by the footprint's shape.
CompiledMap routed_map() {
  CompiledMap m;
  m.parameters.robot.footprint = {{0.5, 0.2}, {-0.5, 0.2}, {-0.5, -0.2}, {0.5, -0.2}};
  m.parameters.robot.footprint_inflation_m = 0.05;
  m.grid.width_cells = 3;
  m.grid.height_cells = 1;
  m.grid.resolution_m = 1.0;
  m.grid.cells.assign(3, CellState::kFree);
  m.nodes.resize(3);
  for (int i = 0; i < 3; ++i) m.nodes[static_cast<std::size_t>(i)].position = {0.5 + i, 0.5};
  GraphEdge a, b;
  a.u = NodeId(0);
  a.v = NodeId(1);
  a.length_m = 1.0;
  a.robot_passable = a.human_passable = true;
  b.u = NodeId(1);
  b.v = NodeId(2);
  b.length_m = 1.0;
  b.human_passable = true;
  m.edges = {a, b};
  EdgeRoute ra;
  ra.waypoints = {{0.5, 0.5, 0.0}, {1.0, 0.6, 0.25}, {1.5, 0.5, -0.5}};
  ra.length_m = 2.0 * std::hypot(0.5, 0.1);
  EdgeRoute rb;
  rb.footprint_blocked = true;
  m.edge_routes = {ra, rb};
  m.cell_to_node = {0, 1, 2};
  m.node_component = {0, 0, 0};
  m.component_count = 1;
  m.visible_nodes.resize(3);
  m.visibility_polygons.resize(3);
  m.fov_nodes.resize(4);
  m.robot_distance_m.assign(9, 0.0f);
  m.human_distance_m.assign(9, 0.0f);
  return m;
}

class EdgeRouteArtifact : public testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("edge_route_artifact"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const char* name) const { return (fs::path(dir_) / name).string(); }
  ArtifactErrorCode load_error(const CompiledMap& m) const {
    const std::string p = path("bad.fsm");
    save_artifact(m, p);
    try {
      load_artifact(p);
    } catch (const ArtifactError& e) {
      return e.code();
    }
    ADD_FAILURE() << "loaded an inconsistent map";
    return ArtifactErrorCode::kCannotOpen;
  }
  std::string dir_;
};

TEST_F(EdgeRouteArtifact, RoundTripKeepsRoutesAndInflation) {
  const CompiledMap m = routed_map();
  save_artifact(m, path("map.fsm"));
  const CompiledMap r = load_artifact(path("map.fsm"));
  EXPECT_EQ(r.format_version, kArtifactFormatVersion);
  EXPECT_DOUBLE_EQ(r.parameters.robot.footprint_inflation_m, 0.05);
  ASSERT_EQ(r.edge_routes.size(), 2u);
  ASSERT_EQ(r.edge_routes[0].waypoints.size(), 3u);
  EXPECT_DOUBLE_EQ(r.edge_routes[0].waypoints[1].y_m, 0.6);
  EXPECT_DOUBLE_EQ(r.edge_routes[0].waypoints[2].yaw_rad, -0.5);
  EXPECT_DOUBLE_EQ(r.edge_routes[0].length_m, m.edge_routes[0].length_m);
  EXPECT_FALSE(r.edge_routes[0].footprint_blocked);
  EXPECT_TRUE(r.edge_routes[1].footprint_blocked);
  EXPECT_TRUE(r.edge_routes[1].waypoints.empty());
}

TEST_F(EdgeRouteArtifact, MapsWithoutRoutesStillLoad) {
  CompiledMap m = routed_map();
  m.edge_routes.clear();
  save_artifact(m, path("plain.fsm"));
  EXPECT_TRUE(load_artifact(path("plain.fsm")).edge_routes.empty());
}

TEST_F(EdgeRouteArtifact, RejectsRoutesThatDoNotMatchTheEdges) {
  CompiledMap m = routed_map();
  m.edge_routes.pop_back();
  EXPECT_EQ(load_error(m), ArtifactErrorCode::kMalformed);  // count
  m = routed_map();
  m.edge_routes[0].waypoints.clear();
  EXPECT_EQ(load_error(m), ArtifactErrorCode::kMalformed);  // passable edge without a route
  m = routed_map();
  m.edge_routes[1].waypoints = {{1.5, 0.5, 0.0}, {2.5, 0.5, 0.0}};
  EXPECT_EQ(load_error(m), ArtifactErrorCode::kMalformed);  // impassable edge with a route
  m = routed_map();
  m.edge_routes[0].waypoints.resize(1);
  EXPECT_EQ(load_error(m), ArtifactErrorCode::kMalformed);  // a route of one pose
  m = routed_map();
  m.edge_routes[0].waypoints[1].x_m = std::nan("");
  EXPECT_EQ(load_error(m), ArtifactErrorCode::kMalformed);
  m = routed_map();
  m.edge_routes[0].length_m = -1.0;
  EXPECT_EQ(load_error(m), ArtifactErrorCode::kMalformed);
}

}  // namespace
}  // namespace foresight

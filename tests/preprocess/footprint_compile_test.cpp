// The map compiler with a polygon footprint (OMPL passability, edge routes)
// on small synthetic maps: a 1.0 x 0.4 m cart passes a 0.6 m door but not a
// right-angle corner between 0.6 m corridors, which a 0.2 m disc passes.
#include <gtest/gtest.h>

#include <cmath>

#include "foresight/preprocess/compile_map.hpp"
#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/core/waypoints.hpp"
#include "planning/routes/route_test_maps.hpp"

namespace foresight {
namespace {

CompiledMap compile_grid(const OccupancyGrid& grid, const RobotParameters& robot) {
  LoadedMap map;
  map.grid = grid;
  map.source_path = "synthetic.yaml";
  Scenario scenario;
  scenario.parameters.robot = robot;
  scenario.parameters.graph.node_spacing_m = 0.8;
  NullProgress quiet;
  return compile_map(map, scenario, CompileOptions{}, quiet);
}

// Robot distance between the nodes nearest to two points.
double robot_distance_between(const CompiledMap& m, Point2 a, Point2 b) {
  return m.robot_distance(m.node_at(a.x_m, a.y_m), m.node_at(b.x_m, b.y_m));
}

TEST(FootprintCompile, CartPassesTheDoor) {
  const CompiledMap m = compile_grid(test::door_map(), test::cart_robot());
  ASSERT_EQ(m.edge_routes.size(), m.edges.size());
  EXPECT_TRUE(std::isfinite(robot_distance_between(m, {1.5, 1.5}, {5.0, 1.5})));
  for (std::size_t i = 0; i < m.edges.size(); ++i) {
    EXPECT_EQ(m.edges[i].robot_passable, !m.edge_routes[i].waypoints.empty()) << i;
    EXPECT_FALSE(test::route_hits_grid(m.grid, test::cart_1_0_by_0_4(), m.edge_routes[i].waypoints, 0.01)) << i;
  }
}

TEST(FootprintCompile, CartCannotTurnTheCornerTheDiscCan) {
  const Point2 a{0.8, 0.5}, b{3.7, 3.5};
  const CompiledMap cart = compile_grid(test::corner_map(), test::cart_robot());
  EXPECT_FALSE(std::isfinite(robot_distance_between(cart, a, b)));
  std::size_t blocked = 0;
  for (const auto& r : cart.edge_routes) blocked += r.footprint_blocked;
  EXPECT_GT(blocked, 0u);  // the corridors are wide enough for the cart's 0.4 m: blocked by its shape
  EXPECT_TRUE(std::isfinite(cart.human_distance(cart.node_at(a.x_m, a.y_m), cart.node_at(b.x_m, b.y_m))));

  const CompiledMap disc = compile_grid(test::corner_map(), test::disc_robot(0.2));
  EXPECT_TRUE(std::isfinite(robot_distance_between(disc, a, b)));
  for (const auto& r : disc.edge_routes) EXPECT_FALSE(r.footprint_blocked);
  // The runtime turns the disc's graph route into waypoints from the stored routes.
  const auto route = robot_route(disc, disc.node_at(a.x_m, a.y_m), disc.node_at(b.x_m, b.y_m));
  const auto poses = waypoints_along(disc, route);
  ASSERT_GE(poses.size(), 2u);
  EXPECT_FALSE(test::route_hits_grid(disc.grid, RobotFootprint::circle(0.2), poses, 0.01));
}

}  // namespace
}  // namespace foresight

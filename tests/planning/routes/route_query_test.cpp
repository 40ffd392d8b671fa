#include "foresight/planning/routes/route_query.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "foresight/runtime/core/waypoints.hpp"
#include "planning/routes/route_test_maps.hpp"

namespace foresight {
namespace {

// Nodes on a 1.5 m lattice over the open hall (not on the pillar), edges
// between lattice neighbours (also diagonal).
CompiledMap open_hall(const RobotParameters& robot) {
  const OccupancyGrid g = test::open_map();
  std::vector<Point2> nodes;
  for (double y = 1.0; y < 8.0; y += 1.5) {
    for (double x = 1.0; x < 12.0; x += 1.5) {
      if (x > 4.6 && x < 7.4 && y > 2.6 && y < 5.4) continue;
      nodes.push_back({x, y});
    }
  }
  std::vector<std::pair<int, int>> edges;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    for (std::size_t j = i + 1; j < nodes.size(); ++j) {
      if (distance_m(nodes[i], nodes[j]) < 2.2) edges.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  }
  return test::hand_compiled(g, nodes, edges, robot);
}

TEST(RouteQuery, OpenMapRoutesAreFreeAndNoLongerThanTheGuide) {
  const CompiledMap m = open_hall(test::cart_robot());
  const RoutePlanner planner(m);
  const RobotFootprint cart = test::cart_1_0_by_0_4();
  const std::vector<std::pair<Point2, Point2>> queries = {
      {{1.0, 1.0}, {11.0, 7.0}}, {{1.5, 4.0}, {10.5, 4.2}}, {{2.0, 7.0}, {9.0, 1.2}}, {{11.0, 1.0}, {3.0, 6.0}}};
  for (std::size_t i = 0; i < queries.size(); ++i) {
    RouteQuery q;
    q.start = queries[i].first;
    q.start_yaw_rad = 0.3;
    q.goal = queries[i].second;
    q.seed = i + 1;
    const RouteQueryResult r = planner.plan(q);
    ASSERT_EQ(r.status, RouteQueryStatus::kFound) << i << ": " << r.message;
    EXPECT_FALSE(test::route_hits_grid(m.grid, cart, r.waypoints, 0.01)) << i;
    EXPECT_DOUBLE_EQ(r.waypoints.front().x_m, q.start.x_m);
    EXPECT_DOUBLE_EQ(r.waypoints.front().yaw_rad, 0.3);
    EXPECT_NEAR(r.waypoints.back().x_m, q.goal.x_m, 1e-9);
    EXPECT_NEAR(r.waypoints.back().y_m, q.goal.y_m, 1e-9);
    EXPECT_GE(r.length_m, r.straight_length_m - 1e-9) << i;
    EXPECT_LE(r.length_m, 1.10 * r.guide_length_m) << i;
    EXPECT_NEAR(r.length_m, waypoints_length_m(r.waypoints), 1e-9);
  }
}

TEST(RouteQuery, SameSeedSameWaypoints) {
  const CompiledMap m = open_hall(test::cart_robot());
  const RoutePlanner planner(m);
  RouteQuery q;
  q.start = {1.0, 4.0};
  q.goal_node = NodeId(static_cast<std::int32_t>(m.node_count() - 1));
  q.seed = 9;
  const RouteQueryResult a = planner.plan(q), b = planner.plan(q);
  ASSERT_EQ(a.status, RouteQueryStatus::kFound) << a.message;
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (std::size_t i = 0; i < a.waypoints.size(); ++i) {
    EXPECT_EQ(a.waypoints[i].x_m, b.waypoints[i].x_m);
    EXPECT_EQ(a.waypoints[i].yaw_rad, b.waypoints[i].yaw_rad);
  }
}

TEST(RouteQuery, CornerBlocksTheCartNotTheCircleAndNeverHangs) {
  const std::vector<Point2> nodes = {{1.0, 0.5}, {2.4, 0.5}, {3.7, 0.5}, {3.7, 1.9}, {3.7, 3.3}};
  const std::vector<std::pair<int, int>> edges = {{0, 1}, {1, 2}, {2, 3}, {3, 4}};
  RouteQuery q;
  q.start = {0.9, 0.5};
  q.goal = {3.7, 3.4};
  const CompiledMap cart_map = test::hand_compiled(test::corner_map(), nodes, edges, test::cart_robot());
  const auto t0 = std::chrono::steady_clock::now();
  const RouteQueryResult blocked = RoutePlanner(cart_map).plan(q);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
  EXPECT_EQ(blocked.status, RouteQueryStatus::kNoRoute);
  EXPECT_NE(blocked.message.find("no robot-passable graph path"), std::string::npos) << blocked.message;

  const CompiledMap disc_map = test::hand_compiled(test::corner_map(), nodes, edges, test::disc_robot(0.2));
  const RouteQueryResult passed = RoutePlanner(disc_map).plan(q);
  ASSERT_EQ(passed.status, RouteQueryStatus::kFound) << passed.message;
  EXPECT_FALSE(test::route_hits_grid(disc_map.grid, RobotFootprint::circle(0.2), passed.waypoints, 0.01));
}

TEST(RouteQuery, BadInputsAreNamed) {
  const CompiledMap m = open_hall(test::cart_robot());
  const RoutePlanner planner(m);
  RouteQuery q;
  q.start = {6.0, 4.0};  // the pillar
  q.goal = {1.0, 1.0};
  RouteQueryResult r = planner.plan(q);
  EXPECT_EQ(r.status, RouteQueryStatus::kBadInput);
  EXPECT_NE(r.message.find("start (6.000, 4.000) is inside a wall"), std::string::npos) << r.message;
  q.start = {1.0, 1.0};
  q.goal = {40.0, 1.0};
  r = planner.plan(q);
  EXPECT_EQ(r.status, RouteQueryStatus::kBadInput);
  EXPECT_NE(r.message.find("outside the map"), std::string::npos) << r.message;
  q.goal_node = NodeId(100000);
  EXPECT_EQ(planner.plan(q).status, RouteQueryStatus::kBadInput);
  q.goal_node.reset();
  q.goal = {2.0, 2.0};
  q.start = {4.5, 4.0};
  q.start_yaw_rad = 0.0;  // the cart's nose is in the pillar
  r = planner.plan(q);
  EXPECT_EQ(r.status, RouteQueryStatus::kBadInput);
  EXPECT_NE(r.message.find("footprint overlaps"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace foresight

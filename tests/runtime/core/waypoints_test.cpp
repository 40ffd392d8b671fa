#include "foresight/runtime/core/waypoints.hpp"

#include <gtest/gtest.h>

#include "foresight/runtime/core/graph_route.hpp"
#include "runtime/core/hand_graph.hpp"

namespace foresight {
namespace {

// A path 0 - 1 - 2 with stored routes; edge 1-2 bends.
CompiledMap three_nodes() {
  CompiledMap m;
  test::add_node(m, 0.0, 0.0);
  test::add_node(m, 2.0, 0.0);
  test::add_node(m, 2.0, 2.0);
  m.edges = {test::make_edge(m, 0, 1, true, true), test::make_edge(m, 1, 2, true, true),
             test::make_edge(m, 0, 2, false, true)};
  EdgeRoute a, b, c;
  a.waypoints = {{0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}};
  b.waypoints = {{2.0, 0.0, 0.0}, {2.3, 1.0, 1.2}, {2.0, 2.0, 1.57}};
  c.footprint_blocked = true;
  m.edge_routes = {a, b, c};
  for (auto& r : m.edge_routes) r.length_m = waypoints_length_m(r.waypoints);
  m.robot_distance_m = test::floyd_warshall(m, true);
  m.human_distance_m = test::floyd_warshall(m, false);
  m.rebuild_adjacency();
  return m;
}

TEST(Waypoints, NextNodeForwardAndBackward) {
  const CompiledMap m = three_nodes();
  const auto forward = waypoints_to_next_node(m, NodeId(1), NodeId(2));
  ASSERT_EQ(forward.size(), 3u);
  EXPECT_DOUBLE_EQ(forward[1].x_m, 2.3);
  const auto backward = waypoints_to_next_node(m, NodeId(2), NodeId(1));
  ASSERT_EQ(backward.size(), 3u);
  EXPECT_DOUBLE_EQ(backward.front().y_m, 2.0);  // starts at node 2
  EXPECT_DOUBLE_EQ(backward.back().y_m, 0.0);
  EXPECT_DOUBLE_EQ(backward[0].yaw_rad, 1.57);  // the same collision-free poses, reversed
}

TEST(Waypoints, NothingWhereTheRobotCannotDrive) {
  const CompiledMap m = three_nodes();
  EXPECT_TRUE(waypoints_to_next_node(m, NodeId(0), NodeId(2)).empty());  // human-only edge
  EXPECT_TRUE(edge_waypoints(m, EdgeId(0), NodeId(2)).empty());          // not an end node
  EXPECT_TRUE(edge_waypoints(m, EdgeId(7), NodeId(0)).empty());
  CompiledMap bare = m;
  bare.edge_routes.clear();  // a hand-built map without routes
  EXPECT_TRUE(waypoints_to_next_node(bare, NodeId(0), NodeId(1)).empty());
}

TEST(Waypoints, AlongARouteSharesTheNodePoses) {
  const CompiledMap m = three_nodes();
  const auto route = robot_route(m, NodeId(0), NodeId(2));
  ASSERT_EQ(route.size(), 3u);
  const auto w = waypoints_along(m, route);
  ASSERT_EQ(w.size(), 4u);  // (0,0) (2,0) (2.3,1) (2,2): node 1's pose written once
  EXPECT_NEAR(waypoints_length_m(w), 2.0 + m.edge_routes[1].length_m, 1e-12);
  EXPECT_TRUE(waypoints_along(m, {NodeId(0), NodeId(2)}).empty());
}

}  // namespace
}  // namespace foresight

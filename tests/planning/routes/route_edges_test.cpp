#include "foresight/planning/routes/route_edges.hpp"

#include <gtest/gtest.h>

#include "planning/routes/route_test_maps.hpp"

namespace foresight {
namespace {

const std::vector<Point2> kCornerNodes = {{1.0, 0.5}, {2.4, 0.5}, {3.7, 0.5}, {3.7, 1.9}, {3.7, 3.3}};
const std::vector<std::pair<int, int>> kCornerEdges = {{0, 1}, {1, 2}, {2, 3}, {3, 4}};

TEST(RouteEdges, RectanglePassesTheDoorEdge) {
  const CompiledMap m = test::hand_compiled(test::door_map(), {{1.8, 1.5}, {4.8, 1.5}}, {{0, 1}}, test::cart_robot());
  ASSERT_EQ(m.edge_routes.size(), 1u);
  EXPECT_TRUE(m.edges[0].robot_passable);
  EXPECT_NEAR(m.edge_routes[0].length_m, 3.0, 1e-9);  // the straight motion is free
  EXPECT_FALSE(test::route_hits_grid(m.grid, test::cart_1_0_by_0_4(), m.edge_routes[0].waypoints, 0.01));
}

TEST(RouteEdges, RectangleCannotTurnTheCornerACircleCan) {
  const CompiledMap cart = test::hand_compiled(test::corner_map(), kCornerNodes, kCornerEdges, test::cart_robot());
  EXPECT_TRUE(cart.edges[0].robot_passable);   // straight along corridor A
  EXPECT_FALSE(cart.edges[1].robot_passable);  // into the corner
  EXPECT_FALSE(cart.edges[2].robot_passable);  // out of it
  EXPECT_TRUE(cart.edges[3].robot_passable);   // straight along corridor B
  // The corridors are wider than the cart's 0.4 m: impassable by shape.
  EXPECT_TRUE(cart.edge_routes[1].footprint_blocked);
  EXPECT_TRUE(cart.edge_routes[2].footprint_blocked);
  EXPECT_TRUE(cart.edge_routes[1].waypoints.empty());

  const CompiledMap disc = test::hand_compiled(test::corner_map(), kCornerNodes, kCornerEdges, test::disc_robot(0.2));
  for (std::size_t i = 0; i < disc.edges.size(); ++i) {
    EXPECT_TRUE(disc.edges[i].robot_passable) << i;
    EXPECT_FALSE(disc.edge_routes[i].footprint_blocked);
    ASSERT_EQ(disc.edge_routes[i].waypoints.size(), 2u);  // circles: the straight segment
  }
}

TEST(RouteEdges, SameResultOnOneAndTwoThreads) {
  const OccupancyGrid g = test::open_map(0.1);
  const ClearanceField field(g);
  std::vector<GraphNode> nodes;
  for (double y = 1.0; y < 8.0; y += 1.5) {
    for (double x = 1.0; x < 12.0; x += 1.5) {
      GraphNode n;
      n.position = {x, y};
      nodes.push_back(n);
    }
  }
  std::vector<GraphEdge> edges;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    for (std::size_t j = i + 1; j < nodes.size(); ++j) {
      if (distance_m(nodes[i].position, nodes[j].position) > 2.2) continue;
      GraphEdge e;
      e.u = NodeId(static_cast<std::int32_t>(i));
      e.v = NodeId(static_cast<std::int32_t>(j));
      e.clearance_m = field.segment_clearance_m(nodes[i].position, nodes[j].position, 5.0);
      edges.push_back(e);
    }
  }
  NullProgress quiet;
  EdgeRoutingOptions one, two;
  one.threads = 1;
  two.threads = 2;
  std::vector<GraphEdge> e1 = edges, e2 = edges;
  const auto r1 = route_edges(field, nodes, e1, test::cart_robot(), one, quiet);
  const auto r2 = route_edges(field, nodes, e2, test::cart_robot(), two, quiet);
  std::size_t planned = 0;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    EXPECT_EQ(e1[i].robot_passable, e2[i].robot_passable);
    ASSERT_EQ(r1[i].waypoints.size(), r2[i].waypoints.size());
    planned += r1[i].waypoints.size() > 2;
    for (std::size_t k = 0; k < r1[i].waypoints.size(); ++k) {
      EXPECT_EQ(r1[i].waypoints[k].x_m, r2[i].waypoints[k].x_m);
      EXPECT_EQ(r1[i].waypoints[k].yaw_rad, r2[i].waypoints[k].yaw_rad);
    }
    EXPECT_FALSE(test::route_hits_grid(g, test::cart_1_0_by_0_4(), r1[i].waypoints, 0.01)) << i;
  }
  EXPECT_GT(planned, 0u);  // some edges near the pillar needed OMPL, not just the straight motion
}

}  // namespace
}  // namespace foresight

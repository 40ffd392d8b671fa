#include "foresight/runtime/core/graph_route.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "runtime/core/hand_graph.hpp"

namespace foresight {
namespace {

using test::ids;

// A hand-made graph: nodes at given positions, edges with passability, and
// distance tables from a plain Floyd–Warshall over the edges each traveller may use.
struct GraphBuilder {
  CompiledMap map;

  int node(double x, double y) { return test::add_node(map, x, y); }
  void edge(int u, int v, bool robot = true, bool human = true, double length_m = -1.0) {
    map.edges.push_back(test::make_edge(map, u, v, robot, human, length_m));
  }
  CompiledMap& finish() {
    test::finish_graph(map);
    return map;
  }
};

// Square 0(0,0) 1(0,3) 2(3,3) 3(3,0): robot edges 0-1, 1-2, 2-3; the direct
// side 0-3 (3 m) is human-only, so the robot must go round (9 m).
CompiledMap square_with_human_shortcut() {
  GraphBuilder g;
  g.node(0, 0);
  g.node(0, 3);
  g.node(3, 3);
  g.node(3, 0);
  g.edge(0, 1);
  g.edge(1, 2);
  g.edge(2, 3);
  g.edge(0, 3, /*robot=*/false, /*human=*/true);
  return g.finish();
}

TEST(GraphRoute, RobotAvoidsHumanOnlyEdge) {
  const CompiledMap map = square_with_human_shortcut();
  EXPECT_EQ(robot_route(map, NodeId(0), NodeId(3)), ids({0, 1, 2, 3}));
  EXPECT_EQ(robot_route(map, NodeId(3), NodeId(0)), ids({3, 2, 1, 0}));
  EXPECT_NEAR(route_length_m(map, robot_route(map, NodeId(0), NodeId(3))), 9.0, 1e-9);
  EXPECT_FLOAT_EQ(map.robot_distance(NodeId(0), NodeId(3)), 9.0f);
  EXPECT_FLOAT_EQ(map.human_distance(NodeId(0), NodeId(3)), 3.0f);
  EXPECT_FALSE(robot_edge_between(map, NodeId(0), NodeId(3)).valid());
  EXPECT_TRUE(robot_edge_between(map, NodeId(2), NodeId(1)).valid());
}

TEST(GraphRoute, SameNodeAndUnreachable) {
  GraphBuilder g;
  g.node(0, 0);
  g.node(1.5, 0);
  g.node(3, 0);
  g.node(9, 9);  // isolated
  g.edge(0, 1);
  g.edge(1, 2, /*robot=*/false);  // only a person fits
  const CompiledMap& map = g.finish();
  EXPECT_EQ(robot_route(map, NodeId(1), NodeId(1)), ids({1}));
  EXPECT_EQ(robot_route(map, NodeId(3), NodeId(3)), ids({3}));
  EXPECT_TRUE(robot_route(map, NodeId(0), NodeId(2)).empty());
  EXPECT_TRUE(robot_route(map, NodeId(0), NodeId(3)).empty());
  EXPECT_TRUE(robot_route(map, NodeId(0), NodeId(7)).empty());  // not a node
  EXPECT_TRUE(robot_route(map, NodeId(), NodeId(1)).empty());
  EXPECT_EQ(robot_route(map, NodeId(1), NodeId(0)), ids({1, 0}));
}

TEST(GraphRoute, TiesGoToTheSmallerNodeId) {
  // Diamond: 0 -> {1, 2} -> 3, both ways 2 · sqrt(2·1.5²) long.
  GraphBuilder g;
  g.node(0, 0);
  g.node(1.5, 1.5);
  g.node(1.5, -1.5);
  g.node(3, 0);
  g.edge(0, 2);  // edge order must not matter
  g.edge(2, 3);
  g.edge(0, 1);
  g.edge(1, 3);
  const CompiledMap& map = g.finish();
  EXPECT_EQ(robot_route(map, NodeId(0), NodeId(3)), ids({0, 1, 3}));
  EXPECT_EQ(robot_route(map, NodeId(3), NodeId(0)), ids({3, 1, 0}));
}

TEST(GraphRoute, ZeroLengthEdgeOnTheWay) {
  // Nodes 0 and 1 coincide (a zero-length edge): the route still passes 1.
  GraphBuilder g;
  g.node(0, 0);
  g.node(0, 0);
  g.node(1.5, 0);
  g.edge(0, 1);
  g.edge(1, 2);
  const CompiledMap& map = g.finish();
  EXPECT_EQ(robot_route(map, NodeId(0), NodeId(2)), ids({0, 1, 2}));
  EXPECT_EQ(robot_route(map, NodeId(2), NodeId(0)), ids({2, 1, 0}));
  std::vector<NodeId> nodes{NodeId(5)};
  std::vector<EdgeId> edges{EdgeId(5)};
  ASSERT_TRUE(robot_route(map, NodeId(0), NodeId(2), nodes, edges));
  EXPECT_EQ(nodes, ids({0, 1, 2}));
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_EQ(edges[0], EdgeId(0));
  EXPECT_EQ(edges[1], EdgeId(1));
  EXPECT_FALSE(robot_route(map, NodeId(0), NodeId(9), nodes, edges));
  EXPECT_TRUE(nodes.empty());
  EXPECT_TRUE(edges.empty());
}

TEST(GraphRoute, InconsistentTableGivesNoRoute) {
  GraphBuilder g;
  g.node(0, 0);
  g.node(1.5, 0);
  g.edge(0, 1);
  CompiledMap& map = g.finish();
  map.robot_distance_m[1] = map.robot_distance_m[2] = 1.0f;  // says 1 m, the edge is 1.5 m
  EXPECT_TRUE(robot_route(map, NodeId(0), NodeId(1)).empty());
}

// Property: on random graphs with random robot passability, every route uses
// robot-passable edges only, its length equals the table distance, and it is
// empty exactly when the table says unreachable.
TEST(GraphRoute, RandomGraphsRoutesMatchTheTable) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> coord(0.0, 20.0);
  std::bernoulli_distribution robot_ok(0.7), connect(0.25);
  int checked_pairs = 0, unreachable_pairs = 0;
  for (int trial = 0; trial < 30; ++trial) {
    GraphBuilder g;
    const int n = 12;
    for (int i = 0; i < n; ++i) g.node(coord(rng), coord(rng));
    for (int u = 0; u < n; ++u)
      for (int v = u + 1; v < n; ++v)
        if (connect(rng)) g.edge(u, v, robot_ok(rng), true);
    const CompiledMap& map = g.finish();
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        const std::vector<NodeId> route = robot_route(map, NodeId(a), NodeId(b));
        const float d = map.robot_distance(NodeId(a), NodeId(b));
        ++checked_pairs;
        if (!std::isfinite(d)) {
          ++unreachable_pairs;
          EXPECT_TRUE(route.empty());
          continue;
        }
        ASSERT_FALSE(route.empty()) << a << " -> " << b;
        EXPECT_EQ(route.front(), NodeId(a));
        EXPECT_EQ(route.back(), NodeId(b));
        for (std::size_t i = 1; i < route.size(); ++i) {
          const EdgeId e = robot_edge_between(map, route[i - 1], route[i]);
          ASSERT_TRUE(e.valid());
          EXPECT_TRUE(map.edges[e.index()].robot_passable);
        }
        EXPECT_NEAR(route_length_m(map, route), d, 1e-3 * (1.0 + d));
      }
    }
  }
  EXPECT_GT(unreachable_pairs, 0);  // the property covered both cases
  EXPECT_LT(unreachable_pairs, checked_pairs);
}

}  // namespace
}  // namespace foresight

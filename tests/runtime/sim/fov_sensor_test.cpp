#include "foresight/runtime/sim/fov_sensor.hpp"

#include "foresight/runtime/core/grid_line_of_sight.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "foresight/runtime/core/math.hpp"

namespace foresight::sim {
namespace {

// A 30 m x 10 m room at 0.5 m, walls on the border and a wall x in [10, 10.5),
// y in [3, 7). Range 10 m, fov 58°, false negatives 0.05 -> 0.15. Nodes:
//   0 (2, 5)  the robot's node      1 (5, 5)     2 (8, 5)
//   3 (11.5, 5) behind the wall      4 (1, 5) behind the robot
//   5 (2, 8) 90° to the left         6 (11, 1.5) in the cone below the wall
//   7 (13, 5.5) beyond range
// O_k = nodes within range with grid line of sight, as the compiler would give.
CompiledMap room_map() {
  CompiledMap m;
  OccupancyGrid& g = m.grid;
  g.width_cells = 60;
  g.height_cells = 20;
  g.resolution_m = 0.5;
  g.cells.assign(static_cast<std::size_t>(g.width_cells * g.height_cells), CellState::kOccupied);
  for (int y = 1; y < g.height_cells - 1; ++y) {
    for (int x = 1; x < g.width_cells - 1; ++x) {
      const bool wall = x == 20 && y >= 6 && y < 14;
      g.cells[g.index(x, y)] = wall ? CellState::kOccupied : CellState::kFree;
    }
  }
  const Point2 positions[] = {{2, 5}, {5, 5}, {8, 5}, {11.5, 5}, {1, 5}, {2, 8}, {11, 1.5}, {13, 5.5}};
  for (const Point2& p : positions) m.nodes.push_back(GraphNode{p, NodeKind::kRoom, 0.5, ""});
  m.cell_to_node.assign(g.cell_count(), -1);
  for (int y = 0; y < g.height_cells; ++y) {
    for (int x = 0; x < g.width_cells; ++x) {
      if (!g.is_free(x, y)) continue;
      double best = 1e9;
      for (std::size_t k = 0; k < m.nodes.size(); ++k) {
        const double d =
            std::hypot(g.cell_center_x_m(x) - m.nodes[k].position.x_m, g.cell_center_y_m(y) - m.nodes[k].position.y_m);
        if (d < best) {
          best = d;
          m.cell_to_node[g.index(x, y)] = static_cast<std::int32_t>(k);
        }
      }
    }
  }
  m.visible_nodes.resize(m.nodes.size());
  for (std::size_t a = 0; a < m.nodes.size(); ++a) {
    for (std::size_t b = 0; b < m.nodes.size(); ++b) {
      const Point2 pa = m.nodes[a].position, pb = m.nodes[b].position;
      if (std::hypot(pa.x_m - pb.x_m, pa.y_m - pb.y_m) <= m.parameters.robot.range_m && grid_line_of_sight(g, pa, pb)) {
        m.visible_nodes[a].push_back(NodeId(static_cast<std::int32_t>(b)));
      }
    }
  }
  m.rebuild_adjacency();
  return m;
}

const RobotPose kRobot{2.0, 5.0, 0.0};  // at node 0, looking along +x

Detection geometry(const CompiledMap& map, Point2 person, const std::vector<Disc>& obstacles = {},
                   ViewMode mode = ViewMode::kCone, RobotPose robot = kRobot) {
  return visibility_of(robot, person, obstacles, map, mode);
}

TEST(SimFovSensor, SeenInTheOpen) {
  const CompiledMap map = room_map();
  EXPECT_EQ(geometry(map, {6, 5}), Detection::kSeen);
  EXPECT_EQ(detect_person(kRobot, {6, 5}, {}, map, ViewMode::kCone, 0.99), Detection::kSeen);
  EXPECT_EQ(geometry(map, {2, 5}), Detection::kSeen);  // at the robot
}

TEST(SimFovSensor, NotSeenBehindAWall) {
  const CompiledMap map = room_map();
  EXPECT_EQ(geometry(map, {11.5, 5}), Detection::kBlockedByWall);
  EXPECT_EQ(geometry(map, {11.5, 5}, {}, ViewMode::kFullRotation), Detection::kBlockedByWall);
  EXPECT_EQ(detect_person(kRobot, {11.5, 5}, {}, map, ViewMode::kCone, 0.99), Detection::kBlockedByWall);
  EXPECT_EQ(geometry(map, {11, 1.5}), Detection::kSeen);  // below the wall's end
}

TEST(SimFovSensor, NotSeenOutsideTheCone) {
  const CompiledMap map = room_map();
  EXPECT_EQ(geometry(map, {2, 8}), Detection::kOutsideCone);
  EXPECT_EQ(geometry(map, {1, 5}), Detection::kOutsideCone);
  EXPECT_EQ(geometry(map, {2, 8}, {}, ViewMode::kFullRotation), Detection::kSeen);
  EXPECT_EQ(geometry(map, {1, 5}, {}, ViewMode::kFullRotation), Detection::kSeen);
  // The cone is 58° wide: 28° off the heading is in, 30° is out.
  auto at = [](double deg) { return Point2{2 + 5 * std::cos(deg * kPi / 180), 5 + 5 * std::sin(deg * kPi / 180)}; };
  EXPECT_EQ(geometry(map, at(28)), Detection::kSeen);
  EXPECT_EQ(geometry(map, at(-28)), Detection::kSeen);
  EXPECT_EQ(geometry(map, at(30)), Detection::kOutsideCone);
  EXPECT_EQ(geometry(map, at(-30)), Detection::kOutsideCone);
  // Turning the robot turns the cone.
  EXPECT_EQ(geometry(map, {2, 8}, {}, ViewMode::kCone, RobotPose{2, 5, kPi / 2}), Detection::kSeen);
}

TEST(SimFovSensor, NotSeenBeyondRange) {
  const CompiledMap map = room_map();
  const RobotPose low{2.0, 1.5, 0.0};  // the row below the wall is open to x = 29.5
  EXPECT_EQ(geometry(map, {11.9, 1.5}, {}, ViewMode::kCone, low), Detection::kSeen);
  EXPECT_EQ(geometry(map, {12.1, 1.5}, {}, ViewMode::kCone, low), Detection::kOutOfRange);
  EXPECT_EQ(geometry(map, {20, 1.5}, {}, ViewMode::kFullRotation, low), Detection::kOutOfRange);
}

TEST(SimFovSensor, BlockedByAnObstacleDiscOnTheLine) {
  const CompiledMap map = room_map();
  EXPECT_EQ(geometry(map, {8, 5}, {Disc{{5, 5}, 0.3}}), Detection::kBlockedByObstacle);
  EXPECT_EQ(geometry(map, {8, 5}, {Disc{{5, 5.25}, 0.3}}), Detection::kBlockedByObstacle);
  EXPECT_EQ(geometry(map, {8, 5}, {Disc{{5, 5.5}, 0.3}}), Detection::kSeen);  // 0.5 m off the line
  EXPECT_EQ(geometry(map, {8, 5}, {Disc{{9, 5}, 0.3}}), Detection::kSeen);    // behind the person
  EXPECT_EQ(geometry(map, {8, 5}, {Disc{{9, 5}, 0.3}, Disc{{4, 5}, 0.3}}), Detection::kBlockedByObstacle);
}

TEST(SimFovSensor, SegmentDiscIntersection) {
  EXPECT_TRUE(segment_hits_disc({0, 0}, {10, 0}, Disc{{5, 0.2}, 0.3}));
  EXPECT_FALSE(segment_hits_disc({0, 0}, {10, 0}, Disc{{5, 0.3}, 0.3}));  // touching the rim
  EXPECT_FALSE(segment_hits_disc({0, 0}, {10, 0}, Disc{{11, 0}, 0.5}));   // past the end
  EXPECT_TRUE(segment_hits_disc({0, 0}, {10, 0}, Disc{{10.4, 0}, 0.5}));  // end inside
  EXPECT_TRUE(segment_hits_disc({1, 1}, {1, 1}, Disc{{1.1, 1}, 0.2}));    // degenerate segment
}

TEST(SimFovSensor, FalseNegativeProbabilityIsLinearInDistance) {
  AgentParameters p;  // 0.05 at 0 m, 0.15 at 10 m
  EXPECT_NEAR(false_negative_probability(p, 0.0), 0.05, 1e-12);
  EXPECT_NEAR(false_negative_probability(p, 5.0), 0.10, 1e-12);
  EXPECT_NEAR(false_negative_probability(p, 10.0), 0.15, 1e-12);
  EXPECT_NEAR(false_negative_probability(p, 25.0), 0.15, 1e-12);
}

double miss_rate(const CompiledMap& map, const RobotPose& robot, Point2 person, int trials, std::uint64_t seed) {
  Rng rng(seed);
  int missed = 0;
  for (int i = 0; i < trials; ++i) {
    if (!sees_person(robot, person, {}, map, ViewMode::kCone, rng)) ++missed;
  }
  return missed / static_cast<double>(trials);
}

TEST(SimFovSensor, FalseNegativeRateMatchesTheModel) {
  const CompiledMap map = room_map();
  const RobotPose low{2.0, 1.5, 0.0};
  const int n = 20000;                                               // binomial sd at p = 0.15: 0.0025
  EXPECT_NEAR(miss_rate(map, low, {12.0, 1.5}, n, 11), 0.15, 0.01);  // at range_m
  EXPECT_NEAR(miss_rate(map, low, {7.0, 1.5}, n, 12), 0.10, 0.01);   // half way
  EXPECT_NEAR(miss_rate(map, low, {2.5, 1.5}, n, 13), 0.055, 0.008);

  CompiledMap clean = map;
  clean.parameters.sensor.false_negative_near = 0.0;
  EXPECT_LT(miss_rate(clean, low, {2.5, 1.5}, n, 14), 0.01);  // near-zero close by
  EXPECT_EQ(miss_rate(clean, low, {2.0, 1.5}, 1000, 15), 0.0);
  // The far end of the model sets the rate at range.
  clean.parameters.sensor.false_negative_far = 0.4;
  EXPECT_NEAR(miss_rate(clean, low, {12.0, 1.5}, n, 16), 0.4, 0.015);
}

TEST(SimFovSensor, SeesPersonDrawsOneNumberPerCallWhateverTheOutcome) {
  const CompiledMap map = room_map();
  Rng a(3), b(3);
  sees_person(kRobot, {11.5, 5}, {}, map, ViewMode::kCone, a);  // behind the wall
  sees_person(kRobot, {6, 5}, {}, map, ViewMode::kCone, b);     // in view
  EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(SimFovSensor, NodesInViewIntersectsVisibilityConeRangeAndObstacles) {
  const CompiledMap map = room_map();
  using V = std::vector<NodeId>;
  const V cone = nodes_in_view(kRobot, {}, map, ViewMode::kCone);
  EXPECT_EQ(cone, (V{NodeId(0), NodeId(1), NodeId(2), NodeId(6)}));
  const V around = nodes_in_view(kRobot, {}, map, ViewMode::kFullRotation);
  EXPECT_EQ(around, (V{NodeId(0), NodeId(1), NodeId(2), NodeId(4), NodeId(5), NodeId(6)}));
  const V hidden = nodes_in_view(kRobot, {Disc{{6.5, 5}, 0.3}}, map, ViewMode::kCone);
  EXPECT_EQ(hidden, (V{NodeId(0), NodeId(1), NodeId(6)}));
  // Without compiled sets: the grid line of sight gives the same answer here.
  CompiledMap bare = map;
  bare.visible_nodes.clear();
  EXPECT_EQ(nodes_in_view(kRobot, {}, bare, ViewMode::kCone), cone);
  EXPECT_EQ(nodes_in_view(kRobot, {}, bare, ViewMode::kFullRotation), around);
  // Outside the map: nothing.
  EXPECT_TRUE(nodes_in_view(RobotPose{-5, -5, 0}, {}, map, ViewMode::kCone).empty());
}

// The compiled set is node 2's, seen from (8, 5); a robot on node 2's cell
// but at (8.5, 6.5) sees node 6 (11, 1.5) only through the wall's end. The
// line-of-sight check drops it, as the camera would (assist simulations
// report this view).
TEST(SimFovSensor, NodesInViewWithLineOfSightDropsCompiledNodesHiddenFromThePose) {
  const CompiledMap map = room_map();
  const RobotPose off_node{8.5, 6.5, 0.0};
  ASSERT_EQ(map.node_at(off_node.x_m, off_node.y_m), NodeId(2));
  using V = std::vector<NodeId>;
  const V compiled = nodes_in_view(off_node, {}, map, ViewMode::kFullRotation);
  EXPECT_NE(std::find(compiled.begin(), compiled.end(), NodeId(6)), compiled.end());
  const V checked = nodes_in_view(off_node, {}, map, ViewMode::kFullRotation, NodesInViewOptions{true});
  EXPECT_EQ(std::find(checked.begin(), checked.end(), NodeId(6)), checked.end());
  EXPECT_EQ(visibility_of(off_node, map.nodes[6].position, {}, map, ViewMode::kFullRotation),
            Detection::kBlockedByWall);
  // Every checked node is in the compiled set: the check only removes.
  for (NodeId k : checked) EXPECT_NE(std::find(compiled.begin(), compiled.end(), k), compiled.end());
  EXPECT_LT(checked.size(), compiled.size());
}

}  // namespace
}  // namespace foresight::sim

#include "foresight/runtime/sim/dynamic_obstacles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace foresight::sim {
namespace {

// A 20 m x 3 m corridor at 0.25 m (walls on the border). Nodes 0..11 every
// 1.5 m along y = 1.5 from x = 1.5 to x = 18; destinations a = node 0 and
// b = node 11. Node 12 at (4.5, 2.5) hangs off node 2 by a human-impassable
// edge and lies on no typical path. dt = 1.5 m / 1 m/s = 1.5 s.
CompiledMap corridor_map() {
  CompiledMap m;
  OccupancyGrid& g = m.grid;
  g.width_cells = 80;
  g.height_cells = 12;
  g.resolution_m = 0.25;
  g.cells.assign(static_cast<std::size_t>(g.width_cells * g.height_cells), CellState::kOccupied);
  for (int y = 1; y < g.height_cells - 1; ++y) {
    for (int x = 1; x < g.width_cells - 1; ++x) g.cells[g.index(x, y)] = CellState::kFree;
  }
  for (int i = 0; i < 12; ++i) {
    GraphNode n;
    n.position = {1.5 + 1.5 * i, 1.5};
    n.kind = (i == 0 || i == 11) ? NodeKind::kDestination : NodeKind::kCorridor;
    m.nodes.push_back(n);
  }
  m.nodes.push_back(GraphNode{{4.5, 2.5}, NodeKind::kRoom, 0.25, ""});
  for (int i = 0; i < 11; ++i) m.edges.push_back({NodeId(i), NodeId(i + 1), 1.5, 1.25, true, true});
  m.edges.push_back({NodeId(2), NodeId(12), 1.0, 0.25, true, false});
  m.destinations = {{"a", NodeId(0)}, {"b", NodeId(11)}};
  m.cell_to_node.assign(g.cell_count(), -1);
  for (int y = 1; y < g.height_cells - 1; ++y) {
    for (int x = 1; x < g.width_cells - 1; ++x) {
      const double cx = g.cell_center_x_m(x), cy = g.cell_center_y_m(y);
      int node = std::clamp(static_cast<int>(std::lround((cx - 1.5) / 1.5)), 0, 11);
      if (cy > 2.25 && cx > 3.75 && cx < 5.25) node = 12;
      m.cell_to_node[g.index(x, y)] = node;
    }
  }
  m.rebuild_adjacency();
  return m;
}

TEST(SimDynamicObstacles, CountRadiusAndSpeedFromTheParameters) {
  const CompiledMap map = corridor_map();  // defaults: 3-5 discs of 0.3 m at 0.5-1.2 m/s
  std::set<std::size_t> counts;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const DynamicObstacles obstacles(map, Rng(seed));
    ASSERT_GE(obstacles.size(), 3u);
    ASSERT_LE(obstacles.size(), 5u);
    counts.insert(obstacles.size());
    ASSERT_EQ(obstacles.discs().size(), obstacles.size());
    for (const DynamicObstacle& o : obstacles.obstacles()) {
      EXPECT_EQ(o.disc.radius_m, 0.3);
      EXPECT_GE(o.speed_mps, 0.5);
      EXPECT_LE(o.speed_mps, 1.2);
    }
  }
  EXPECT_EQ(counts, (std::set<std::size_t>{3, 4, 5}));

  CompiledMap none = map;
  none.parameters.dynamic_obstacles.count_min = none.parameters.dynamic_obstacles.count_max = 0;
  EXPECT_EQ(DynamicObstacles(none, Rng(1)).size(), 0u);
  EXPECT_EQ(DynamicObstacles().size(), 0u);
}

TEST(SimDynamicObstacles, WanderInFreeSpaceOverHumanPassableEdgesAtTheirSpeed) {
  const CompiledMap map = corridor_map();
  const double dt = 1.5;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    DynamicObstacles obstacles(map, Rng(seed));
    std::vector<double> travelled(obstacles.size(), 0.0);
    std::vector<double> min_x(obstacles.size(), 1e9), max_x(obstacles.size(), -1e9);
    for (int step = 0; step < 1000; ++step) {
      const std::vector<Disc> before = obstacles.discs();
      obstacles.step(dt);
      for (std::size_t i = 0; i < obstacles.size(); ++i) {
        const Point2 c = obstacles.discs()[i].center;
        const int cx = map.grid.world_to_cell_x(c.x_m), cy = map.grid.world_to_cell_y(c.y_m);
        ASSERT_TRUE(map.grid.is_free(cx, cy)) << "seed " << seed << " step " << step;
        // Never over the human-impassable edge to node 12 (y = 2.5).
        ASSERT_EQ(c.y_m, 1.5) << "seed " << seed << " step " << step;
        const double moved = std::hypot(c.x_m - before[i].center.x_m, c.y_m - before[i].center.y_m);
        ASSERT_LE(moved, obstacles.obstacles()[i].speed_mps * dt + 1e-9);
        travelled[i] += moved;
        min_x[i] = std::min(min_x[i], c.x_m);
        max_x[i] = std::max(max_x[i], c.x_m);
      }
    }
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      EXPECT_GT(travelled[i], 100.0);               // they keep moving
      EXPECT_GT(max_x[i] - min_x[i], 6.0);          // and wander, not jitter in place
    }
  }
}

TEST(SimDynamicObstacles, SameSeedSameMotionDifferentSeedDifferent) {
  const CompiledMap map = corridor_map();
  DynamicObstacles a(map, Rng(77)), b(map, Rng(77)), c(map, Rng(78));
  bool differs = a.size() != c.size();
  for (int step = 0; step < 300; ++step) {
    a.step(1.5);
    b.step(1.5);
    c.step(1.5);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.discs()[i].center.x_m, b.discs()[i].center.x_m);
      ASSERT_EQ(a.discs()[i].center.y_m, b.discs()[i].center.y_m);
      if (i < c.size() && a.discs()[i].center.x_m != c.discs()[i].center.x_m) differs = true;
    }
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace foresight::sim

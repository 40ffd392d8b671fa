#include "foresight/runtime/sim/dynamic_obstacles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "runtime/sim/sim_test_map.hpp"

namespace foresight::sim {
namespace {

using test::corridor_map;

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
      EXPECT_GT(travelled[i], 100.0);       // they keep moving
      EXPECT_GT(max_x[i] - min_x[i], 6.0);  // and wander, not jitter in place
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

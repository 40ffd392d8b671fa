// The chapter-4 trajectory generator: deterministic for a seed, independent
// streams per trajectory, 25 cm segments within the orientation interval,
// collision-free for the person's disc, ending on the destination; detours
// loop round the left obstacle; A* distances on the grid world.
#include <gtest/gtest.h>

#include <cmath>

#include "foresight/planning/known_trajectories.hpp"
#include "foresight/planning/known_world.hpp"
#include "foresight/runtime/known/grid_world.hpp"

namespace foresight {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A 4.8 x 3.6 m lab at 3 cm with 6 cm walls and the Fig. 7a obstacle.
KnownEnvironmentSpec lab() {
  KnownEnvironmentSpec s;
  s.name = "lab";
  OccupancyGrid& g = s.map;
  g.resolution_m = 0.03;
  g.width_cells = 160;
  g.height_cells = 120;
  g.cells.assign(static_cast<std::size_t>(g.width_cells) * static_cast<std::size_t>(g.height_cells), CellState::kFree);
  for (int y = 0; y < g.height_cells; ++y) {
    for (int x = 0; x < g.width_cells; ++x) {
      const double cx = g.cell_center_x_m(x), cy = g.cell_center_y_m(y);
      const bool wall = cx < 0.06 || cy < 0.06 || cx > 4.74 || cy > 3.54;
      const bool box = cx > 0.9 && cx < 1.5 && cy > 1.2 && cy < 1.8;
      if (wall || box) g.cells[g.index(x, y)] = CellState::kOccupied;
    }
  }
  s.locations = {{"start", {2.7, 0.9}}, {"d1", {0.9, 2.7}}, {"d2", {2.7, 2.7}}, {"d3", {3.9, 2.7}}};
  s.fixed_start = "start";
  return s;
}

double dist(Point2 a, Point2 b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

TEST(KnownWorld, ClassesAndAStarDistances) {
  const KnownWorld w = build_known_world(lab());
  ASSERT_EQ(w.classes.size(), 3u);
  EXPECT_EQ(w.starts, std::vector<int>{0});
  const known::GridWorld& g = w.robot_grid;
  // Free straight line along the bottom row: 7 cells = 4.2 m.
  EXPECT_NEAR(w.robot_distances.at(g.index({0, 0}), g.index({7, 0})), 4.2, 1e-9);
  // Diagonal: 3 diagonal steps.
  EXPECT_NEAR(w.robot_distances.at(g.index({4, 0}), g.index({7, 3})), 3 * 0.6 * std::sqrt(2.0), 1e-9);
  // Around the obstacle (cells (1,2) and (2,2) are blocked for the robot):
  // the diagonals past its corners come within 0.212 m < 0.225 m of it at
  // 3 cm sampling, so from (1,1) to (1,3) the robot drives four straight
  // steps through (0,1), (0,2), (0,3).
  EXPECT_FALSE(g.passable(g.index({1, 2})));
  EXPECT_EQ(g.move(g.index({1, 1}), 4), -1);  // north-west past the corner collides
  EXPECT_NEAR(w.robot_distances.at(g.index({1, 1}), g.index({1, 3})), 4 * 0.6, 1e-9);
  // Symmetric.
  for (int a = 0; a < g.cell_count(); a += 5) {
    for (int b = 0; b < g.cell_count(); b += 3) {
      EXPECT_DOUBLE_EQ(w.robot_distances.at(a, b), w.robot_distances.at(b, a));
    }
  }
  KnownEnvironmentSpec bad = lab();
  bad.fixed_start = "nowhere";
  EXPECT_THROW(build_known_world(bad), std::invalid_argument);
}

TEST(KnownTrajectories, DeterministicCollisionFreeAndShapedAsSpecified) {
  const KnownWorld w = build_known_world(lab());
  KnownTrajectoryOptions o;
  o.training_per_class = 4;
  o.test_per_class = 2;
  o.with_cycles = true;
  const KnownTrajectorySets a = generate_known_trajectories(w, o, 42);
  const KnownTrajectorySets b = generate_known_trajectories(w, o, 42);
  const KnownTrajectorySets c = generate_known_trajectories(w, o, 43);
  ASSERT_EQ(a.training.size(), 12u);
  ASSERT_EQ(a.test_basic.size(), 6u);
  ASSERT_EQ(a.test_detour.size(), 2u);  // 6 basic + 2 detours: 25 %
  bool differs = false;
  for (std::size_t i = 0; i < a.training.size(); ++i) {
    ASSERT_EQ(a.training[i].points.size(), b.training[i].points.size());
    for (std::size_t k = 0; k < a.training[i].points.size(); ++k) {
      EXPECT_EQ(a.training[i].points[k].x_m, b.training[i].points[k].x_m);
      EXPECT_EQ(a.training[i].points[k].y_m, b.training[i].points[k].y_m);
    }
    differs = differs || a.training[i].points.size() != c.training[i].points.size() ||
              a.training[i].points[1].x_m != c.training[i].points[1].x_m;
  }
  EXPECT_TRUE(differs) << "another seed gives other trajectories";
  // More trajectories per class leave the first ones unchanged (own streams).
  KnownTrajectoryOptions more = o;
  more.training_per_class = 6;
  const KnownTrajectorySets m = generate_known_trajectories(w, more, 42);
  EXPECT_EQ(m.training[0].points.size(), a.training[0].points.size());
  EXPECT_EQ(m.training[0].points.back().x_m, a.training[0].points.back().x_m);

  int within_interval = 0, segments = 0;
  for (const auto* set : {&a.training, &a.test_basic, &a.test_detour}) {
    for (const KnownTrajectory& t : *set) {
      ASSERT_GE(t.points.size(), 2u);
      EXPECT_LT(dist(t.points.front(), w.spec.locations[static_cast<std::size_t>(t.from)].position), 1e-12);
      EXPECT_LT(dist(t.points.back(), w.spec.locations[static_cast<std::size_t>(t.to)].position), 1e-12);
      EXPECT_GE(t.speed_mps, w.spec.human_speed_min_mps);
      EXPECT_LE(t.speed_mps, w.spec.human_speed_max_mps);
      for (std::size_t k = 1; k < t.points.size(); ++k) {
        const double l = dist(t.points[k - 1], t.points[k]);
        EXPECT_LE(l, 0.25 + 1e-9);
        if (k + 1 < t.points.size()) {
          EXPECT_NEAR(l, 0.25, 1e-9);
        }
        EXPECT_TRUE(known::segment_is_free(w.spec.map, t.points[k - 1], t.points[k], w.spec.human_radius_m, 0.03));
        if (!t.detour && k + 1 < t.points.size()) {
          const Point2 p = t.points[k - 1], q = t.points[k], goal = t.points.back();
          const double heading = std::atan2(goal.y_m - p.y_m, goal.x_m - p.x_m);
          double dev = std::abs(std::atan2(q.y_m - p.y_m, q.x_m - p.x_m) - heading);
          if (dev > kPi) dev = 2 * kPi - dev;
          within_interval += dev <= 60.0 * kPi / 180.0 + 1e-9;
          ++segments;
        }
      }
    }
  }
  // Only segments that would otherwise collide leave [0°, 60°].
  EXPECT_GT(within_interval, 0.97 * segments);
}

TEST(KnownTrajectories, DetoursLoopRoundTheLeftObstacle) {
  const KnownWorld w = build_known_world(lab());
  const std::vector<Point2> loop = left_obstacle_loop(w.spec.map, 0.45);
  ASSERT_EQ(loop.size(), 4u);
  EXPECT_NEAR(loop[0].x_m, 0.45, 0.031);
  EXPECT_NEAR(loop[2].x_m, 1.95, 0.031);
  EXPECT_NEAR(loop[0].y_m, 0.75, 0.031);
  EXPECT_NEAR(loop[2].y_m, 2.25, 0.031);
  KnownTrajectoryOptions o;
  o.training_per_class = 1;
  o.test_per_class = 3;
  o.with_cycles = true;
  const KnownTrajectorySets s = generate_known_trajectories(w, o, 7);
  ASSERT_EQ(s.test_detour.size(), 3u);
  for (const KnownTrajectory& t : s.test_detour) {
    EXPECT_TRUE(t.detour);
    EXPECT_GT(t.detour_length_m, 3.0);  // the loop's perimeter is 6 m
    // The loop passes every side of the obstacle: left of it, right of it, below, above.
    bool left = false, right = false, below = false, above = false;
    for (const Point2& p : t.points) {
      left = left || (p.x_m < 0.9 && p.y_m > 1.2 && p.y_m < 1.8);
      right = right || (p.x_m > 1.5 && p.y_m > 1.2 && p.y_m < 1.8);
      below = below || (p.y_m < 1.2 && p.x_m > 0.9 && p.x_m < 1.5);
      above = above || (p.y_m > 1.8 && p.x_m > 0.9 && p.x_m < 1.5);
    }
    EXPECT_TRUE(left && right && below && above);
  }
  for (const KnownTrajectory& t : s.training) EXPECT_FALSE(t.detour);  // never in training
}

}  // namespace
}  // namespace foresight

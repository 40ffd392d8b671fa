// The chapter-4 trajectory generator: deterministic for a seed, independent
// streams per trajectory, 25 cm segments within the orientation interval
// (both readings: [0°, 60°] counter-clockwise and ±60°), collision-free for
// the person's disc, ending on the destination; detours loop round the left
// obstacle; A* distances on the grid world.
#include <gtest/gtest.h>

#include <cmath>

#include "foresight/planning/learning/known_trajectories.hpp"
#include "foresight/planning/learning/known_world.hpp"
#include "foresight/runtime/core/math.hpp"
#include "foresight/runtime/known/grid_world.hpp"

namespace foresight {
namespace {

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

// Signed angle (counter-clockwise positive, in (-180°, 180°]) from the line
// p -> goal to the segment p -> q.
double signed_deg(Point2 p, Point2 q, Point2 goal) {
  double d = std::atan2(q.y_m - p.y_m, q.x_m - p.x_m) - std::atan2(goal.y_m - p.y_m, goal.x_m - p.x_m);
  while (d > kPi) d -= 2 * kPi;
  while (d <= -kPi) d += 2 * kPi;
  return d * 180.0 / kPi;
}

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
  o.orientation = SegmentOrientation::kSymmetric;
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
      const int outside_before = segments - within_interval;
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
      EXPECT_LE(segments - within_interval - outside_before, t.widened_segments);
    }
  }
  // Only segments that would otherwise collide leave [0°, 60°].
  EXPECT_GT(within_interval, 0.97 * segments);
}

TEST(KnownTrajectories, SymmetricReadingReproducesTheTrajectoriesBeforeTheOption) {
  // Pinned from the generator before SegmentOrientation existed (its
  // docs/results/known JSON files reproduce under --orientation symmetric):
  // the same draws in the same order give the same points.
  const KnownWorld w = build_known_world(lab());
  KnownTrajectoryOptions o;
  o.orientation = SegmentOrientation::kSymmetric;
  o.training_per_class = 1;
  o.test_per_class = 1;
  const KnownTrajectorySets s = generate_known_trajectories(w, o, 42);
  ASSERT_EQ(s.training.size(), 3u);
  const KnownTrajectory& t = s.training[0];
  ASSERT_EQ(t.points.size(), 14u);
  EXPECT_NEAR(t.points[5].x_m, 2.143186512797024, 1e-9);
  EXPECT_NEAR(t.points[5].y_m, 1.8129782346466812, 1e-9);
  EXPECT_NEAR(t.speed_mps, 1.0891597948270018, 1e-12);
  std::size_t points = 0;
  double checksum = 0.0;
  for (const auto* set : {&s.training, &s.test_basic}) {
    for (const KnownTrajectory& tr : *set) {
      for (const Point2& p : tr.points) checksum += 3.0 * p.x_m + p.y_m, ++points;
    }
  }
  EXPECT_EQ(points, 74u);
  EXPECT_NEAR(checksum, 720.40517581204233, 1e-8);
}

TEST(KnownTrajectories, LiteralReadingTurnsCounterClockwiseWithinZeroToSixtyDegrees) {
  const KnownWorld w = build_known_world(lab());
  KnownTrajectoryOptions o;  // the default
  ASSERT_EQ(o.orientation, SegmentOrientation::kLiteral);
  EXPECT_STREQ(to_string(o.orientation), "literal");
  EXPECT_STREQ(to_string(SegmentOrientation::kSymmetric), "symmetric");
  o.training_per_class = 6;
  o.test_per_class = 3;
  o.with_cycles = true;
  const KnownTrajectorySets a = generate_known_trajectories(w, o, 42);
  const KnownTrajectorySets b = generate_known_trajectories(w, o, 42);
  ASSERT_EQ(a.training.size(), b.training.size());
  for (std::size_t i = 0; i < a.training.size(); ++i) {
    ASSERT_EQ(a.training[i].points.size(), b.training[i].points.size());
    for (std::size_t k = 0; k < a.training[i].points.size(); ++k) {
      EXPECT_EQ(a.training[i].points[k].x_m, b.training[i].points[k].x_m);
      EXPECT_EQ(a.training[i].points[k].y_m, b.training[i].points[k].y_m);
    }
  }
  KnownTrajectoryOptions sym = o;
  sym.orientation = SegmentOrientation::kSymmetric;
  const KnownTrajectorySets c = generate_known_trajectories(w, sym, 42);
  bool differs = false;  // (a first left turn can coincide: both map the first draw to the same angle)
  for (std::size_t i = 0; i < a.training.size() && !differs; ++i) {
    differs = a.training[i].points.size() != c.training[i].points.size() ||
              a.training[i].points[2].x_m != c.training[i].points[2].x_m;
  }
  EXPECT_TRUE(differs) << "the readings draw differently";

  int inside = 0, outside = 0;
  double sum_deg = 0.0;
  for (const auto* set : {&a.training, &a.test_basic, &a.test_detour}) {
    for (const KnownTrajectory& t : *set) {
      const int outside_before = outside;
      EXPECT_LT(dist(t.points.front(), w.spec.locations[static_cast<std::size_t>(t.from)].position), 1e-12);
      EXPECT_LT(dist(t.points.back(), w.spec.locations[static_cast<std::size_t>(t.to)].position), 1e-12);
      for (std::size_t k = 1; k < t.points.size(); ++k) {
        const Point2 p = t.points[k - 1], q = t.points[k];
        EXPECT_TRUE(known::segment_is_free(w.spec.map, p, q, w.spec.human_radius_m, 0.03));
        // Detour legs aim at loop corners; the last segment ends on the goal.
        if (t.detour || k + 1 == t.points.size()) continue;
        EXPECT_NEAR(dist(p, q), 0.25, 1e-9);
        const double deg = signed_deg(p, q, t.points.back());
        if (deg >= -1e-9 && deg <= 60.0 + 1e-9) {
          ++inside;
          sum_deg += deg;
          continue;
        }
        // The documented fallback: a segment leaves [0°, 60°] only when part
        // of that fan collides (a free fan is hit by the first draw).
        ++outside;
        bool fan_blocked = false;
        for (int fan = 0; fan <= 60 && !fan_blocked; ++fan) {
          const double a_rad = std::atan2(t.points.back().y_m - p.y_m, t.points.back().x_m - p.x_m) + fan * kPi / 180.0;
          const Point2 r{p.x_m + 0.25 * std::cos(a_rad), p.y_m + 0.25 * std::sin(a_rad)};
          fan_blocked = !known::segment_is_free(w.spec.map, p, r, w.spec.human_radius_m, 0.03);
        }
        EXPECT_TRUE(fan_blocked) << "segment at " << deg << "° from a free fan at (" << p.x_m << ", " << p.y_m << ")";
      }
      EXPECT_LE(outside - outside_before, t.widened_segments) << "every segment outside [0°, 60°] is a widened one";
    }
  }
  ASSERT_GT(inside, 100);
  // Leaning left pushes the person into the lab's walls and box more often
  // than the zig-zag does, but the fallback stays the exception.
  EXPECT_GT(inside, 0.8 * (inside + outside));
  // One side only: the mean angle is the interval's centre (30°), not 0°.
  EXPECT_NEAR(sum_deg / inside, 30.0, 3.0);
}

TEST(KnownTrajectories, LiteralFallbackWidensBothEndsSoThePersonCanTurnRight) {
  // The start lies in a pocket: a wall 0.3 m above it reaches from the left
  // wall to x = 2.7 m, another closes it 0.3 m to its left; the destination
  // lies up and to the right, past the upper wall's end. Every step in
  // [0°, 60°] (counter-clockwise from the line to the destination: up or
  // up-left) and every further step to the left hits a wall, so the first
  // segment comes from the widened interval's clockwise end: widening
  // [0°, 60°] on the counter-clockwise end only would leave the person
  // boxed in.
  KnownEnvironmentSpec s = lab();
  OccupancyGrid& g = s.map;
  for (int y = 0; y < g.height_cells; ++y) {
    for (int x = 0; x < g.width_cells; ++x) {
      const double cx = g.cell_center_x_m(x), cy = g.cell_center_y_m(y);
      const bool above = cx < 2.7 && cy > 1.2 && cy < 1.35;
      const bool left = cx > 1.95 && cx < 2.1 && cy < 1.35;
      if (above || left) g.cells[g.index(x, y)] = CellState::kOccupied;
    }
  }
  s.locations = {{"start", {2.4, 0.9}}, {"up", {3.3, 2.7}}};
  const KnownWorld w = build_known_world(s);
  KnownTrajectoryOptions o;
  o.training_per_class = 5;
  o.test_per_class = 1;
  const KnownTrajectorySets t = generate_known_trajectories(w, o, 5);
  for (const KnownTrajectory& tr : t.training) {
    ASSERT_GE(tr.points.size(), 3u);
    EXPECT_LT(dist(tr.points.back(), s.locations[1].position), 1e-12);
    EXPECT_LT(signed_deg(tr.points[0], tr.points[1], tr.points.back()), 0.0) << "first step turns right";
    EXPECT_GE(tr.widened_segments, 1);
    for (std::size_t k = 1; k < tr.points.size(); ++k) {
      EXPECT_TRUE(known::segment_is_free(w.spec.map, tr.points[k - 1], tr.points[k], w.spec.human_radius_m, 0.03));
    }
  }
}

// On a map turned by a yaw (nav2's origin yaw) the loop is the unturned
// map's loop turned about the origin corner: it still goes round the obstacle.
TEST(KnownTrajectories, TheDetourLoopTurnsWithARotatedMap) {
  const KnownWorld w = build_known_world(lab());
  OccupancyGrid turned = w.spec.map;
  turned.origin_yaw_rad = 1.0;
  const std::vector<Point2> flat = left_obstacle_loop(w.spec.map, 0.45), loop = left_obstacle_loop(turned, 0.45);
  ASSERT_EQ(loop.size(), 4u);
  ASSERT_EQ(flat.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const Point2 want = turned.to_world(flat[i]);
    EXPECT_NEAR(loop[i].x_m, want.x_m, 1e-9);
    EXPECT_NEAR(loop[i].y_m, want.y_m, 1e-9);
    EXPECT_TRUE(disc_is_free(turned, loop[i], 0.2)) << "corner " << i << " off the turned map's free space";
  }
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

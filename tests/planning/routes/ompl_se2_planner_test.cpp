#include "foresight/planning/routes/se2_planner.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "foresight/runtime/core/math.hpp"
#include "planning/routes/route_test_maps.hpp"

namespace foresight {
namespace {

Se2Problem corner_problem(const FootprintChecker& checker) {
  Se2Problem p;
  p.starts = free_headings(checker, {1.0, 0.5}, 0.0, 16);
  p.goals = free_headings(checker, {3.7, 3.2}, kPi / 2, 16);
  p.guide = {{1.0, 0.5}, {3.7, 0.5}, {3.7, 3.2}};
  return p;
}

TEST(OmplSe2Planner, RectanglePassesAStraightDoor) {
  const OccupancyGrid g = test::door_map();
  const ClearanceField field(g);
  const RobotFootprint cart = test::cart_1_0_by_0_4();
  const FootprintChecker checker = planning_checker(field, cart);
  Se2Problem p;
  p.starts = {{1.5, 1.5, 0.0}};
  p.goals = free_headings(checker, {5.0, 1.5}, 0.0, 16);
  p.guide = {{1.5, 1.5}, {5.0, 1.5}};
  const Se2Result r = plan_se2(checker, p, 1);
  ASSERT_EQ(r.status, Se2Status::kSolved);
  EXPECT_FALSE(test::route_hits_grid(g, cart, r.waypoints, 0.01));
  EXPECT_NEAR(r.length_m, 3.5, 0.05);
}

TEST(OmplSe2Planner, RectangleCannotTurnARightAngleCornerButACircleCan) {
  const OccupancyGrid g = test::corner_map();
  const ClearanceField field(g);
  const RobotFootprint cart = test::cart_1_0_by_0_4();
  const FootprintChecker cart_checker = planning_checker(field, cart);
  const Se2Problem cart_problem = corner_problem(cart_checker);
  ASSERT_FALSE(cart_problem.starts.empty());  // it fits in each corridor ...
  ASSERT_FALSE(cart_problem.goals.empty());
  Se2PlanOptions options;
  options.max_iterations = 5000;
  options.corridor_half_width_m = 1.0;
  const Se2Result blocked = plan_se2(cart_checker, cart_problem, 1, options);
  EXPECT_EQ(blocked.status, Se2Status::kNoRoute);  // ... but cannot turn: needs 0.9 m < 1.0 m
  EXPECT_FALSE(blocked.time_capped);

  const RobotFootprint disc = RobotFootprint::circle(0.2);
  const FootprintChecker disc_checker = planning_checker(field, disc);
  const Se2Result passed = plan_se2(disc_checker, corner_problem(disc_checker), 1, options);
  ASSERT_EQ(passed.status, Se2Status::kSolved);
  EXPECT_FALSE(test::route_hits_grid(g, disc, passed.waypoints, 0.01));
}

TEST(OmplSe2Planner, ShorterCartTurnsTheCorner) {
  // 0.8 m < 0.90 m, the longest rectangle of width 0.4 that turns between 0.6 m corridors.
  const OccupancyGrid g = test::corner_map(0.02);
  const ClearanceField field(g);
  const RobotFootprint cart = RobotFootprint::polygon({{0.4, 0.2}, {-0.4, 0.2}, {-0.4, -0.2}, {0.4, -0.2}}, 0.0);
  const FootprintChecker checker = planning_checker(field, cart);
  Se2PlanOptions options;
  options.max_iterations = 200000;  // a narrow passage in SE(2): about 50k iterations with this seed
  const Se2Result r = plan_se2(checker, corner_problem(checker), 3, options);
  ASSERT_EQ(r.status, Se2Status::kSolved);
  EXPECT_FALSE(test::route_hits_grid(g, cart, r.waypoints, 0.005));
}

TEST(OmplSe2Planner, SameSeedSameRouteDifferentSeedStillValid) {
  const OccupancyGrid g = test::open_map();
  const ClearanceField field(g);
  const RobotFootprint cart = test::cart_1_0_by_0_4();
  const FootprintChecker checker = planning_checker(field, cart);
  Se2Problem p;
  p.starts = {{2.0, 4.0, 0.0}};
  p.goals = {{10.0, 4.0, 0.0}};
  p.guide = {{2.0, 4.0}, {6.0, 6.5}, {10.0, 4.0}};
  Se2PlanOptions options;
  options.corridor_half_width_m = 1.2;
  const Se2Result a = plan_se2(checker, p, 11, options);
  const Se2Result b = plan_se2(checker, p, 11, options);
  ASSERT_EQ(a.status, Se2Status::kSolved);
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (std::size_t i = 0; i < a.waypoints.size(); ++i) {
    EXPECT_EQ(a.waypoints[i].x_m, b.waypoints[i].x_m);
    EXPECT_EQ(a.waypoints[i].y_m, b.waypoints[i].y_m);
    EXPECT_EQ(a.waypoints[i].yaw_rad, b.waypoints[i].yaw_rad);
  }
  const Se2Result c = plan_se2(checker, p, 12, options);
  ASSERT_EQ(c.status, Se2Status::kSolved);
  EXPECT_FALSE(test::route_hits_grid(g, cart, c.waypoints, 0.01));
}

TEST(OmplSe2Planner, NoRouteEndsWithinTheBudget) {
  const OccupancyGrid g = test::corner_map();
  const ClearanceField field(g);
  const FootprintChecker checker = planning_checker(field, test::cart_1_0_by_0_4());
  Se2PlanOptions options;
  options.max_iterations = 1000000000;
  options.time_cap_s = 0.3;
  const auto t0 = std::chrono::steady_clock::now();
  const Se2Result r = plan_se2(checker, corner_problem(checker), 5, options);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, Se2Status::kNoRoute);
  EXPECT_TRUE(r.time_capped);
  EXPECT_LT(s, 5.0);  // the cap stops it; never hangs
}

TEST(OmplSe2Planner, RejectsStartsAndGoalsInCollision) {
  const OccupancyGrid g = test::door_map();
  const ClearanceField field(g);
  const FootprintChecker checker = planning_checker(field, test::cart_1_0_by_0_4());
  Se2Problem p;
  p.starts = {{3.3, 1.5, kPi / 2}};
  p.goals = {{5.0, 1.5, 0.0}};
  EXPECT_EQ(plan_se2(checker, p, 1).status, Se2Status::kNoValidStart);
  p.starts = {{1.5, 1.5, 0.0}};
  p.goals = {{3.3, 1.5, kPi / 2}};
  EXPECT_EQ(plan_se2(checker, p, 1).status, Se2Status::kNoValidGoal);
}

}  // namespace
}  // namespace foresight

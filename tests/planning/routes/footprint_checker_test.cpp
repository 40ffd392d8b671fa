#include "foresight/planning/routes/footprint_checker.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "foresight/runtime/core/math.hpp"
#include "foresight/runtime/sim/rng.hpp"
#include "planning/routes/route_test_maps.hpp"

namespace foresight {
namespace {

TEST(FootprintChecker, RectangleFitsAlongTheDoorButNotAcrossIt) {
  const OccupancyGrid g = test::door_map();
  const ClearanceField field(g);
  const FootprintChecker checker(field, test::cart_1_0_by_0_4());
  EXPECT_TRUE(checker.is_free({3.3, 1.5, 0.0}));       // through the 0.6 m door, lengthwise
  EXPECT_FALSE(checker.is_free({3.3, 1.5, kPi / 2}));  // crosswise: 1.0 m > 0.6 m
  EXPECT_FALSE(checker.is_free({3.3, 1.5, kPi / 4}));
  EXPECT_FALSE(checker.is_free({3.3, 1.3, 0.0}));  // 0.1 m off centre: the side touches the jamb
  EXPECT_TRUE(checker.is_free({1.5, 1.5, 1.0}));   // middle of a room, any heading
}

// A rotated map: poses in the world, the door turned with the grid.
TEST(FootprintChecker, RotatedMapChecksWorldPoses) {
  const OccupancyGrid flat = test::door_map();
  OccupancyGrid rotated = flat;
  rotated.origin_yaw_rad = 0.9;
  const ClearanceField flat_field(flat), rotated_field(rotated);
  const FootprintChecker flat_checker(flat_field, test::cart_1_0_by_0_4());
  const FootprintChecker rotated_checker(rotated_field, test::cart_1_0_by_0_4());
  for (const Waypoint& p : {Waypoint{3.3, 1.5, 0.0}, Waypoint{3.3, 1.5, kPi / 2}, Waypoint{3.3, 1.3, 0.0},
                            Waypoint{1.5, 1.5, 1.0}, Waypoint{3.31, 1.52, 0.05}}) {
    const Point2 q = rotated.to_world({p.x_m, p.y_m});
    const Waypoint turned{q.x_m, q.y_m, p.yaw_rad + rotated.origin_yaw_rad};
    EXPECT_EQ(rotated_checker.is_free(turned), flat_checker.is_free(p)) << p.x_m << ", " << p.y_m << ", " << p.yaw_rad;
    EXPECT_EQ(rotated_checker.point_is_free(q), flat_checker.point_is_free({p.x_m, p.y_m}));
  }
  // Through the turned door lengthwise, not crosswise.
  const Point2 door = rotated.to_world({3.3, 1.5});
  EXPECT_TRUE(rotated_checker.is_free({door.x_m, door.y_m, 0.9}));
  EXPECT_FALSE(rotated_checker.is_free({door.x_m, door.y_m, 0.9 + kPi / 2}));
}

TEST(FootprintChecker, InflationGrowsTheBody) {
  const OccupancyGrid g = test::door_map();
  const ClearanceField field(g);
  const RobotFootprint base = test::cart_1_0_by_0_4();
  const FootprintChecker inflated(field, RobotFootprint::polygon(base.vertices(), 0.12));
  EXPECT_FALSE(inflated.is_free({3.3, 1.5, 0.0}));  // 0.4 + 2 * 0.12 > 0.6
  const FootprintChecker slim(field, RobotFootprint::polygon(base.vertices(), 0.05));
  EXPECT_TRUE(slim.is_free({3.3, 1.5, 0.0}));
}

TEST(FootprintChecker, CircleMatchesTheClearance) {
  const OccupancyGrid g = test::corner_map();
  const ClearanceField field(g);
  const FootprintChecker small(field, RobotFootprint::circle(0.2));
  const FootprintChecker big(field, RobotFootprint::circle(0.35));
  EXPECT_TRUE(small.is_free({1.0, 0.5, 0.0}));
  EXPECT_FALSE(big.is_free({1.0, 0.5, 0.0}));
  EXPECT_FALSE(small.is_free({1.0, 1.5, 0.0}));  // inside the wall
}

TEST(FootprintChecker, AgreesWithDenseSamplingOnRandomPoses) {
  const OccupancyGrid g = test::open_map(0.1);
  const ClearanceField field(g);
  const RobotFootprint f =
      RobotFootprint::polygon({{0.6, 0.0}, {0.2, 0.35}, {-0.4, 0.25}, {-0.4, -0.25}, {0.2, -0.35}}, 0.0);
  const FootprintChecker checker(field, f);
  sim::Rng rng(7);
  int missed = 0, false_alarms = 0, collisions = 0;
  for (int i = 0; i < 3000; ++i) {
    const Waypoint p{rng.uniform(0.0, 12.0), rng.uniform(0.0, 8.0), rng.uniform(-kPi, kPi)};
    const bool free = checker.is_free(p);
    const bool hit = test::body_hits_grid(g, f, p, 0.01);
    collisions += hit;
    // The checker must never call a colliding pose free; dense sampling can
    // miss a collision only where the body merely grazes a cell.
    if (free && hit) ++missed;
    if (!free && !hit && !test::body_hits_grid(g, f, p, 0.001)) ++false_alarms;
  }
  EXPECT_EQ(missed, 0);
  EXPECT_LE(false_alarms, 3);
  EXPECT_GT(collisions, 100);  // the sample exercises both outcomes
}

}  // namespace
}  // namespace foresight

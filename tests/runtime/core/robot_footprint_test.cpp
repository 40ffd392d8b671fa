#include "foresight/runtime/core/robot_footprint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace foresight {
namespace {

TEST(RobotFootprint, RectangleRadii) {
  RobotParameters p;
  p.footprint = {{0.5, 0.2}, {-0.5, 0.2}, {-0.5, -0.2}, {0.5, -0.2}};
  p.footprint_inflation_m = 0.1;
  const RobotFootprint f = RobotFootprint::from_parameters(p);
  EXPECT_FALSE(f.is_circle());
  EXPECT_NEAR(f.circumscribed_radius_m(), std::hypot(0.5, 0.2) + 0.1, 1e-12);
  EXPECT_NEAR(f.inscribed_radius_m(), 0.2 + 0.1, 1e-12);
}

TEST(RobotFootprint, OriginOutsideThePolygonHasNoInscribedDisc) {
  const RobotFootprint f = RobotFootprint::polygon({{0.2, -0.1}, {0.6, -0.1}, {0.6, 0.1}, {0.2, 0.1}}, 0.0);
  EXPECT_DOUBLE_EQ(f.inscribed_radius_m(), 0.0);
}

TEST(RobotFootprint, CircleWhenNoPolygon) {
  RobotParameters p;
  p.radius_m = 0.3;
  const RobotFootprint f = RobotFootprint::from_parameters(p);
  EXPECT_TRUE(f.is_circle());
  EXPECT_DOUBLE_EQ(f.circumscribed_radius_m(), 0.3);
  EXPECT_DOUBLE_EQ(f.inscribed_radius_m(), 0.3);
}

TEST(RobotFootprint, PlacedRotatesAndTranslates) {
  const RobotFootprint f = RobotFootprint::polygon({{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}}, 0.0);
  const auto w = f.placed({10.0, 5.0, 3.14159265358979323846 / 2});
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NEAR(w[0].x_m, 10.0, 1e-12);
  EXPECT_NEAR(w[0].y_m, 6.0, 1e-12);
  EXPECT_NEAR(w[1].x_m, 9.0, 1e-12);
}

TEST(RobotFootprint, RejectsBadShapes) {
  EXPECT_THROW(RobotFootprint::circle(0.0), std::invalid_argument);
  EXPECT_THROW(RobotFootprint::polygon({{0, 0}, {1, 0}}, 0.0), std::invalid_argument);
  EXPECT_THROW(RobotFootprint::polygon({{0, 0}, {1, 0}, {0, 1}}, -0.1), std::invalid_argument);
}

TEST(PolygonContains, EvenOdd) {
  const std::vector<Point2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(polygon_contains(square, {0.5, 0.5}));
  EXPECT_FALSE(polygon_contains(square, {1.5, 0.5}));
}

}  // namespace
}  // namespace foresight

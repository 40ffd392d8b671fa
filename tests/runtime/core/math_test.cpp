#include "foresight/runtime/core/math.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace foresight {
namespace {

TEST(Math, PiAndDegrees) {
  EXPECT_EQ(kPi, std::acos(-1.0));
  EXPECT_EQ(kTwoPi, 6.283185307179586476925286766559);  // the literal the old copies used
  EXPECT_EQ(kTwoPi / 2, kPi);
  EXPECT_EQ(degrees_to_rad(180.0), kPi);
  EXPECT_NEAR(degrees_to_rad(90.0), 1.5707963267948966, 1e-15);
  EXPECT_NEAR(degrees_to_rad(-45.0), -0.7853981633974483, 1e-15);
  const double x = 37.3;
  EXPECT_EQ(degrees_to_rad(x), x * kPi / 180.0);  // the order of the operations
}

TEST(Math, WrapAngleIsHalfOpenAbove) {
  EXPECT_EQ(wrap_angle_rad(0.0), 0.0);
  EXPECT_EQ(wrap_angle_rad(kPi), kPi);
  EXPECT_EQ(wrap_angle_rad(-kPi), kPi);
  EXPECT_NEAR(wrap_angle_rad(1.5 * kPi), -0.5 * kPi, 1e-15);
  EXPECT_NEAR(wrap_angle_rad(-1.5 * kPi), 0.5 * kPi, 1e-15);
  EXPECT_NEAR(wrap_angle_rad(7.0), 7.0 - kTwoPi, 1e-15);
  EXPECT_NEAR(wrap_angle_rad(100.0), 100.0 - 16.0 * kTwoPi, 1e-13);
  for (double a = -20.0; a <= 20.0; a += 0.37) {
    const double w = wrap_angle_rad(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-12);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-12);
  }
}

TEST(Math, So2WrapIsHalfOpenBelow) {
  EXPECT_EQ(wrap_angle_so2_rad(kPi), -kPi);
  EXPECT_EQ(wrap_angle_so2_rad(-kPi), -kPi);
  EXPECT_NEAR(wrap_angle_so2_rad(1.5 * kPi), -0.5 * kPi, 1e-15);
  for (double a = -20.0; a <= 20.0; a += 0.37) {
    const double w = wrap_angle_so2_rad(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-12);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-12);
  }
}

TEST(Math, RemainderAndAtan2Wraps) {
  EXPECT_EQ(angle_remainder_rad(3.0), 3.0);
  EXPECT_NEAR(angle_remainder_rad(4.0), 4.0 - kTwoPi, 1e-15);
  EXPECT_NEAR(angle_remainder_rad(-4.0), kTwoPi - 4.0, 1e-15);
  EXPECT_NEAR(wrap_angle_atan2_rad(1.5 * kPi), -0.5 * kPi, 1e-15);
  EXPECT_NEAR(wrap_angle_atan2_rad(0.25), 0.25, 1e-15);
  EXPECT_NEAR(std::abs(wrap_angle_atan2_rad(kPi)), kPi, 1e-15);
}

TEST(Math, ProjectionOntoSegment) {
  const SegmentProjection mid = project_onto_segment({1.0, 3.0}, {0.0, 1.0}, {4.0, 1.0});
  EXPECT_DOUBLE_EQ(mid.t, 0.25);
  EXPECT_DOUBLE_EQ(mid.point.x_m, 1.0);
  EXPECT_DOUBLE_EQ(mid.point.y_m, 1.0);
  const SegmentProjection past = project_onto_segment({9.0, -2.0}, {0.0, 1.0}, {4.0, 1.0});
  EXPECT_EQ(past.t, 1.0);
  EXPECT_EQ(past.point.x_m, 4.0);
  const SegmentProjection before = project_onto_segment({-3.0, 0.0}, {0.0, 1.0}, {4.0, 1.0});
  EXPECT_EQ(before.t, 0.0);
  EXPECT_EQ(before.point.x_m, 0.0);
  const SegmentProjection degenerate = project_onto_segment({5.0, 5.0}, {2.0, 2.0}, {2.0, 2.0});
  EXPECT_EQ(degenerate.t, 0.0);
  EXPECT_EQ(degenerate.point.x_m, 2.0);
  EXPECT_EQ(degenerate.point.y_m, 2.0);
}

TEST(Math, PointSegmentDistance) {
  EXPECT_NEAR(point_segment_distance_m({0.5, 2.0}, {0, 1}, {1, 1}), 1.0, 1e-12);
  EXPECT_NEAR(point_segment_distance_m({4.0, 5.0}, {0, 1}, {1, 1}), 5.0, 1e-12);  // past b: 3-4-5
  EXPECT_NEAR(point_segment_distance_m({1.0, 1.0}, {0, 0}, {2, 2}), 0.0, 1e-12);  // on the segment
  EXPECT_NEAR(point_segment_distance_m({3.0, 4.0}, {0, 0}, {0, 0}), 5.0, 1e-12);  // a point
  // Diagonal: distance of (0, 2) to the line y = x is sqrt(2).
  EXPECT_NEAR(point_segment_distance_m({0.0, 2.0}, {-5, -5}, {5, 5}), std::sqrt(2.0), 1e-12);
}

}  // namespace
}  // namespace foresight

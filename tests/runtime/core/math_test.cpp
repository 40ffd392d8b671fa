#include "foresight/runtime/core/math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "foresight/runtime/sim/rng.hpp"

namespace foresight {
namespace {

// Hands out a fixed list of uniforms and counts the draws.
struct ScriptedUniforms {
  std::vector<double> values;
  std::size_t drawn = 0;
  double uniform01() { return values.at(drawn++); }
};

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

TEST(Math, BoxMullerByHand) {
  ScriptedUniforms s{{std::exp(-0.5), 0.0, std::exp(-2.0), 0.5}};
  EXPECT_NEAR(standard_normal_box_muller(s), 1.0, 1e-14);   // sqrt(1) cos(0)
  EXPECT_NEAR(standard_normal_box_muller(s), -2.0, 1e-14);  // sqrt(4) cos(pi)
  EXPECT_EQ(s.drawn, 4u);
  ScriptedUniforms zero{{0.0, 0.0}};  // u1 = 0 is held at 1e-300: finite
  EXPECT_NEAR(standard_normal_box_muller(zero), std::sqrt(-2.0 * std::log(1e-300)), 1e-12);
}

TEST(Math, PolarByHandKeepsTheSpare) {
  // (0, 0) -> u = v = -1, q = 2: rejected. (0.75, 0.5) -> u = 0.5, v = 0, q = 0.25.
  ScriptedUniforms s{{0.0, 0.0, 0.75, 0.5, 0.5 + 0.5 * std::sqrt(0.5), 0.5}};
  PolarNormalSampler normals;
  const double k = std::sqrt(-2.0 * std::log(0.25) / 0.25);
  EXPECT_NEAR(normals.next(s), 0.5 * k, 1e-15);
  EXPECT_EQ(s.drawn, 4u);
  EXPECT_EQ(normals.next(s), 0.0);  // the spare: v k, no draw
  EXPECT_EQ(s.drawn, 4u);
  // u = sqrt(0.5), v = 0: q = 0.5.
  EXPECT_NEAR(normals.next(s), std::sqrt(0.5) * std::sqrt(-2.0 * std::log(0.5) / 0.5), 1e-12);
  EXPECT_EQ(s.drawn, 6u);
}

TEST(Math, SamplersHaveUnitMoments) {
  sim::Rng a(7), b(8);
  PolarNormalSampler polar;
  const int n = 200000;
  double sum_a = 0.0, sq_a = 0.0, sum_b = 0.0, sq_b = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = standard_normal_box_muller(a), y = polar.next(b);
    sum_a += x;
    sq_a += x * x;
    sum_b += y;
    sq_b += y * y;
  }
  EXPECT_NEAR(sum_a / n, 0.0, 0.01);  // 4.5 standard errors
  EXPECT_NEAR(sq_a / n, 1.0, 0.015);
  EXPECT_NEAR(sum_b / n, 0.0, 0.01);
  EXPECT_NEAR(sq_b / n, 1.0, 0.015);
}

TEST(Math, StationaryDistributionOfPeriodicAndSkewedChains) {
  for (auto stationary : {stationary_distribution_l1, stationary_distribution_max}) {
    // A two-cycle is periodic: plain power iteration would oscillate.
    const auto two = stationary({{0, 1}, {1, 0}});
    EXPECT_NEAR(two[0], 0.5, 1e-12);
    EXPECT_NEAR(two[1], 0.5, 1e-12);
    // pi P = pi by hand: from 0 always to 1; from 1 half to 0, half to 2; from 2 to 1.
    const auto pi = stationary({{0, 1, 0}, {0.5, 0, 0.5}, {0, 1, 0}});
    EXPECT_NEAR(pi[0], 0.25, 1e-10);
    EXPECT_NEAR(pi[1], 0.5, 1e-10);
    EXPECT_NEAR(pi[2], 0.25, 1e-10);
    // Two states: pi_0 = q / (p + q) for P = [[1-p, p], [q, 1-q]].
    const auto skewed = stationary({{0.9, 0.1}, {0.3, 0.7}});
    EXPECT_NEAR(skewed[0], 0.75, 1e-10);
    EXPECT_NEAR(skewed[1], 0.25, 1e-10);
    EXPECT_TRUE(stationary({}).empty());
  }
}

}  // namespace
}  // namespace foresight

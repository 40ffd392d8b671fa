#include "foresight/runtime/robot/path_ahead.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace foresight::robot {
namespace {

// An L: (0, 0) -> (4, 0) -> (4, 3).
const std::vector<Point2> kL{{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.0}};

void expect_point(Point2 p, double x, double y) {
  EXPECT_NEAR(p.x_m, x, 1e-9);
  EXPECT_NEAR(p.y_m, y, 1e-9);
}

TEST(PathAheadTest, TheRestStartsAtTheRobot) {
  const Point2 robot{2.0, 0.1};
  const std::size_t segment = nearest_segment_from(kL, 0, robot);
  EXPECT_EQ(segment, 0u);
  const std::vector<Point2> rest = path_from(kL, segment, robot);
  ASSERT_EQ(rest.size(), 3u);
  expect_point(rest[0], 2.0, 0.1);
  expect_point(rest[1], 4.0, 0.0);
  expect_point(rest[2], 4.0, 3.0);

  const Point2 later{4.1, 1.0};
  EXPECT_EQ(nearest_segment_from(kL, segment, later), 1u);
  EXPECT_EQ(path_from(kL, 1, later).size(), 2u);
  EXPECT_EQ(path_from(kL, 1, {4.0, 3.0}).size(), 1u);  // arrived
  EXPECT_EQ(path_from({{1.0, 1.0}}, 0, {0.0, 0.0}).size(), 1u);
}

// Progress never goes back: from segment 1 on, a point near the first segment still maps to segment 1.
TEST(PathAheadTest, ProgressDoesNotGoBack) {
  EXPECT_EQ(nearest_segment_from(kL, 1, {1.0, 0.0}), 1u);
  EXPECT_EQ(nearest_segment_from(kL, 7, {1.0, 0.0}), 1u);
  EXPECT_EQ(nearest_segment_from({}, 3, {1.0, 0.0}), 0u);
}

TEST(PathAheadTest, CutsWhereThePathComesWithinTheStandOff) {
  // The person stands at the corner's far end: the path ends 1 m before them.
  std::vector<Point2> cut = cut_at_standoff(kL, {4.0, 3.0}, 1.0);
  ASSERT_EQ(cut.size(), 3u);
  expect_point(cut[2], 4.0, 2.0);
  // The person stands beside the first segment: it is cut on its way past them.
  cut = cut_at_standoff(kL, {2.0, 0.5}, 1.0);
  ASSERT_EQ(cut.size(), 2u);
  expect_point(cut[1], 2.0 - std::sqrt(0.75), 0.0);
  // Already within: stay.
  EXPECT_EQ(cut_at_standoff(kL, {0.5, 0.0}, 1.0).size(), 1u);
  // Far away, or no stand-off: unchanged.
  EXPECT_EQ(cut_at_standoff(kL, {20.0, 20.0}, 1.0).size(), 3u);
  EXPECT_EQ(cut_at_standoff(kL, {4.0, 3.0}, 0.0).size(), 3u);
}

}  // namespace
}  // namespace foresight::robot

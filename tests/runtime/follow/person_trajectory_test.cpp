#include "foresight/runtime/follow/person_trajectory.hpp"

#include <gtest/gtest.h>

#include "runtime/follow/follow_test_support.hpp"

namespace foresight {
namespace {

TEST(PersonTrajectory, PositionHoldsTheArrivalAfterTheLastSample) {
  follow::PersonTrajectory t;
  t.positions = {{0, 0}, {1, 0}, {2, 0}};
  EXPECT_EQ(t.arrival_step(), 2);
  EXPECT_DOUBLE_EQ(t.position_at(1).x_m, 1.0);
  EXPECT_DOUBLE_EQ(t.position_at(10).x_m, 2.0);
  EXPECT_DOUBLE_EQ(t.position_at(-3).x_m, 0.0);
  EXPECT_DOUBLE_EQ(t.length_m(), 2.0);
}

TEST(PersonTrajectory, ResamplingKeepsTheWalkAndItsEnd) {
  const std::vector<Point2> one_hz = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  const std::vector<Point2> r = follow::resample_trajectory(one_hz, 1.0, 1.5);
  ASSERT_EQ(r.size(), 3u);  // 0, 1.5, 3 s
  EXPECT_NEAR(r[1].x_m, 1.5, 1e-12);
  EXPECT_NEAR(r[2].x_m, 3.0, 1e-12);
  EXPECT_THROW(follow::resample_trajectory(one_hz, 0.0, 1.0), std::invalid_argument);
}

TEST(PersonTrajectory, ValidationNamesTheProblem) {
  const CompiledMap m = test::loop_map();
  follow::PersonTrajectory t = test::walk_path(m, test::find_path(m, 0, 1));
  EXPECT_NO_THROW(follow::validate_trajectory(t, m));
  follow::PersonTrajectory wall = t;
  wall.positions[1] = {4.5, 4.0};  // inside a block
  try {
    follow::validate_trajectory(wall, m);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sample 1"), std::string::npos);
  }
  follow::PersonTrajectory wrong_end = t;
  wrong_end.to_destination = 2;
  EXPECT_THROW(follow::validate_trajectory(wrong_end, m), std::invalid_argument);
  follow::PersonTrajectory short_one = t;
  short_one.positions.resize(1);
  EXPECT_THROW(follow::validate_trajectory(short_one, m), std::invalid_argument);
  const std::vector<follow::PersonTrajectory> both = {t, [&] {
                                                        follow::PersonTrajectory x = t;
                                                        x.split = follow::TrajectorySplit::kTest;
                                                        return x;
                                                      }()};
  EXPECT_EQ(follow::select_split(both, follow::TrajectorySplit::kTest).size(), 1u);
}

}  // namespace
}  // namespace foresight

#include "foresight/planning/learning/follow_trajectories.hpp"

#include <gtest/gtest.h>

#include <map>

#include "runtime/search/search_test_map.hpp"

namespace foresight {
namespace {

FollowTrajectoryOptions three_routes() {
  FollowTrajectoryOptions o;
  o.routes = {0, 1, 2};
  o.per_route = 15;
  o.seed = 4;
  return o;
}

TEST(FollowTrajectories, FifteenPerRouteSixtyPercentForTraining) {
  const CompiledMap m = test::loop_map();
  const std::vector<follow::PersonTrajectory> all = generate_follow_trajectories(m, three_routes());
  ASSERT_EQ(all.size(), 45u);
  std::map<std::int32_t, int> train, test;
  for (const follow::PersonTrajectory& t : all) (t.split == follow::TrajectorySplit::kTrain ? train : test)[t.route]++;
  for (std::int32_t r : {0, 1, 2}) {
    EXPECT_EQ(train[r], 9);
    EXPECT_EQ(test[r], 6);
  }
}

TEST(FollowTrajectories, WalksStayOnFreeCellsAndEndAtTheDestinations) {
  const CompiledMap m = test::loop_map();
  FollowTrajectoryOptions o = three_routes();
  o.vertex_jitter_m = 0.5;  // large offsets must still be rejected near walls
  const double dt_s = step_seconds(m.parameters);
  for (const follow::PersonTrajectory& t : generate_follow_trajectories(m, o)) {
    EXPECT_NO_THROW(follow::validate_trajectory(t, m, 1e-9)) << t.name;
    const TypicalPath& path = m.person.paths[static_cast<std::size_t>(t.route)];
    EXPECT_DOUBLE_EQ(t.positions.front().x_m, path.points.front().x_m);
    EXPECT_DOUBLE_EQ(t.positions.back().y_m, path.points.back().y_m);
    EXPECT_GE(t.speed_mps, m.parameters.human.speed_min_mps);
    EXPECT_LE(t.speed_mps, m.parameters.human.speed_max_mps);
    for (std::size_t k = 1; k < t.positions.size(); ++k) {
      const Point2 a = t.positions[k - 1], b = t.positions[k];
      // One step at most 1 + 4 sigma of the speed noise above the nominal speed.
      EXPECT_LE(distance_m(a, b), t.speed_mps * dt_s * 1.5 + 1e-9);
      for (int i = 0; i <= 20; ++i) {
        const double x = a.x_m + (b.x_m - a.x_m) * i / 20.0, y = a.y_m + (b.y_m - a.y_m) * i / 20.0;
        ASSERT_TRUE(m.grid.is_free(m.grid.world_to_cell_x(x), m.grid.world_to_cell_y(y))) << t.name << " step " << k;
      }
    }
  }
}

TEST(FollowTrajectories, SameSeedSameTrajectoriesOtherSeedOthers) {
  const CompiledMap m = test::loop_map();
  const auto a = generate_follow_trajectories(m, three_routes());
  const auto b = generate_follow_trajectories(m, three_routes());
  FollowTrajectoryOptions other = three_routes();
  other.seed = 5;
  const auto c = generate_follow_trajectories(m, other);
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].positions.size(), b[i].positions.size());
    for (std::size_t k = 0; k < a[i].positions.size(); ++k) EXPECT_EQ(a[i].positions[k].x_m, b[i].positions[k].x_m);
    EXPECT_EQ(a[i].split, b[i].split);
    differs = differs || a[i].speed_mps != c[i].speed_mps;
  }
  EXPECT_TRUE(differs);
}

TEST(FollowTrajectories, RejectsBadOptions) {
  const CompiledMap m = test::loop_map();
  FollowTrajectoryOptions o;
  o.routes = {999};
  EXPECT_THROW(generate_follow_trajectories(m, o), std::invalid_argument);
  o = FollowTrajectoryOptions{};
  o.per_route = 0;
  EXPECT_THROW(generate_follow_trajectories(m, o), std::invalid_argument);
  o = FollowTrajectoryOptions{};
  o.train_fraction = 1.5;
  EXPECT_THROW(generate_follow_trajectories(m, o), std::invalid_argument);
}

}  // namespace
}  // namespace foresight

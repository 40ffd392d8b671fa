// Eq. 28's relative state: dense encoding, round trip, range, and the
// robot-side policy that only lets allowed actions compete.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "foresight/runtime/known/following_policy.hpp"
#include "foresight/runtime/known/relative_state.hpp"

#include "runtime/known/known_test_maps.hpp"

namespace foresight::known {
namespace {

TEST(KnownRelativeState, EncodingRoundTripsOverTheWholeSpace) {
  const RelativeStateSpace space(8, 6);
  ASSERT_EQ(space.state_count(), 15 * 11 * 15 * 11);
  std::set<int> seen;
  for (int pdx = -7; pdx <= 7; ++pdx) {
    for (int pdy = -5; pdy <= 5; ++pdy) {
      for (int qdx = -7; qdx <= 7; qdx += 2) {
        for (int qdy = -5; qdy <= 5; ++qdy) {
          const RelativeState s{{pdx, pdy}, {qdx, qdy}};
          ASSERT_TRUE(space.contains(s));
          const int i = space.encode(s);
          ASSERT_GE(i, 0);
          ASSERT_LT(i, space.state_count());
          EXPECT_TRUE(space.decode(i) == s);
          seen.insert(i);
        }
      }
    }
  }
  EXPECT_EQ(seen.size(), 15u * 11u * 8u * 11u);  // distinct states, distinct indices
  for (int i = 0; i < space.state_count(); i += 97) EXPECT_EQ(space.encode(space.decode(i)), i);
  EXPECT_FALSE(space.contains({{8, 0}, {0, 0}}));
  EXPECT_FALSE(space.contains({{0, 0}, {0, -6}}));
  EXPECT_THROW(RelativeStateSpace(0, 3), std::invalid_argument);
}

TEST(KnownRelativeState, EncodeCellsIsPersonAndPredictionMinusRobot) {
  const GridWorld grid = GridWorld::build(test::free_room(4.8, 3.6), 0.225, GridWorld::CellRule::kCentre);
  const RelativeStateSpace space(grid);
  const int s = space.encode_cells(grid, grid.index({2, 1}), grid.index({4, 1}), grid.index({7, 5}));
  const RelativeState r = space.decode(s);
  EXPECT_EQ(r.person.x, 2);
  EXPECT_EQ(r.person.y, 0);
  EXPECT_EQ(r.predicted.x, 5);
  EXPECT_EQ(r.predicted.y, 4);
}

TEST(KnownFollowingPolicy, GreedyAmongAllowedActionsOnly) {
  const GridWorld grid = GridWorld::build(test::free_room(4.8, 3.6), 0.225, GridWorld::CellRule::kCentre);
  const RelativeStateSpace space(grid);
  QTable q(std::vector<int>(static_cast<std::size_t>(space.state_count()), kActionCount), 0.0);
  const int robot = grid.index({0, 0}), person = grid.index({1, 0});
  const int s = space.encode_cells(grid, robot, person, person);
  q.set_value(s, 5, 100.0);  // west: off the grid from (0, 0)
  q.set_value(s, 1, 10.0);   // east
  const FollowingPolicy policy(grid, q);
  EXPECT_EQ(policy.greedy(robot, person, person), 1);
  sim::Rng rng(3);
  int explored = 0;
  for (int i = 0; i < 2000; ++i) {
    const int a = policy.choose(robot, person, person, 0.5, rng);
    EXPECT_GE(grid.move(robot, a), 0) << "chose a blocked action";
    explored += a != 1;
  }
  EXPECT_NEAR(explored / 2000.0, 0.5, 0.05);
  EXPECT_THROW(FollowingPolicy(grid, QTable(std::vector<int>{9, 9}, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace foresight::known

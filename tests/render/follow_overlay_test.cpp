// Losses and reacquisitions along a walk (render/follow_overlay.hpp): what
// the follow picture marks and the viewer lists as events.
#include <gtest/gtest.h>

#include "foresight/render/follow_overlay.hpp"

namespace foresight::render {
namespace {

TEST(SightChanges, FirstSeenLostWhereLastSeenAndSeenAgain) {
  const std::vector<Point2> person{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}};
  const std::vector<bool> visible{false, true, true, false, false, true};
  const std::vector<SightChange> c = sight_changes(person, visible);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].step, 1u);
  EXPECT_TRUE(c[0].first);
  EXPECT_FALSE(c[0].lost);
  EXPECT_EQ(c[1].step, 3u);
  EXPECT_TRUE(c[1].lost);
  EXPECT_DOUBLE_EQ(c[1].at.x_m, 2.0) << "a loss is marked where the person was last seen";
  EXPECT_EQ(c[2].step, 5u);
  EXPECT_FALSE(c[2].first);
  EXPECT_DOUBLE_EQ(c[2].at.x_m, 5.0);
  const FollowTrail t = follow_trail(person, visible);
  EXPECT_EQ(t.person_path.size(), 6u);
  ASSERT_EQ(t.lost_at.size(), 1u);
  ASSERT_EQ(t.seen_again_at.size(), 1u) << "the first detection is not a reacquisition";
  EXPECT_DOUBLE_EQ(t.seen_again_at[0].x_m, 5.0);
}

}  // namespace
}  // namespace foresight::render

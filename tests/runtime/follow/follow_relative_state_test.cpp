#include "foresight/runtime/follow/follow_relative_state.hpp"

#include <gtest/gtest.h>

#include <set>

#include "foresight/runtime/follow/follow_relative_actions.hpp"
#include "runtime/search/search_test_map.hpp"

namespace foresight {
namespace {

using test::kSlitNode;

// The person seen at node 3, heading for destination c (node 10) with weight
// 0.9 and 6 m still to walk; the robot at node 1.
follow::FollowContext seen_on_the_way() {
  follow::FollowContext c;
  c.robot_node = NodeId(1);
  c.person_visible = true;
  c.person_node = NodeId(3);
  c.last_seen_node = NodeId(3);
  c.prediction.node = NodeId(5);
  c.prediction.destination = 2;
  c.prediction.destination_node = NodeId(10);
  c.prediction.destination_weight = 0.9;
  c.remaining_walk_m = 6.0;
  return c;
}

TEST(FollowRelativeState, MeasuresTheRobotAgainstThePersonAndTheirDestination) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  const follow::FollowContext c = seen_on_the_way();
  const follow::RelativeFollowState s = follow::relative_follow_state(space, c);
  EXPECT_TRUE(s.visible);
  EXPECT_EQ(s.unseen_steps, 0);
  EXPECT_DOUBLE_EQ(s.destination_weight, 0.9);
  const double robot_to_c = space.robot_distance_to_m(NodeId(1), NodeId(10));
  const double robot_to_person = space.robot_distance_between_m(NodeId(1), NodeId(3));
  EXPECT_NEAR(s.shortcut_m, robot_to_person + 6.0 - robot_to_c, 1e-9);
  EXPECT_NEAR(s.lead_m, space.robot_distance_to_m(NodeId(3), NodeId(10)) - robot_to_c, 1e-9);
  EXPECT_NEAR(s.apart_m, robot_to_person, 1e-9);
  EXPECT_FALSE(s.target_unreachable);
  EXPECT_FALSE(s.at_destination);
  // Last seen in the human-only slit: out of the robot's reach.
  follow::FollowContext lost = c;
  lost.person_visible = false;
  lost.person_node = NodeId();
  lost.last_seen_node = NodeId(kSlitNode);
  lost.unseen_steps = 4;
  const follow::RelativeFollowState l = follow::relative_follow_state(space, lost);
  EXPECT_FALSE(l.visible);
  EXPECT_TRUE(l.target_unreachable);
  // No prediction yet: only the discrete part.
  follow::FollowContext none;
  none.robot_node = NodeId(0);
  none.last_seen_node = NodeId(0);
  const follow::RelativeFollowState n = follow::relative_follow_state(space, none);
  EXPECT_EQ(n.destination_weight, 0.0);
  EXPECT_EQ(n.shortcut_m, 0.0);
}

TEST(FollowRelativeState, FeaturesAreAFixedNumberWhateverTheMap) {
  const follow::FollowFeatures features;
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  std::vector<int> a, b;
  features.active(follow::relative_follow_state(space, seen_on_the_way()), a);
  ASSERT_EQ(a.size(), static_cast<std::size_t>(follow::FollowFeatures::kActiveFeatures));
  for (int f : a) {
    EXPECT_GE(f, 0);
    EXPECT_LT(f, features.count());
  }
  EXPECT_EQ(std::set<int>(a.begin(), a.end()).size(), a.size()) << "the groups do not overlap";
  // Out of view the visible tilings' features are off.
  follow::FollowContext lost = seen_on_the_way();
  lost.person_visible = false;
  lost.unseen_steps = 3;
  features.active(follow::relative_follow_state(space, lost), b);
  int common = 0;
  for (int f : b) common += std::set<int>(a.begin(), a.end()).count(f) > 0 ? 1 : 0;
  EXPECT_EQ(common, 1) << "only the bias";
}

// Tiles in units of the walk ("scale"): a floor twice as large, with every
// distance doubled, lights the features data/follow's metres light; a
// missing route stays at the far end of its range at any scale.
TEST(FollowRelativeState, ScaledFeaturesTileDistancesInWalks) {
  follow::RelativeFollowState s;
  s.visible = true;
  s.destination_weight = 0.6;
  s.shortcut_m = 13.0;
  s.lead_m = -7.0;
  s.apart_m = 5.5;
  follow::RelativeFollowState twice = s;
  twice.shortcut_m *= 2.0;
  twice.lead_m *= 2.0;
  twice.apart_m *= 2.0;
  std::vector<int> metres, walks, unscaled;
  follow::FollowFeatures().active(s, metres);
  follow::FollowFeatures(2.0).active(twice, walks);
  follow::FollowFeatures().active(twice, unscaled);
  EXPECT_EQ(walks, metres);
  EXPECT_NE(unscaled, metres) << "the doubled distances fall on other tiles in metres";

  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  follow::FollowContext c = seen_on_the_way();
  follow::RelativeFollowState none = follow::relative_follow_state(space, c);
  none.shortcut_m = -1e9;  // what relative_follow_state gives for no route: far past the range's end
  none.lead_m = -1e9;
  none.apart_m = 1e9;
  std::vector<int> far1, far3;
  follow::FollowFeatures().active(none, far1);
  follow::FollowFeatures(3.0).active(none, far3);
  EXPECT_EQ(far1, far3);
}

TEST(FollowRelativeActions, EachBecomesOnePrimitiveAction) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  const follow::FollowVariant v = follow::FollowVariant::named("relative");
  follow::FollowContext c = seen_on_the_way();
  const follow::FollowAction ahead = follow::relative_action_step(space, c, v, follow::RelativeAction::kAhead);
  EXPECT_EQ(ahead.target, space.step_toward(NodeId(1), NodeId(10)).target);
  EXPECT_EQ(follow::relative_action_step(space, c, v, follow::RelativeAction::kHold).kind,
            follow::FollowActionKind::kWait);
  c.person_visible = false;
  EXPECT_EQ(follow::relative_action_step(space, c, v, follow::RelativeAction::kHold).kind,
            follow::FollowActionKind::kObserve);
  // Never back along the edge just driven: there the rule's step.
  follow::FollowContext back = seen_on_the_way();
  back.robot_node = ahead.target;
  back.previous = ahead;
  back.previous.edge = space.step_toward(ahead.target, NodeId(1)).edge;
  back.prediction.destination_node = NodeId(0);  // ahead would now drive back to node 1
  const follow::FollowAction rule = follow::relative_action_step(space, back, v, follow::RelativeAction::kRule);
  const follow::FollowAction turned = follow::relative_action_step(space, back, v, follow::RelativeAction::kAhead);
  EXPECT_EQ(turned.kind, rule.kind);
  EXPECT_EQ(turned.target, rule.target);
  EXPECT_STREQ(follow::to_string(follow::RelativeAction::kAhead), "ahead");
}

// The side changes on a learned hold, the person in view at node 3 and the
// robot at node 1: `sure` waits only at the intercept confidence, `coming`
// only for a person who came nearer since the step before; else the rule's
// step (trailing them).
TEST(FollowRelativeActions, SureAndComingHoldsFallBackToTheRule) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  follow::FollowVariant v = follow::FollowVariant::named("relative");
  v.intercept_confidence = 0.9;
  follow::FollowContext c = seen_on_the_way();
  const follow::FollowAction rule = follow::relative_action_step(space, c, v, follow::RelativeAction::kRule);
  ASSERT_EQ(rule.kind, follow::FollowActionKind::kMove);
  auto hold = [&](const follow::FollowContext& context) {
    return follow::relative_action_step(space, context, v, follow::RelativeAction::kHold);
  };
  v.sure_hold = true;
  EXPECT_EQ(hold(c).kind, follow::FollowActionKind::kWait) << "weight 0.9: sure";
  c.prediction.destination_weight = 0.5;
  EXPECT_EQ(hold(c).kind, follow::FollowActionKind::kMove);
  EXPECT_EQ(hold(c).target, rule.target);
  v.sure_hold = false;
  v.coming_hold = true;
  c.previous_person_node = NodeId(4);  // 4.5 m from the robot, now 3 m: coming
  EXPECT_EQ(hold(c).kind, follow::FollowActionKind::kWait);
  c.previous_person_node = NodeId(2);  // 1.5 m, now 3 m: walking away
  EXPECT_EQ(hold(c).target, rule.target);
  c.previous_person_node = NodeId();  // not in view a step ago
  EXPECT_EQ(hold(c).kind, follow::FollowActionKind::kMove);
  c.person_visible = false;  // lost: the hold is a look round, whatever came before
  c.person_node = NodeId();
  EXPECT_EQ(hold(c).kind, follow::FollowActionKind::kObserve);
}

}  // namespace
}  // namespace foresight

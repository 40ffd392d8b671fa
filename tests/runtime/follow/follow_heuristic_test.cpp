#include "foresight/runtime/follow/follow_heuristic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "runtime/search/search_test_map.hpp"

namespace foresight {
namespace {

using test::kSlitNode;

// The heuristic step of a variant: kind, 8 search steps, whether it sweeps the destinations.
follow::FollowVariant heuristic(follow::FollowHeuristic kind, bool sweep) {
  follow::FollowVariant v;
  v.heuristic = kind;
  v.search_steps = 8;
  v.search_destinations = sweep;
  return v;
}

// On the loop: the robot at node 0, the person last seen at node 3 (the
// junction to the cross corridor), the prediction at node 13 and the
// predicted destination at node 10.
follow::FollowContext lost_at_junction() {
  follow::FollowContext c;
  c.robot_node = NodeId(0);
  c.last_seen_node = NodeId(3);
  c.prediction.node = NodeId(13);
  c.prediction.destination_node = NodeId(10);
  c.unseen_steps = 1;
  return c;
}

TEST(FollowHeuristic, TrailsAPersonInView) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  follow::FollowContext c = lost_at_junction();
  c.person_visible = true;
  c.person_node = NodeId(5);
  c.unseen_steps = 0;
  EXPECT_EQ(follow::follow_heuristic_step(space, c, heuristic(follow::FollowHeuristic::kTrail, false)).target,
            NodeId(1));
  c.robot_node = NodeId(5);
  EXPECT_EQ(follow::follow_heuristic_step(space, c, heuristic(follow::FollowHeuristic::kTrail, false)).kind,
            follow::FollowActionKind::kWait)
      << "standing with the person";
  // In the human-only slit: as near as the robot gets (node 18 or 21, its proxy).
  c.robot_node = NodeId(0);
  c.person_node = NodeId(kSlitNode);
  const follow::FollowAction a =
      follow::follow_heuristic_step(space, c, heuristic(follow::FollowHeuristic::kTrail, false));
  ASSERT_EQ(a.kind, follow::FollowActionKind::kMove);
  EXPECT_EQ(a.target, space.step_toward(NodeId(0), space.robot_proxy(NodeId(kSlitNode))).target);
}

TEST(FollowHeuristic, SearchesWhereThePersonWasLostThenHeadsForThePrediction) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  follow::FollowContext c = lost_at_junction();
  EXPECT_EQ(follow::follow_heuristic_step(space, c, heuristic(follow::FollowHeuristic::kTrail, false)).target,
            NodeId(1))
      << "back to node 3";
  c.robot_node = NodeId(3);
  c.last_seen_visited = true;
  c.unseen_steps = 4;
  EXPECT_EQ(follow::follow_heuristic_step(space, c, heuristic(follow::FollowHeuristic::kTrail, false)).kind,
            follow::FollowActionKind::kObserve);
  c.unseen_steps = 8;
  EXPECT_EQ(follow::follow_heuristic_step(space, c, heuristic(follow::FollowHeuristic::kTrail, false)).target,
            NodeId(20))
      << "to node 13";
  // Standing on the predicted node: on to the predicted destination.
  c.robot_node = NodeId(13);
  c.prediction.node = NodeId(13);
  EXPECT_EQ(follow::follow_heuristic_step(space, c, heuristic(follow::FollowHeuristic::kTrail, false)).target,
            NodeId(12));
  // The prediction heuristic never trails.
  c = lost_at_junction();
  EXPECT_EQ(follow::follow_heuristic_step(space, c, heuristic(follow::FollowHeuristic::kPrediction, false)).target,
            space.step_toward(NodeId(0), NodeId(13)).target);
}

TEST(FollowHeuristic, LooksRoundOnlyWhenThereIsNowhereToGo) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  follow::FollowContext c;
  c.robot_node = NodeId(10);
  c.last_seen_node = NodeId(10);
  c.last_seen_visited = true;
  c.prediction.node = NodeId(10);
  c.prediction.destination_node = NodeId(10);
  c.unseen_steps = 50;
  for (follow::FollowHeuristic h : {follow::FollowHeuristic::kTrail, follow::FollowHeuristic::kPrediction})
    EXPECT_EQ(follow::follow_heuristic_step(space, c, heuristic(h, false)).kind, follow::FollowActionKind::kObserve);
}

TEST(FollowHeuristic, SearchesTheOtherDestinationsOnceThePredictedOneIsSearched) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  follow::FollowContext c;
  c.robot_node = NodeId(10);
  c.last_seen_node = NodeId(3);
  c.last_seen_visited = true;
  c.prediction.node = NodeId(10);
  c.prediction.destination_node = NodeId(10);
  c.unseen_steps = 50;
  c.predicted_destination_searched = true;
  c.next_unsearched_destination = NodeId(0);
  const follow::FollowAction a =
      follow::follow_heuristic_step(space, c, heuristic(follow::FollowHeuristic::kTrail, true));
  ASSERT_EQ(a.kind, follow::FollowActionKind::kMove);
  EXPECT_EQ(a.target, space.step_toward(NodeId(10), NodeId(0)).target);
  EXPECT_EQ(follow::follow_heuristic_step(space, c, heuristic(follow::FollowHeuristic::kTrail, false)).kind,
            follow::FollowActionKind::kObserve)
      << "without the change the robot keeps looking round at the searched destination";
  c.next_unsearched_destination = NodeId();
  EXPECT_EQ(follow::follow_heuristic_step(space, c, heuristic(follow::FollowHeuristic::kTrail, true)).kind,
            follow::FollowActionKind::kObserve)
      << "nothing left to search";
}

// "detour": the person lost in the human-only slit. Toward a destination
// the robot's way from the slit's robot proxy is much longer than the
// person's walk through it, the robot heads for the destination instead of
// trailing them to the slit's mouth; toward one it reaches about as soon, it trails.
TEST(FollowHeuristic, MeetsThePersonWhereTrailingThemIsADetour) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  follow::FollowContext c;
  c.robot_node = NodeId(2);
  c.last_seen_node = NodeId(kSlitNode);
  c.unseen_steps = 1;
  const NodeId mouth = space.robot_proxy(NodeId(kSlitNode));
  const std::vector<NodeId> destinations = {NodeId(0), NodeId(6), NodeId(10), NodeId(16)};
  // How much longer the robot's way from the mouth is than the walk through
  // the slit, per destination; the ratio splits them.
  std::vector<double> longer;
  for (const NodeId d : destinations)
    longer.push_back(space.robot_distance_to_m(mouth, d) / space.human_distance_to_m(NodeId(kSlitNode), d) - 1.0);
  const double low = *std::min_element(longer.begin(), longer.end());
  const double high = *std::max_element(longer.begin(), longer.end());
  ASSERT_GT(high, 0.0) << "the slit is a shortcut toward some destination";
  follow::FollowVariant v = heuristic(follow::FollowHeuristic::kTrail, true);
  v.detour_ratio = 0.5 * (std::max(low, 0.0) + high);
  int detours = 0, trails = 0;
  for (std::size_t k = 0; k < destinations.size(); ++k) {
    const NodeId destination = destinations[k];
    c.prediction.node = destination;
    c.prediction.destination_node = destination;
    const NodeId expected = longer[k] > v.detour_ratio ? destination : mouth;
    (expected == destination ? detours : trails) += 1;
    EXPECT_EQ(follow::follow_heuristic_step(space, c, v).target, space.step_toward(NodeId(2), expected).target)
        << "destination node " << destination.value;
  }
  EXPECT_GT(detours, 0);
  EXPECT_GT(trails, 0);
  // Without the change the robot trails toward every destination.
  v.detour_ratio = 0.0;
  c.prediction.destination_node = NodeId(0);
  EXPECT_EQ(follow::follow_heuristic_step(space, c, v).target, space.step_toward(NodeId(2), mouth).target);
}

TEST(FollowHeuristic, MeetsThePersonWhereItIsAheadOfThem) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  // The person, in view at node 3, confidently heads for destination c (node
  // 10); the robot at node 6 is nearer node 10 than they are.
  follow::FollowContext c;
  c.robot_node = NodeId(6);
  c.person_visible = true;
  c.person_node = NodeId(3);
  c.last_seen_node = NodeId(3);
  c.prediction.node = NodeId(4);
  c.prediction.destination = 2;
  c.prediction.destination_node = NodeId(10);
  c.prediction.destination_weight = 0.95;
  follow::FollowVariant v = heuristic(follow::FollowHeuristic::kTrail, true);
  ASSERT_EQ(follow::follow_heuristic_step(space, c, v).target, NodeId(5)) << "without interception: trail them";
  v.intercept_confidence = 0.9;
  EXPECT_EQ(follow::follow_heuristic_step(space, c, v).kind, follow::FollowActionKind::kWait) << "let them come";
  // Lost: on to the destination, and wait there.
  c.person_visible = false;
  c.person_node = NodeId();
  c.unseen_steps = 1;
  EXPECT_EQ(follow::follow_heuristic_step(space, c, v).target, space.step_toward(NodeId(6), NodeId(10)).target);
  c.robot_node = NodeId(10);
  EXPECT_EQ(follow::follow_heuristic_step(space, c, v).kind, follow::FollowActionKind::kObserve);
  // Not confident enough, or the robot behind them: trail.
  c.robot_node = NodeId(6);
  c.prediction.destination_weight = 0.5;
  EXPECT_EQ(follow::follow_heuristic_step(space, c, v).target, NodeId(5)) << "back to where they were last seen";
  c.prediction.destination_weight = 0.95;
  c.robot_node = NodeId(0);
  EXPECT_EQ(follow::follow_heuristic_step(space, c, v).target, NodeId(1));
  // A searched destination is not waited at.
  c.robot_node = NodeId(6);
  c.predicted_destination_searched = true;
  EXPECT_EQ(follow::follow_heuristic_step(space, c, v).target, NodeId(5));
}

}  // namespace
}  // namespace foresight

#include "foresight/runtime/follow/follow_policy.hpp"

#include <gtest/gtest.h>

#include "foresight/runtime/sim/rng.hpp"
#include "runtime/search_test_map.hpp"

namespace foresight {
namespace {

using test::kSlitNode;

FollowContext at(int robot, int predicted) {
  FollowContext c;
  c.robot_node = NodeId(robot);
  c.prediction.node = NodeId(predicted);
  c.last_seen_node = NodeId(robot);
  return c;
}

TEST(FollowPolicy, LearnedPolicyNeverChoosesARobotImpassableEdge) {
  const CompiledMap m = test::loop_map();
  const FollowActionSpace space(m);
  QTable q(space.action_counts(), 0.0);
  sim::Rng rng(3);
  for (double& v : q.mutable_values()) v = rng.uniform(-100.0, 100.0);
  const LearnedFollowPolicy policy(space, q);
  int moves = 0;
  for (int r = 0; r < space.node_count(); ++r)
    for (int p = 0; p < space.node_count(); ++p) {
      const FollowAction a = policy.decide(at(r, p));
      EXPECT_EQ(space.index_of(NodeId(r), a), q.greedy_action(space.state(NodeId(r), NodeId(p))));
      if (a.kind != FollowActionKind::kMove) continue;
      ++moves;
      EXPECT_TRUE(m.edges[a.edge.index()].robot_passable);
      EXPECT_NE(a.target, NodeId(kSlitNode));
    }
  EXPECT_GT(moves, 0);
}

TEST(FollowPolicy, LearnedPolicyRejectsATableOfAnotherLayout) {
  const CompiledMap m = test::loop_map();
  const FollowActionSpace space(m);
  EXPECT_THROW(LearnedFollowPolicy(space, QTable(std::vector<int>(10, 3), 0.0)), std::invalid_argument);
  std::vector<int> counts = space.action_counts();
  counts[0] += 1;
  EXPECT_THROW(LearnedFollowPolicy(space, QTable(counts, 0.0)), std::invalid_argument);
}

TEST(FollowPolicy, DirectFollowingHeadsForThePersonOrWhereTheyWereLastSeen) {
  const CompiledMap m = test::loop_map();
  const FollowActionSpace space(m);
  const DirectFollowingPolicy direct(space);
  FollowContext c = at(0, 0);
  c.person_visible = true;
  c.person_node = NodeId(3);
  EXPECT_EQ(direct.decide(c).target, NodeId(1));
  c.person_visible = false;
  c.last_seen_node = NodeId(18);
  EXPECT_EQ(direct.decide(c).target, NodeId(19));
  // The person in the human-only slit: direct following cannot get there and waits.
  c.robot_node = NodeId(18);
  c.person_visible = true;
  c.person_node = NodeId(kSlitNode);
  EXPECT_EQ(direct.decide(c).kind, FollowActionKind::kWait);
  EXPECT_FALSE(direct.converts_waits_to_observations());
}

TEST(FollowPolicy, HeuristicsHeadForThePredictionThroughTheRobotProxy) {
  const CompiledMap m = test::loop_map();
  const FollowActionSpace space(m);
  FollowContext c = at(0, kSlitNode);
  c.prediction.destination_node = NodeId(10);
  EXPECT_EQ(PredictionHeuristicPolicy(space, FollowMethod::kThreeStepsAhead).decide(c).target, NodeId(19));
  const FollowAction to_destination = PredictionHeuristicPolicy(space, FollowMethod::kFinalDestination).decide(c);
  ASSERT_EQ(to_destination.kind, FollowActionKind::kMove);
  EXPECT_EQ(to_destination.target, space.step_toward(NodeId(0), NodeId(10)).target);
  EXPECT_THROW(PredictionHeuristicPolicy(space, FollowMethod::kDirect), std::invalid_argument);
}

TEST(FollowPolicy, MethodNamesRoundTrip) {
  for (FollowMethod method : all_follow_methods()) EXPECT_EQ(parse_follow_method(to_string(method)), method);
  EXPECT_THROW(parse_follow_method("closest"), std::invalid_argument);
  const CompiledMap m = test::loop_map();
  const FollowActionSpace space(m);
  EXPECT_THROW(make_follow_policy(FollowMethod::kLearned, space, nullptr), std::invalid_argument);
  EXPECT_EQ(make_follow_policy(FollowMethod::kDirect, space)->method(), FollowMethod::kDirect);
}

}  // namespace
}  // namespace foresight

#include "foresight/runtime/follow/follow_policy.hpp"

#include <gtest/gtest.h>

#include "foresight/runtime/sim/rng.hpp"
#include "runtime/search/search_test_map.hpp"

namespace foresight {
namespace {

using test::kSlitNode;

follow::FollowContext at(int robot, int predicted) {
  follow::FollowContext c;
  c.robot_node = NodeId(robot);
  c.prediction.node = NodeId(predicted);
  c.last_seen_node = NodeId(robot);
  return c;
}

TEST(FollowPolicy, LearnedPolicyNeverChoosesARobotImpassableEdge) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  QTable q(space.action_counts(), 0.0);
  sim::Rng rng(3);
  for (double& v : q.mutable_values()) v = rng.uniform(-100.0, 100.0);
  const follow::LearnedFollowPolicy policy(space, q);
  int moves = 0;
  for (int r = 0; r < space.node_count(); ++r)
    for (int p = 0; p < space.node_count(); ++p) {
      const follow::FollowAction a = policy.decide(at(r, p));
      EXPECT_EQ(space.index_of(NodeId(r), a), q.greedy_action(space.state(NodeId(r), NodeId(p))));
      if (a.kind != follow::FollowActionKind::kMove) continue;
      ++moves;
      EXPECT_TRUE(m.edges[a.edge.index()].robot_passable);
      EXPECT_NE(a.target, NodeId(kSlitNode));
    }
  EXPECT_GT(moves, 0);
}

TEST(FollowPolicy, LearnedPolicyRejectsATableOfAnotherLayout) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  EXPECT_THROW(follow::LearnedFollowPolicy(space, QTable(std::vector<int>(10, 3), 0.0)), std::invalid_argument);
  std::vector<int> counts = space.action_counts();
  counts[0] += 1;
  EXPECT_THROW(follow::LearnedFollowPolicy(space, QTable(counts, 0.0)), std::invalid_argument);
}

TEST(FollowPolicy, DirectFollowingHeadsForThePersonOrWhereTheyWereLastSeen) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  const follow::DirectFollowingPolicy direct(space);
  follow::FollowContext c = at(0, 0);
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
  EXPECT_EQ(direct.decide(c).kind, follow::FollowActionKind::kWait);
  EXPECT_FALSE(direct.converts_waits_to_observations());
}

TEST(FollowPolicy, HeuristicsHeadForThePredictionThroughTheRobotProxy) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  follow::FollowContext c = at(0, kSlitNode);
  c.prediction.destination_node = NodeId(10);
  EXPECT_EQ(follow::PredictionHeuristicPolicy(space, follow::FollowMethod::kThreeStepsAhead).decide(c).target,
            NodeId(19));
  const follow::FollowAction to_destination =
      follow::PredictionHeuristicPolicy(space, follow::FollowMethod::kFinalDestination).decide(c);
  ASSERT_EQ(to_destination.kind, follow::FollowActionKind::kMove);
  EXPECT_EQ(to_destination.target, space.step_toward(NodeId(0), NodeId(10)).target);
  EXPECT_THROW(follow::PredictionHeuristicPolicy(space, follow::FollowMethod::kDirect), std::invalid_argument);
}

TEST(FollowPolicy, OracleDrivesTheShortestPathToTheTrueDestination) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  const follow::OracleFollowPolicy oracle(space, NodeId(10));
  follow::FollowContext c = at(0, kSlitNode);
  c.prediction.destination_node = NodeId(19);  // what it believes does not matter
  EXPECT_EQ(oracle.decide(c).target, space.step_toward(NodeId(0), NodeId(10)).target);
  EXPECT_EQ(oracle.decide(at(10, 3)).kind, follow::FollowActionKind::kWait);
  EXPECT_FALSE(oracle.choose(c).overrides_rule);
  EXPECT_THROW(follow::make_follow_policy(follow::FollowMethod::kOracle, space), std::invalid_argument);
  EXPECT_EQ(
      follow::make_follow_policy(follow::FollowMethod::kOracle, space, nullptr, {}, nullptr, NodeId(10))->method(),
      follow::FollowMethod::kOracle);
}

TEST(FollowPolicy, ChooseSaysWhenTheTableChangedTheRulesChoice) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  follow::FollowVariant v = follow::FollowVariant::named("prior");
  v.min_visits = 0;  // no visit counts in this test
  QTable q(space.action_counts(), 0.0);
  const follow::LearnedFollowPolicy rule_only(space, follow::FollowVariant::named("heuristic"));
  follow::FollowContext c = at(0, 10);
  c.person_visible = true;  // the rule trails them
  c.person_node = NodeId(10);
  EXPECT_FALSE(rule_only.choose(c).overrides_rule);
  const follow::LearnedFollowPolicy flat(space, q, v);
  const follow::FollowChoice same = flat.choose(c);  // no value above the margin: the rule's step
  EXPECT_FALSE(same.overrides_rule);
  // A wait worth far more than the margin in this state overrides the rule's move.
  ASSERT_EQ(same.action.kind, follow::FollowActionKind::kMove);
  q.set_value(space.state(NodeId(0), NodeId(10)), follow::FollowActionSpace::kWaitIndex, 2.0 * v.override_margin + 1.0);
  const follow::LearnedFollowPolicy tuned(space, q, v);
  const follow::FollowChoice other = tuned.choose(c);
  EXPECT_EQ(other.action.kind, follow::FollowActionKind::kWait);
  EXPECT_TRUE(other.overrides_rule);
}

TEST(FollowPolicy, MethodNamesRoundTrip) {
  for (follow::FollowMethod method : follow::all_follow_methods())
    EXPECT_EQ(follow::parse_follow_method(to_string(method)), method);
  EXPECT_THROW(follow::parse_follow_method("closest"), std::invalid_argument);
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  EXPECT_THROW(follow::make_follow_policy(follow::FollowMethod::kLearned, space, nullptr), std::invalid_argument);
  EXPECT_EQ(follow::make_follow_policy(follow::FollowMethod::kDirect, space)->method(), follow::FollowMethod::kDirect);
}

}  // namespace
}  // namespace foresight

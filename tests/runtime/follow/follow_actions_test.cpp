#include "foresight/runtime/follow/follow_actions.hpp"

#include <gtest/gtest.h>

#include "runtime/search/search_test_map.hpp"

namespace foresight {
namespace {

using test::kSlitNode;

TEST(FollowActions, StatesPairRobotAndPredictedNodes) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  const int n = static_cast<int>(m.node_count());
  EXPECT_EQ(space.state_count(), n * n);
  for (int r : {0, 5, n - 1})
    for (int p : {0, 7, n - 1}) {
      const int s = space.state(NodeId(r), NodeId(p));
      EXPECT_EQ(space.robot_of(s), NodeId(r));
      EXPECT_EQ(space.predicted_of(s), NodeId(p));
    }
}

TEST(FollowActions, MovesOnlyOverRobotPassableEdges) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  // Node 18 has ring neighbours 17 and 19 and the human-only edge to the slit.
  ASSERT_EQ(space.action_count(NodeId(18)), 4);
  EXPECT_EQ(space.action(NodeId(18), 0).kind, follow::FollowActionKind::kWait);
  EXPECT_EQ(space.action(NodeId(18), 1).kind, follow::FollowActionKind::kObserve);
  EXPECT_EQ(space.action(NodeId(18), 2).target, NodeId(17));
  EXPECT_EQ(space.action(NodeId(18), 3).target, NodeId(19));
  // The slit node has no robot move at all.
  EXPECT_EQ(space.action_count(NodeId(kSlitNode)), 2);
  for (int k = 0; k < static_cast<int>(m.node_count()); ++k)
    for (int a = follow::FollowActionSpace::kFirstMoveIndex; a < space.action_count(NodeId(k)); ++a) {
      const follow::FollowAction act = space.action(NodeId(k), a);
      EXPECT_TRUE(m.edges[act.edge.index()].robot_passable);
      EXPECT_EQ(space.index_of(NodeId(k), act), a);
    }
  EXPECT_EQ(space.index_of(NodeId(18), {follow::FollowActionKind::kMove, NodeId(kSlitNode), EdgeId()}), -1);
  EXPECT_THROW(space.action(NodeId(18), 4), std::out_of_range);
}

TEST(FollowActions, UnreachableNodesHaveTheNearestReachableNodeAsProxy) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  EXPECT_FALSE(space.robot_reachable(NodeId(kSlitNode)));
  // Slit (3.75, 4.5): node 18 (1.5, 4.5) is 2.25 m away, node 21 (6, 4.5) too; the lower id wins.
  EXPECT_EQ(space.robot_proxy(NodeId(kSlitNode)), NodeId(18));
  EXPECT_TRUE(space.robot_reachable(NodeId(5)));
  EXPECT_NEAR(space.robot_distance_to_m(NodeId(0), NodeId(kSlitNode)), m.robot_distance(NodeId(0), NodeId(18)), 1e-6);
}

TEST(FollowActions, StepTowardFollowsTheShortestRobotRouteAndWaitsWhenUnreachable) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  EXPECT_EQ(space.step_toward(NodeId(0), NodeId(3)).target, NodeId(1));
  EXPECT_EQ(space.step_toward(NodeId(0), NodeId(18)).target, NodeId(19));
  EXPECT_EQ(space.step_toward(NodeId(4), NodeId(4)).kind, follow::FollowActionKind::kWait);
  EXPECT_EQ(space.step_toward(NodeId(18), NodeId(kSlitNode)).kind, follow::FollowActionKind::kWait);
}

// A map without dense distance tables (a large floor) finds the same first
// moves and lengths by A*, and toward a destination from its cached row.
TEST(FollowActions, WithoutDenseTablesAStarFindsTheSameRoutes) {
  const CompiledMap dense = test::loop_map();
  CompiledMap rows = test::loop_map();
  rows.robot_distance_m.clear();
  rows.human_distance_m.clear();
  rows.rebuild_adjacency();
  const follow::FollowActionSpace a(dense), b(rows);
  for (int from = 0; from < a.node_count(); ++from)
    for (int to = 0; to < a.node_count(); ++to) {
      if (!a.robot_reachable(NodeId(to)) || !a.robot_reachable(NodeId(from))) continue;
      const double da = a.robot_distance_between_m(NodeId(from), NodeId(to));
      const double db = b.robot_distance_between_m(NodeId(from), NodeId(to));
      EXPECT_NEAR(da, db, 1e-4) << from << " -> " << to;
      const follow::FollowAction sa = a.step_toward(NodeId(from), NodeId(to));
      const follow::FollowAction sb = b.step_toward(NodeId(from), NodeId(to));
      EXPECT_EQ(sa.kind, sb.kind) << from << " -> " << to;
      // Of two equally short routes the two may take either first node.
      if (sa.kind == follow::FollowActionKind::kMove && sa.target != sb.target) {
        EXPECT_NEAR(da, dense.edges[sb.edge.index()].length_m + a.robot_distance_between_m(sb.target, NodeId(to)),
                    1e-4);
      }
    }
}

TEST(FollowActions, SuccessiveWaitsOutOfViewBecomeObservations) {
  const follow::FollowAction wait = follow::FollowAction::wait(), observe = follow::FollowAction::observe();
  const follow::FollowAction move{follow::FollowActionKind::kMove, NodeId(1), EdgeId(0)};
  EXPECT_EQ(follow::effective_action(wait, move, false).kind,
            follow::FollowActionKind::kWait);  // the first wait stays a wait
  EXPECT_EQ(follow::effective_action(wait, wait, false).kind, follow::FollowActionKind::kObserve);
  EXPECT_EQ(follow::effective_action(wait, observe, false).kind, follow::FollowActionKind::kObserve);
  EXPECT_EQ(follow::effective_action(wait, wait, true).kind, follow::FollowActionKind::kWait);  // person in view
  EXPECT_EQ(follow::effective_action(move, wait, false).kind, follow::FollowActionKind::kMove);
}

TEST(FollowActions, GraphFingerprintChangesWithRobotPassability) {
  CompiledMap m = test::loop_map();
  const std::string before = follow::follow_graph_fingerprint(m);
  EXPECT_EQ(before.size(), 16u);
  EXPECT_EQ(follow::follow_graph_fingerprint(test::loop_map()), before);
  m.edges[0].robot_passable = false;
  EXPECT_NE(follow::follow_graph_fingerprint(m), before);
}

}  // namespace
}  // namespace foresight

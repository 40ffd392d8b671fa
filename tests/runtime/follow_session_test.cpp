#include "foresight/runtime/follow/follow_session.hpp"

#include <gtest/gtest.h>

#include "foresight/runtime/follow/follow_policy.hpp"
#include "runtime/follow_test_support.hpp"

namespace foresight {
namespace {

QTableFile tables_for(const CompiledMap& m, const std::string& name, double value) {
  const FollowActionSpace space(m);
  QTableFile file;
  file.manifest["graph_fingerprint"] = follow_graph_fingerprint(m);
  file.tables.push_back({name, QTable(space.action_counts(), value)});
  return file;
}

TEST(FollowSession, ReturnsNeighbourGoalsFromTheStartDestinationsTable) {
  const CompiledMap m = testing::loop_map();
  const FollowActionSpace space(m);
  QTableFile file = tables_for(m, "a", 0.0);
  // Prefer moving to the first neighbour everywhere.
  QTable& q = file.tables[0].table;
  for (int s = 0; s < q.state_count(); ++s)
    if (q.action_count(s) > FollowActionSpace::kFirstMoveIndex) q.set_value(s, FollowActionSpace::kFirstMoveIndex, 1.0);
  FollowSessionOptions options;
  options.filter.particle_count = 100;
  FollowSession session(m, file, options);
  EXPECT_THROW(session.step({1.5, 1.5, 0.0}, std::nullopt), std::logic_error);
  EXPECT_THROW(session.start("b"), std::invalid_argument);  // no table for b
  session.start("a");
  const FollowDecision d = session.step({1.5, 1.5, 0.0}, Point2{1.6, 1.5});
  EXPECT_EQ(d.kind, FollowActionKind::kMove);
  EXPECT_EQ(d.robot_node, NodeId(0));
  EXPECT_EQ(d.goal_node, space.moves(NodeId(0)).front().node);
  EXPECT_DOUBLE_EQ(d.goal_position.x_m, m.nodes[d.goal_node.index()].position.x_m);
  EXPECT_TRUE(d.person_visible);
  EXPECT_TRUE(d.prediction.node.valid());
}

TEST(FollowSession, WaitsOutOfViewTurnIntoAWholeRotation) {
  const CompiledMap m = testing::loop_map();
  FollowSessionOptions options;
  options.filter.particle_count = 100;
  FollowSession session(m, tables_for(m, "a", 0.0), options);  // all-zero table: always wait
  session.start("a");
  EXPECT_EQ(session.step({1.5, 1.5, 0.0}, Point2{1.5, 1.5}).kind, FollowActionKind::kWait);
  EXPECT_EQ(session.step({1.5, 1.5, 0.0}, std::nullopt).kind, FollowActionKind::kObserve);
  for (int k = 1; k < session.rotation_steps(); ++k)
    EXPECT_EQ(session.step({1.5, 1.5, 0.0}, std::nullopt, true).kind, FollowActionKind::kObserve);
  // Seen during the rotation: it ends.
  EXPECT_EQ(session.step({1.5, 1.5, 0.0}, Point2{3.0, 1.5}, true).kind, FollowActionKind::kWait);
}

TEST(FollowSession, RejectsTablesOfAnotherMap) {
  const CompiledMap m = testing::loop_map();
  QTableFile file = tables_for(m, "a", 0.0);
  file.manifest["graph_fingerprint"] = "0123456789abcdef";
  EXPECT_THROW(FollowSession(m, file), std::invalid_argument);
  QTableFile unknown = tables_for(m, "nowhere", 0.0);
  EXPECT_THROW(FollowSession(m, unknown), std::invalid_argument);
  QTableFile small;
  small.tables.push_back({"a", QTable(std::vector<int>(4, 2), 0.0)});
  EXPECT_THROW(FollowSession(m, small), std::invalid_argument);
}

TEST(FollowSession, KeepsTheLastNodeWhenThePoseLeavesTheMap) {
  const CompiledMap m = testing::loop_map();
  FollowSessionOptions options;
  options.filter.particle_count = 50;
  FollowSession session(m, tables_for(m, "a", 0.0), options);
  session.start("a");
  EXPECT_THROW(session.step({-5.0, -5.0, 0.0}, std::nullopt), std::invalid_argument);
  session.step({1.5, 1.5, 0.0}, std::nullopt);
  EXPECT_EQ(session.step({-5.0, -5.0, 0.0}, std::nullopt).robot_node, NodeId(0));
}

}  // namespace
}  // namespace foresight

#include "foresight/runtime/assist/assist_session.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "foresight/runtime/core/session_error.hpp"
#include "runtime/assist/assist_test_support.hpp"

namespace foresight {
namespace {

Observation at(Point2 robot, double elapsed_s, std::optional<Point2> person = std::nullopt, bool rotating = false) {
  Observation o;
  o.pose = {robot.x_m, robot.y_m, 0.0};
  o.elapsed_s = elapsed_s;
  o.person = person;
  o.rotated_last_step = rotating;
  return o;
}

assist::AssistSessionOptions options_for(assist::AssistMethod method) {
  assist::AssistSessionOptions o;
  o.method = method;
  o.search.selector = search::SelectorKind::kLimited;
  o.follow.filter.particle_count = 200;
  o.lost_after_s = 6.0;
  return o;
}

// Search -> follow -> re-find, with the modes in the decisions and the log.
TEST(AssistSession, SearchesFollowsAndSearchesAgain) {
  const CompiledMap m = test::assist_loop_map();
  assist::AssistSession s =
      assist::AssistSession::create(m, test::flat_tables(m), options_for(assist::AssistMethod::kHandoff));
  const double dt = s.step_seconds();
  const Point2 robot = m.nodes[0].position;
  Decision d = s.step(at(robot, 0.0));
  EXPECT_EQ(d.mode, SessionMode::kSearching);
  EXPECT_NE(s.search_belief(), nullptr);
  EXPECT_EQ(s.filter(), nullptr);
  d = s.step(at(robot, dt, m.nodes[3].position));  // found at node 3
  EXPECT_EQ(d.mode, SessionMode::kFollowing);
  EXPECT_TRUE(d.person_visible);
  EXPECT_EQ(d.step, 1) << "the assist session's own clock";
  ASSERT_NE(s.filter(), nullptr);
  EXPECT_EQ(s.search_belief(), nullptr);
  int k = 2;
  for (; k < 20 && s.mode() == SessionMode::kFollowing; ++k) d = s.step(at(robot, k * dt));
  EXPECT_EQ(d.mode, SessionMode::kRefinding);
  EXPECT_EQ(k - 1, 1 + static_cast<int>(std::ceil(6.0 / dt))) << "lost after lost_after_s unseen";
  ASSERT_NE(s.search_belief(), nullptr);
  ASSERT_EQ(s.mode_changes().size(), 2u);
  EXPECT_EQ(s.mode_changes()[0].to, SessionMode::kFollowing);
  EXPECT_EQ(s.mode_changes()[1].from, SessionMode::kFollowing);
  EXPECT_EQ(s.mode_changes()[1].to, SessionMode::kRefinding);
  // Found again: following again.
  d = s.step(at(robot, k * dt, m.nodes[1].position));
  EXPECT_EQ(d.mode, SessionMode::kFollowing);
  EXPECT_THROW(s.step(at(robot, 0.0)), std::invalid_argument) << "time went backwards";
}

// What following knew decides where the re-find search starts.
TEST(AssistSession, HandoffStartsTheRefindFromTheFilterNotThePrior) {
  const CompiledMap m = test::assist_loop_map();
  search::Belief after[2];
  const assist::AssistMethod methods[] = {assist::AssistMethod::kHandoff, assist::AssistMethod::kRestart};
  for (int i = 0; i < 2; ++i) {
    assist::AssistSession s = assist::AssistSession::create(m, test::flat_tables(m), options_for(methods[i]));
    const double dt = s.step_seconds();
    const Point2 robot = m.nodes[10].position;  // far from the bottom corridor
    s.step(at(robot, 0.0));
    s.step(at(robot, dt, m.nodes[3].position));
    int k = 2;
    for (; s.mode() == SessionMode::kFollowing; ++k) s.step(at(robot, k * dt));
    after[i] = *s.search_belief();
  }
  // The hand-off keeps the person near where they were found (bottom of the
  // ring and the cross corridor); the restart spreads them as the prior.
  auto near_bottom = [&](const search::Belief& b) {
    double sum = 0.0;
    for (int node : {0, 1, 2, 3, 4, 5, 6, 20, 21}) sum += b[node];
    return sum;
  };
  EXPECT_GT(near_bottom(after[0]), 0.5);
  EXPECT_LT(near_bottom(after[1]), near_bottom(after[0]) - 0.2);
}

// H2-legs (the default) re-finds by tracking the HMM's fine chain; H2
// (kNodes) with the node chain; the search from the prior always with the
// node chain. Both hand-offs keep the person near where they were found.
TEST(AssistSession, RefindStatesChooseTheChainTheSearchTracks) {
  const CompiledMap m = test::assist_loop_map();
  const std::pair<assist::RefindStates, double> variants[] = {
      {assist::RefindStates::kLegs, 0.0}, {assist::RefindStates::kLegs, 1.0}, {assist::RefindStates::kNodes, 0.0}};
  for (const auto& [states, fine_filter_share] : variants) {
    assist::AssistSessionOptions o = options_for(assist::AssistMethod::kHandoff);
    o.handoff.states = states;
    o.handoff.fine_filter_share = fine_filter_share;  // 1: the fine forward filter alone
    assist::AssistSession s = assist::AssistSession::create(m, test::flat_tables(m), o);
    const double dt = s.step_seconds();
    const Point2 robot = m.nodes[10].position;
    s.step(at(robot, 0.0));
    EXPECT_EQ(s.search_fine_belief(), nullptr) << "the first search starts from the prior";
    s.step(at(robot, dt, m.nodes[3].position));
    int k = 2;
    for (; s.mode() == SessionMode::kFollowing; ++k) s.step(at(robot, k * dt));
    ASSERT_NE(s.search_belief(), nullptr);
    EXPECT_EQ(s.search_fine_belief() != nullptr, states == assist::RefindStates::kLegs);
    double near_bottom = 0.0;
    for (int node : {0, 1, 2, 3, 4, 5, 6, 20, 21}) near_bottom += (*s.search_belief())[node];
    EXPECT_GT(near_bottom, 0.5);
    // Found again from the fine search: following again.
    const Decision d = s.step(at(robot, k * dt, m.nodes[1].position));
    EXPECT_EQ(d.mode, SessionMode::kFollowing);
  }
}

// The rotate baseline turns in place for rotate_s, then drives to where the
// person was last seen, then searches from the prior.
TEST(AssistSession, RotateBaselineTurnsThenDrivesToTheLastSighting) {
  const CompiledMap m = test::assist_loop_map();
  assist::AssistSessionOptions o = options_for(assist::AssistMethod::kRotate);
  o.rotate_s = 6.0;
  assist::AssistSession s = assist::AssistSession::create(m, test::flat_tables(m), o);
  const double dt = s.step_seconds();
  const Point2 robot = m.nodes[10].position;
  s.step(at(robot, 0.0));
  s.step(at(robot, dt, m.nodes[3].position));
  int k = 2;
  Decision d;
  for (; s.mode() == SessionMode::kFollowing; ++k) d = s.step(at(robot, k * dt));
  EXPECT_EQ(d.mode, SessionMode::kRefinding);
  EXPECT_EQ(d.kind, DecisionKind::kObserve);
  int rotations = 1;
  for (;; ++k) {
    d = s.step(at(robot, k * dt, std::nullopt, true));
    if (d.kind != DecisionKind::kObserve) break;
    ++rotations;
  }
  EXPECT_EQ(rotations, static_cast<int>(std::ceil(6.0 / dt)));
  EXPECT_EQ(d.kind, DecisionKind::kMove);
  EXPECT_EQ(d.target_node, NodeId(3)) << "the last sighting's node";
  ASSERT_FALSE(d.route.empty());
  EXPECT_EQ(d.route.back(), NodeId(3));
  ASSERT_GE(d.path.size(), 2u);
  EXPECT_EQ(d.path.front().x_m, robot.x_m) << "the path starts where the robot stands";
  EXPECT_EQ(d.path.front().y_m, robot.y_m);
  // Standing there: search from the prior.
  d = s.step(at(m.nodes[3].position, ++k * dt));
  EXPECT_EQ(d.mode, SessionMode::kRefinding);
  EXPECT_NE(s.search_belief(), nullptr);
  EXPECT_EQ(s.mode_changes().size(), 2u) << "driving and searching are one re-find";
}

TEST(AssistSession, RejectsBadOptionsAndForeignTables) {
  const CompiledMap m = test::assist_loop_map();
  {
    // An HMM built with other speed classes than the options name.
    assist::AssistSessionOptions k = options_for(assist::AssistMethod::kHandoff);
    const search::PersonHmm one = search::PersonHmm::build(m, m.person, 1);
    EXPECT_THROW(assist::AssistSession::create(m, std::make_shared<const QTableFile>(test::flat_tables(m)), one, k),
                 std::invalid_argument);
    k.handoff.speed_classes = 0;
    EXPECT_THROW(assist::AssistSession::create(m, test::flat_tables(m), k), std::invalid_argument);
  }
  assist::AssistSessionOptions o = options_for(assist::AssistMethod::kHandoff);
  o.lost_after_s = 0.0;
  EXPECT_THROW(assist::AssistSession::create(m, test::flat_tables(m), o), std::invalid_argument);
  o = options_for(assist::AssistMethod::kHandoff);
  o.handoff.prior_mix = -0.1;
  EXPECT_THROW(assist::AssistSession::create(m, test::flat_tables(m), o), std::invalid_argument);
  QTableFile foreign = test::flat_tables(m);
  foreign.manifest["graph_fingerprint"] = "0000";
  EXPECT_THROW(assist::AssistSession::create(m, foreign, options_for(assist::AssistMethod::kHandoff)),
               std::invalid_argument);
  assist::AssistMethod parsed;
  EXPECT_TRUE(assist::parse_assist_method("rotate", parsed));
  EXPECT_EQ(parsed, assist::AssistMethod::kRotate);
  EXPECT_FALSE(assist::parse_assist_method("spin", parsed));
}

TEST(AssistSession, GivesUpAtMaxDurationAndResetsToSearching) {
  const CompiledMap m = test::assist_loop_map();
  assist::AssistSessionOptions o = options_for(assist::AssistMethod::kHandoff);
  assist::AssistSession fresh = assist::AssistSession::create(m, test::flat_tables(m), o);
  o.max_duration_s = 20.0;
  assist::AssistSession s = assist::AssistSession::create(m, test::flat_tables(m), o);
  const double dt = s.step_seconds();
  const Point2 robot = m.nodes[0].position;
  s.step(at(robot, 0.0));
  EXPECT_EQ(s.step(at(robot, dt, m.nodes[3].position)).mode, SessionMode::kFollowing);
  Decision d;
  int k = 2;
  for (; k * dt < 20.0; ++k) EXPECT_FALSE(s.step(at(robot, k * dt)).finished) << "step " << k;
  d = s.step(at(robot, k * dt));
  EXPECT_TRUE(d.finished);
  EXPECT_EQ(d.reason, GiveUpReason::kTimeLimit);
  EXPECT_EQ(d.kind, DecisionKind::kWait);
  EXPECT_TRUE(s.step(at(robot, (k + 1) * dt, m.nodes[1].position)).finished) << "stays given up";

  s.reset();
  EXPECT_EQ(s.mode(), SessionMode::kSearching);
  EXPECT_TRUE(s.mode_changes().empty());
  for (int j = 0; j < 6; ++j) {
    const std::optional<Point2> person = j == 3 ? std::optional<Point2>(m.nodes[2].position) : std::nullopt;
    const Decision a = fresh.step(at(robot, j * dt, person));
    const Decision b = s.step(at(robot, j * dt, person));
    ASSERT_EQ(a.mode, b.mode) << "step " << j;
    ASSERT_EQ(a.kind, b.kind) << "step " << j;
    ASSERT_EQ(a.target_node, b.target_node) << "step " << j;
  }
}

TEST(AssistSession, BadObservationsAreSessionErrors) {
  const CompiledMap m = test::assist_loop_map();
  assist::AssistSession s =
      assist::AssistSession::create(m, test::flat_tables(m), options_for(assist::AssistMethod::kHandoff));
  const Point2 robot = m.nodes[0].position;
  s.step(at(robot, 3.0));
  try {
    s.step(at(robot, 1.0));
    ADD_FAILURE() << "time ran backwards";
  } catch (const SessionError& e) {
    EXPECT_EQ(e.session(), "AssistSession");
    EXPECT_EQ(e.field(), "observation.elapsed_s");
  }
  EXPECT_THROW(s.step(at(Point2{INFINITY, 1.0}, 4.0)), SessionError);
  EXPECT_THROW(s.step(at(robot, 4.0, Point2{1e6, 0.0})), SessionError);
  EXPECT_EQ(s.mode(), SessionMode::kSearching) << "a refused detection starts no following";
  assist::AssistSessionOptions o = options_for(assist::AssistMethod::kHandoff);
  o.max_duration_s = 0.0;
  EXPECT_THROW(assist::AssistSession::create(m, test::flat_tables(m), o), SessionError);
}

}  // namespace
}  // namespace foresight

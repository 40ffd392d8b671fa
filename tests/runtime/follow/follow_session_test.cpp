#include "foresight/runtime/follow/follow_session.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>

#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/session_error.hpp"
#include "foresight/runtime/follow/follow_policy.hpp"
#include "foresight/runtime/follow/follow_simulation.hpp"
#include "foresight/runtime/search/search_selector.hpp"
#include "runtime/follow/follow_test_support.hpp"

namespace foresight {
namespace {

QTableFile tables_for(const CompiledMap& m, const std::string& name, double value) {
  const follow::FollowActionSpace space(m);
  QTableFile file;
  file.manifest["graph_fingerprint"] = follow::follow_graph_fingerprint(m);
  file.tables.push_back({name, QTable(space.action_counts(), value)});
  return file;
}

Observation seen_at(Point2 robot, double elapsed_s, std::optional<Point2> person, bool rotating = false) {
  Observation o;
  o.pose = {robot.x_m, robot.y_m, 0.0};
  o.elapsed_s = elapsed_s;
  o.person = person;
  o.rotated_last_step = rotating;
  return o;
}

TEST(FollowSession, ReturnsNeighbourGoalsFromTheStartDestinationsTable) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  QTableFile file = tables_for(m, "a", 0.0);
  // Prefer moving to the first neighbour everywhere.
  QTable& q = file.tables[0].table;
  for (int s = 0; s < q.state_count(); ++s)
    if (q.action_count(s) > follow::FollowActionSpace::kFirstMoveIndex)
      q.set_value(s, follow::FollowActionSpace::kFirstMoveIndex, 1.0);
  follow::FollowSessionOptions options;
  options.filter.particle_count = 100;
  follow::FollowSession session = follow::FollowSession::create(m, file, options);
  EXPECT_EQ(session.step(seen_at({1.5, 1.5}, 0.0, std::nullopt)).kind, DecisionKind::kWait) << "nobody to follow yet";
  EXPECT_FALSE(session.started());
  EXPECT_THROW(session.start("b"), std::invalid_argument);  // no table for b
  session.start("a");
  const Decision d = session.step(seen_at({1.5, 1.5}, 0.0, Point2{1.6, 1.5}));
  EXPECT_EQ(d.kind, DecisionKind::kMove);
  EXPECT_EQ(d.robot_node, NodeId(0));
  EXPECT_EQ(d.target_node, space.moves(NodeId(0)).front().node);
  EXPECT_DOUBLE_EQ(d.target_position.x_m, m.nodes[d.target_node.index()].position.x_m);
  ASSERT_GE(d.path.size(), 2u) << "the edge's path to the goal";
  EXPECT_DOUBLE_EQ(d.path.back().x_m, d.target_position.x_m);
  EXPECT_TRUE(d.person_visible);
  EXPECT_TRUE(d.prediction.node.valid());
  EXPECT_EQ(&session.map(), &m) << "the session shares the map";
}

// The search bookkeeping the heuristic step reads: a destination the robot
// has stood on out of view is searched (the next one to search is another),
// and a detection starts the search afresh.
TEST(FollowSession, DestinationsStoodOnOutOfViewCountAsSearched) {
  const CompiledMap m = test::loop_map();
  follow::FollowSessionOptions options;
  options.filter.particle_count = 100;
  follow::FollowSession session = follow::FollowSession::create(m, tables_for(m, "a", 0.0), options);
  EXPECT_THROW(session.context(), std::logic_error);
  session.start("a");
  const double dt = session.step_seconds();
  const NodeId b = m.destinations[1].node;  // node 6, 9 m along the loop from a
  const Point2 at_b = m.nodes[b.index()].position;
  // The robot sees the person walk from a to b, then stands there and loses them.
  int step = 0;
  for (int k = 0; k <= 6; ++k, ++step) {
    const Point2 p = m.nodes[static_cast<std::size_t>(k)].position;
    session.step(seen_at(p, step * dt, p));
  }
  ASSERT_EQ(session.context().last_seen_node, b);
  EXPECT_EQ(session.context().next_unsearched_destination, b) << "nearest the last-seen node: b itself";
  for (int k = 0; k < 40; ++k, ++step) session.step(seen_at(at_b, step * dt, std::nullopt));
  const follow::FollowContext& lost = session.context();
  ASSERT_TRUE(lost.next_unsearched_destination.valid());
  EXPECT_NE(lost.next_unsearched_destination, b) << "b was stood on for 60 s unseen";
  const NodeId next = lost.next_unsearched_destination;
  for (const Destination& d : m.destinations) {
    if (d.node == b || d.node == next) continue;
    EXPECT_LE(m.human_distance(b, next), m.human_distance(b, d.node)) << "nearest to b first, not " << d.name;
  }
  // Seen again: nothing counts as searched any more.
  session.step(seen_at(at_b, step * dt, at_b));
  EXPECT_FALSE(session.context().predicted_destination_searched);
  EXPECT_EQ(session.context().next_unsearched_destination, b);
}

TEST(FollowSession, WaitsOutOfViewTurnIntoAWholeRotation) {
  const CompiledMap m = test::loop_map();
  follow::FollowSessionOptions options;
  options.filter.particle_count = 100;
  follow::FollowSession session =
      follow::FollowSession::create(m, tables_for(m, "a", 0.0), options);  // all-zero table: always wait
  session.start("a");
  const double dt = session.step_seconds();
  EXPECT_EQ(session.step(seen_at({1.5, 1.5}, 0.0, Point2{1.5, 1.5})).kind, DecisionKind::kWait);
  EXPECT_EQ(session.step(seen_at({1.5, 1.5}, dt, std::nullopt)).kind, DecisionKind::kObserve);
  for (int k = 1; k < session.rotation_steps(); ++k)
    EXPECT_EQ(session.step(seen_at({1.5, 1.5}, (k + 1) * dt, std::nullopt, true)).kind, DecisionKind::kObserve);
  // Seen during the rotation: it ends.
  EXPECT_EQ(session.step(seen_at({1.5, 1.5}, (session.rotation_steps() + 1) * dt, Point2{3.0, 1.5}, true)).kind,
            DecisionKind::kWait);
}

TEST(FollowSession, TimestampsCountTheStepsThatPassed) {
  const CompiledMap m = test::loop_map();
  follow::FollowSessionOptions options;
  options.filter.particle_count = 50;
  follow::FollowSession session = follow::FollowSession::create(m, tables_for(m, "a", 0.0), options);
  session.start("a");
  const double dt = session.step_seconds();
  EXPECT_EQ(session.step(seen_at({1.5, 1.5}, 0.0, Point2{1.5, 1.5})).step, 0);
  EXPECT_EQ(session.step(seen_at({1.5, 1.5}, 3.0 * dt, Point2{1.5, 1.5})).step, 3) << "a late update catches up";
  EXPECT_EQ(session.step(seen_at({1.5, 1.5}, 3.2 * dt, Point2{1.5, 1.5})).step, 4) << "at least one step per update";
  EXPECT_THROW(session.step(seen_at({1.5, 1.5}, 1.0 * dt, std::nullopt)), std::invalid_argument)
      << "time went backwards";
}

TEST(FollowSession, UsesTheNodesThePerceptionReallySaw) {
  const CompiledMap m = test::loop_map();
  follow::FollowSessionOptions options;
  options.filter.particle_count = 200;
  follow::FollowSession a = follow::FollowSession::create(m, tables_for(m, "a", 0.0), options);
  follow::FollowSession b = follow::FollowSession::create(m, tables_for(m, "a", 0.0), options);
  a.start("a");
  b.start("a");
  const double dt = a.step_seconds();
  a.step(seen_at({1.5, 1.5}, 0.0, Point2{1.5, 1.5}));
  b.step(seen_at({1.5, 1.5}, 0.0, Point2{1.5, 1.5}));
  Observation nothing = seen_at({1.5, 1.5}, dt, std::nullopt);
  nothing.observed_nodes = std::vector<NodeId>{};  // an occluded camera saw no node
  a.step(seen_at({1.5, 1.5}, dt, std::nullopt));
  b.step(nothing);
  EXPECT_NE(a.filter().weights(), b.filter().weights()) << "the default view down-weights the nodes in the cone";
}

TEST(FollowSession, RejectsTablesOfAnotherMap) {
  const CompiledMap m = test::loop_map();
  QTableFile file = tables_for(m, "a", 0.0);
  file.manifest["graph_fingerprint"] = "0123456789abcdef";
  EXPECT_THROW(follow::FollowSession::create(m, file), std::invalid_argument);
  QTableFile unknown = tables_for(m, "nowhere", 0.0);
  EXPECT_THROW(follow::FollowSession::create(m, unknown), std::invalid_argument);
  QTableFile small;
  small.tables.push_back({"a", QTable(std::vector<int>(4, 2), 0.0)});
  EXPECT_THROW(follow::FollowSession::create(m, small), std::invalid_argument);
  QTableFile needs_visits = tables_for(m, "a", 0.0);
  for (const auto& [key, value] : follow::FollowVariant::named("fallback").to_manifest())
    needs_visits.manifest[key] = value;
  EXPECT_THROW(follow::FollowSession::create(m, needs_visits), std::invalid_argument)
      << "a fallback variant needs visit counts";
}

TEST(FollowSession, KeepsTheLastNodeWhenThePoseLeavesTheMap) {
  const CompiledMap m = test::loop_map();
  follow::FollowSessionOptions options;
  options.filter.particle_count = 50;
  follow::FollowSession session = follow::FollowSession::create(m, tables_for(m, "a", 0.0), options);
  session.start("a");
  const double dt = session.step_seconds();
  EXPECT_THROW(session.step(seen_at({-5.0, -5.0}, 0.0, std::nullopt)), std::invalid_argument);
  session.step(seen_at({1.5, 1.5}, 0.0, std::nullopt));
  EXPECT_EQ(session.step(seen_at({-5.0, -5.0}, dt, std::nullopt)).robot_node, NodeId(0));
}

// The robot-side session and the simulated episode run one tracker and one
// executor: fed what the simulation sensed, step by step, the session makes
// the simulation's decisions.
TEST(FollowSession, MakesTheSimulatedEpisodesDecisions) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  for (const char* variant :
       {"dissertation", "unstuck", "fallback", "trail", "prior", "sweep", "intercept", "recover", "seen", "heuristic",
        "pathcost", "detour", "guard", "scale", "meet", "trust", "weigh", "sure", "coming"}) {
    const follow::FollowVariant v = follow::FollowVariant::named(variant);
    QTableFile file;
    file.manifest = v.to_manifest();
    file.manifest["graph_fingerprint"] = follow::follow_graph_fingerprint(m);
    const follow::FollowStates states(space, v.seen_in_state);
    // A relative-state table: one row of relative actions per feature.
    const std::vector<int> rows =
        v.relative_state
            ? std::vector<int>(static_cast<std::size_t>(follow::FollowFeatures().count()), follow::kRelativeActionCount)
            : states.action_counts();
    const double tried = v.relative_state ? 2.0 * v.min_visits : 5.0;
    QTable q(rows, 0.0), visits(rows, tried);
    for (int s = 0; s < q.state_count(); ++s) {  // a table that waits in some states and moves in others
      const int a = (s * 7) % q.action_count(s);
      q.set_value(s, a, s % 2 == 0 ? 1000.0 : 1.0);  // above and below the prior's override margin
      if (s % 3 == 0) visits.set_value(s, a, 0.0);
    }
    file.tables.push_back({"a", q});
    file.tables.push_back({follow::visits_table_name("a"), visits});
    const std::size_t path = test::find_path(m, 0, 1);
    ASSERT_LT(path, m.person.paths.size());
    const follow::PersonTrajectory walk = test::walk_path(m, path, 0.8);
    const std::uint64_t seed = 42;
    follow::FollowSimulationOptions sim;
    sim.filter.particle_count = 150;
    sim.record = true;
    const follow::LearnedFollowPolicy policy(space, q, v, &visits);
    const follow::FollowEpisodeResult episode = follow::run_follow_episode(m, space, walk, policy, seed, sim);
    ASSERT_GT(episode.records.size(), 5u);

    follow::FollowSessionOptions options;
    options.filter = sim.filter;
    options.seed = seed;
    follow::FollowSession session = follow::FollowSession::create(m, file, options);
    session.start(m.destinations[static_cast<std::size_t>(walk.from_destination)].name);
    const double dt = session.step_seconds();
    // The last step ends the episode: no decision was made there.
    for (std::size_t i = 0; i + 1 < episode.records.size(); ++i) {
      const follow::FollowStepRecord& r = episode.records[i];
      Observation o;
      o.pose = r.robot;
      o.elapsed_s = static_cast<double>(r.step) * dt;
      o.rotated_last_step = r.rotating;
      if (r.person_visible) o.person = r.person;
      const Decision d = session.step(o);
      EXPECT_EQ(d.robot_node, r.robot_node) << variant << " step " << r.step;
      EXPECT_EQ(d.prediction.node, r.predicted_node) << variant << " step " << r.step;
      EXPECT_EQ(to_string(d.kind), std::string(to_string(r.action))) << variant << " step " << r.step;
    }
  }
}

// A table that prefers the first move everywhere: the robot drives.
QTableFile moving_tables(const CompiledMap& m) {
  QTableFile file = tables_for(m, "a", 0.0);
  QTable& q = file.tables[0].table;
  for (int s = 0; s < q.state_count(); ++s)
    if (q.action_count(s) > follow::FollowActionSpace::kFirstMoveIndex)
      q.set_value(s, follow::FollowActionSpace::kFirstMoveIndex, 1.0);
  return file;
}

TEST(FollowSession, PathStartsAtTheRobotNotAtItsNode) {
  const CompiledMap m = test::loop_map();
  follow::FollowSessionOptions options;
  options.filter.particle_count = 100;
  follow::FollowSession session = follow::FollowSession::create(m, moving_tables(m), options);
  session.start("a");
  const Point2 robot{1.7, 1.4};  // near node 0 at (1.5, 1.5), not on it
  const Decision d = session.step(seen_at(robot, 0.0, Point2{1.6, 1.5}));
  ASSERT_EQ(d.kind, DecisionKind::kMove);
  ASSERT_GE(d.path.size(), 2u);
  EXPECT_EQ(d.path.front().x_m, robot.x_m);
  EXPECT_EQ(d.path.front().y_m, robot.y_m);
  EXPECT_EQ(d.path.back().x_m, d.target_position.x_m);
}

TEST(FollowSession, GivesUpWhenLostOrOutOfTime) {
  const CompiledMap m = test::loop_map();
  follow::FollowSessionOptions options;
  options.filter.particle_count = 50;
  options.lost_after_s = 3.0;
  follow::FollowSession session = follow::FollowSession::create(m, tables_for(m, "a", 0.0), options);
  session.start("a");
  const double dt = session.step_seconds();  // 1.5 s
  EXPECT_FALSE(session.step(seen_at({1.5, 1.5}, 0.0, Point2{1.5, 1.5})).finished);
  EXPECT_FALSE(session.step(seen_at({1.5, 1.5}, dt, std::nullopt)).finished);
  const Decision lost = session.step(seen_at({1.5, 1.5}, 2 * dt, std::nullopt));
  EXPECT_TRUE(lost.finished);
  EXPECT_EQ(lost.reason, GiveUpReason::kPersonLost);
  EXPECT_EQ(lost.kind, DecisionKind::kWait);
  EXPECT_EQ(session.step(seen_at({1.5, 1.5}, 3 * dt, Point2{1.5, 1.5})).reason, GiveUpReason::kPersonLost)
      << "stays given up";
  session.reset();
  EXPECT_FALSE(session.started());
  EXPECT_FALSE(session.step(seen_at({1.5, 1.5}, 0.0, std::nullopt)).finished) << "reset: not given up any more";

  options.lost_after_s = std::numeric_limits<double>::infinity();
  options.max_duration_s = 2 * dt;
  follow::FollowSession timed = follow::FollowSession::create(m, tables_for(m, "a", 0.0), options);
  timed.start("a");
  EXPECT_FALSE(timed.step(seen_at({1.5, 1.5}, 0.0, Point2{1.5, 1.5})).finished);
  EXPECT_EQ(timed.step(seen_at({1.5, 1.5}, 2 * dt, Point2{1.5, 1.5})).reason, GiveUpReason::kTimeLimit);
  options.max_duration_s = -1.0;
  EXPECT_THROW(follow::FollowSession::create(m, tables_for(m, "a", 0.0), options), SessionError);
}

TEST(FollowSession, ResetThenStartDecidesAsAFreshSession) {
  const CompiledMap m = test::loop_map();
  follow::FollowSessionOptions options;
  options.filter.particle_count = 100;
  follow::FollowSession fresh = follow::FollowSession::create(m, moving_tables(m), options);
  follow::FollowSession reused = follow::FollowSession::create(m, moving_tables(m), options);
  reused.start("a");
  for (int k = 0; k < 5; ++k) reused.step(seen_at({1.5, 1.5}, k * 1.5, std::nullopt));
  reused.reset();
  fresh.start("a");
  reused.start("a");
  for (int k = 0; k < 8; ++k) {
    const std::optional<Point2> person = k % 3 == 0 ? std::optional<Point2>(Point2{3.0, 1.5}) : std::nullopt;
    const Decision a = fresh.step(seen_at({1.5, 1.5}, k * 1.5, person));
    const Decision b = reused.step(seen_at({1.5, 1.5}, k * 1.5, person));
    ASSERT_EQ(a.kind, b.kind) << "step " << k;
    ASSERT_EQ(a.target_node, b.target_node) << "step " << k;
    ASSERT_EQ(a.prediction.node, b.prediction.node) << "step " << k;
  }
}

TEST(FollowSession, BadObservationsAreSessionErrors) {
  const CompiledMap m = test::loop_map();
  follow::FollowSessionOptions options;
  options.filter.particle_count = 50;
  follow::FollowSession session = follow::FollowSession::create(m, tables_for(m, "a", 0.0), options);
  session.start("a");
  try {
    session.step(seen_at({1.5, 1.5}, 0.0, Point2{-40.0, 1.5}));
    ADD_FAILURE() << "a person outside the map";
  } catch (const SessionError& e) {
    EXPECT_EQ(e.session(), "FollowSession");
    EXPECT_EQ(e.field(), "observation.person");
  }
  EXPECT_THROW(session.step(seen_at({std::nan(""), 1.5}, 0.0, std::nullopt)), SessionError);
  EXPECT_THROW(session.start("nowhere"), SessionError);
}

TEST(FollowSession, LoadKeepsItsOwnMap) {
  CompiledMap m = test::loop_map();
  m.visibility_polygons.assign(m.node_count(), {});  // the file format holds one per node
  const std::string stem =
      (std::filesystem::temp_directory_path() / ("follow_session_load_" + std::to_string(::getpid()))).string();
  save_artifact(m, stem + ".fsm");
  const CompiledMap loaded_map = load_artifact(stem + ".fsm");
  save_q_tables(moving_tables(loaded_map), stem + ".fsq");
  follow::FollowSession session = follow::FollowSession::load(stem + ".fsm", stem + ".fsq");
  std::filesystem::remove(stem + ".fsm");
  std::filesystem::remove(stem + ".fsq");
  EXPECT_EQ(session.map().node_count(), m.node_count());
  session.start("a");
  EXPECT_EQ(session.step(seen_at({1.5, 1.5}, 0.0, Point2{1.6, 1.5})).kind, DecisionKind::kMove);
  EXPECT_THROW(follow::FollowSession::load("/nonexistent/map.fsm", stem + ".fsq"), ArtifactError);
}

// A session that was not started starts at the first detection, on the
// legs near it, and counts its filter steps from there.
TEST(FollowSession, StartsAtTheFirstDetection) {
  const CompiledMap m = test::loop_map();
  follow::FollowSessionOptions options;
  options.filter.particle_count = 200;
  follow::FollowSession session = follow::FollowSession::create(m, moving_tables(m), options);
  const double dt = session.step_seconds();
  EXPECT_EQ(session.step(seen_at({1.5, 1.5}, 0.0, std::nullopt)).kind, DecisionKind::kWait);
  EXPECT_EQ(session.step(seen_at({1.5, 1.5}, 4 * dt, std::nullopt)).kind, DecisionKind::kWait);
  const Point2 person = m.nodes[2].position;
  const Decision d = session.step(seen_at({1.5, 1.5}, 5 * dt, person));
  ASSERT_TRUE(session.started());
  EXPECT_EQ(d.step, 0) << "the filter's clock starts at the detection";
  EXPECT_TRUE(d.person_visible);
  EXPECT_EQ(session.step(seen_at({1.5, 1.5}, 6 * dt, std::nullopt)).step, 1);
  // The particles sit near the detection.
  const std::vector<double> h = session.filter().node_histogram();
  double near = 0.0;
  for (std::size_t k = 0; k < h.size(); ++k)
    if (distance_m(m.nodes[k].position, person) <= 3.0 + 1.5) near += h[k];
  EXPECT_GT(near, 0.9);
  EXPECT_THROW(session.start_at(Point2{std::nan(""), 0.0}), SessionError);
}

// Without a learned policy the session runs the heuristic rule.
TEST(FollowSession, RunsTheHeuristicRuleWithoutAPolicy) {
  CompiledMap m = test::loop_map();
  follow::FollowSessionOptions options;
  options.filter.particle_count = 100;
  follow::FollowSession session = follow::FollowSession::create(m, options);
  EXPECT_TRUE(session.variant().heuristic_only);
  session.start("a");
  int moves = 0;
  Point2 person = m.nodes[0].position;
  for (int k = 0; k < 12; ++k) {
    person = m.nodes[static_cast<std::size_t>(std::min(k, 6))].position;  // walks along the bottom corridor
    const Decision d = session.step(seen_at(m.nodes[0].position, k * session.step_seconds(), person));
    moves += d.kind == DecisionKind::kMove ? 1 : 0;
  }
  EXPECT_GT(moves, 0) << "the heuristic follows the walking person";
  session.reset();
  session.start_at(m.nodes[5].position);
  EXPECT_TRUE(session.started());

  m.visibility_polygons.assign(m.node_count(), {});
  const std::string path =
      (std::filesystem::temp_directory_path() / ("follow_heuristic_" + std::to_string(::getpid()) + ".fsm")).string();
  save_artifact(m, path);
  follow::FollowSession loaded = follow::FollowSession::load(path, "", options);
  std::filesystem::remove(path);
  EXPECT_TRUE(loaded.variant().heuristic_only) << "an empty policy path: the heuristic rule";
}

}  // namespace
}  // namespace foresight

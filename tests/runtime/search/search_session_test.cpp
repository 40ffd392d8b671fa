#include "foresight/runtime/search/search_session.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <unistd.h>
#include <cstdio>
#include <filesystem>

#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/core/session_error.hpp"
#include "foresight/runtime/search/search_episode.hpp"
#include "runtime/search/search_test_map.hpp"

namespace foresight::search {
namespace {

using test::distance;
using test::kAllKinds;
using test::loop_map;
using test::same_belief;

bool slit_node(NodeId n) { return n.value == test::kSlitNode; }

// The options of a session with selector `kind`.
SearchSessionOptions with(SelectorKind kind, SearchSessionOptions options = {}) {
  options.selector = kind;
  return options;
}

class SearchSessionTest : public ::testing::Test {
 protected:
  SearchSessionTest() : map_(loop_map()) {}
  double dt() const { return step_seconds(map_.parameters); }
  double step_m() const { return map_.parameters.robot.speed_mps * dt(); }

  static Observation at(const RobotPose& pose, double elapsed_s, bool rotating = false) {
    Observation o;
    o.pose = pose;
    o.elapsed_s = elapsed_s;
    o.rotated_last_step = rotating;
    return o;
  }

  CompiledMap map_;
};

// A robot that does what the session says, in the simulator: the session's
// decisions must reproduce run_search_episode exactly (same pose and belief
// at every step, same goals, same detection step), on the loop with the
// default sensor (short searches, intermediate rotations of `full`) and with
// a short-sighted, unreliable one (long searches), with and without the
// hand-over to greedy.
TEST_F(SearchSessionTest, MatchesTheEpisodeLoopStepForStep) {
  std::int64_t total_steps = 0, rotations_on_the_way = 0, switched = 0;
  for (const CompiledMap& map : {loop_map(), loop_map(4.0, 0.5, 0.7)}) {
    const search::PersonHmm hmm = search::PersonHmm::build(map, map.person);
    const double step_m = map.parameters.robot.speed_mps * step_seconds(map.parameters);
    for (double switch_s : {1e9, 20.0}) {
      for (SelectorKind kind : kAllKinds) {
        for (std::uint64_t seed = 0; seed < 8; ++seed) {
          EpisodeOptions episode_options;
          episode_options.switch_to_greedy_after_s = switch_s;
          std::vector<EpisodeStep> trace;
          const EpisodeResult expected = run_search_episode(map, hmm, kind, seed, episode_options, &trace);

          SearchSessionOptions options;
          options.switch_to_greedy_after_s = switch_s;
          options.arrival_tolerance_m = 1e-6;  // the simulated robot stops exactly on nodes
          SearchSession session = SearchSession::create(map, with(kind, options));
          sim::World world(map, map.person, seed, episode_world_options(map, hmm, seed));
          RobotPose pose = episode_robot_start(map, seed);
          bool rotating = false;
          Decision d;
          std::size_t step = 0;
          for (;; ++step) {
            if (step > 0) {
              world.step();
              rotating = d.rotating();
              pose = drive_toward(pose, d, step_m);
              if (rotating && map.node_at(pose.x_m, pose.y_m) != d.target_node) ++rotations_on_the_way;
            }
            const sim::ViewMode mode = rotating ? sim::ViewMode::kFullRotation : sim::ViewMode::kCone;
            Observation o = at(pose, world.time_s(), rotating);
            if (world.detect_person(pose, mode) == sim::Detection::kSeen) o.person = world.person().position();
            o.observed_nodes = world.nodes_in_view(pose, mode);
            const NodeId previous_goal = d.target_node;
            d = session.step(o);
            const std::string where =
                std::string(to_string(kind)) + " seed " + std::to_string(seed) + " step " + std::to_string(step);
            ASSERT_LT(step, trace.size()) << where;
            const EpisodeStep& e = trace[step];
            ASSERT_EQ(distance(pose.position(), e.robot), 0.0) << where;
            ASSERT_TRUE(same_belief(session.belief(), e.belief)) << where;
            if (step > 0) {
              ASSERT_EQ(previous_goal, e.goal) << where;
            }
            if (d.finished || static_cast<std::int64_t>(step) == expected.steps) break;
          }
          EXPECT_EQ(d.finished, expected.found) << to_string(kind) << " seed " << seed;
          EXPECT_EQ(static_cast<std::int64_t>(step), expected.steps);
          EXPECT_EQ(d.switched_to_greedy, expected.switched_to_greedy);
          if (d.finished) {
            EXPECT_TRUE(d.person_position.has_value());
          }
          total_steps += expected.steps;
          switched += expected.switched_to_greedy ? 1 : 0;
        }
      }
    }
  }
  // The comparison covered long searches, rotations on the way and hand-overs.
  EXPECT_GT(total_steps, 1500);
  EXPECT_GT(rotations_on_the_way, 0);
  EXPECT_GT(switched, 5);
}

// No simulator: a fake navigation stack moves the robot speed * dt along the
// waypoints each step; the person is never reported.
TEST_F(SearchSessionTest, GoalsAreRobotReachableAndKeptUntilReached) {
  for (SelectorKind kind : kAllKinds) {
    SearchSession session = SearchSession::create(map_, with(kind));
    const double tolerance_m = 0.5;
    RobotPose pose{10.5, 4.5, 1.5707963267948966};  // node 8, looking up the right corridor
    Decision d = session.step(at(pose, 0.0));
    EXPECT_TRUE(d.new_plan);
    int plans = 1;
    for (int step = 1; step <= 150; ++step) {
      ASSERT_TRUE(d.target_node.valid());
      EXPECT_FALSE(slit_node(d.target_node)) << to_string(kind);
      EXPECT_TRUE(std::isfinite(map_.robot_distance(d.robot_node, d.target_node)));
      EXPECT_EQ(d.target_position.x_m, map_.nodes[d.target_node.index()].position.x_m);
      ASSERT_EQ(d.route.size(), d.waypoints.size());
      if (!d.route.empty()) {
        EXPECT_EQ(d.route.back(), d.target_node);
        EXPECT_LT(d.stop, d.route.size());
        for (std::size_t i = 0; i + 1 < d.route.size(); ++i) {
          EXPECT_TRUE(robot_edge_between(map_, d.route[i], d.route[i + 1]).valid())
              << to_string(kind) << ": route leaves the robot's edges";
        }
        EXPECT_EQ(d.next_node(), d.route.front());
        // At most one edge (plus the arrival tolerance) away.
        EXPECT_LE(distance(pose.position(), d.next_position()), 1.5 + tolerance_m + 1e-9);
      }
      const Decision previous = d;
      pose = d.rotating() ? pose : drive_toward(pose, d, step_m());
      d = session.step(at(pose, step * dt(), previous.rotating()));
      if (d.new_plan) {
        ++plans;
        // A new search location only once the old one is reached (and its
        // rotation done); one-step selects again after every driving step (6.5.1).
        if (kind != SelectorKind::kOneStep) {
          EXPECT_LE(distance(pose.position(), previous.target_position), tolerance_m) << to_string(kind);
          EXPECT_TRUE(previous.route.size() <= 1 || previous.stop + 1 == previous.route.size());
        }
      } else {
        EXPECT_EQ(d.target_node, previous.target_node) << to_string(kind) << " step " << step;
      }
      EXPECT_FALSE(d.finished);
      EXPECT_NEAR(session.belief().sum(), 1.0, 1e-9);
    }
    EXPECT_GT(plans, 3) << to_string(kind);
  }
}

// A map stored without dense tables (large floors) computes distance rows on
// demand; the selectors that reconstruct routes one by one must then decide
// exactly as with the tables. (The full selector walks a route tree instead,
// which may pick another of two equally long routes: search_selector_test.cpp.)
TEST_F(SearchSessionTest, DecidesTheSameWithoutDenseDistanceTables) {
  CompiledMap on_demand = map_;
  on_demand.robot_distance_m.clear();
  on_demand.human_distance_m.clear();
  ASSERT_FALSE(on_demand.has_dense_distances());
  for (SelectorKind kind : kAllKinds) {
    if (kind == SelectorKind::kFull) continue;
    SearchSession dense = SearchSession::create(map_, with(kind));
    SearchSession rows = SearchSession::create(on_demand, with(kind));
    RobotPose pose{10.5, 4.5, 1.5707963267948966};
    Decision a = dense.step(at(pose, 0.0));
    Decision b = rows.step(at(pose, 0.0));
    for (int step = 1; step <= 60; ++step) {
      ASSERT_EQ(a.target_node, b.target_node) << to_string(kind) << " step " << step;
      ASSERT_EQ(a.route, b.route) << to_string(kind) << " step " << step;
      ASSERT_TRUE(same_belief(dense.belief(), rows.belief())) << to_string(kind) << " step " << step;
      const bool rotating = a.rotating();
      pose = rotating ? pose : drive_toward(pose, a, step_m());
      a = dense.step(at(pose, step * dt(), rotating));
      b = rows.step(at(pose, step * dt(), rotating));
    }
  }
  EXPECT_GT(on_demand.robot_rows.rows_computed(), 0U);
}

// A robot whose cell lies nearest to the slit node (reached only over
// human-only edges) plans from the nearest node it can drive from. Planned
// from the slit node, nothing would be reachable and the new search would
// turn in place for good (it did on a real floor, after a hand-off).
TEST_F(SearchSessionTest, ARobotNearAPeopleOnlyNodePlansFromTheNearestDrivableNode) {
  const RobotPose pose{3.0, 4.5, 0.0};
  ASSERT_TRUE(slit_node(map_.node_at(pose.x_m, pose.y_m)));
  for (SelectorKind kind : {SelectorKind::kFull, SelectorKind::kLimited}) {
    SearchSession session = SearchSession::create(map_, with(kind));
    const Decision d = session.step(at(pose, 0.0));
    EXPECT_EQ(d.robot_node, NodeId(18)) << to_string(kind);  // (1.5, 4.5), 1.5 m away
    EXPECT_EQ(d.kind, DecisionKind::kMove) << to_string(kind);
    ASSERT_FALSE(d.route.empty());
    EXPECT_FALSE(slit_node(d.target_node));
    EXPECT_TRUE(std::isfinite(map_.robot_distance(NodeId(18), d.target_node)));
  }
}

TEST_F(SearchSessionTest, KeepsThePlanWhileTheRobotDoesNotMove) {
  SearchSession session = SearchSession::create(map_, with(SelectorKind::kLimited));
  const RobotPose pose{1.5, 1.5, 0.0};
  const Decision first = session.step(at(pose, 0.0));
  ASSERT_FALSE(first.route.empty());
  const search::Belief before = session.belief();
  for (int step = 1; step <= 20; ++step) {
    const Decision d = session.step(at(pose, step * dt()));
    EXPECT_FALSE(d.new_plan);
    EXPECT_EQ(d.target_node, first.target_node);
    EXPECT_EQ(d.route, first.route);
  }
  EXPECT_FALSE(same_belief(before, session.belief()));  // the belief still evolves
}

TEST_F(SearchSessionTest, RotationLastsRotationStepsUpdatesWhileTheRobotRotates) {
  SearchSession session = SearchSession::create(map_, with(SelectorKind::kGreedy));
  ASSERT_EQ(session.rotation_steps(), 4);  // ceil(6 s / 1.5 s)
  // Standing on destination a: greedy selects it at distance 0 and rotates there.
  const RobotPose pose{1.5, 1.5, 0.0};
  Decision d = session.step(at(pose, 0.0));
  ASSERT_TRUE(d.rotating());
  EXPECT_EQ(d.target_node, NodeId(0));
  EXPECT_TRUE(d.route.empty());
  int step = 0;
  // A robot that does not rotate is asked again, and the rotation does not progress.
  for (int i = 0; i < 3; ++i) {
    d = session.step(at(pose, ++step * dt(), false));
    EXPECT_TRUE(d.rotating());
  }
  int rotate_decisions = 1;  // the one the rotation starts with
  while (true) {
    d = session.step(at(pose, ++step * dt(), true));
    if (!d.rotating()) break;
    ++rotate_decisions;
    ASSERT_LT(rotate_decisions, 10);
  }
  EXPECT_EQ(rotate_decisions, session.rotation_steps());
  EXPECT_TRUE(d.new_plan);
  EXPECT_NE(d.target_node, NodeId(0));
  EXPECT_FALSE(d.route.empty());
}

TEST_F(SearchSessionTest, ADetectionEndsTheSession) {
  SearchSession session = SearchSession::create(map_, with(SelectorKind::kFull));
  RobotPose pose{1.5, 1.5, 0.0};
  Decision d = session.step(at(pose, 0.0));
  pose = drive_toward(pose, d, step_m());
  d = session.step(at(pose, dt()));
  EXPECT_FALSE(d.finished);
  const search::Belief before = session.belief();
  Observation seen = at(pose, 2 * dt());
  seen.person = Point2{4.0, 1.5};
  d = session.step(seen);
  EXPECT_TRUE(d.finished);
  EXPECT_FALSE(d.rotating());
  ASSERT_TRUE(d.person_position.has_value());
  EXPECT_EQ(d.person_position->x_m, 4.0);
  EXPECT_TRUE(session.finished());
  EXPECT_TRUE(same_belief(before, session.belief()));  // no negative update on a detection
  // Later updates change nothing.
  const Decision later = session.step(at(RobotPose{9.0, 1.5, 0.0}, 10 * dt()));
  EXPECT_TRUE(later.finished);
  EXPECT_EQ(later.target_node, d.target_node);
  EXPECT_TRUE(same_belief(before, session.belief()));
  EXPECT_EQ(drive_toward(pose, later, 5.0).x_m, pose.x_m);  // nothing moves once finished
}

TEST_F(SearchSessionTest, BeliefFollowsTheElapsedStepsAndTheCompiledView) {
  SearchSession session = SearchSession::create(map_, with(SelectorKind::kOneStep));
  const search::PersonHmm& hmm = session.hmm();
  const RobotPose pose{1.5, 1.5, 0.0};
  // Default view: the compiled O_k of the robot's node, in range and cone, no obstacles.
  session.step(at(pose, 0.0));
  const std::vector<NodeId> view = sim::nodes_in_view(pose, {}, map_, sim::ViewMode::kCone);
  ASSERT_FALSE(view.empty());
  search::Belief expected = hmm.observe_negative(hmm.initial_belief(), view, pose.position()).belief;
  EXPECT_TRUE(same_belief(session.belief(), expected));
  // Three steps later (one late call): three predictions, then the observation.
  Observation o = at(pose, 3 * dt() + 0.1);
  o.observed_nodes = std::vector<NodeId>{};
  session.step(o);
  for (int i = 0; i < 3; ++i) expected = hmm.predict(expected);
  EXPECT_TRUE(same_belief(session.belief(), expected));
  EXPECT_EQ(session.last_decision().step, 3);
  // A rotating report looks all around: O_k within range.
  Observation r = at(pose, 4 * dt(), true);
  session.step(r);
  expected = hmm.predict(expected);
  expected =
      hmm.observe_negative(expected, sim::nodes_in_view(pose, {}, map_, sim::ViewMode::kFullRotation), pose.position())
          .belief;
  EXPECT_TRUE(same_belief(session.belief(), expected));
}

TEST_F(SearchSessionTest, CreateRejectsWhatCannotWork) {
  EXPECT_THROW(SearchSession::create(CompiledMap{}, with(SelectorKind::kGreedy)), std::invalid_argument);
  CompiledMap no_adjacency = map_;
  no_adjacency.adjacency.clear();
  EXPECT_THROW(SearchSession::create(no_adjacency, with(SelectorKind::kGreedy)), std::invalid_argument);
  CompiledMap bad_person = map_;
  bad_person.person.paths[0].from = 17;  // no such destination
  try {
    SearchSession::create(bad_person, with(SelectorKind::kFull));
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("person model"), std::string::npos) << e.what();
  }
  SearchSessionOptions bad;
  bad.arrival_tolerance_m = 0.0;
  EXPECT_THROW(SearchSession::create(map_, with(SelectorKind::kGreedy, bad)), std::invalid_argument);
}

// A session started from a fine belief tracks the finer chain: its node
// belief is the lumping of the fine one, predicted and observed in fine
// states, and the selectors plan on it.
TEST_F(SearchSessionTest, AFineBeliefIsTrackedInFineStates) {
  const PersonHmm hmm = PersonHmm::build(map_, map_.person);
  const FineChain& chain = hmm.fine_chain();
  const int start = chain.walking_state(0, 2);
  ASSERT_GE(start, 0);
  FineBelief fine = 0.05 * chain.stationary();
  fine[start] += 0.95;
  SearchSessionOptions options;
  options.initial_fine_belief = fine;
  SearchSession session = SearchSession::create(map_, hmm, with(SelectorKind::kFull, options));
  ASSERT_NE(session.fine_belief(), nullptr);
  const RobotPose pose{10.5, 7.5, 0.0};
  Observation o = at(pose, 0.0);
  o.observed_nodes = std::vector<NodeId>{NodeId(10)};
  const Decision d = session.step(o);
  EXPECT_EQ(d.kind, DecisionKind::kMove);
  FineBelief expected = chain.observe_negative(fine, {NodeId(10)}, pose.position());
  o = at(pose, 2 * dt());
  o.observed_nodes = std::vector<NodeId>{NodeId(11)};
  session.step(o);
  FineBelief next;
  for (int i = 0; i < 2; ++i) {
    chain.predict_into(expected, next);
    expected = next;
  }
  expected = chain.observe_negative(expected, {NodeId(11)}, pose.position());
  ASSERT_NE(session.fine_belief(), nullptr);
  EXPECT_LT((*session.fine_belief() - expected).cwiseAbs().maxCoeff(), 1e-15);
  Belief lumped;
  chain.lump_into(expected, lumped);
  EXPECT_LT((session.belief() - lumped).cwiseAbs().maxCoeff(), 1e-15);
  // A node-belief session has none.
  EXPECT_EQ(SearchSession::create(map_, with(SelectorKind::kGreedy)).fine_belief(), nullptr);
}

TEST_F(SearchSessionTest, CreateRejectsABadFineBelief) {
  const PersonHmm hmm = PersonHmm::build(map_, map_.person);
  SearchSessionOptions wrong_size;
  wrong_size.initial_fine_belief = FineBelief::Ones(3);
  EXPECT_THROW(SearchSession::create(map_, hmm, with(SelectorKind::kFull, wrong_size)), std::invalid_argument);
  SearchSessionOptions negative;
  negative.initial_fine_belief = -hmm.fine_chain().stationary();
  EXPECT_THROW(SearchSession::create(map_, hmm, with(SelectorKind::kFull, negative)), std::invalid_argument);
  SearchSessionOptions both;
  both.initial_fine_belief = hmm.fine_chain().stationary();
  both.initial_belief = hmm.initial_belief();
  EXPECT_THROW(SearchSession::create(map_, hmm, with(SelectorKind::kFull, both)), std::invalid_argument);
}

TEST_F(SearchSessionTest, UpdateRejectsBadReportsAndSurvivesAMove) {
  SearchSession a = SearchSession::create(map_, with(SelectorKind::kLimited));
  const RobotPose pose{1.5, 1.5, 0.0};
  a.step(at(pose, 3.0));
  EXPECT_THROW(a.step(at(pose, 1.5)), std::invalid_argument);  // time went backwards
  EXPECT_THROW(a.step(at(RobotPose{std::nan(""), 1.5, 0.0}, 4.5)), std::invalid_argument);
  SearchSession b = std::move(a);
  const Decision d = b.step(at(pose, 4.5));
  EXPECT_TRUE(d.target_node.valid());
  EXPECT_EQ(b.kind(), SelectorKind::kLimited);
  EXPECT_DOUBLE_EQ(b.step_seconds(), 1.5);
  // A pose off the graph's cells still gets a plan from the nearest node.
  SearchSession c = SearchSession::create(map_, with(SelectorKind::kGreedy));
  const Decision off = c.step(at(RobotPose{-3.0, 1.5, 0.0}, 0.0));
  EXPECT_EQ(off.robot_node, NodeId(0));
  EXPECT_TRUE(off.target_node.valid());
}

// Drives `session` from `pose` for `steps` steps the way a robot would
// (along decision.path at the robot's speed); returns every decision.
std::vector<Decision> drive(SearchSession& session, RobotPose pose, int steps, double dt, double step_m) {
  std::vector<Decision> out;
  bool rotated = false;
  for (int k = 0; k < steps; ++k) {
    Observation o;
    o.pose = pose;
    o.elapsed_s = k * dt;
    o.rotated_last_step = rotated;
    out.push_back(session.step(o));
    rotated = out.back().rotating();
    pose = drive_toward(pose, out.back(), step_m);
  }
  return out;
}

TEST_F(SearchSessionTest, PathStartsAtTheRobot) {
  SearchSession session = SearchSession::create(map_, with(SelectorKind::kFull));
  RobotPose pose{2.0, 1.4, 0.0};
  for (int k = 0; k < 30; ++k) {
    const Decision d = session.step(at(pose, k * dt()));
    if (d.moving()) {
      ASSERT_GE(d.path.size(), 2u);
      EXPECT_EQ(d.path.front().x_m, pose.x_m) << "step " << k;
      EXPECT_EQ(d.path.front().y_m, pose.y_m) << "step " << k;
    } else {
      EXPECT_TRUE(d.path.empty());
    }
    pose = drive_toward(pose, d, step_m());
  }
}

TEST_F(SearchSessionTest, ResetStartsAfresh) {
  for (SelectorKind kind : kAllKinds) {
    if (kind == SelectorKind::kPomcp) continue;
    SearchSession fresh = SearchSession::create(map_, with(kind));
    SearchSession reused = SearchSession::create(map_, with(kind));
    drive(reused, RobotPose{9.0, 7.5, 3.0}, 12, dt(), step_m());
    reused.reset();
    EXPECT_FALSE(reused.finished());
    EXPECT_TRUE(same_belief(reused.belief(), fresh.belief()));
    const std::vector<Decision> a = drive(fresh, RobotPose{1.5, 1.5, 0.0}, 20, dt(), step_m());
    const std::vector<Decision> b = drive(reused, RobotPose{1.5, 1.5, 0.0}, 20, dt(), step_m());
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a[k].kind, b[k].kind) << to_string(kind) << " step " << k;
      ASSERT_EQ(a[k].target_node, b[k].target_node) << to_string(kind) << " step " << k;
      ASSERT_EQ(a[k].route, b[k].route) << to_string(kind) << " step " << k;
    }
  }
}

TEST_F(SearchSessionTest, GivesUpAtMaxDuration) {
  SearchSessionOptions options = with(SelectorKind::kLimited);
  options.max_duration_s = 4 * dt();
  SearchSession session = SearchSession::create(map_, options);
  const RobotPose pose{1.5, 1.5, 0.0};
  for (int k = 0; k < 4; ++k) EXPECT_FALSE(session.step(at(pose, k * dt())).finished);
  const Decision d = session.step(at(pose, 4 * dt()));
  EXPECT_TRUE(d.finished);
  EXPECT_EQ(d.reason, GiveUpReason::kTimeLimit);
  EXPECT_EQ(d.kind, DecisionKind::kWait);
  EXPECT_TRUE(d.path.empty());
  EXPECT_TRUE(session.finished());
  EXPECT_EQ(session.step(at(pose, 5 * dt())).reason, GiveUpReason::kTimeLimit) << "stays given up";
  session.reset();
  EXPECT_FALSE(session.step(at(pose, 0.0)).finished) << "a reset session searches again";
  options.max_duration_s = 0.0;
  EXPECT_THROW(SearchSession::create(map_, options), SessionError);
}

TEST_F(SearchSessionTest, BadObservationsAreSessionErrorsNamingTheField) {
  SearchSession session = SearchSession::create(map_, with(SelectorKind::kGreedy));
  const RobotPose pose{1.5, 1.5, 0.0};
  session.step(at(pose, 3.0));
  try {
    session.step(at(pose, 1.5));
    ADD_FAILURE() << "time ran backwards";
  } catch (const SessionError& e) {
    EXPECT_EQ(e.session(), "SearchSession");
    EXPECT_EQ(e.field(), "observation.elapsed_s");
  }
  Observation off = at(pose, 4.5);
  off.person = Point2{100.0, 1.5};
  EXPECT_THROW(session.step(off), SessionError) << "a person outside the map";
  EXPECT_FALSE(session.finished()) << "a refused observation changes nothing";
}

TEST_F(SearchSessionTest, LoadKeepsItsOwnMap) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("search_session_load_" + std::to_string(::getpid()) + ".fsm");
  CompiledMap saved = map_;
  saved.visibility_polygons.assign(saved.node_count(), {});  // the file format holds one per node
  save_artifact(saved, path.string());
  SearchSession loaded = SearchSession::load(path.string(), with(SelectorKind::kLimited));
  std::filesystem::remove(path);
  SearchSession created = SearchSession::create(map_, with(SelectorKind::kLimited));
  EXPECT_EQ(loaded.map().node_count(), map_.node_count());
  const std::vector<Decision> a = drive(loaded, RobotPose{1.5, 1.5, 0.0}, 10, dt(), step_m());
  const std::vector<Decision> b = drive(created, RobotPose{1.5, 1.5, 0.0}, 10, dt(), step_m());
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k].target_node, b[k].target_node) << "step " << k;
  EXPECT_THROW(SearchSession::load("/nonexistent/map.fsm"), ArtifactError);
}

}  // namespace
}  // namespace foresight::search

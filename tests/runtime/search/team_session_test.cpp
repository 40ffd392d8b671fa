#include "foresight/runtime/search/team_session.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "foresight/runtime/core/session_error.hpp"
#include "foresight/runtime/search/search_episode.hpp"
#include "foresight/runtime/search/search_session.hpp"
#include "foresight/runtime/search/team_episode.hpp"
#include "runtime/search/search_test_map.hpp"

namespace foresight::search {
namespace {

using test::loop_map;
using test::same_belief;

Observation at(const RobotPose& pose, double elapsed_s, std::vector<NodeId> seen, bool rotating = false) {
  Observation o;
  o.pose = pose;
  o.elapsed_s = elapsed_s;
  o.rotated_last_step = rotating;
  o.observed_nodes = std::move(seen);
  return o;
}

RobotPose at_node(const CompiledMap& map, int node) {
  const Point2 p = map.nodes[static_cast<std::size_t>(node)].position;
  return RobotPose{p.x_m, p.y_m, 0.0};
}

TeamSessionOptions team(TeamMethod method, int robots, SelectorKind selector = SelectorKind::kLimited) {
  TeamSessionOptions o;
  o.method = method;
  o.robots = robots;
  o.selector = selector;
  o.arrival_tolerance_m = 1e-6;
  return o;
}

// With one robot, every method is SearchSession: the same decisions and the
// same belief at every step of a simulated search.
TEST(TeamSessionTest, OneRobotDecidesAsASearchSession) {
  const CompiledMap map = loop_map(4.0, 0.5, 0.7);  // long searches
  const PersonHmm hmm = PersonHmm::build(map, map.person);
  const double step_m = map.parameters.robot.speed_mps * step_seconds(map.parameters);
  std::int64_t steps_compared = 0;
  for (const TeamMethod method : all_team_methods()) {
    for (const SelectorKind kind : {SelectorKind::kLimited, SelectorKind::kFull}) {
      for (std::uint64_t seed = 0; seed < 3; ++seed) {
        SearchSessionOptions single;
        single.selector = kind;
        single.arrival_tolerance_m = 1e-6;
        SearchSession one = SearchSession::create(map, hmm, single);
        TeamSession both = TeamSession::create(map, hmm, team(method, 1, kind));
        sim::World world(map, map.person, seed, episode_world_options(map, hmm, seed));
        RobotPose pose = episode_robot_start(map, seed);
        Decision d;
        for (int step = 0; step < 400; ++step) {
          if (step > 0) {
            world.step();
            pose = drive_toward(pose, d, step_m);
          }
          const bool rotating = step > 0 && d.rotating();
          const sim::ViewMode mode = rotating ? sim::ViewMode::kFullRotation : sim::ViewMode::kCone;
          Observation o = at(pose, world.time_s(), world.nodes_in_view(pose, mode), rotating);
          if (world.detect_person(pose, mode) == sim::Detection::kSeen) o.person = world.person().position();
          d = one.step(o);
          const std::vector<Decision> t = both.step({o});
          const std::string where = std::string(to_string(method)) + " " + to_string(kind) + " seed " +
                                    std::to_string(seed) + " step " + std::to_string(step);
          ASSERT_EQ(t.size(), 1u);
          ASSERT_EQ(t[0].kind, d.kind) << where;
          ASSERT_EQ(t[0].target_node, d.target_node) << where;
          ASSERT_EQ(t[0].route, d.route) << where;
          ASSERT_EQ(t[0].finished, d.finished) << where;
          ASSERT_TRUE(same_belief(both.belief(), one.belief())) << where;
          ++steps_compared;
          if (d.finished) break;
        }
      }
    }
  }
  EXPECT_GT(steps_compared, 300);
}

// Every robot's negative observation updates the shared belief (Eq. 32 once,
// then Eq. 33 per robot); an independent robot's belief sees its own view only.
TEST(TeamSessionTest, TwoRobotsViewsUpdateTheSharedBelief) {
  const CompiledMap map = loop_map();
  const PersonHmm hmm = PersonHmm::build(map, map.person);
  const RobotPose a = at_node(map, 0), b = at_node(map, 10);
  const std::vector<NodeId> seen_a = {NodeId(0), NodeId(1), NodeId(2)}, seen_b = {NodeId(10), NodeId(11)};
  const double dt = step_seconds(map.parameters);

  Belief expected = hmm.initial_belief();
  TeamSession shared = TeamSession::create(map, hmm, team(TeamMethod::kShared, 2));
  TeamSession independent = TeamSession::create(map, hmm, team(TeamMethod::kIndependent, 2));
  for (int step = 0; step < 3; ++step) {
    const std::vector<Observation> obs = {at(a, step * dt, seen_a), at(b, step * dt, seen_b)};
    shared.step(obs);
    independent.step(obs);
    if (step > 0) expected = hmm.predict(expected);
    expected = hmm.observe_negative(expected, seen_a, a.position()).belief;
    expected = hmm.observe_negative(expected, seen_b, b.position()).belief;
  }
  EXPECT_LT((shared.belief() - expected).cwiseAbs().maxCoeff(), 1e-12);
  // Both robots' views lowered the belief there.
  EXPECT_LT(shared.belief()[0], hmm.initial_belief()[0]);
  EXPECT_LT(shared.belief()[10], hmm.initial_belief()[10]);
  // Independent: robot 0 never looked at node 10, robot 1 never at node 0.
  EXPECT_GT(independent.belief(0)[10], shared.belief()[10]);
  EXPECT_GT(independent.belief(1)[0], shared.belief()[0]);
  EXPECT_LT(independent.belief(0)[0], independent.belief(1)[0]);
}

TEST(TeamSessionTest, RobotsJoinAndLeave) {
  const CompiledMap map = loop_map();
  const double dt = step_seconds(map.parameters);
  TeamSession s = TeamSession::create(map, team(TeamMethod::kCoordinated, 2));
  EXPECT_EQ(s.robots(), (std::vector<TeamRobotId>{0, 1}));
  std::vector<Decision> d = s.step({at(at_node(map, 0), 0.0, {}), at(at_node(map, 6), 0.0, {})});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_TRUE(d[0].new_plan && d[1].new_plan);

  const TeamRobotId third = s.add_robot();
  EXPECT_EQ(third, 2);
  EXPECT_THROW(s.step({at(at_node(map, 0), dt, {}), at(at_node(map, 6), dt, {})}), SessionError);
  d = s.step({at(at_node(map, 0), dt, {}), at(at_node(map, 6), dt, {}), at(at_node(map, 13), dt, {})});
  ASSERT_EQ(d.size(), 3u);
  EXPECT_TRUE(d[2].new_plan);  // the newcomer plans at once
  EXPECT_FALSE(d[0].new_plan);

  s.remove_robot(0);
  EXPECT_EQ(s.robots(), (std::vector<TeamRobotId>{1, 2}));
  EXPECT_THROW(s.remove_robot(0), SessionError);
  EXPECT_THROW(s.belief(0), SessionError);
  d = s.step({at(at_node(map, 6), 2 * dt, {}), at(at_node(map, 13), 2 * dt, {})});
  EXPECT_EQ(d.size(), 2u);
  EXPECT_EQ(s.add_robot(), 3);  // ids are not reused

  // A detection by one robot ends the search for all.
  Observation seen = at(at_node(map, 6), 3 * dt, {});
  seen.person = map.nodes[7].position;
  d = s.step({at(at_node(map, 6), 3 * dt, {}), seen, at(at_node(map, 0), 3 * dt, {})});
  for (const Decision& x : d) EXPECT_TRUE(x.finished);
  EXPECT_TRUE(s.finished());
}

// Two separated belief peaks, both robots at the same node: sharing the
// belief sends both to the larger peak, coordination one to each.
TEST(TeamSessionTest, CoordinationSplitsTwoRobotsOverTwoPeaks) {
  const CompiledMap map = loop_map(3.0);
  const auto n = static_cast<Eigen::Index>(map.node_count());
  TransitionMatrix still(n, n);
  still.setIdentity();  // the person stays put: the peaks stay where they are
  Belief peaks = Belief::Constant(n, 1e-4);
  peaks[0] = 0.6;    // corner a (1.5, 1.5)
  peaks[10] = 0.45;  // corner c (10.5, 7.5), the opposite corner
  peaks /= peaks.sum();
  std::vector<Point2> positions;
  for (const GraphNode& node : map.nodes) positions.push_back(node.position);
  const PersonHmm hmm =
      PersonHmm::from_transition(still, peaks, positions, map.parameters.sensor, map.parameters.robot.range_m);
  const auto covers = [&](NodeId goal, int node) {
    const std::vector<NodeId>& o = map.visible_nodes[goal.index()];
    return std::find(o.begin(), o.end(), NodeId(node)) != o.end();
  };
  const RobotPose start = at_node(map, 5);
  for (const TeamMethod method : {TeamMethod::kCoordinated, TeamMethod::kShared}) {
    TeamSession s = TeamSession::create(map, hmm, team(method, 2));
    const std::vector<Decision> d = s.step({at(start, 0.0, {}), at(start, 0.0, {})});
    ASSERT_EQ(d.size(), 2u);
    EXPECT_TRUE(covers(d[0].target_node, 0)) << to_string(method);
    if (method == TeamMethod::kCoordinated) {
      EXPECT_NE(d[0].target_node, d[1].target_node);
      EXPECT_TRUE(covers(d[1].target_node, 10));
      EXPECT_FALSE(covers(d[1].target_node, 0));
    } else {
      EXPECT_EQ(d[0].target_node, d[1].target_node);
    }
  }
}

TEST(TeamSessionTest, BadInputIsASessionErrorNamingTheField) {
  const CompiledMap map = loop_map();
  const auto message = [&](auto&& f) {
    try {
      f();
    } catch (const SessionError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string robots = message([&] { TeamSession::create(map, team(TeamMethod::kShared, -1)); });
  EXPECT_NE(robots.find("TeamSession"), std::string::npos) << robots;
  EXPECT_NE(robots.find("options.robots"), std::string::npos) << robots;
  EXPECT_NE(robots.find("-1"), std::string::npos) << robots;
  TeamSession s = TeamSession::create(map, team(TeamMethod::kShared, 2));
  const std::string steps = message([&] { s.step({at(at_node(map, 0), 0.0, {}), at(at_node(map, 6), 10.0, {})}); });
  EXPECT_NE(steps.find("observations[1].elapsed_s"), std::string::npos) << steps;
  EXPECT_THROW(team_method_from_string("together"), std::invalid_argument);
  EXPECT_EQ(team_method_from_string("independent"), TeamMethod::kIndependent);
}

// The simulated team: same seed, same result; a detection ends it.
TEST(TeamEpisodeTest, IsDeterministicAndStartsRobotZeroWhereOneRobotStarts) {
  const CompiledMap map = loop_map(4.0, 0.5, 0.7);
  const PersonHmm hmm = PersonHmm::build(map, map.person);
  const std::vector<sim::RobotPose> starts = team_robot_starts(map, 7, 3);
  ASSERT_EQ(starts.size(), 3u);
  EXPECT_EQ(starts[0].x_m, episode_robot_start(map, 7).x_m);
  EXPECT_EQ(starts[0].y_m, episode_robot_start(map, 7).y_m);
  for (const TeamMethod method : all_team_methods()) {
    const TeamEpisodeResult a = run_team_episode(map, hmm, method, SelectorKind::kLimited, 2, 7);
    const TeamEpisodeResult b = run_team_episode(map, hmm, method, SelectorKind::kLimited, 2, 7);
    EXPECT_EQ(a.search_time_s, b.search_time_s);
    EXPECT_EQ(a.robot_path_m, b.robot_path_m);
    EXPECT_TRUE(a.found);
    EXPECT_GE(a.found_by, 0);
  }
  EXPECT_THROW(run_team_episode(map, hmm, TeamMethod::kShared, SelectorKind::kLimited, 0, 7), std::invalid_argument);
  // One robot: the team loop is the one-robot episode (find-bench's baseline).
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const EpisodeResult one = run_search_episode(map, hmm, SelectorKind::kLimited, seed);
    const TeamEpisodeResult t = run_team_episode(map, hmm, TeamMethod::kCoordinated, SelectorKind::kLimited, 1, seed);
    EXPECT_EQ(t.search_time_s, one.search_time_s) << seed;
    EXPECT_EQ(t.steps, one.steps) << seed;
  }
}

}  // namespace
}  // namespace foresight::search

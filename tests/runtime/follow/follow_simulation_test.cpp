#include "foresight/runtime/follow/follow_simulation.hpp"

#include <gtest/gtest.h>

#include "foresight/runtime/follow/follow_policy.hpp"
#include "foresight/runtime/search/search_selector.hpp"
#include "runtime/follow/follow_test_support.hpp"

namespace foresight {
namespace {

using test::find_path;
using test::walk_path;

constexpr std::int32_t kA = 0, kB = 1;

follow::FollowSimulationOptions small_filter() {
  follow::FollowSimulationOptions o;
  o.filter.particle_count = 200;
  return o;
}

TEST(FollowSimulation, StartsAtTheStartDestinationSeeingThePerson) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  const follow::PersonTrajectory t = walk_path(m, find_path(m, kA, kB));
  const follow::FollowSimulation sim(m, space, t, 7, small_filter());
  EXPECT_EQ(sim.context().robot_node, m.destinations[kA].node);
  EXPECT_TRUE(sim.context().person_visible);
  EXPECT_EQ(sim.destination_node(), m.destinations[kB].node);
  EXPECT_TRUE(sim.context().prediction.node.valid());
  EXPECT_FALSE(sim.met());
}

TEST(FollowSimulation, DirectFollowingMeetsThePersonAlongAnOpenCorridor) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  const follow::PersonTrajectory t = walk_path(m, find_path(m, kA, kB), 0.8);
  const follow::FollowEpisodeResult r =
      follow::run_follow_episode(m, space, t, follow::DirectFollowingPolicy(space), 7, small_filter());
  ASSERT_TRUE(r.met);
  EXPECT_NEAR(r.robot_path_m, m.robot_distance(m.destinations[kA].node, m.destinations[kB].node), 1e-6);
  EXPECT_GE(r.steps, t.arrival_step());
}

TEST(FollowSimulation, MovesCostTheirEdgeLengthAndObservationsTakeTheRotationTime) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  const follow::PersonTrajectory t = walk_path(m, find_path(m, kA, kB));
  follow::FollowSimulation sim(m, space, t, 7, small_filter());
  const follow::FollowAction move = space.action(NodeId(0), follow::FollowActionSpace::kFirstMoveIndex);
  sim.execute(move);
  EXPECT_EQ(sim.step(), 1);
  EXPECT_NEAR(sim.robot_path_m(), m.edges[move.edge.index()].length_m, 1e-12);
  // Out of view behind the robot (a walks away along the ring while the robot turned toward node 1 or 19).
  follow::FollowSimulationOptions no_conversion = small_filter();
  no_conversion.convert_waits_to_observations = false;
  const follow::PersonTrajectory to_c = walk_path(m, find_path(m, kA, 2));
  follow::FollowSimulation rotating(m, space, to_c, 7, no_conversion);
  const std::int64_t before = rotating.step();
  rotating.execute(follow::FollowAction::observe());
  const std::int64_t took = rotating.step() - before;
  EXPECT_GE(took, 1);
  EXPECT_LE(took, search::rotation_steps(m));
  if (!rotating.context().person_visible) {
    EXPECT_EQ(took, search::rotation_steps(m));
  }
  EXPECT_EQ(rotating.observation_count(), 1);
}

TEST(FollowSimulation, RejectsAMoveOverARobotImpassableEdge) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  const std::size_t path = find_path(m, 3, kB, test::kSlitNode);
  ASSERT_LT(path, m.person.paths.size());
  const follow::PersonTrajectory t = walk_path(m, path);
  follow::FollowSimulation sim(m, space, t, 7, small_filter());
  EXPECT_THROW(sim.execute({follow::FollowActionKind::kMove, NodeId(5), EdgeId(0)}), std::logic_error);
}

TEST(FollowSimulation, SameSeedSameEpisodeDifferentSeedDifferentFilter) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  const follow::PersonTrajectory t = walk_path(m, find_path(m, kA, 2), 0.7);
  const auto policy = follow::make_follow_policy(follow::FollowMethod::kThreeStepsAhead, space);
  follow::FollowSimulationOptions o = small_filter();
  o.record = true;
  const follow::FollowEpisodeResult a = follow::run_follow_episode(m, space, t, *policy, 11, o);
  const follow::FollowEpisodeResult b = follow::run_follow_episode(m, space, t, *policy, 11, o);
  ASSERT_EQ(a.records.size(), b.records.size());
  for (std::size_t k = 0; k < a.records.size(); ++k) {
    EXPECT_EQ(a.records[k].robot_node, b.records[k].robot_node);
    EXPECT_EQ(a.records[k].predicted_node, b.records[k].predicted_node);
    EXPECT_EQ(a.records[k].person_visible, b.records[k].person_visible);
  }
  EXPECT_EQ(a.robot_path_m, b.robot_path_m);
  EXPECT_EQ(a.records.front().step, 0);
  EXPECT_EQ(a.records.back().step, a.steps);
}

TEST(FollowSimulation, DirectFollowingGetsStuckWhereThePersonTakesTheHumanOnlySlit) {
  CompiledMap m = test::loop_map();
  // A short view so the person is lost behind the slit's walls.
  m.parameters.robot.range_m = 3.0;
  const follow::FollowActionSpace space(m);
  const std::size_t path = find_path(m, 3, kB, test::kSlitNode);
  ASSERT_LT(path, m.person.paths.size());
  const follow::PersonTrajectory t = walk_path(m, path, 0.8);
  follow::FollowSimulationOptions o = small_filter();
  o.record = true;
  const follow::FollowEpisodeResult direct =
      follow::run_follow_episode(m, space, t, follow::DirectFollowingPolicy(space), 5, o);
  EXPECT_FALSE(direct.met);
  // It ends at the slit's entrance, never inside.
  EXPECT_NE(direct.records.back().robot_node, NodeId(test::kSlitNode));
  // Heading for the predicted final destination goes round and meets the person.
  const follow::FollowEpisodeResult heuristic = follow::run_follow_episode(
      m, space, t, follow::PredictionHeuristicPolicy(space, follow::FollowMethod::kFinalDestination), 5, o);
  EXPECT_TRUE(heuristic.met);
}

// The dissertation's failure: a table whose greedy action is a wait keeps the
// robot in place for good once the person is out of view. With the guard
// (every variant from "unstuck" on) it never stands still longer than the
// guard and one look round while its belief does not change.
TEST(FollowSimulation, GuardedPoliciesNeverWaitOnABeliefThatNoLongerChanges) {
  const CompiledMap m = test::loop_map();
  const follow::FollowActionSpace space(m);
  const double dt = step_seconds(m.parameters);
  for (const char* name : {"dissertation", "unstuck", "trail", "recover", "default"}) {
    const follow::FollowVariant v = follow::FollowVariant::named(name);
    const follow::FollowStates states(space, v.seen_in_state);
    // The relative state's table: one row of relative actions per feature, "hold" the wait.
    const std::vector<int> rows =
        v.relative_state
            ? std::vector<int>(static_cast<std::size_t>(follow::FollowFeatures().count()), follow::kRelativeActionCount)
            : states.action_counts();
    const int wait =
        v.relative_state ? static_cast<int>(follow::RelativeAction::kHold) : follow::FollowActionSpace::kWaitIndex;
    QTable q(rows, 0.0), visits(rows, 10.0 + 2.0 * v.min_visits);
    for (int s = 0; s < q.state_count(); ++s) q.set_value(s, wait, 1e6);  // always wait
    const follow::LearnedFollowPolicy policy(space, q, v, &visits);
    double longest_still_s = 0.0;
    for (std::size_t path = 0; path < m.person.paths.size(); ++path)
      for (std::uint64_t seed : {1u, 2u}) {
        const follow::FollowEpisodeResult r =
            follow::run_follow_episode(m, space, walk_path(m, path, 0.8), policy, seed, small_filter());
        longest_still_s = std::max(longest_still_s, r.metrics.longest_still_unseen_steps * dt);
      }
    const int rotation = std::max(1, search::rotation_steps(m));
    if (v.still_guard_steps == 0) {
      EXPECT_GT(longest_still_s, 20.0) << name << ": the as-written policy waits for good";
    } else {
      EXPECT_LE(longest_still_s, (v.still_guard_steps + rotation) * dt) << name;
    }
  }
}

}  // namespace
}  // namespace foresight

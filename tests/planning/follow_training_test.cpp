#include "foresight/planning/follow_training.hpp"

#include <gtest/gtest.h>

#include "foresight/planning/follow_benchmark.hpp"
#include "foresight/planning/follow_trajectories.hpp"
#include "runtime/search_test_map.hpp"

namespace foresight {
namespace {

// Trajectories from a (destination 0) to b and c on the loop map.
std::vector<PersonTrajectory> trajectories_from_a(const CompiledMap& m) {
  FollowTrajectoryOptions o;
  for (std::size_t i = 0; i < m.person.paths.size(); ++i)
    if (m.person.paths[i].from == 0 && m.person.paths[i].to != 3) o.routes.push_back(static_cast<std::int32_t>(i));
  o.per_route = 10;
  o.seed = 2;
  return generate_follow_trajectories(m, o);
}

FollowTrainingOptions quick(int episodes, int threads) {
  FollowTrainingOptions o;
  o.sarsa.max_episodes = episodes;
  o.sarsa.seed = 9;
  o.simulation.filter.particle_count = 100;
  o.threads = threads;
  return o;
}

TEST(FollowTraining, LearnsToMeetThePersonAtTheirDestination) {
  const CompiledMap m = test::loop_map();
  const std::vector<PersonTrajectory> all = trajectories_from_a(m);
  NullProgress quiet;
  const FollowTrainingResult r = train_follow_policies(m, all, quick(1500, 1), quiet);
  ASSERT_EQ(r.tables.size(), 1u);
  EXPECT_EQ(r.tables[0].start_destination, "a");
  EXPECT_EQ(r.file.manifest.at("graph_fingerprint"), follow_graph_fingerprint(m));
  // The return grows: the last 10 % of the episodes beat the first 10 %.
  const auto& curve = r.tables[0].learning.curve;
  double first = 0.0, last = 0.0;
  for (std::size_t k = 0; k < 150; ++k) {
    first += curve[k].total_reward;
    last += curve[curve.size() - 1 - k].total_reward;
  }
  EXPECT_GT(last, first);
  // The greedy policy meets the person on training trajectories, which the
  // untrained table (all zero: always wait) never does.
  const FollowActionSpace space(m);
  const LearnedFollowPolicy policy(space, r.file.tables[0].table);
  const QTable untrained(space.action_counts(), 0.0);
  const LearnedFollowPolicy waiting(space, untrained);
  FollowSimulationOptions sim;
  sim.filter.particle_count = 100;
  int met = 0, met_untrained = 0;
  for (const PersonTrajectory& t : select_split(all, TrajectorySplit::kTrain)) {
    met += run_follow_episode(m, space, t, policy, 3, sim).met ? 1 : 0;
    met_untrained += run_follow_episode(m, space, t, waiting, 3, sim).met ? 1 : 0;
  }
  EXPECT_EQ(met_untrained, 0);
  EXPECT_GT(met, 0);
}

TEST(FollowTraining, TablesDoNotDependOnTheThreadCount) {
  const CompiledMap m = test::loop_map();
  std::vector<PersonTrajectory> all = trajectories_from_a(m);
  // A second start destination (c) so two tables train in parallel.
  FollowTrajectoryOptions o;
  for (std::size_t i = 0; i < m.person.paths.size(); ++i)
    if (m.person.paths[i].from == 2) o.routes.push_back(static_cast<std::int32_t>(i));
  o.per_route = 3;
  for (PersonTrajectory& t : generate_follow_trajectories(m, o)) all.push_back(std::move(t));
  NullProgress quiet;
  const FollowTrainingResult one = train_follow_policies(m, all, quick(200, 1), quiet);
  const FollowTrainingResult two = train_follow_policies(m, all, quick(200, 2), quiet);
  ASSERT_EQ(one.file.tables.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_TRUE(one.file.tables[i].table == two.file.tables[i].table);
}

TEST(FollowTraining, RejectsNoTrainingDataAndBadOptions) {
  const CompiledMap m = test::loop_map();
  std::vector<PersonTrajectory> test_only = select_split(trajectories_from_a(m), TrajectorySplit::kTest);
  NullProgress quiet;
  EXPECT_THROW(train_follow_policies(m, test_only, quick(10, 1), quiet), std::invalid_argument);
  FollowTrainingOptions bad = quick(10, 1);
  bad.r_max = -1.0;
  EXPECT_THROW(train_follow_policies(m, trajectories_from_a(m), bad, quiet), std::invalid_argument);
  bad = quick(10, 0);
  EXPECT_THROW(train_follow_policies(m, trajectories_from_a(m), bad, quiet), std::invalid_argument);
}

TEST(FollowBenchmark, PairedRunsAreIdenticalAtAnyThreadCount) {
  const CompiledMap m = test::loop_map();
  const std::vector<PersonTrajectory> all = trajectories_from_a(m);
  NullProgress quiet;
  const FollowTrainingResult trained = train_follow_policies(m, all, quick(200, 1), quiet);
  FollowBenchmarkOptions o;
  o.runs = 24;
  o.seed = 5;
  o.simulation.filter.particle_count = 100;
  const std::vector<PersonTrajectory> test = select_split(all, TrajectorySplit::kTest);
  o.threads = 1;
  const FollowBenchmarkResult a = run_follow_benchmark(m, test, &trained.file, o, quiet);
  o.threads = 2;
  const FollowBenchmarkResult b = run_follow_benchmark(m, test, &trained.file, o, quiet);
  ASSERT_EQ(a.methods.size(), 4u);
  for (std::size_t i = 0; i < a.methods.size(); ++i)
    for (std::size_t k = 0; k < a.methods[i].runs.size(); ++k) {
      EXPECT_EQ(a.methods[i].runs[k].robot_path_m, b.methods[i].runs[k].robot_path_m);
      EXPECT_EQ(a.methods[i].runs[k].met, b.methods[i].runs[k].met);
    }
  const std::vector<FollowMethodSummary> s = summarize_follow_benchmark(a);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[1].method, FollowMethod::kDirect);
  EXPECT_FALSE(s[1].path_reduction_vs_direct_pct.has_value());
  for (const FollowMethodSummary& m_s : s) {
    EXPECT_GE(m_s.failed_runs_pct, 0.0);
    EXPECT_LE(m_s.failed_runs_pct, 100.0);
  }
}

TEST(FollowBenchmark, RejectsMissingTablesAndBadOptions) {
  const CompiledMap m = test::loop_map();
  const std::vector<PersonTrajectory> test = select_split(trajectories_from_a(m), TrajectorySplit::kTest);
  NullProgress quiet;
  FollowBenchmarkOptions o;
  o.runs = 2;
  EXPECT_THROW(run_follow_benchmark(m, test, nullptr, o, quiet), std::invalid_argument);  // learned without tables
  o.methods = {FollowMethod::kDirect, FollowMethod::kDirect};
  EXPECT_THROW(run_follow_benchmark(m, test, nullptr, o, quiet), std::invalid_argument);
  o.methods = {FollowMethod::kDirect};
  o.runs = 0;
  EXPECT_THROW(run_follow_benchmark(m, test, nullptr, o, quiet), std::invalid_argument);
  o.runs = 2;
  EXPECT_THROW(run_follow_benchmark(m, {}, nullptr, o, quiet), std::invalid_argument);
}

}  // namespace
}  // namespace foresight

#include "foresight/planning/evaluation/follow_benchmark.hpp"

#include <gtest/gtest.h>

#include "foresight/planning/learning/follow_training.hpp"
#include "foresight/planning/learning/follow_trajectories.hpp"
#include "planning/learning/follow_training_fixtures.hpp"
#include "runtime/search/search_test_map.hpp"

namespace foresight {
namespace {

using test::quick;
using test::trajectories_from_a;

TEST(FollowBenchmark, PairedRunsAreIdenticalAtAnyThreadCount) {
  const CompiledMap m = test::loop_map();
  const std::vector<follow::PersonTrajectory> all = trajectories_from_a(m);
  NullProgress quiet;
  const FollowTrainingResult trained = train_follow_policies(m, all, quick(200, 1), quiet);
  FollowBenchmarkOptions o;
  o.runs = 24;
  o.seed = 5;
  o.simulation.filter.particle_count = 100;
  const std::vector<follow::PersonTrajectory> test = follow::select_split(all, follow::TrajectorySplit::kTest);
  o.threads = 1;
  const FollowBenchmarkResult a = run_follow_benchmark(m, test, &trained.file, o, quiet);
  o.threads = 2;
  const FollowBenchmarkResult b = run_follow_benchmark(m, test, &trained.file, o, quiet);
  ASSERT_EQ(a.methods.size(), 5u);  // learned, direct, the two heuristics, the oracle
  for (std::size_t i = 0; i < a.methods.size(); ++i)
    for (std::size_t k = 0; k < a.methods[i].runs.size(); ++k) {
      EXPECT_EQ(a.methods[i].runs[k].robot_path_m, b.methods[i].runs[k].robot_path_m);
      EXPECT_EQ(a.methods[i].runs[k].met, b.methods[i].runs[k].met);
    }
  const std::vector<FollowMethodSummary> s = summarize_follow_benchmark(a);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s[1].method, follow::FollowMethod::kDirect);
  EXPECT_FALSE(s[1].path_reduction_vs_direct_pct.has_value());
  // The oracle drives the shortest path to the true destination: it meets
  // the person in every run, by a path no longer than direct following's.
  EXPECT_EQ(s[4].method, follow::FollowMethod::kOracle);
  EXPECT_EQ(s[4].failed_runs_pct, 0.0);
  for (std::size_t k = 0; k < a.methods[4].runs.size(); ++k) {
    if (a.methods[1].runs[k].met) {
      EXPECT_LE(a.methods[4].runs[k].robot_path_m, a.methods[1].runs[k].robot_path_m + 1e-9) << "run " << k;
    }
  }
  for (const FollowMethodSummary& m_s : s) {
    EXPECT_GE(m_s.failed_runs_pct, 0.0);
    EXPECT_LE(m_s.failed_runs_pct, 100.0);
    if (m_s.method != follow::FollowMethod::kLearned) {
      EXPECT_EQ(m_s.overrides_pct, 0.0);
    }
  }
}

TEST(FollowBenchmark, RejectsMissingTablesAndBadOptions) {
  const CompiledMap m = test::loop_map();
  const std::vector<follow::PersonTrajectory> test =
      follow::select_split(trajectories_from_a(m), follow::TrajectorySplit::kTest);
  NullProgress quiet;
  FollowBenchmarkOptions o;
  o.runs = 2;
  EXPECT_THROW(run_follow_benchmark(m, test, nullptr, o, quiet), std::invalid_argument);  // learned without tables
  o.methods = {follow::FollowMethod::kDirect, follow::FollowMethod::kDirect};
  EXPECT_THROW(run_follow_benchmark(m, test, nullptr, o, quiet), std::invalid_argument);
  o.methods = {follow::FollowMethod::kDirect};
  o.runs = 0;
  EXPECT_THROW(run_follow_benchmark(m, test, nullptr, o, quiet), std::invalid_argument);
  o.runs = 2;
  EXPECT_THROW(run_follow_benchmark(m, {}, nullptr, o, quiet), std::invalid_argument);
}

}  // namespace
}  // namespace foresight

#include "foresight/planning/learning/follow_training.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "foresight/planning/learning/follow_trajectories.hpp"
#include "planning/learning/follow_training_fixtures.hpp"
#include "runtime/search/search_test_map.hpp"

namespace foresight {
namespace {

using test::quick;
using test::trajectories_from_a;

// The trajectories from a plus three per route from c: two start destinations.
std::vector<follow::PersonTrajectory> trajectories_from_a_and_c(const CompiledMap& m) {
  std::vector<follow::PersonTrajectory> all = trajectories_from_a(m);
  FollowTrajectoryOptions o;
  for (std::size_t i = 0; i < m.person.paths.size(); ++i)
    if (m.person.paths[i].from == 2) o.routes.push_back(static_cast<std::int32_t>(i));
  o.per_route = 3;
  for (follow::PersonTrajectory& t : generate_follow_trajectories(m, o)) all.push_back(std::move(t));
  return all;
}

TEST(FollowTraining, LearnsToMeetThePersonAtTheirDestination) {
  const CompiledMap m = test::loop_map();
  const std::vector<follow::PersonTrajectory> all = trajectories_from_a(m);
  NullProgress quiet;
  const FollowTrainingResult r = train_follow_policies(m, all, quick(1500, 1), quiet);
  ASSERT_EQ(r.tables.size(), 1u);
  EXPECT_EQ(r.tables[0].start_destination, "a");
  EXPECT_EQ(r.file.manifest.at("graph_fingerprint"), follow::follow_graph_fingerprint(m));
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
  const follow::FollowActionSpace space(m);
  const follow::LearnedFollowPolicy policy(space, r.file.tables[0].table);
  const QTable untrained(space.action_counts(), 0.0);
  const follow::LearnedFollowPolicy waiting(space, untrained);
  follow::FollowSimulationOptions sim;
  sim.filter.particle_count = 100;
  int met = 0, met_untrained = 0;
  for (const follow::PersonTrajectory& t : follow::select_split(all, follow::TrajectorySplit::kTrain)) {
    met += follow::run_follow_episode(m, space, t, policy, 3, sim).met ? 1 : 0;
    met_untrained += follow::run_follow_episode(m, space, t, waiting, 3, sim).met ? 1 : 0;
  }
  EXPECT_EQ(met_untrained, 0);
  EXPECT_GT(met, 0);
}

TEST(FollowTraining, TablesDoNotDependOnTheThreadCount) {
  const CompiledMap m = test::loop_map();
  // A second start destination (c) so two tables train in parallel.
  const std::vector<follow::PersonTrajectory> all = trajectories_from_a_and_c(m);
  NullProgress quiet;
  const FollowTrainingResult one = train_follow_policies(m, all, quick(200, 1), quiet);
  const FollowTrainingResult two = train_follow_policies(m, all, quick(200, 2), quiet);
  ASSERT_EQ(one.file.tables.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_TRUE(one.file.tables[i].table == two.file.tables[i].table);
}

TEST(FollowTraining, OneStartAloneGivesThatStartsTablesOfTheFullRun) {
  const CompiledMap m = test::loop_map();
  const std::vector<follow::PersonTrajectory> all = trajectories_from_a_and_c(m);
  const std::vector<std::string> starts = follow_training_starts(m, all);
  ASSERT_EQ(starts.size(), 2u);
  NullProgress quiet;
  const FollowTrainingResult full = train_follow_policies(m, all, quick(200, 2), quiet);
  ASSERT_EQ(full.tables.size(), 2u);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    FollowTrainingOptions only = quick(200, 1);
    only.only_start = starts[i];
    const FollowTrainingResult part = train_follow_policies(m, all, only, quiet);
    ASSERT_EQ(part.tables.size(), 1u);
    EXPECT_EQ(part.tables[0].start_destination, starts[i]);
    EXPECT_EQ(full.tables[i].start_destination, starts[i]) << "tables in start order";
    EXPECT_TRUE(part.file.tables[0].table == full.file.tables[i].table) << starts[i];
  }
  FollowTrainingOptions missing = quick(10, 1);
  missing.only_start = "nowhere";
  EXPECT_THROW(train_follow_policies(m, all, missing, quiet), std::invalid_argument);
}

// "vouch": each start's values run against the rule alone on its own
// training walks. The verdict and both mean returns are reported and kept in
// the manifest; dropped values leave a visits table of zeros (the robot then
// takes the rule's step), kept ones the learner's counts. Values that never
// override the rule (trained too briefly for any action to count as tried)
// return what the rule returns, and are kept. The same at any thread count.
TEST(FollowTraining, VouchKeepsTheValuesOnlyWhereTheRuleDoesNotBeatThem) {
  const CompiledMap m = test::loop_map();
  const std::vector<follow::PersonTrajectory> all = trajectories_from_a_and_c(m);
  NullProgress quiet;
  auto trained = [&](int episodes, int threads) {
    FollowTrainingOptions o = quick(episodes, threads);
    o.variant = follow::FollowVariant::named("vouch");
    return train_follow_policies(m, all, o, quiet);
  };
  const FollowTrainingResult brief = trained(2, 1);
  ASSERT_EQ(brief.tables.size(), 2u);
  for (const FollowTableResult& t : brief.tables) {
    EXPECT_DOUBLE_EQ(t.vouch_values_return, t.vouch_rule_return) << t.start_destination;
    EXPECT_TRUE(t.values_kept) << t.start_destination;
    EXPECT_EQ(brief.file.manifest.at("vouch." + t.start_destination).rfind("values: ", 0), 0u);
  }
  const FollowTrainingResult one = trained(300, 1);
  const FollowTrainingResult two = trained(300, 2);
  ASSERT_EQ(one.tables.size(), 2u);
  for (std::size_t i = 0; i < one.tables.size(); ++i) {
    const FollowTableResult& t = one.tables[i];
    EXPECT_TRUE(std::isfinite(t.vouch_values_return) && std::isfinite(t.vouch_rule_return));
    EXPECT_EQ(t.values_kept, two.tables[i].values_kept);
    EXPECT_DOUBLE_EQ(t.vouch_values_return, two.tables[i].vouch_values_return);
    const QTable* visits = nullptr;
    for (const NamedQTable& named : one.file.tables)
      if (named.name == follow::visits_table_name(t.start_destination)) visits = &named.table;
    ASSERT_NE(visits, nullptr);
    double counted = 0.0;
    for (int st = 0; st < visits->state_count(); ++st)
      for (int a = 0; a < visits->action_count(st); ++a) counted += visits->value(st, a);
    if (t.values_kept) {
      EXPECT_TRUE(*visits == t.learning.visits);
      EXPECT_GT(counted, 0.0);
    } else {
      EXPECT_EQ(counted, 0.0) << t.start_destination << ": dropped values, no action counts as tried";
    }
  }
  // Without the change: no check, no verdict.
  FollowTrainingOptions plain = quick(2, 1);
  plain.variant = follow::FollowVariant::named("weigh");
  const FollowTrainingResult unchecked = train_follow_policies(m, all, plain, quiet);
  EXPECT_TRUE(std::isnan(unchecked.tables[0].vouch_values_return) && unchecked.tables[0].values_kept);
  EXPECT_EQ(unchecked.file.manifest.count("vouch.a"), 0u);
}

TEST(FollowTraining, RejectsNoTrainingDataAndBadOptions) {
  const CompiledMap m = test::loop_map();
  std::vector<follow::PersonTrajectory> test_only =
      follow::select_split(trajectories_from_a(m), follow::TrajectorySplit::kTest);
  NullProgress quiet;
  EXPECT_THROW(train_follow_policies(m, test_only, quick(10, 1), quiet), std::invalid_argument);
  FollowTrainingOptions bad = quick(10, 1);
  bad.r_max = -1.0;
  EXPECT_THROW(train_follow_policies(m, trajectories_from_a(m), bad, quiet), std::invalid_argument);
  bad = quick(10, 0);
  EXPECT_THROW(train_follow_policies(m, trajectories_from_a(m), bad, quiet), std::invalid_argument);
}

TEST(FollowTraining, LearningCurveSummaryUsesTheFirstAndLastTenth) {
  // 20 episodes: the first two return 0 and fail; the last two return 9000
  // and 4000 and end in the goal (4000 < R_max / 2 = 5000 does not count).
  std::vector<SarsaEpisodeStats> curve(20);
  for (std::size_t k = 0; k < curve.size(); ++k) curve[k].total_reward = 100.0;
  curve[0].total_reward = curve[1].total_reward = 0.0;
  curve[18].total_reward = 9000.0;
  curve[19].total_reward = 4000.0;
  curve[18].terminal = curve[19].terminal = true;
  const LearningCurveSummary s = summarize_learning_curve(curve, 10000.0);
  EXPECT_DOUBLE_EQ(s.mean_return_first, 0.0);
  EXPECT_DOUBLE_EQ(s.mean_return_last, 6500.0);
  EXPECT_DOUBLE_EQ(s.success_first_pct, 0.0);
  EXPECT_DOUBLE_EQ(s.success_last_pct, 50.0);
  const LearningCurveSummary none = summarize_learning_curve({}, 10000.0);
  EXPECT_TRUE(std::isnan(none.mean_return_first) && std::isnan(none.success_last_pct));
}

}  // namespace
}  // namespace foresight

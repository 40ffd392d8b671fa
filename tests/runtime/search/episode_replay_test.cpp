#include "foresight/runtime/search/episode_replay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "foresight/runtime/sim/rng.hpp"
#include "runtime/search/search_test_map.hpp"

namespace foresight::search {
namespace {

using test::same_belief;
using test::same_bits;

constexpr SelectorKind kWithLikelihood[] = {SelectorKind::kLimited, SelectorKind::kFull};

class EpisodeReplayTest : public ::testing::Test {
 protected:
  // A short range and a poor detector: searches take many selections.
  EpisodeReplayTest() : map_(test::loop_map(3.0, 0.3, 0.5)), hmm_(PersonHmm::build(map_, map_.person)) {}

  // The benchmark's own run of the episode, stopped at `step`.
  std::vector<EpisodeStep> trace(const EpisodeReplayOptions& o) const {
    EpisodeOptions run = o.episode;
    run.max_time_s = static_cast<double>(o.step) * step_seconds(map_.parameters);
    std::vector<EpisodeStep> t;
    run_search_episode(map_, hmm_, o.method, sim::episode_seed(o.master_seed, o.episode_index), run, &t);
    return t;
  }

  CompiledMap map_;
  PersonHmm hmm_;
};

TEST_F(EpisodeReplayTest, ShowsTheBenchmarksEpisodeAtTheStep) {
  for (const SelectorKind kind : kWithLikelihood) {
    for (const std::int64_t step : {3, 11, 25}) {
      EpisodeReplayOptions o;
      o.method = kind;
      o.master_seed = 5;
      o.episode_index = 2;
      o.step = step;
      const std::vector<EpisodeStep> t = trace(o);
      const EpisodeReplay r = replay_search_episode(map_, hmm_, o);
      ASSERT_LT(static_cast<std::size_t>(r.shown_step), t.size());
      EXPECT_LE(r.shown_step, step);
      const EpisodeStep& now = t[static_cast<std::size_t>(r.shown_step)];
      EXPECT_TRUE(same_bits(r.state.robot.x_m, now.robot.x_m) && same_bits(r.state.robot.y_m, now.robot.y_m));
      EXPECT_TRUE(same_bits(r.state.person.x_m, now.person.x_m) && same_bits(r.state.person.y_m, now.person.y_m));
      EXPECT_TRUE(same_belief(r.state.belief, now.belief));
      // The selection is where the goal last changed, and it is the goal being driven to.
      const auto sel = static_cast<std::size_t>(r.selection_step);
      ASSERT_GE(sel, 1u);
      ASSERT_LE(r.selection_step, r.shown_step);
      EXPECT_NE(t[sel].goal, t[sel - 1].goal);
      for (std::size_t s = sel + 1; s <= static_cast<std::size_t>(r.shown_step); ++s) EXPECT_EQ(t[s].goal, t[sel].goal);
      EXPECT_EQ(r.goal, t[sel].goal) << to_string(kind) << " step " << step;
      if (sel > 1) {
        EXPECT_EQ(r.selection_robot_node, t[sel - 1].goal);
      }
      EXPECT_TRUE(r.selection_matches) << "the recomputed argmax l_k is the selector's goal";
      ASSERT_FALSE(r.route.empty());
      EXPECT_EQ(r.route.front(), r.selection_robot_node);
      EXPECT_EQ(r.route.back(), r.goal);
      // l_k: a value on the candidates only, the goal's the largest.
      ASSERT_EQ(r.node_values.size(), map_.node_count());
      EXPECT_TRUE(std::isnan(r.node_values[r.selection_robot_node.index()])) << "the robot's node is no candidate";
      EXPECT_TRUE(same_bits(r.node_values[r.goal.index()], r.goal_score));
      for (const double v : r.node_values) {
        if (!std::isnan(v)) {
          EXPECT_LE(v, r.goal_score + 1e-12);
        }
      }
    }
  }
}

TEST_F(EpisodeReplayTest, StepZeroShowsTheComingSelectionFromTheStartNode) {
  EpisodeReplayOptions o;
  o.master_seed = 9;
  const EpisodeReplay r = replay_search_episode(map_, hmm_, o);
  EXPECT_EQ(r.shown_step, 0);
  EXPECT_EQ(r.selection_step, 1);
  const sim::RobotPose start = episode_robot_start(map_, sim::episode_seed(9, 0));
  EXPECT_EQ(r.selection_robot_node, map_.node_at(start.x_m, start.y_m));
  EXPECT_TRUE(r.goal.valid());
  EXPECT_TRUE(r.selection_matches);
  EXPECT_FALSE(r.after_switch);
}

TEST_F(EpisodeReplayTest, BeliefValuesAreDistributions) {
  EpisodeReplayOptions o;
  o.step = 14;
  o.value = ReplayedValue::kCurrentBelief;
  const EpisodeReplay now = replay_search_episode(map_, hmm_, o);
  ASSERT_EQ(now.node_values.size(), map_.node_count());
  double sum = 0.0;
  for (std::size_t i = 0; i < now.node_values.size(); ++i) {
    EXPECT_TRUE(same_bits(now.node_values[i], now.state.belief[static_cast<Eigen::Index>(i)]));
    sum += now.node_values[i];
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
  o.value = ReplayedValue::kPredictedBelief;
  const EpisodeReplay ahead = replay_search_episode(map_, hmm_, o);
  EXPECT_GE(ahead.predicted_steps, 1);
  sum = 0.0;
  for (const double v : ahead.node_values) {
    EXPECT_GE(v, 0.0);
    sum += v;
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
  // The value asked for does not change the replayed episode.
  EXPECT_EQ(ahead.goal, now.goal);
  EXPECT_EQ(ahead.selection_step, now.selection_step);
}

TEST_F(EpisodeReplayTest, StopsWhereThePersonWasFound) {
  EpisodeReplayOptions o;
  o.method = SelectorKind::kLimited;
  o.step = 100000;
  const std::vector<EpisodeStep> t = trace(o);
  const EpisodeReplay r = replay_search_episode(map_, hmm_, o);
  EXPECT_EQ(static_cast<std::size_t>(r.shown_step) + 1, t.size());
  EXPECT_TRUE(r.found);
}

TEST_F(EpisodeReplayTest, AfterTheTimeLimitThePlanIsGreedys) {
  int later_selections = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    EpisodeReplayOptions o;
    o.master_seed = seed;
    o.step = 40;
    EXPECT_FALSE(replay_search_episode(map_, hmm_, o).after_switch);
    o.episode.switch_to_greedy_after_s = 1e-3;  // every selection but the first at time 0
    const EpisodeReplay r = replay_search_episode(map_, hmm_, o);
    EXPECT_EQ(r.after_switch, r.selection_step > 1) << "seed " << seed;
    later_selections += r.selection_step > 1;
  }
  EXPECT_GT(later_selections, 0);
}

TEST_F(EpisodeReplayTest, SameOptionsSameReplay) {
  EpisodeReplayOptions o;
  o.step = 20;
  o.master_seed = 3;
  const EpisodeReplay a = replay_search_episode(map_, hmm_, o);
  const EpisodeReplay b = replay_search_episode(map_, hmm_, o);
  EXPECT_EQ(a.shown_step, b.shown_step);
  EXPECT_EQ(a.goal, b.goal);
  EXPECT_EQ(a.route, b.route);
  ASSERT_EQ(a.node_values.size(), b.node_values.size());
  for (std::size_t i = 0; i < a.node_values.size(); ++i) EXPECT_TRUE(same_bits(a.node_values[i], b.node_values[i]));
}

TEST_F(EpisodeReplayTest, RejectsSelectorsWithoutLikelihoodAndNegativeSteps) {
  EpisodeReplayOptions o;
  for (const SelectorKind kind : {SelectorKind::kGreedy, SelectorKind::kOneStep}) {
    o.method = kind;
    EXPECT_THROW(replay_search_episode(map_, hmm_, o), std::invalid_argument) << to_string(kind);
  }
  o.method = SelectorKind::kFull;
  o.step = -1;
  EXPECT_THROW(replay_search_episode(map_, hmm_, o), std::invalid_argument);
}

}  // namespace
}  // namespace foresight::search

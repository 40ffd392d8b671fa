// Chapter-4 learning and evaluation: the learned policy on a corridor with
// one destination reaches it; Eq. 29's reward; the predictor's priors; and
// the paired evaluation is the same at any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "foresight/planning/evaluation/known_benchmark.hpp"
#include "foresight/planning/learning/known_learning.hpp"

#include "runtime/known/known_test_maps.hpp"

namespace foresight {
namespace {

// An 8 x 2 cell corridor (4.8 x 1.2 m): the person walks from the left end to the right end.
KnownEnvironmentSpec corridor() {
  KnownEnvironmentSpec s;
  s.name = "corridor";
  s.map = test::free_room(4.8, 1.2);
  s.locations = {{"start", {0.3, 0.3}}, {"end", {4.5, 0.9}}};
  s.fixed_start = "start";
  return s;
}

KnownTrajectory straight(const KnownWorld& w, double speed_mps) {
  KnownTrajectory t;
  t.from = 0;
  t.to = 1;
  t.speed_mps = speed_mps;
  const Point2 a = w.spec.locations[0].position, b = w.spec.locations[1].position;
  const double l = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  const int n = static_cast<int>(std::ceil(l / 0.25));
  for (int k = 0; k <= n; ++k) {
    const double f = std::min(1.0, k * 0.25 / l);
    t.points.push_back({a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m)});
  }
  return t;
}

TEST(KnownLearning, PolicyOnACorridorWithOneDestinationReachesIt) {
  const KnownWorld w = build_known_world(corridor());
  const std::vector<KnownTrajectory> training{straight(w, 0.9), straight(w, 1.0), straight(w, 1.1)};
  const KnownPredictor predictor = train_known_predictor(w, training, {});
  EXPECT_DOUBLE_EQ(predictor.priors[0][1], 1.0);
  KnownLearningOptions options;
  options.sarsa.max_episodes = 3000;
  options.sarsa.epsilon_schedule = {{0, 0.4}, {1500, 0.2}};
  NullProgress silent;
  const std::vector<KnownTable> tables = train_known_tables(w, predictor, training, options, 5, 1, silent);
  ASSERT_EQ(tables.size(), 1u);
  // The learner succeeds in (nearly) every late episode.
  int late_success = 0;
  for (std::size_t i = tables[0].result.curve.size() - 200; i < tables[0].result.curve.size(); ++i) {
    late_success += tables[0].result.curve[i].terminal;
  }
  EXPECT_GE(late_success, 190);
  // Executed greedily from every start cell near the person, the policy meets
  // the person at the end of the corridor.
  const KnownPolicies policies = KnownPolicies::make(w, tables);
  const PersonTimeline person = make_person_timeline(w, predictor, straight(w, 1.0), 30);
  KnownBenchOptions bench;
  bench.execution_epsilon = 0.0;
  for (const int start : {w.robot_grid.index({0, 0}), w.robot_grid.index({1, 0}), w.robot_grid.index({0, 1})}) {
    const KnownRunTrace r = run_known_method(policies, person, KnownMethod::kLearned, start, sim::Rng(1), bench);
    ASSERT_TRUE(r.outcome.completed) << "start cell " << start;
    const Point2 end = w.robot_grid.centre(r.robot_cells.back());
    EXPECT_LT(std::hypot(end.x_m - 4.5, end.y_m - 0.9), 1.2);
    EXPECT_LE(r.outcome.steps, person.arrival_step + 3);
  }
}

TEST(KnownLearning, RewardIsEquation29) {
  const KnownWorld w = build_known_world(corridor());
  const std::vector<KnownTrajectory> training{straight(w, 1.0)};
  const KnownPredictor predictor = train_known_predictor(w, training, {});
  const PersonTimeline person = make_person_timeline(w, predictor, training[0], 5);
  const int t = 2;
  const int robot = w.robot_grid.index({0, 0});
  const int predicted = w.robot_proxy(person.predicted_cell[static_cast<std::size_t>(t)]);
  const double expected =
      -w.robot_distances.at(robot, predicted) + (person.travelled_m[static_cast<std::size_t>(t)] - 0.6);
  EXPECT_DOUBLE_EQ(known_step_reward(w, person, t, robot, 0.6), expected);
  // The prediction three steps ahead is ahead of the person.
  EXPECT_GT(w.robot_grid.cell(person.predicted_cell[0]).x, w.robot_grid.cell(person.cell[0]).x);
  KnownTaskOptions task;
  EXPECT_FALSE(known_episode_done(w, person, person.arrival_step - 1, w.robot_grid.index({7, 1}), task));
  EXPECT_TRUE(known_episode_done(w, person, person.arrival_step, w.robot_grid.index({7, 1}), task));
  EXPECT_FALSE(
      known_episode_done(w, person, person.arrival_step, w.robot_grid.index({5, 1}), task));  // 1.2 m: not closer
}

// 4.3.3: the terminal state earns R_max only "via a shorter path compared to
// the direct following strategy"; a meeting by a longer path ends the episode
// with the step's own reward.
TEST(KnownLearning, RMaxNeedsAShorterPathThanDirectFollowing) {
  const KnownWorld w = build_known_world(corridor());
  // The person walks to the far end, back 1.8 m and on to the destination:
  // direct following walks the detour with them.
  KnownTrajectory detour;
  detour.from = 0;
  detour.to = 1;
  detour.speed_mps = 1.0;
  for (double x = 0.3; x < 4.5; x += 0.25) detour.points.push_back({x, 0.3});
  for (double x = 4.5; x > 2.7; x -= 0.25) detour.points.push_back({x, 0.3});
  for (double x = 2.7; x <= 4.5 + 1e-9; x += 0.25) detour.points.push_back({x, 0.3 + 0.6 * (x - 2.7) / 1.8});
  const KnownPredictor predictor = train_known_predictor(w, {detour}, {});
  const PersonTimeline person = make_person_timeline(w, predictor, detour, 100);
  KnownTaskOptions task;
  for (const int start : {w.robot_grid.index({0, 0}), w.robot_grid.index({1, 0}), w.robot_grid.index({0, 1})}) {
    const double direct_m = known_direct_distance_m(w, person, start, task, 100);
    ASSERT_TRUE(std::isfinite(direct_m));
    EXPECT_GT(direct_m, 4.2 + 1e-9);  // more than the straight 7 cells to the far end
  }
  EXPECT_EQ(known_direct_distance_m(w, person, w.robot_grid.index({0, 0}), task, 1),
            std::numeric_limits<double>::infinity());
  // Replays of one episode: straight to the far end (at most 4.2 m) meets by
  // a shorter path than direct following; 16 moves up and down first (9.6 m
  // more) by a longer one.
  auto episode_end = [&](bool needs_shorter, bool zig_zag) {
    task.r_max_needs_shorter_path = needs_shorter;
    KnownFollowingEnvironment env(w, {person}, task, 100);
    sim::Rng rng(3);
    int s = env.reset(rng);
    SarsaStep out;
    for (int t = 0; t < 100; ++t) {
      const int up_down = t % 2 == 0 ? 3 : 7;  // +y, -y (grid_world.hpp)
      out = env.step(s, zig_zag && t < 16 ? up_down : 1, rng);
      if (out.terminal) break;
      s = out.next_state;
    }
    return out;
  };
  const SarsaStep straight_end = episode_end(true, false);
  ASSERT_TRUE(straight_end.terminal);
  EXPECT_EQ(straight_end.reward, task.r_max);
  const SarsaStep zig_zag_end = episode_end(true, true);
  ASSERT_TRUE(zig_zag_end.terminal);
  EXPECT_LT(zig_zag_end.reward, 0.0);
  EXPECT_EQ(episode_end(false, true).reward, task.r_max);  // the reading before 4.3.3 was measured
}

TEST(KnownBenchmark, SameSeedSameResultAtAnyThreadCount) {
  const KnownWorld w = build_known_world(corridor());
  const std::vector<KnownTrajectory> training{straight(w, 0.9), straight(w, 1.1)};
  const KnownPredictor predictor = train_known_predictor(w, training, {});
  KnownLearningOptions options;
  options.sarsa.max_episodes = 300;
  NullProgress silent;
  const std::vector<KnownTable> one = train_known_tables(w, predictor, training, options, 9, 1, silent);
  const std::vector<KnownTable> two = train_known_tables(w, predictor, training, options, 9, 2, silent);
  EXPECT_TRUE(one[0].result.q == two[0].result.q);
  const KnownPolicies policies = KnownPolicies::make(w, one);
  const std::vector<PersonTimeline> set{make_person_timeline(w, predictor, straight(w, 1.0), 26),
                                        make_person_timeline(w, predictor, straight(w, 0.9), 26)};
  KnownBenchOptions bench;
  bench.runs_per_trajectory = 40;
  bench.seed = 3;
  bench.threads = 1;
  const KnownSetResult a = run_known_set(policies, set, "basic", 0, bench, silent);
  bench.threads = 2;
  const KnownSetResult b = run_known_set(policies, set, "basic", 0, bench, silent);
  ASSERT_EQ(a.outcomes.size(), b.outcomes.size());
  for (std::size_t i = 0; i < a.outcomes.size(); ++i) {
    EXPECT_EQ(a.outcomes[i].completed, b.outcomes[i].completed);
    EXPECT_EQ(a.outcomes[i].steps, b.outcomes[i].steps);
    EXPECT_EQ(a.outcomes[i].distance_m, b.outcomes[i].distance_m);
  }
  EXPECT_EQ(a.learned.distance_gain_pct, b.learned.distance_gain_pct);
  EXPECT_EQ(a.runs, 80);
  // Wait-and-observe never moves before the person's arrival, so it is never faster than the person.
  for (int i = 0; i < a.runs; ++i) {
    const KnownRunOutcome& wait = a.outcomes[static_cast<std::size_t>(i) * kKnownMethodCount + 3];
    EXPECT_GE(wait.steps, set[static_cast<std::size_t>(i / 40)].arrival_step);
  }
}

TEST(KnownBenchmark, TestPathSummaryIsTheMeanShapeOfThePaths) {
  KnownTrajectory line;  // straight: 2 segments, 4 m, no offset
  line.points = {{0, 0}, {2, 0}, {4, 0}};
  KnownTrajectory bend;  // 3 m east then 4 m north, then back 1 m: 3 segments, one widened
  bend.points = {{0, 0}, {3, 0}, {3, 4}, {3, 3}};
  bend.widened_segments = 1;
  const KnownTestPathSummary s = summarize_test_paths({line, bend});
  EXPECT_DOUBLE_EQ(s.mean_length_m, (4.0 + 8.0) / 2.0);
  // bend's segment start -> destination runs (0, 0) -> (3, 3); (3, 0) and (3, 4) are both 3 / sqrt 2 off it.
  EXPECT_NEAR(s.mean_max_offset_m, (0.0 + 3.0 / std::sqrt(2.0)) / 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.widened_segments_pct, 100.0 * 1.0 / 5.0);
  const KnownTestPathSummary none = summarize_test_paths({});
  EXPECT_EQ(none.mean_length_m, 0.0);
  EXPECT_EQ(none.mean_max_offset_m, 0.0);
  EXPECT_EQ(none.widened_segments_pct, 0.0);
}

TEST(KnownBenchmark, SuccessfulEpisodesAreCountedOverTheLastOnes) {
  KnownTable t;
  for (int k = 0; k < 10; ++k) {
    SarsaEpisodeStats e;
    e.terminal = k >= 6;  // the last 4 of 10 reach the destination
    t.result.curve.push_back(e);
  }
  EXPECT_DOUBLE_EQ(successful_episodes_pct(t, 1000), 40.0);  // fewer episodes than asked: all of them
  EXPECT_DOUBLE_EQ(successful_episodes_pct(t, 5), 80.0);
  EXPECT_DOUBLE_EQ(successful_episodes_pct(t, 4), 100.0);
  EXPECT_TRUE(std::isnan(successful_episodes_pct(KnownTable{}, 1000)));
}

}  // namespace
}  // namespace foresight

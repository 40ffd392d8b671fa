// SARSA(λ) (Algorithm 1, Eq. 15-18) on tiny MDPs with known answers.
#include "foresight/planning/learning/sarsa_lambda.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>

namespace foresight {
namespace {

constexpr int kLeft = 0;
constexpr int kRight = 1;

// States 0..n-1 in a line; actions left/right; -1 per step, +10 (terminal) on
// reaching the right end. Episodes start in a random non-terminal state.
class ChainMdp final : public SarsaEnvironment {
 public:
  explicit ChainMdp(int n = 5) : n_(n) {}
  int state_count() const override { return n_; }
  int action_count(int) const override { return 2; }
  int reset(sim::Rng& rng) override { return static_cast<int>(rng.uniform_int(0, n_ - 2)); }
  SarsaStep step(int s, int a, sim::Rng&) override {
    const int next = a == kRight ? s + 1 : std::max(0, s - 1);
    if (next == n_ - 1) return {next, 10.0, true};
    return {next, -1.0, false};
  }

 private:
  int n_;
};

// States 0..n-1 visited in order, one action each, never terminal: every pair
// is visited exactly once, so its trace after k more steps is (γλ)^k.
class Conveyor final : public SarsaEnvironment {
 public:
  explicit Conveyor(int n) : n_(n) {}
  int state_count() const override { return n_; }
  int action_count(int) const override { return 1; }
  int reset(sim::Rng&) override { return 0; }
  SarsaStep step(int s, int, sim::Rng&) override { return {(s + 1) % n_, -1.0, false}; }

 private:
  int n_;
};

// A realistic-size stand-in for chapter 5: 10000 states, 5 actions, random
// transitions, a terminal with small probability.
class RandomGraph final : public SarsaEnvironment {
 public:
  int state_count() const override { return 10000; }
  int action_count(int s) const override { return 3 + s % 3; }
  int reset(sim::Rng& rng) override { return static_cast<int>(rng.uniform_int(0, 9999)); }
  SarsaStep step(int s, int a, sim::Rng& rng) override {
    const int next = static_cast<int>(
        (static_cast<std::uint64_t>(s) * 7919u + static_cast<std::uint64_t>(a) * 104729u + rng.uniform_int(0, 3)) %
        10000u);
    return {next, -1.0 - 0.1 * a, rng.bernoulli(0.002)};
  }
};

SarsaOptions chain_options() {
  SarsaOptions o;
  o.alpha = 0.1;
  o.gamma = 0.95;
  o.lambda = 0.9;
  o.epsilon_schedule = {{0, 0.2}};
  o.max_episodes = 600;
  o.max_steps_per_episode = 100;
  o.seed = 7;
  return o;
}

TEST(SarsaLambdaTest, ChainConvergesToRightInEveryState) {
  ChainMdp env;
  NullProgress silent;
  const SarsaResult r = train_sarsa(env, chain_options(), silent);
  for (int s = 0; s < 4; ++s) {
    EXPECT_EQ(r.q.greedy_action(s), kRight) << "state " << s;
    EXPECT_GT(r.q.value(s, kRight), r.q.value(s, kLeft) + 1.0) << "state " << s;
  }
  // Greedy from state 0 reaches the goal in the optimal 4 steps.
  int s = 0;
  int steps = 0;
  sim::Rng unused(1);
  for (; steps < 20; ++steps) {
    const SarsaStep out = env.step(s, r.q.greedy_action(s), unused);
    if (out.terminal) break;
    s = out.next_state;
  }
  EXPECT_EQ(steps + 1, 4);
  // The value of "right" next to the goal approaches the reward 10 (ε-greedy
  // SARSA learns the on-policy value, so only roughly).
  EXPECT_NEAR(r.q.value(3, kRight), 10.0, 0.5);
  // Learning curve: late episodes are short and positive.
  ASSERT_EQ(r.curve.size(), 600u);
  double late = 0.0;
  for (std::size_t k = 500; k < 600; ++k) late += r.curve[k].total_reward;
  EXPECT_GT(late / 100.0, 5.0);
}

TEST(SarsaLambdaTest, TracesDecayByGammaLambdaPerStep) {
  Conveyor env(50);
  SarsaOptions o;
  o.gamma = 0.9;
  o.lambda = 0.8;
  o.trace_cutoff = 0.0;
  o.max_steps_per_episode = 30;
  SarsaLearner learner(env, o);
  int checked = 0;
  learner.set_observer([&](const SarsaLearner& l, const SarsaTransition& t) {
    // Pair (0, 0) was visited at step 0; after step k its trace is (γλ)^k.
    EXPECT_NEAR(l.trace(0, 0), std::pow(0.72, t.step), 1e-12) << "step " << t.step;
    EXPECT_DOUBLE_EQ(l.trace(t.state, t.action), 1.0);  // just visited: γλ·0 + 1
    if (t.step >= 1) {
      EXPECT_NEAR(l.trace(t.state - 1, 0), 0.72, 1e-12);
    }
    ++checked;
  });
  sim::Rng rng(3);
  const SarsaEpisodeStats stats = learner.run_episode(env, rng, 0.0);
  EXPECT_EQ(stats.steps, 30);
  EXPECT_FALSE(stats.terminal);
  EXPECT_EQ(checked, 30);
  EXPECT_EQ(learner.trace(0, 0), 0.0) << "traces are cleared at the end of an episode";
  EXPECT_EQ(learner.active_trace_count(), 0u);
}

TEST(SarsaLambdaTest, TracesAccumulateOnRevisits) {
  Conveyor env(1);  // one state, one action: the same pair every step
  SarsaOptions o;
  o.gamma = 0.9;
  o.lambda = 0.5;
  o.max_steps_per_episode = 6;
  SarsaLearner learner(env, o);
  learner.set_observer([&](const SarsaLearner& l, const SarsaTransition& t) {
    double expected = 0.0;
    for (int j = 0; j <= t.step; ++j) expected += std::pow(0.45, j);  // Eq. 16, accumulating
    EXPECT_NEAR(l.trace(0, 0), expected, 1e-12);
  });
  sim::Rng rng(1);
  learner.run_episode(env, rng, 0.0);
}

TEST(SarsaLambdaTest, ReplacingTracesResetToOneOnRevisits) {
  Conveyor env(1);
  SarsaOptions o;
  o.gamma = 0.9;
  o.lambda = 0.5;
  o.max_steps_per_episode = 6;
  o.traces = TraceKind::kReplacing;
  SarsaLearner learner(env, o);
  int steps = 0;
  learner.set_observer([&](const SarsaLearner& l, const SarsaTransition&) {
    EXPECT_DOUBLE_EQ(l.trace(0, 0), 1.0);
    ++steps;
  });
  sim::Rng rng(1);
  learner.run_episode(env, rng, 0.0);
  EXPECT_EQ(steps, 6);
}

TEST(SarsaLambdaTest, TraceCutoffKeepsUpdatesSparseAndChangesNothingMeasurable) {
  // Long episodes: with cutoff 1e-6 and γλ = 0.855 a trace lives ~88 steps.
  Conveyor conveyor(500);
  SarsaOptions o;
  o.max_steps_per_episode = 400;
  SarsaLearner learner(conveyor, o);
  std::size_t most_active = 0;
  learner.set_observer([&](const SarsaLearner& l, const SarsaTransition&) {
    most_active = std::max(most_active, l.active_trace_count());
  });
  sim::Rng rng(1);
  learner.run_episode(conveyor, rng, 0.0);
  const auto lifetime = static_cast<std::size_t>(std::ceil(std::log(1e-6) / std::log(0.95 * 0.9)));
  EXPECT_LE(most_active, lifetime + 1);
  EXPECT_GE(most_active, lifetime - 1);

  // On the chain MDP the cut-off changes no decision and no value measurably.
  ChainMdp chain;
  NullProgress silent;
  SarsaOptions exact = chain_options();
  exact.trace_cutoff = 0.0;
  exact.max_steps_per_episode = 300;  // random-walk episodes long enough for cut-offs to happen
  exact.epsilon_schedule = {{0, 0.6}, {300, 0.2}};
  SarsaOptions sparse = exact;
  sparse.trace_cutoff = 1e-6;
  const SarsaResult a = train_sarsa(chain, exact, silent);
  const SarsaResult b = train_sarsa(chain, sparse, silent);
  ASSERT_EQ(a.q.pair_count(), b.q.pair_count());
  for (std::size_t i = 0; i < a.q.pair_count(); ++i)
    EXPECT_NEAR(a.q.values()[i], b.q.values()[i], 1e-9);  // measured: 3e-12
  for (int s = 0; s < 5; ++s) EXPECT_EQ(a.q.greedy_action(s), b.q.greedy_action(s));
  for (std::size_t k = 0; k < a.curve.size(); ++k) ASSERT_EQ(a.curve[k].steps, b.curve[k].steps) << "episode " << k;
}

TEST(SarsaLambdaTest, EpsilonGreedyExploresOnlyNonGreedyActions) {
  class FiveActions final : public SarsaEnvironment {
   public:
    int state_count() const override { return 1; }
    int action_count(int) const override { return 5; }
    int reset(sim::Rng&) override { return 0; }
    SarsaStep step(int, int, sim::Rng&) override { return {0, 0.0, true}; }
  } env;
  SarsaLearner learner(env, SarsaOptions{});
  learner.mutable_q().set_value(0, 2, 1.0);  // greedy = 2
  sim::Rng rng(12345);
  const int n = 200000;
  const double eps = 0.3;
  std::vector<int> counts(5, 0);
  for (int i = 0; i < n; ++i) ++counts[static_cast<std::size_t>(learner.select_action(0, eps, rng))];
  // Greedy with 1 - ε; each of the 4 others with ε / 4. Tolerance ~ 5 σ.
  EXPECT_NEAR(counts[2] / double(n), 1.0 - eps, 0.005);
  for (int a : {0, 1, 3, 4}) EXPECT_NEAR(counts[static_cast<std::size_t>(a)] / double(n), eps / 4.0, 0.0035) << a;

  // ε = 1: never the greedy action.
  std::vector<int> all_explore(5, 0);
  for (int i = 0; i < 20000; ++i) ++all_explore[static_cast<std::size_t>(learner.select_action(0, 1.0, rng))];
  EXPECT_EQ(all_explore[2], 0);

  // Ties: all equal -> greedy is the lowest index, so exploring never picks 0.
  learner.mutable_q().set_value(0, 2, 0.0);
  EXPECT_EQ(learner.q().greedy_action(0), 0);
  int zeros = 0;
  for (int i = 0; i < 20000; ++i) zeros += learner.select_action(0, 1.0, rng) == 0;
  EXPECT_EQ(zeros, 0);
  // ε = 0: always greedy.
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(learner.select_action(0, 0.0, rng), 0);
}

TEST(SarsaLambdaTest, SameSeedSameResultDifferentSeedDifferentResult) {
  ChainMdp env;
  NullProgress silent;
  const SarsaResult a = train_sarsa(env, chain_options(), silent);
  const SarsaResult b = train_sarsa(env, chain_options(), silent);
  EXPECT_EQ(a.q, b.q);
  ASSERT_EQ(a.curve.size(), b.curve.size());
  for (std::size_t k = 0; k < a.curve.size(); ++k) {
    EXPECT_EQ(a.curve[k].total_reward, b.curve[k].total_reward);
    EXPECT_EQ(a.curve[k].steps, b.curve[k].steps);
  }
  SarsaOptions other = chain_options();
  other.seed = 8;
  EXPECT_NE(train_sarsa(env, other, silent).q, a.q);
}

TEST(SarsaLambdaTest, TrainManyIsIndependentOfThreadCount) {
  std::vector<SarsaProblem> problems;
  for (int i = 0; i < 5; ++i) {
    SarsaProblem p;
    p.name = "start" + std::to_string(i);
    p.make_environment = [i] { return std::make_unique<ChainMdp>(4 + i); };
    p.options = chain_options();
    p.options.max_episodes = 200;
    p.options.seed = sim::derive_seed(99, static_cast<std::uint64_t>(i));
    problems.push_back(p);
  }
  const auto one = train_many(problems, 1);
  const auto two = train_many(problems, 2);
  const auto eight = train_many(problems, 8);
  ASSERT_EQ(one.size(), 5u);
  NullProgress silent;
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].q, two[i].q) << i;
    EXPECT_EQ(one[i].q, eight[i].q) << i;
    EXPECT_EQ(one[i].q.state_count(), static_cast<int>(4 + i));
    ChainMdp alone(static_cast<int>(4 + i));
    EXPECT_EQ(train_sarsa(alone, problems[i].options, silent).q, one[i].q) << "same as a lone run";
  }
}

TEST(SarsaLambdaTest, TrainManyRethrowsTheFirstFailure) {
  std::vector<SarsaProblem> problems(2);
  problems[0].name = "fine";
  problems[0].make_environment = [] { return std::make_unique<ChainMdp>(); };
  problems[1].name = "broken";
  problems[1].make_environment = [] { return std::unique_ptr<SarsaEnvironment>(); };
  EXPECT_THROW(train_many(problems, 2), std::invalid_argument);
  EXPECT_THROW(train_many(problems, 0), std::invalid_argument);
}

TEST(SarsaLambdaTest, EpsilonScheduleIsApplied) {
  const EpsilonSchedule schedule = {{0, 0.4}, {100, 0.2}, {150, 0.05}};
  EXPECT_DOUBLE_EQ(epsilon_at(schedule, 0), 0.4);
  EXPECT_DOUBLE_EQ(epsilon_at(schedule, 99), 0.4);
  EXPECT_DOUBLE_EQ(epsilon_at(schedule, 100), 0.2);
  EXPECT_DOUBLE_EQ(epsilon_at(schedule, 149), 0.2);
  EXPECT_DOUBLE_EQ(epsilon_at(schedule, 100000), 0.05);

  ChainMdp env;
  SarsaOptions o = chain_options();
  o.epsilon_schedule = schedule;
  o.max_episodes = 200;
  NullProgress silent;
  const SarsaResult r = train_sarsa(env, o, silent);
  for (int k = 0; k < 200; ++k) {
    EXPECT_DOUBLE_EQ(r.curve[static_cast<std::size_t>(k)].epsilon, epsilon_at(schedule, k)) << k;
  }

  const EpsilonSchedule parsed = parse_epsilon_schedule("0:0.4,6000:0.2");
  ASSERT_EQ(parsed.size(), 2u);
  EXPECT_EQ(parsed[1].from_episode, 6000);
  EXPECT_DOUBLE_EQ(parsed[1].epsilon, 0.2);
  EXPECT_EQ(format_epsilon_schedule(parsed), "0:0.40000000000000002,6000:0.20000000000000001");
  EXPECT_EQ(parse_epsilon_schedule(format_epsilon_schedule(parsed)).size(), 2u);
  EXPECT_DOUBLE_EQ(parse_epsilon_schedule("0.35").front().epsilon, 0.35);
  EXPECT_THROW(parse_epsilon_schedule("10:0.4"), std::invalid_argument);       // must start at 0
  EXPECT_THROW(parse_epsilon_schedule("0:0.4,0:0.2"), std::invalid_argument);  // not increasing
  EXPECT_THROW(parse_epsilon_schedule("0:1.5"), std::invalid_argument);
  EXPECT_THROW(parse_epsilon_schedule("0:abc"), std::invalid_argument);
}

TEST(SarsaLambdaTest, RejectsBadOptionsAndBadEnvironments) {
  ChainMdp env;
  SarsaOptions o;
  o.alpha = 0.0;
  EXPECT_THROW(SarsaLearner(env, o), std::invalid_argument);
  o = SarsaOptions{};
  o.lambda = 1.5;
  EXPECT_THROW(SarsaLearner(env, o), std::invalid_argument);
  o = SarsaOptions{};
  o.epsilon_schedule.clear();
  EXPECT_THROW(SarsaLearner(env, o), std::invalid_argument);
  o = SarsaOptions{};
  o.max_steps_per_episode = 0;
  EXPECT_THROW(SarsaLearner(env, o), std::invalid_argument);

  class OutOfRange final : public SarsaEnvironment {
   public:
    int state_count() const override { return 2; }
    int action_count(int s) const override { return s == 0 ? 1 : 0; }
    int reset(sim::Rng&) override { return 0; }
    SarsaStep step(int, int, sim::Rng&) override { return {next, 0.0, false}; }
    int next = 5;
  } bad;
  SarsaLearner learner(bad, SarsaOptions{});
  sim::Rng rng(1);
  EXPECT_THROW(learner.run_episode(bad, rng, 0.1), std::logic_error);
  bad.next = 1;  // a state without actions, reached non-terminally
  EXPECT_THROW(learner.run_episode(bad, rng, 0.1), std::logic_error);
}

TEST(SarsaLambdaTest, FourThousandEpisodesOfHundredStepsAreCheap) {
  RandomGraph env;
  SarsaOptions o;
  o.max_episodes = 4000;
  o.max_steps_per_episode = 100;
  o.epsilon_schedule = {{0, 0.35}};
  NullProgress silent;
  const auto start = std::chrono::steady_clock::now();
  const SarsaResult r = train_sarsa(env, o, silent);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  long steps = 0;
  for (const auto& e : r.curve) steps += e.steps;
  std::printf("[ sarsa    ] %ld steps in %.3f s (%.1f ns/step, learner + toy environment)\n", steps, seconds,
              1e9 * seconds / static_cast<double>(steps));
  EXPECT_GT(steps, 200000);
  EXPECT_LT(seconds, 10.0);  // generous: sanitizer builds run this too
}

}  // namespace
}  // namespace foresight

// SARSA(λ) with linear function approximation over binary features
// (Sutton & Barto 12.7) on tiny problems with known answers.
#include "foresight/planning/learning/linear_sarsa_lambda.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace foresight {
namespace {

// The chain of sarsa_lambda_test.cpp with one-hot features: states 0..n-1,
// left / right, -1 per step, +10 on reaching the right end. One-hot
// features make linear SARSA(λ) the tabular learner, so it must find the
// same answer: right everywhere.
class OneHotChain final : public LinearSarsaEnvironment {
 public:
  explicit OneHotChain(int n = 5) : n_(n) {}
  int feature_count() const override { return n_; }
  int action_count() const override { return 2; }
  void reset(sim::Rng& rng, std::vector<int>& f) override {
    s_ = static_cast<int>(rng.uniform_int(0, n_ - 2));
    f.assign(1, s_);
  }
  SarsaStep step(int a, sim::Rng&, std::vector<int>& f) override {
    s_ = a == 1 ? s_ + 1 : std::max(0, s_ - 1);
    f.assign(1, s_);
    if (s_ == n_ - 1) return {0, 10.0, true};
    return {0, -1.0, false};
  }
  int episode_outcome() const override { return s_ == n_ - 1 ? 1 : 0; }

 private:
  int n_;
  int s_ = 0;
};

// Two features on in every state: the state's own and a shared bias. The
// values generalise through the bias, yet the greedy action stays right.
class BiasedChain final : public LinearSarsaEnvironment {
 public:
  int feature_count() const override { return 6; }
  int action_count() const override { return 2; }
  void reset(sim::Rng& rng, std::vector<int>& f) override {
    s_ = static_cast<int>(rng.uniform_int(0, 3));
    f = {s_, 5};
  }
  SarsaStep step(int a, sim::Rng&, std::vector<int>& f) override {
    s_ = a == 1 ? s_ + 1 : std::max(0, s_ - 1);
    f = {s_, 5};
    if (s_ == 4) return {0, 10.0, true};
    return {0, -1.0, false};
  }

 private:
  int s_ = 0;
};

SarsaOptions options() {
  SarsaOptions o;
  o.epsilon_schedule = {{0, 0.2}};
  o.max_episodes = 600;
  o.max_steps_per_episode = 100;
  o.traces = TraceKind::kReplacing;
  o.seed = 7;
  return o;
}

TEST(LinearSarsaLambda, OneHotFeaturesLearnTheChainLikeTheTabularLearner) {
  OneHotChain env;
  NullProgress quiet;
  const SarsaResult r = train_linear_sarsa(env, options(), quiet);
  ASSERT_EQ(r.q.state_count(), 5);
  for (int s = 0; s < 4; ++s) EXPECT_EQ(linear_greedy_action(r.q, {s}), 1) << "state " << s;
  // Q(3, right) = 10 (one step to the goal); Q(2, right) = -1 + γ 10.
  EXPECT_NEAR(linear_value(r.q, {3}, 1), 10.0, 0.5);
  EXPECT_NEAR(linear_value(r.q, {2}, 1), -1.0 + 0.95 * 10.0, 1.0);
  EXPECT_EQ(r.curve.size(), 600u);
  EXPECT_EQ(r.curve.back().outcome, 1);
}

TEST(LinearSarsaLambda, SharedFeaturesStillRankTheActions) {
  BiasedChain env;
  NullProgress quiet;
  const SarsaResult r = train_linear_sarsa(env, options(), quiet);
  for (int s = 0; s < 4; ++s) EXPECT_EQ(linear_greedy_action(r.q, {s, 5}), 1) << "state " << s;
  EXPECT_EQ(r.curve.back().outcome, -1);  // no verdict from this environment
}

TEST(LinearSarsaLambda, SameSeedSameWeightsAtAnyThreadCount) {
  std::vector<SarsaProblem> problems;
  for (int i = 0; i < 3; ++i) {
    SarsaProblem p;
    p.name = "chain" + std::to_string(i);
    p.options = options();
    p.options.seed = 11 + static_cast<std::uint64_t>(i);
    p.make_linear_environment = [i]() { return std::make_unique<OneHotChain>(4 + i); };
    problems.push_back(std::move(p));
  }
  const std::vector<SarsaResult> one = train_many(problems, 1);
  const std::vector<SarsaResult> two = train_many(problems, 2);
  ASSERT_EQ(one.size(), 3u);
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(one[i].q, two[i].q);
  // A problem needs exactly one kind of environment.
  problems[0].make_environment = [] { return std::unique_ptr<SarsaEnvironment>(); };
  EXPECT_THROW(train_many(problems, 1), std::invalid_argument);
}

}  // namespace
}  // namespace foresight

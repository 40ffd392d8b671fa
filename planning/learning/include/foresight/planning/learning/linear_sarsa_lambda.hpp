#pragma once
// SARSA(λ) with linear function approximation over binary features (Sutton
// & Barto, Reinforcement Learning, 2nd ed., 12.7, "Sarsa(λ) with binary
// features and linear function approximation"): the chapter-5 learner of
// the relative state (follow_relative_state.hpp), whose states are sets of
// active features rather than table rows, so the values' memory is the
// feature count times the actions, whatever the map.
//
//   Q(s, a)  = Σ_{i ∈ F(s)} w(i, a)
//   δ        = r + γ Q(s', a') − Q(s, a)        (r − Q(s, a) when s' is terminal)
//   z(i, a)  = 1 for i ∈ F(s), a the action taken (replacing traces; accumulating: + 1)
//   w       += (α / |F(s)|) δ z,   then z *= γλ
//
// The step size is divided by the number of active features so that α keeps
// its tabular meaning (one update moves Q(s, a) by α δ). Traces are kept
// sparse as in the tabular learner (sarsa_lambda.hpp): only pairs with
// z ≥ trace_cutoff, so a step costs O(active pairs). ε-greedy, episode
// streams and determinism as there: episode k draws from Rng(seed).split(k),
// and train_many (sarsa_lambda.hpp) runs such problems in parallel with
// results independent of the thread count.
#include <vector>

#include "foresight/planning/learning/sarsa_lambda.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight {

class LinearSarsaEnvironment {
 public:
  virtual ~LinearSarsaEnvironment() = default;
  virtual int feature_count() const = 0;
  virtual int action_count() const = 0;  // the same in every state, >= 1
  // Starts an episode; `features` receives the start state's active features.
  virtual void reset(sim::Rng& rng, std::vector<int>& features) = 0;
  // Executes `action`; `features` receives the next state's (unless terminal).
  // SarsaStep::next_state is unused.
  virtual SarsaStep step(int action, sim::Rng& rng, std::vector<int>& features) = 0;
  // The action exploited with probability 1 − ε in the state of `features`
  // (the state reset/step last returned): the greedy one by default (ties
  // to the lowest index), or an environment's own rule over the live weights.
  virtual int exploited_action(const std::vector<int>& features, const QTable& weights) const;
  // Whether the episode that just ended succeeded (1), failed (0), or no verdict (-1, the default).
  virtual int episode_outcome() const { return -1; }
};

// Q(s, a) of the state with `features`.
double linear_value(const QTable& weights, const std::vector<int>& features, int action);
// The greedy action (highest value, lowest index on ties).
int linear_greedy_action(const QTable& weights, const std::vector<int>& features);

class LinearSarsaLearner {
 public:
  // Weights laid out from env.feature_count() x env.action_count(), all
  // options.initial_q / (features per state unknown: the start is per
  // weight); validates the options.
  LinearSarsaLearner(const LinearSarsaEnvironment& env, const SarsaOptions& options);

  SarsaEpisodeStats run_episode(LinearSarsaEnvironment& env, sim::Rng& rng, double epsilon);

  const QTable& weights() const { return w_; }
  QTable release_weights() { return std::move(w_); }
  // How often each (feature, action) was active in an executed pair.
  QTable release_visits() { return std::move(visits_); }

 private:
  int choose(const LinearSarsaEnvironment& env, const std::vector<int>& features, double epsilon, sim::Rng& rng) const;
  // z(i, a) for i in `features`; new pairs join the active list.
  void mark(const std::vector<int>& features, int action);
  // w += step * z; z *= γλ (pairs below the cutoff dropped).
  void update_and_decay(double step);
  void clear_traces();

  SarsaOptions options_;
  int actions_ = 0;
  double decay_ = 0.0;
  QTable w_;
  QTable visits_;
  SparseTraces traces_;
};

// Runs options.max_episodes episodes; episode k uses Rng(options.seed).split(k).
// Progress: stage "sarsa". The result's q holds the weights.
SarsaResult train_linear_sarsa(LinearSarsaEnvironment& env, const SarsaOptions& options, ProgressSink& progress);

}  // namespace foresight

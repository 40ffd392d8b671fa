#pragma once
// Tabular SARSA(λ) (dissertation 3.4, Algorithm 1, Eq. 15-18), independent of
// any state space: the chapter-4 learner (relative grid states, Eq. 28) and
// the chapter-5 learner (robot node x predicted node, Eq. 30) are both a
// SarsaEnvironment over dense state indices 0..S-1 where each state has its
// own action count.
//
// Per step t, with a_{t+1} chosen ε-greedily in s_{t+1}:
//   δ_t       = r_{t+1} + γ Q(s_{t+1}, a_{t+1}) − Q(s_t, a_t)       (Eq. 18)
//               (r_{t+1} − Q(s_t, a_t) when s_{t+1} is terminal)
//   e_t(s,a)  = γλ e_{t−1}(s,a) + [s = s_t ∧ a = a_t]              (Eq. 16, accumulating)
//   Q(s,a)   += α δ_t e_t(s,a)   for every eligible pair            (Eq. 17)
// Traces start at 0 in every episode (Algorithm 1 initialises them once; an
// episode boundary is a terminal or an abort, after which nothing of the old
// episode should be credited). An episode cut off at max_steps_per_episode
// keeps its last update's bootstrap γ Q(s', a').
//
// Sparse traces: only pairs with e ≥ trace_cutoff are kept (a list of active
// pairs plus a slot per pair), so one step costs O(active pairs), never
// O(|S||A|); with γλ ≤ 0.99 and cutoff 1e-6 at most ~1400 pairs per episode
// are active. A dropped trace would have contributed less than
// α|δ|·cutoff·γλ/(1−γλ) over the rest of the episode.
//
// ε-greedy (4.3.4, 5.4.4): the greedy action (highest Q, lowest index on
// ties) with probability 1 − ε, otherwise one of the A(s) − 1 other actions
// uniformly; a state with one action always takes it.
//
// Deterministic for a seed: there is no other source of randomness than the
// sim::Rng passed in; train_sarsa gives episode k the stream
// Rng(seed).split(k), shared by the learner's ε-greedy draws and the
// environment's reset/step, so a run is a pure function of (environment,
// options) and train_many's results do not depend on the thread count.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "foresight/planning/learning/sparse_traces.hpp"
#include "foresight/runtime/core/progress.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight {

struct SarsaStep {
  int next_state = 0;   // 0..state_count()-1; ignored when terminal
  double reward = 0.0;  // r_{t+1}
  bool terminal = false;
};

// The simulated task. The state and action sets are fixed for a learning run
// (the learner lays out its Q-table from them once); an environment may keep
// hidden episode state (the person's true trajectory) between reset and step.
// One instance is used by one learner at a time (no const: step may mutate).
class SarsaEnvironment {
 public:
  virtual ~SarsaEnvironment() = default;
  virtual int state_count() const = 0;
  // Actions 0..action_count(s)-1; may be 0 for states the learner never
  // reaches non-terminally (it throws std::logic_error if it does).
  virtual int action_count(int state) const = 0;
  // Starts an episode; returns the start state.
  virtual int reset(sim::Rng& rng) = 0;
  // Executes `action` in `state` (the state reset/step last returned).
  virtual SarsaStep step(int state, int action, sim::Rng& rng) = 0;
  // The action the learner exploits in `state` (the state reset/step last
  // returned) with probability 1 − ε: the table's greedy action, unless the
  // environment runs a prior policy that the table only overrides (chapter
  // 5's "prior" variant, follow_variant.hpp).
  virtual int exploited_action(int state, const QTable& q) const { return q.greedy_action(state); }
};

// ε for episodes [from_episode, next breakpoint's from_episode).
struct EpsilonBreakpoint {
  int from_episode = 0;
  double epsilon = 0.1;
};
// Chapter 4: {{0, 0.4}, {k, 0.2}}; chapter 5: {{0, 0.35}}.
using EpsilonSchedule = std::vector<EpsilonBreakpoint>;

// ε of episode `episode` (0-based): the last breakpoint with from_episode <= episode.
double epsilon_at(const EpsilonSchedule& schedule, int episode);
// "0:0.4,6000:0.2" <-> schedule; parse throws std::invalid_argument.
EpsilonSchedule parse_epsilon_schedule(const std::string& text);
std::string format_epsilon_schedule(const EpsilonSchedule& schedule);

// Eq. 16 accumulates: a pair revisited within an episode gets e + 1.
// Replacing traces (Singh and Sutton 1996) reset it to 1 instead, so a state
// the agent loops in (waiting) is not credited several times for one return;
// an option for comparison, not the dissertation's default.
enum class TraceKind : std::uint8_t { kAccumulating = 0, kReplacing = 1 };

struct SarsaOptions {
  double alpha = 0.1;                              // learning rate, (0, 1]
  double gamma = 0.95;                             // discount, [0, 1]
  double lambda = 0.9;                             // trace decay, [0, 1]
  EpsilonSchedule epsilon_schedule = {{0, 0.35}};  // first breakpoint at episode 0, increasing, ε in [0, 1]
  int max_episodes = 4000;                         // >= 1
  int max_steps_per_episode = 100;                 // >= 1
  double initial_q = 0.0;
  std::uint64_t seed = 1;
  double trace_cutoff = 1e-6;                   // traces below this are dropped; 0 keeps every trace until episode end
  TraceKind traces = TraceKind::kAccumulating;  // Eq. 16
};
// Throws std::invalid_argument naming the first bad field.
void validate(const SarsaOptions& options);

struct SarsaEpisodeStats {
  double total_reward = 0.0;  // undiscounted sum of rewards (the learning curve)
  int steps = 0;              // transitions executed
  bool terminal = false;      // reached a terminal state (vs cut off at the step limit)
  double epsilon = 0.0;       // ε used in this episode
  int outcome = -1;           // the environment's verdict when it gives one: 1 succeeded, 0 failed, -1 none
};

// What an observer sees after the update of one step (test and debug hook).
struct SarsaTransition {
  int episode = 0;
  int step = 0;  // 0-based within the episode
  int state = 0;
  int action = 0;
  double reward = 0.0;
  bool terminal = false;
  int next_state = 0;   // valid when !terminal
  int next_action = 0;  // valid when !terminal
  double td_error = 0.0;
};

// The learner: a Q-table laid out from an environment, plus its traces. Use
// train_sarsa unless you need to run episodes one by one.
class SarsaLearner {
 public:
  using Observer = std::function<void(const SarsaLearner&, const SarsaTransition&)>;

  // Lays out the table from env.state_count()/action_count(); validates options.
  SarsaLearner(const SarsaEnvironment& env, const SarsaOptions& options);

  // One episode with exploration rate `epsilon`; `episode` only labels the
  // observer's transitions. Allocation-free once the trace list has grown.
  SarsaEpisodeStats run_episode(SarsaEnvironment& env, sim::Rng& rng, double epsilon, int episode = 0);

  // ε-greedy choice in `state`: draws nothing when A(s) = 1, else one word
  // (explore?) plus one more when exploring. Throws std::logic_error if A(s) = 0.
  int select_action(int state, double epsilon, sim::Rng& rng) const;
  // The same around a given exploited action (0..A(s)-1).
  int select_action(int state, int exploited, double epsilon, sim::Rng& rng) const;

  const QTable& q() const { return q_; }
  QTable& mutable_q() { return q_; }
  QTable release_q() { return std::move(q_); }
  // How often each pair was executed so far (same layout as q()).
  const QTable& visits() const { return visits_; }
  QTable release_visits() { return std::move(visits_); }
  // e(s, a) as of the last processed step (Eq. 16); 0 after an episode ends.
  double trace(int state, int action) const;
  std::size_t active_trace_count() const { return traces_.active_count(); }

  // Called after every step's update; empty by default (costs one branch).
  void set_observer(Observer observer) { observer_ = std::move(observer); }

 private:
  void update(std::size_t visited_pair, double td_error);
  void clear_traces();

  SarsaOptions options_;
  double decay_ = 0.0;  // γλ
  QTable q_;
  QTable visits_;
  SparseTraces traces_;
  Observer observer_;
};

struct SarsaResult {
  QTable q;
  QTable visits;                         // executions per pair (same layout as q)
  std::vector<SarsaEpisodeStats> curve;  // one per episode, in order
  SarsaOptions options;                  // as run (seed included)
};

// Runs options.max_episodes episodes; episode k uses Rng(options.seed).split(k).
// Progress: stage "sarsa", fraction of episodes done (at most ~200 reports).
SarsaResult train_sarsa(SarsaEnvironment& env, const SarsaOptions& options, ProgressSink& progress);

class LinearSarsaEnvironment;  // linear_sarsa_lambda.hpp

// Several independent tables (chapter 5: one per start destination).
struct SarsaProblem {
  std::string name;
  // Builds this problem's environment inside its worker thread (so
  // environments never share mutable state); called once. Exactly one of
  // the two is set: a tabular environment, or one of binary features
  // learned with linear function approximation (linear_sarsa_lambda.hpp).
  std::function<std::unique_ptr<SarsaEnvironment>()> make_environment;
  std::function<std::unique_ptr<LinearSarsaEnvironment>()> make_linear_environment;
  SarsaOptions options;  // seeds should differ per problem (e.g. sim::derive_seed(seed, i))
};

// Trains problems[i] into result[i] on up to `threads` threads (>= 1). Each
// problem has its own environment and RNG stream, so every table is
// bit-identical at any thread count. Progress: stage "sarsa", fraction of all
// episodes done, one report at a time. Rethrows the first exception.
std::vector<SarsaResult> train_many(const std::vector<SarsaProblem>& problems, int threads, ProgressSink& progress);
inline std::vector<SarsaResult> train_many(const std::vector<SarsaProblem>& problems, int threads) {
  NullProgress silent;
  return train_many(problems, threads, silent);
}

}  // namespace foresight

#include "foresight/planning/learning/linear_sarsa_lambda.hpp"

#include <stdexcept>
#include <string>

#include "episode_progress.hpp"

namespace foresight {
namespace {

std::vector<int> rows_of(const LinearSarsaEnvironment& env) {
  if (env.feature_count() < 1 || env.action_count() < 1)
    throw std::invalid_argument("linear SARSA: the environment needs at least one feature and one action");
  return std::vector<int>(static_cast<std::size_t>(env.feature_count()), env.action_count());
}

}  // namespace

double linear_value(const QTable& weights, const std::vector<int>& features, int action) {
  double q = 0.0;
  for (const int f : features) q += weights.value(f, action);
  return q;
}

int linear_greedy_action(const QTable& weights, const std::vector<int>& features) {
  const int actions = weights.state_count() > 0 ? weights.action_count(0) : 0;
  int best = 0;
  double best_q = linear_value(weights, features, 0);
  for (int a = 1; a < actions; ++a) {
    const double q = linear_value(weights, features, a);
    if (q > best_q) {
      best_q = q;
      best = a;
    }
  }
  return best;
}

int LinearSarsaEnvironment::exploited_action(const std::vector<int>& features, const QTable& weights) const {
  return linear_greedy_action(weights, features);
}

LinearSarsaLearner::LinearSarsaLearner(const LinearSarsaEnvironment& env, const SarsaOptions& options)
    : options_(options),
      actions_(env.action_count()),
      decay_(options.gamma * options.lambda),
      w_(rows_of(env), options.initial_q),
      visits_(rows_of(env), 0.0) {
  validate(options_);
  if (w_.pair_count() >= static_cast<std::size_t>(0x7fffffff))
    throw std::invalid_argument("linear SARSA: too many weights");
  traces_.reset(w_.pair_count());
}

int LinearSarsaLearner::choose(const LinearSarsaEnvironment& env, const std::vector<int>& features, double epsilon,
                               sim::Rng& rng) const {
  const int exploited = env.exploited_action(features, w_);
  if (exploited < 0 || exploited >= actions_)
    throw std::logic_error("linear SARSA: exploited action " + std::to_string(exploited) + " outside 0.." +
                           std::to_string(actions_ - 1));
  // As the tabular learner: one draw (explore?), one more when exploring.
  if (actions_ == 1 || !rng.bernoulli(epsilon)) return exploited;
  const int k = static_cast<int>(rng.uniform_int(0, actions_ - 2));
  return k >= exploited ? k + 1 : k;
}

void LinearSarsaLearner::mark(const std::vector<int>& features, int action) {
  const bool replacing = options_.traces == TraceKind::kReplacing;
  for (const int f : features) {
    if (f < 0 || f >= w_.state_count())
      throw std::logic_error("linear SARSA: feature " + std::to_string(f) + " outside 0.." +
                             std::to_string(w_.state_count() - 1));
    const std::size_t pair = w_.pair_index(f, action);
    visits_.mutable_values()[pair] += 1.0;
    double& z = traces_.activate(pair).trace;
    z = replacing ? 1.0 : z + 1.0;
  }
}

void LinearSarsaLearner::update_and_decay(double step) {
  double* values = w_.mutable_values().data();
  traces_.update_each(options_.trace_cutoff, [&](SparseTraces::Entry& t) {
    values[t.pair] += step * t.trace;
    t.trace *= decay_;
  });
}

void LinearSarsaLearner::clear_traces() { traces_.clear(); }

SarsaEpisodeStats LinearSarsaLearner::run_episode(LinearSarsaEnvironment& env, sim::Rng& rng, double epsilon) {
  clear_traces();
  SarsaEpisodeStats stats;
  stats.epsilon = epsilon;
  std::vector<int> features, next;
  env.reset(rng, features);
  int a = choose(env, features, epsilon, rng);
  for (int t = 0; t < options_.max_steps_per_episode; ++t) {
    const double q = linear_value(w_, features, a);
    const SarsaStep out = env.step(a, rng, next);
    stats.total_reward += out.reward;
    ++stats.steps;
    double td_error = out.reward - q;
    int a_next = -1;
    if (!out.terminal) {
      a_next = choose(env, next, epsilon, rng);
      td_error += options_.gamma * linear_value(w_, next, a_next);
    }
    mark(features, a);
    update_and_decay(options_.alpha / static_cast<double>(features.size()) * td_error);
    if (out.terminal) {
      stats.terminal = true;
      break;
    }
    features.swap(next);
    a = a_next;
  }
  clear_traces();
  stats.outcome = env.episode_outcome();
  return stats;
}

SarsaResult train_linear_sarsa(LinearSarsaEnvironment& env, const SarsaOptions& options, ProgressSink& progress) {
  validate(options);
  LinearSarsaLearner learner(env, options);
  SarsaResult result = detail::train_episodes(learner, options, progress,
                                              [&env](LinearSarsaLearner& l, sim::Rng& rng, double epsilon, int /*k*/) {
                                                return l.run_episode(env, rng, epsilon);
                                              });
  result.q = learner.release_weights();
  result.visits = learner.release_visits();
  return result;
}

}  // namespace foresight

#include "foresight/planning/learning/sarsa_lambda.hpp"

#include "episode_progress.hpp"
#include "foresight/planning/learning/linear_sarsa_lambda.hpp"
#include "foresight/runtime/core/parallel_for_indexed.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace foresight {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

std::vector<int> action_counts_of(const SarsaEnvironment& env) {
  const int n = env.state_count();
  require(n >= 0, "SarsaEnvironment: negative state_count");
  std::vector<int> counts(static_cast<std::size_t>(n));
  for (int s = 0; s < n; ++s) {
    counts[static_cast<std::size_t>(s)] = env.action_count(s);
    require(counts[static_cast<std::size_t>(s)] >= 0, "SarsaEnvironment: negative action_count");
  }
  return counts;
}

// Aggregates the per-problem "sarsa" fractions of train_many into one
// fraction of all episodes; one report at a time.
class ProblemsProgress {
 public:
  ProblemsProgress(ProgressSink& sink, const std::vector<SarsaProblem>& problems) : sink_(sink) {
    for (const auto& p : problems) {
      weights_.push_back(static_cast<double>(std::max(1, p.options.max_episodes)));
      total_ += weights_.back();
    }
    fractions_.assign(problems.size(), 0.0);
  }
  void report(std::size_t problem, double fraction) {
    std::lock_guard<std::mutex> lock(mutex_);
    fractions_[problem] = fraction;
    double done = 0.0;
    for (std::size_t i = 0; i < fractions_.size(); ++i) done += fractions_[i] * weights_[i];
    sink_.report("sarsa", total_ > 0.0 ? done / total_ : 1.0);
  }

 private:
  ProgressSink& sink_;
  std::vector<double> weights_;
  std::vector<double> fractions_;
  double total_ = 0.0;
  std::mutex mutex_;
};

class ProblemProgress final : public ProgressSink {
 public:
  ProblemProgress(ProblemsProgress& shared, std::size_t problem) : shared_(shared), problem_(problem) {}
  void report(std::string_view, double fraction) override { shared_.report(problem_, fraction); }

 private:
  ProblemsProgress& shared_;
  std::size_t problem_;
};

}  // namespace

// ---- ε schedule ---------------------------------------------------------------

double epsilon_at(const EpsilonSchedule& schedule, int episode) {
  double eps = schedule.empty() ? 0.0 : schedule.front().epsilon;
  for (const auto& b : schedule) {
    if (b.from_episode > episode) break;
    eps = b.epsilon;
  }
  return eps;
}

EpsilonSchedule parse_epsilon_schedule(const std::string& text) {
  EpsilonSchedule schedule;
  std::stringstream all(text);
  std::string item;
  while (std::getline(all, item, ',')) {
    EpsilonBreakpoint b;
    const auto colon = item.find(':');
    try {
      std::size_t used = 0;
      if (colon == std::string::npos) {
        b.from_episode = 0;
        b.epsilon = std::stod(item, &used);
        require(used == item.size(), "");
      } else {
        const std::string ep = item.substr(0, colon);
        const std::string ev = item.substr(colon + 1);
        b.from_episode = std::stoi(ep, &used);
        require(used == ep.size(), "");
        b.epsilon = std::stod(ev, &used);
        require(used == ev.size(), "");
      }
    } catch (const std::exception&) {
      throw std::invalid_argument("epsilon schedule '" + text + "': cannot parse '" + item +
                                  "' (expected EPISODE:EPSILON, e.g. 0:0.4,6000:0.2)");
    }
    schedule.push_back(b);
  }
  SarsaOptions probe;
  probe.epsilon_schedule = schedule;
  validate(probe);
  return schedule;
}

std::string format_epsilon_schedule(const EpsilonSchedule& schedule) {
  std::ostringstream out;
  out.precision(17);
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    if (i) out << ',';
    out << schedule[i].from_episode << ':' << schedule[i].epsilon;
  }
  return out.str();
}

void validate(const SarsaOptions& o) {
  require(o.alpha > 0.0 && o.alpha <= 1.0, "sarsa: alpha must be in (0, 1]");
  require(o.gamma >= 0.0 && o.gamma <= 1.0, "sarsa: gamma must be in [0, 1]");
  require(o.lambda >= 0.0 && o.lambda <= 1.0, "sarsa: lambda must be in [0, 1]");
  require(!o.epsilon_schedule.empty(), "sarsa: epsilon_schedule is empty");
  require(o.epsilon_schedule.front().from_episode == 0, "sarsa: epsilon_schedule must start at episode 0");
  for (std::size_t i = 0; i < o.epsilon_schedule.size(); ++i) {
    const auto& b = o.epsilon_schedule[i];
    require(b.epsilon >= 0.0 && b.epsilon <= 1.0, "sarsa: epsilon must be in [0, 1]");
    require(i == 0 || b.from_episode > o.epsilon_schedule[i - 1].from_episode,
            "sarsa: epsilon_schedule episodes must increase");
  }
  require(o.max_episodes >= 1, "sarsa: max_episodes must be at least 1");
  require(o.max_steps_per_episode >= 1, "sarsa: max_steps_per_episode must be at least 1");
  require(std::isfinite(o.initial_q), "sarsa: initial_q must be finite");
  require(o.trace_cutoff >= 0.0 && o.trace_cutoff < 1.0, "sarsa: trace_cutoff must be in [0, 1)");
}

// ---- learner --------------------------------------------------------------------

SarsaLearner::SarsaLearner(const SarsaEnvironment& env, const SarsaOptions& options)
    : options_(options),
      decay_(options.gamma * options.lambda),
      q_(action_counts_of(env), options.initial_q),
      visits_(action_counts_of(env), 0.0) {
  validate(options_);
  require(q_.pair_count() < static_cast<std::size_t>(0x7fffffff), "sarsa: too many state-action pairs");
  traces_.reset(q_.pair_count());
  traces_.reserve(
      std::min<std::size_t>(q_.pair_count(), 4u * static_cast<std::size_t>(options_.max_steps_per_episode)));
}

int SarsaLearner::select_action(int state, double epsilon, sim::Rng& rng) const {
  if (q_.action_count(state) <= 0) throw std::logic_error("sarsa: state " + std::to_string(state) + " has no actions");
  return select_action(state, q_.greedy_action(state), epsilon, rng);
}

int SarsaLearner::select_action(int state, int greedy, double epsilon, sim::Rng& rng) const {
  const int n = q_.action_count(state);
  if (n <= 0) throw std::logic_error("sarsa: state " + std::to_string(state) + " has no actions");
  if (greedy < 0 || greedy >= n)
    throw std::logic_error("sarsa: exploited action " + std::to_string(greedy) + " outside 0.." +
                           std::to_string(n - 1));
  if (n == 1) return greedy;
  if (!rng.bernoulli(epsilon)) return greedy;
  const int k = static_cast<int>(rng.uniform_int(0, n - 2));  // one of the n - 1 non-greedy actions
  return k >= greedy ? k + 1 : k;
}

double SarsaLearner::trace(int state, int action) const { return traces_.trace(q_.pair_index(state, action)); }

void SarsaLearner::update(std::size_t visited_pair, double td_error) {
  traces_.activate(visited_pair);
  const double step = options_.alpha * td_error;
  const bool replacing = options_.traces == TraceKind::kReplacing;
  double* values = q_.mutable_values().data();
  traces_.update_each(options_.trace_cutoff, [&](SparseTraces::Entry& t) {
    if (t.pair != visited_pair) {
      t.trace *= decay_;
    } else {
      t.trace = replacing ? 1.0 : decay_ * t.trace + 1.0;  // Eq. 16 (accumulating), or replacing
    }
    values[t.pair] += step * t.trace;  // Eq. 17
  });
}

void SarsaLearner::clear_traces() { traces_.clear(); }

SarsaEpisodeStats SarsaLearner::run_episode(SarsaEnvironment& env, sim::Rng& rng, double epsilon, int episode) {
  clear_traces();
  SarsaEpisodeStats stats;
  stats.epsilon = epsilon;
  const int n_states = q_.state_count();
  auto check_state = [&](int s) {
    if (s < 0 || s >= n_states) {
      throw std::logic_error("sarsa: environment returned state " + std::to_string(s) + " outside 0.." +
                             std::to_string(n_states - 1));
    }
  };
  int s = env.reset(rng);
  check_state(s);
  auto choose = [&](int state) {
    if (q_.action_count(state) <= 0)
      throw std::logic_error("sarsa: state " + std::to_string(state) + " has no actions");
    return select_action(state, env.exploited_action(state, q_), epsilon, rng);
  };
  int a = choose(s);
  for (int t = 0; t < options_.max_steps_per_episode; ++t) {
    const SarsaStep out = env.step(s, a, rng);
    stats.total_reward += out.reward;
    ++stats.steps;
    const std::size_t pair = q_.pair_index(s, a);
    visits_.mutable_values()[pair] += 1.0;
    double target = out.reward;
    int s_next = -1;
    int a_next = -1;
    if (!out.terminal) {
      s_next = out.next_state;
      check_state(s_next);
      a_next = choose(s_next);
      target += options_.gamma * q_.value(s_next, a_next);  // Q_t, before this step's update
    }
    const double td_error = target - q_.values()[pair];  // Eq. 18
    update(pair, td_error);
    if (observer_) {
      observer_(*this, SarsaTransition{episode, t, s, a, out.reward, out.terminal, s_next, a_next, td_error});
    }
    if (out.terminal) {
      stats.terminal = true;
      break;
    }
    s = s_next;
    a = a_next;
  }
  clear_traces();
  return stats;
}

// ---- training -------------------------------------------------------------------

SarsaResult train_sarsa(SarsaEnvironment& env, const SarsaOptions& options, ProgressSink& progress) {
  validate(options);
  SarsaLearner learner(env, options);
  SarsaResult result = detail::train_episodes(
      learner, options, progress,
      [&env](SarsaLearner& l, sim::Rng& rng, double epsilon, int k) { return l.run_episode(env, rng, epsilon, k); });
  result.q = learner.release_q();
  result.visits = learner.release_visits();
  return result;
}

std::vector<SarsaResult> train_many(const std::vector<SarsaProblem>& problems, int threads, ProgressSink& progress) {
  require(threads >= 1, "train_many: threads must be at least 1");
  for (const auto& p : problems) {
    require(static_cast<bool>(p.make_environment) != static_cast<bool>(p.make_linear_environment),
            "train_many: problem '" + p.name + "' needs exactly one environment");
    validate(p.options);
  }
  std::vector<SarsaResult> results(problems.size());
  ProblemsProgress shared(progress, problems);
  parallel_for_indexed(threads, problems.size(), [&](std::size_t i) {
    ProblemProgress sink(shared, i);
    if (problems[i].make_linear_environment) {
      const std::unique_ptr<LinearSarsaEnvironment> env = problems[i].make_linear_environment();
      if (!env) throw std::invalid_argument("train_many: problem '" + problems[i].name + "' made no environment");
      results[i] = train_linear_sarsa(*env, problems[i].options, sink);
      return;
    }
    const std::unique_ptr<SarsaEnvironment> env = problems[i].make_environment();
    if (!env) throw std::invalid_argument("train_many: problem '" + problems[i].name + "' made no environment");
    results[i] = train_sarsa(*env, problems[i].options, sink);
  });
  return results;
}

}  // namespace foresight

#pragma once
// Private: the learners' episode loop (tabular and linear SARSA(λ)) and its
// progress: at most ~200 reports per run, and always the final 1.0.
#include <algorithm>
#include <cstdint>

#include "foresight/planning/learning/sarsa_lambda.hpp"
#include "foresight/runtime/core/progress.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight::detail {

class EpisodeProgress {
 public:
  EpisodeProgress(ProgressSink& sink, int episodes)
      : sink_(sink), episodes_(episodes), every_(std::max(1, episodes / 200)) {}
  void done(int finished) {
    if (finished == episodes_ || finished % every_ == 0) {
      sink_.report("sarsa", static_cast<double>(finished) / episodes_);
    }
  }

 private:
  ProgressSink& sink_;
  int episodes_;
  int every_;
};

// options.max_episodes episodes of `learner` (its values and visit counts
// released into the result): episode k draws from Rng(options.seed).split(k)
// with ε from the schedule; `run(learner, rng, epsilon, k)` runs one.
template <class Learner, class RunEpisode>
SarsaResult train_episodes(Learner& learner, const SarsaOptions& options, ProgressSink& progress, RunEpisode run) {
  SarsaResult result;
  result.options = options;
  result.curve.reserve(static_cast<std::size_t>(options.max_episodes));
  const sim::Rng master(options.seed);
  EpisodeProgress report(progress, options.max_episodes);
  for (int k = 0; k < options.max_episodes; ++k) {
    sim::Rng rng = master.split(static_cast<std::uint64_t>(k));
    result.curve.push_back(run(learner, rng, epsilon_at(options.epsilon_schedule, k), k));
    report.done(k + 1);
  }
  return result;
}

}  // namespace foresight::detail

#pragma once
// Private: the learners' progress over the episodes of one run (tabular and
// linear SARSA(λ)): at most ~200 reports per run, and always the final 1.0.
#include <algorithm>

#include "foresight/runtime/core/progress.hpp"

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

}  // namespace foresight::detail

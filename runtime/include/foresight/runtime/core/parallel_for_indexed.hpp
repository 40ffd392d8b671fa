#pragma once
// Indexed jobs on a few threads, the one worker loop of the library (paired
// benchmarks, SARSA(λ) training, OMPL edge routes): job i writes its result
// into slot i, so the results never depend on the thread count or on the
// order in which threads pick jobs. Jobs are taken in index order; after a
// failure no new job starts, and the failure of the lowest index is
// rethrown, the same one at any thread count (every lower job had started).
#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>

#include "foresight/runtime/core/progress.hpp"

namespace foresight {

// Progress from several threads: one report at a time, only when the shown
// fraction moves by at least 0.5 % (and always at the end).
class SharedProgress {
 public:
  SharedProgress(ProgressSink& sink, std::string stage, std::size_t total)
      : sink_(sink), stage_(std::move(stage)), total_(total) {}
  void start() { sink_.report(stage_, 0.0); }
  void one_done();

 private:
  static constexpr double kStep = 0.005;
  ProgressSink& sink_;
  std::string stage_;
  std::size_t total_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
  double last_ = 0.0;
};

// Runs job(0) .. job(total - 1) on min(threads, total) threads (inline for
// one), calling progress->one_done() after each job that returns, when given.
void parallel_for_indexed(int threads, std::size_t total, const std::function<void(std::size_t)>& job,
                          SharedProgress* progress = nullptr);

}  // namespace foresight

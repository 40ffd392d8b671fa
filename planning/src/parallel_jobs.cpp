#include "foresight/planning/parallel_jobs.hpp"

#include <algorithm>
#include <exception>

#include "foresight/planning/thread_pool.hpp"

namespace foresight {

void SharedProgress::one_done() {
  const std::size_t done = ++done_;
  const double f = static_cast<double>(done) / static_cast<double>(total_);
  std::lock_guard<std::mutex> lock(mutex_);
  if ((done == total_ || f - last_ >= kStep) && f > last_) {
    last_ = f;
    sink_.report(stage_, f);
  }
}

void run_jobs(int threads, std::size_t total, const std::function<void(std::size_t)>& job, SharedProgress* progress) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (;;) {
      if (failed.load()) return;
      const std::size_t item = next++;
      if (item >= total) return;
      try {
        job(item);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
      if (progress != nullptr) progress->one_done();
    }
  };
  const int n = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), std::max<std::size_t>(total, 1)));
  run_on_threads(n, worker);
  if (error) std::rethrow_exception(error);
}

}  // namespace foresight

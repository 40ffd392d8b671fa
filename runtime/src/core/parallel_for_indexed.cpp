#include "foresight/runtime/core/parallel_for_indexed.hpp"

#include <algorithm>
#include <exception>
#include <limits>
#include <thread>
#include <vector>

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

void parallel_for_indexed(int threads, std::size_t total, const std::function<void(std::size_t)>& job,
                          SharedProgress* progress) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::exception_ptr error;
  std::size_t error_index = std::numeric_limits<std::size_t>::max();
  auto worker = [&] {
    for (;;) {
      if (failed.load()) return;
      const std::size_t item = next++;
      if (item >= total) return;
      try {
        job(item);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (item < error_index) {
          error_index = item;
          error = std::current_exception();
        }
        failed = true;
        return;
      }
      if (progress != nullptr) progress->one_done();
    }
  };
  const auto n = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), std::max<std::size_t>(total, 1));
  if (n <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(n);
    for (std::size_t t = 0; t < n; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace foresight

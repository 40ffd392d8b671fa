#pragma once
// Runs `worker` on `threads` threads (inline when 1) and joins them. Workers
// pull their own jobs (e.g. from an atomic counter) and write results by job
// index, so what they compute never depends on the thread count.
#include <functional>
#include <thread>
#include <vector>

namespace foresight {

inline void run_on_threads(int threads, const std::function<void()>& worker) {
  if (threads <= 1) {
    worker();
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
}

}  // namespace foresight

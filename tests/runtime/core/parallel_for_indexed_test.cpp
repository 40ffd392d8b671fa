#include "foresight/runtime/core/parallel_for_indexed.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "recording_progress.hpp"

namespace foresight {
namespace {

TEST(ParallelForIndexed, RunsEveryIndexOnceAtAnyThreadCount) {
  for (int threads : {1, 2, 3, 8}) {
    std::vector<std::atomic<int>> hits(101);
    parallel_for_indexed(threads, hits.size(), [&](std::size_t i) { ++hits[i]; });
    for (std::size_t i = 0; i < hits.size(); ++i) EXPECT_EQ(hits[i].load(), 1) << i << " at " << threads << " threads";
  }
  parallel_for_indexed(4, 0, [](std::size_t) { FAIL() << "no job to run"; });
}

TEST(ParallelForIndexed, RethrowsTheLowestFailingIndexAtAnyThreadCount) {
  for (int threads : {1, 2, 4}) {
    try {
      parallel_for_indexed(threads, 64, [](std::size_t i) {
        if (i == 5 || i == 6 || i == 40) throw std::runtime_error("job " + std::to_string(i));
      });
      FAIL() << "no exception at " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "job 5") << threads << " threads";
    }
  }
}

TEST(ParallelForIndexed, NoNewJobStartsAfterAFailure) {
  std::atomic<int> started{0};
  EXPECT_THROW(parallel_for_indexed(1, 1000,
                                    [&](std::size_t i) {
                                      ++started;
                                      if (i == 3) throw std::runtime_error("stop");
                                    }),
               std::runtime_error);
  EXPECT_EQ(started.load(), 4);
}

TEST(ParallelForIndexed, ReportsProgressUpToOne) {
  test::RecordingProgress sink;
  SharedProgress progress(sink, "jobs", 1000);
  progress.start();
  parallel_for_indexed(
      3, 1000, [](std::size_t) {}, &progress);
  ASSERT_FALSE(sink.fractions.empty());
  EXPECT_EQ(sink.fractions.front(), 0.0);
  EXPECT_EQ(sink.fractions.back(), 1.0);
  EXPECT_LE(sink.fractions.size(), 202u) << "at most one report per 0.5 %";
  for (std::size_t k = 1; k < sink.fractions.size(); ++k) EXPECT_GT(sink.fractions[k], sink.fractions[k - 1]);
  for (const std::string& s : sink.stages) EXPECT_EQ(s, "jobs");
}

}  // namespace
}  // namespace foresight

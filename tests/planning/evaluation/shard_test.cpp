// The K/N spec of --shard and the run block of each shard.
#include "foresight/planning/evaluation/shard.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace foresight {
namespace {

TEST(ShardSpec, ParsesKOverN) {
  const ShardSpec s = parse_shard_spec("3/8");
  EXPECT_EQ(s.k, 3);
  EXPECT_EQ(s.n, 8);
  EXPECT_EQ(parse_shard_spec("1/1").n, 1);
  EXPECT_EQ(parse_shard_spec("1000000/1000000").k, 1000000);
}

TEST(ShardSpec, RefusesOutOfRangeAndMalformedSpecs) {
  for (const char* bad : {"0/3", "4/3", "1/0", "0/0", "", "/", "3", "1/", "/3", "a/3", "1/b", "-1/3", "+1/3", " 1/3",
                          "1/3 ", "1/3/3", "1.0/3", "1/2000000"}) {
    EXPECT_THROW(parse_shard_spec(bad), std::invalid_argument) << bad;
  }
}

TEST(ShardRunRange, BlocksTileTheRunsInOrder) {
  for (const int runs : {0, 1, 2, 7, 10, 1000, 999983}) {
    for (const int n : {1, 2, 3, 7, 16, 1000}) {
      int next = 0;
      int smallest = runs, largest = 0;
      for (int k = 1; k <= n; ++k) {
        const RunRange r = shard_run_range(ShardSpec{k, n}, runs);
        EXPECT_EQ(r.begin, next) << runs << " runs, shard " << k << "/" << n;
        EXPECT_GE(r.size(), 0);
        smallest = std::min(smallest, r.size());
        largest = std::max(largest, r.size());
        next = r.end;
      }
      EXPECT_EQ(next, runs) << runs << " runs, " << n << " shards";
      EXPECT_LE(largest - smallest, 1) << "blocks differ by at most one run";
    }
  }
  const RunRange r = shard_run_range(ShardSpec{2, 3}, 7);
  EXPECT_EQ(r.begin, 2);
  EXPECT_EQ(r.end, 4);
}

TEST(ShardRunRange, LargeRunCountsDoNotOverflow) {
  const RunRange r = shard_run_range(ShardSpec{999999, 1000000}, 2000000000);
  EXPECT_EQ(r.begin, 1999996000);
  EXPECT_EQ(r.end, 1999998000);
}

TEST(CheckedRunRange, AllRunsByDefaultAndRefusesRangesOutside) {
  EXPECT_EQ(checked_run_range(std::nullopt, 5).end, 5);
  EXPECT_EQ(checked_run_range(RunRange{1, 3}, 5).begin, 1);
  EXPECT_THROW(checked_run_range(RunRange{-1, 3}, 5), std::invalid_argument);
  EXPECT_THROW(checked_run_range(RunRange{3, 2}, 5), std::invalid_argument);
  EXPECT_THROW(checked_run_range(RunRange{0, 6}, 5), std::invalid_argument);
}

}  // namespace
}  // namespace foresight

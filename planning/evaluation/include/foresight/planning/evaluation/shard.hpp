#pragma once
// Splitting a benchmark's runs over machines (docs/cluster.md): shard K of N
// runs a contiguous block of the run indices, and run k keeps the seed
// sim::episode_seed(seed, k) it has in the unsharded run, so the parts merge
// into exactly the unsharded result.
#include <optional>
#include <string>

namespace foresight {

// Run indices [begin, end).
struct RunRange {
  int begin = 0;
  int end = 0;
  int size() const { return end - begin; }
};

// Shard k of n, 1 <= k <= n.
struct ShardSpec {
  int k = 1;
  int n = 1;
};

// "K/N" -> {K, N}. Throws std::invalid_argument naming the problem for
// anything but two decimal integers with 1 <= K <= N <= 1000000.
ShardSpec parse_shard_spec(const std::string& text);

// The runs of shard k of n among `runs`: [floor((k-1) runs / n), floor(k runs / n)).
// The blocks of k = 1..n tile [0, runs) in order; a block is empty when n > runs.
// Throws std::invalid_argument for an invalid spec or runs < 0.
RunRange shard_run_range(const ShardSpec& shard, int runs);

// The range a benchmark runs: `range` checked against `runs` (0 <= begin <=
// end <= runs), or all runs when `range` is empty. Throws std::invalid_argument.
RunRange checked_run_range(const std::optional<RunRange>& range, int runs);

}  // namespace foresight

#include "foresight/planning/evaluation/shard.hpp"

#include <cstdint>
#include <stdexcept>

namespace foresight {

namespace {

constexpr long long kMaxShards = 1000000;

// A decimal integer without sign or spaces, at most kMaxShards; -1 otherwise.
long long parse_count(const std::string& text) {
  if (text.empty() || text.size() > 7) return -1;
  long long v = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return -1;
    v = v * 10 + (c - '0');
  }
  return v <= kMaxShards ? v : -1;
}

}  // namespace

ShardSpec parse_shard_spec(const std::string& text) {
  const std::size_t slash = text.find('/');
  const std::string what = "'" + text + "' ";
  if (slash == std::string::npos) throw std::invalid_argument(what + "must be K/N, e.g. 2/8");
  const long long k = parse_count(text.substr(0, slash));
  const long long n = parse_count(text.substr(slash + 1));
  if (k < 0 || n < 0) throw std::invalid_argument(what + "must be K/N with whole numbers up to 1000000, e.g. 2/8");
  if (n < 1) throw std::invalid_argument(what + "needs N >= 1");
  if (k < 1 || k > n) throw std::invalid_argument(what + "needs 1 <= K <= N");
  return ShardSpec{static_cast<int>(k), static_cast<int>(n)};
}

RunRange shard_run_range(const ShardSpec& shard, int runs) {
  if (shard.n < 1 || shard.k < 1 || shard.k > shard.n) throw std::invalid_argument("shard: needs 1 <= K <= N");
  if (runs < 0) throw std::invalid_argument("shard: runs must be >= 0");
  const auto bound = [&](long long k) {
    return static_cast<int>(k * static_cast<long long>(runs) / static_cast<long long>(shard.n));
  };
  return RunRange{bound(shard.k - 1), bound(shard.k)};
}

RunRange checked_run_range(const std::optional<RunRange>& range, int runs) {
  if (!range) return RunRange{0, runs};
  if (range->begin < 0 || range->begin > range->end || range->end > runs) {
    throw std::invalid_argument("run range [" + std::to_string(range->begin) + ", " + std::to_string(range->end) +
                                ") is not inside [0, " + std::to_string(runs) + ")");
  }
  return *range;
}

}  // namespace foresight

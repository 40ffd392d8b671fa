// The engine's refill without a branch per word (rng.hpp): GCC keeps a
// loop's if-conversion by default only where it vectorises the loop. Before
// the includes, so that the engine's template code parsed here carries it.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC optimize("tree-loop-if-convert")
#endif
#include "foresight/runtime/sim/rng.hpp"

#include <cmath>
#include <limits>

namespace foresight::sim {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream_id) {
  // Two rounds so that (seed, id) and (seed', id') with seed ^ id == seed' ^ id'
  // still land far apart.
  return splitmix64(splitmix64(seed) ^ splitmix64(stream_id + 0x632BE59BD9B4E019ull));
}

void Rng::refill() {
  if (!engine_) engine_.emplace(seed_);
  Engine& engine = *engine_;
  for (std::uint64_t& word : block_) word = engine();
  next_ = 0;
}

std::int64_t Rng::uniform_int(std::int64_t lo, std::int64_t hi) {
  const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo) + 1;
  if (span == 0) return static_cast<std::int64_t>(next_u64());  // the full 64-bit range
  // Reject the lowest (2^64 mod span) words so every residue is equally likely.
  const std::uint64_t threshold = (0 - span) % span;
  std::uint64_t x = next_u64();
  while (x < threshold) x = next_u64();
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + x % span);
}

std::size_t Rng::discrete(const std::vector<double>& weights) {
  double total = 0.0;
  for (double w : weights) {
    if (w > 0.0) total += w;  // false for NaN
  }
  if (!(total > 0.0) || !std::isfinite(total)) return weights.size();
  const double target = uniform01() * total;
  double acc = 0.0;
  std::size_t last_positive = weights.size();
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (!(weights[i] > 0.0)) continue;
    acc += weights[i];
    last_positive = i;
    if (target < acc) return i;
  }
  return last_positive;  // rounding: target landed on the total
}

}  // namespace foresight::sim

#pragma once
// Seeded random numbers for the simulator (STYLE.md: no global RNG; every
// random component takes a seed or an Rng).
//
// Rng wraps std::mt19937_64, whose output sequence the C++ standard fixes, and
// turns its 64-bit words into uniforms with its own arithmetic instead of the
// <random> distributions (whose algorithms differ between standard libraries):
// one seed gives one episode on every compiler.
//
// Streams: split(stream_id) derives a new generator from this generator's
// *seed* (never from its state), so a component's stream does not depend on
// how much any other component drew, and episode k's world is the same
// whether it runs first, last, alone or on another thread.
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace foresight::sim {

// A well-mixed seed for sub-stream `stream_id` of `seed` (SplitMix64 finaliser
// over both); distinct stream ids give unrelated seeds.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream_id);

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : seed_(seed), engine_(seed) {}

  std::uint64_t seed() const { return seed_; }
  // An independent generator for `stream_id`; depends on seed() only.
  Rng split(std::uint64_t stream_id) const { return Rng(derive_seed(seed_, stream_id)); }

  std::uint64_t next_u64() { return engine_(); }
  // Uniform in [0, 1), 53 random bits.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi); returns lo when lo == hi.
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Uniform integer in [lo, hi] (inclusive), without modulo bias; requires lo <= hi.
  std::int64_t uniform_int(std::int64_t lo, std::int64_t hi);
  // True with probability p (p <= 0 never, p >= 1 always); draws one word.
  bool bernoulli(double p) { return uniform01() < p; }
  // Index i with probability weights[i] / sum; negative and NaN weights count
  // as 0. Returns weights.size() when no weight is positive (draws nothing then).
  std::size_t discrete(const std::vector<double>& weights);

 private:
  std::uint64_t seed_;
  std::mt19937_64 engine_;
};

// Seed of episode `episode` of an experiment run with `master_seed`; every
// method of a paired comparison builds its world for episode k from this.
inline std::uint64_t episode_seed(std::uint64_t master_seed, std::uint64_t episode) {
  return Rng(master_seed).split(episode).seed();
}

}  // namespace foresight::sim

#pragma once
// Seeded random numbers for the simulator (STYLE.md: no global RNG; every
// random component takes a seed or an Rng).
//
// Rng wraps std::mt19937_64, whose output sequence the C++ standard fixes, and
// turns its 64-bit words into uniforms with its own arithmetic instead of the
// <random> distributions (whose algorithms differ between standard libraries):
// one seed gives one episode on every compiler.
//
// Speed: the engine runs in rng.cpp only, one block of its words at a time,
// seeded on the first draw (a stream split off and never drawn from costs
// nothing). libstdc++'s refill of the state compiles, as GCC instantiates it
// elsewhere, to a branch on each word's random low bit (mispredicted every
// second word: 5.3 ns a word on the project's machine); rng.cpp is compiled
// so that it keeps the branch-free form (1.8 ns), and the engine is an
// instantiation of its own (std::mt19937_64's parameters over unsigned long
// long), so no other library's copy of the refill can stand in for it.
//
// Streams: split(stream_id) derives a new generator from this generator's
// *seed* (never from its state), so a component's stream does not depend on
// how much any other component drew, and episode k's world is the same
// whether it runs first, last, alone or on another thread.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

namespace foresight::sim {

// A well-mixed seed for sub-stream `stream_id` of `seed` (SplitMix64 finaliser
// over both); distinct stream ids give unrelated seeds.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream_id);

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : seed_(seed) {}

  std::uint64_t seed() const { return seed_; }
  // An independent generator for `stream_id`; depends on seed() only.
  Rng split(std::uint64_t stream_id) const { return Rng(derive_seed(seed_, stream_id)); }

  std::uint64_t next_u64() {
    if (next_ == kBlock) refill();
    return block_[next_++];
  }
  // Uniform in [0, 1), 53 random bits.
  double uniform01() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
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
  // std::mt19937_64, word for word (rng_test.cpp compares them).
  using Engine = std::mersenne_twister_engine<unsigned long long, 64, 312, 156, 31, 0xb5026f5aa96619e9ULL, 29,
                                              0x5555555555555555ULL, 17, 0x71d67fffeda60000ULL, 37,
                                              0xfff7eee000000000ULL, 43, 6364136223846793005ULL>;
  // Words drawn at once: the engine's state, so that each block is one regeneration of it.
  static constexpr std::size_t kBlock = 312;
  // The engine's next block of words (seeding it first).
  void refill();

  std::uint64_t seed_;
  std::optional<Engine> engine_;  // seeded on the first draw
  std::size_t next_ = kBlock;     // block_ is used up
  std::array<std::uint64_t, kBlock> block_{};
};

// Seed of episode `episode` of an experiment run with `master_seed`; every
// method of a paired comparison builds its world for episode k from this.
inline std::uint64_t episode_seed(std::uint64_t master_seed, std::uint64_t episode) {
  return Rng(master_seed).split(episode).seed();
}

}  // namespace foresight::sim

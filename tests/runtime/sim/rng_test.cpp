#include "foresight/runtime/sim/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

namespace foresight::sim {
namespace {

TEST(SimRng, EngineIsTheStandardMt19937_64) {
  // The C++ standard fixes this value ([rand.predef]): the same seed gives
  // the same words with every standard library.
  Rng rng(5489);
  std::uint64_t x = 0;
  for (int i = 0; i < 10000; ++i) x = rng.next_u64();
  EXPECT_EQ(x, 9981545732273789042ull);
}

TEST(SimRng, WordsAreStdMt19937_64sAcrossBlocksAndCopies) {
  // Rng draws its engine's words a block at a time and seeds it on the first
  // draw (rng.hpp): the words must still be std::mt19937_64's, one for one,
  // and a copy taken before the first draw or inside a block must go on as
  // the original does.
  for (const std::uint64_t seed : {0ull, 1ull, 5489ull, 0x9E3779B97F4A7C15ull}) {
    std::mt19937_64 reference(seed);
    Rng rng(seed);
    const Rng unseeded = rng;
    std::optional<Rng> copy;
    for (int i = 0; i < 1000; ++i) {  // three blocks and a part
      if (i == 400) copy = rng;
      ASSERT_EQ(rng.next_u64(), reference()) << "seed " << seed << ", word " << i;
    }
    Rng again = unseeded;
    std::mt19937_64 from_start(seed);
    for (int i = 0; i < 500; ++i) ASSERT_EQ(again.next_u64(), from_start());
    std::mt19937_64 from_400(seed);
    from_400.discard(400);
    for (int i = 0; i < 500; ++i) ASSERT_EQ(copy->next_u64(), from_400());
  }
}

TEST(SimRng, SameSeedSameSequenceDifferentSeedDifferent) {
  Rng a(42), b(42), c(43);
  int same_as_c = 0;
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform01();
    EXPECT_EQ(x, b.uniform01());
    if (x == c.uniform01()) ++same_as_c;
  }
  EXPECT_LT(same_as_c, 2);
}

TEST(SimRng, SplitDependsOnTheSeedOnlyNotOnTheState) {
  Rng fresh(7);
  Rng used(7);
  for (int i = 0; i < 1000; ++i) used.next_u64();
  Rng s1 = fresh.split(3), s2 = used.split(3);
  EXPECT_EQ(s1.seed(), s2.seed());
  for (int i = 0; i < 10; ++i) EXPECT_EQ(s1.next_u64(), s2.next_u64());
  // Distinct streams and parents give distinct seeds.
  EXPECT_NE(fresh.split(3).seed(), fresh.split(4).seed());
  EXPECT_NE(fresh.split(3).seed(), Rng(8).split(3).seed());
  EXPECT_NE(fresh.split(0).seed(), fresh.seed());
  EXPECT_EQ(episode_seed(7, 3), fresh.split(3).seed());
  EXPECT_NE(episode_seed(7, 3), episode_seed(7, 4));
}

TEST(SimRng, UniformStaysInItsInterval) {
  Rng rng(1);
  double lo = 1.0, hi = 0.0, sum = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.uniform(2.0, 5.0);
    ASSERT_GE(x, 2.0);
    ASSERT_LT(x, 5.0);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    sum += x;
  }
  EXPECT_NEAR(sum / n, 3.5, 0.02);
  EXPECT_EQ(rng.uniform(1.5, 1.5), 1.5);
}

TEST(SimRng, UniformIntIsInclusiveAndUnbiased) {
  Rng rng(2);
  std::vector<int> counts(5, 0);
  const int n = 50000;
  for (int i = 0; i < n; ++i) {
    const auto x = rng.uniform_int(3, 7);
    ASSERT_GE(x, 3);
    ASSERT_LE(x, 7);
    ++counts[static_cast<std::size_t>(x - 3)];
  }
  for (int c : counts) EXPECT_NEAR(c, n / 5.0, 5 * std::sqrt(n * 0.2 * 0.8));
  EXPECT_EQ(rng.uniform_int(4, 4), 4);
}

TEST(SimRng, DiscreteFollowsTheWeights) {
  Rng rng(3);
  const std::vector<double> w = {1.0, 0.0, 3.0, -2.0};
  std::vector<int> counts(4, 0);
  const int n = 40000;
  for (int i = 0; i < n; ++i) ++counts[rng.discrete(w)];
  EXPECT_EQ(counts[1], 0);
  EXPECT_EQ(counts[3], 0);
  EXPECT_NEAR(counts[2] / static_cast<double>(n), 0.75, 0.01);
  EXPECT_EQ(rng.discrete({0.0, -1.0}), 2u);
  EXPECT_EQ(rng.discrete({}), 0u);
}

}  // namespace
}  // namespace foresight::sim

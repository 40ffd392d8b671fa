// Paired statistics against values computed by hand (closed-form Student-t
// CDFs for 1, 2 and 4 degrees of freedom, tabulated quantiles).
#include "foresight/planning/evaluation/paired_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "foresight/runtime/core/math.hpp"

namespace foresight {
namespace {

TEST(PairedStatistics, MeanMedianStddev) {
  EXPECT_DOUBLE_EQ(mean({1, 2, 3, 4, 5}), 3.0);
  EXPECT_DOUBLE_EQ(median({5, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(median({5, 1, 3}), 3.0);
  EXPECT_DOUBLE_EQ(median({7}), 7.0);
  EXPECT_NEAR(sample_stddev({1, 2, 3, 4, 5}), std::sqrt(2.5), 1e-12);
  EXPECT_TRUE(std::isnan(mean({})));
  EXPECT_TRUE(std::isnan(median({})));
  EXPECT_TRUE(std::isnan(sample_stddev({4})));
}

TEST(PairedStatistics, StudentQuantilesMatchTables) {
  EXPECT_NEAR(student_t_975(1), 12.7062047362, 1e-8);
  EXPECT_NEAR(student_t_975(4), 2.7764451052, 1e-8);
  EXPECT_NEAR(student_t_975(9), 2.2621571628, 1e-8);
  EXPECT_NEAR(student_t_975(1e7), 1.959964, 1e-5);  // -> the normal quantile
  EXPECT_THROW(student_t_975(0), std::invalid_argument);
}

TEST(PairedStatistics, ConfidenceIntervalOfTheMean) {
  // {1..5}: s = sqrt(2.5), n = 5: 2.7764451052 * sqrt(2.5) / sqrt(5) = 2.7764451052 / sqrt(2).
  EXPECT_NEAR(ci95_half_width({1, 2, 3, 4, 5}), 2.7764451052 / std::sqrt(2.0), 1e-8);
  const SampleSummary s = summarize({1, 2, 3, 4, 5});
  EXPECT_EQ(s.count, 5u);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_NEAR(s.stddev, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(s.ci95_half_width, 1.9632432, 1e-6);
  // One value: a mean, no interval.
  const SampleSummary one = summarize({4.0});
  EXPECT_DOUBLE_EQ(one.mean, 4.0);
  EXPECT_DOUBLE_EQ(one.stddev, 0.0);
  EXPECT_TRUE(std::isnan(one.ci95_half_width));
}

TEST(PairedStatistics, TwoTailedPMatchesClosedFormCdfs) {
  // df = 1 (Cauchy): p = 1 - 2 atan(|t|) / pi.
  EXPECT_NEAR(two_tailed_p(2.0, 1), 1.0 - 2.0 * std::atan(2.0) / kPi, 1e-12);
  // df = 2: F(t) = 1/2 + t / (2 sqrt(2 + t^2)).
  const double t2 = 1.7;
  EXPECT_NEAR(two_tailed_p(t2, 2), 1.0 - t2 / std::sqrt(2.0 + t2 * t2), 1e-12);
  EXPECT_NEAR(two_tailed_p(-t2, 2), two_tailed_p(t2, 2), 1e-15);
  EXPECT_DOUBLE_EQ(two_tailed_p(0.0, 7), 1.0);
  EXPECT_DOUBLE_EQ(two_tailed_p(std::numeric_limits<double>::infinity(), 7), 0.0);
  // Tiny tails keep their precision (no 1 - 1 cancellation).
  const double p = two_tailed_p(40.0, 4999);
  EXPECT_GT(p, 0.0);
  EXPECT_LT(p, 1e-200);
}

TEST(PairedStatistics, PairedTTestByHand) {
  // d = a - b = {1, 1, 0, 1, 2}: mean 1, s^2 = 2 / 4, se = sqrt(0.5 / 5), t = sqrt(10), df = 4.
  const std::vector<double> a{3, 5, 4, 6, 7}, b{2, 4, 4, 5, 5};
  const PairedTTest r = paired_t_test(a, b);
  EXPECT_EQ(r.count, 5u);
  EXPECT_DOUBLE_EQ(r.mean_difference, 1.0);
  EXPECT_NEAR(r.stddev_difference, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(r.t, std::sqrt(10.0), 1e-12);
  EXPECT_DOUBLE_EQ(r.degrees_of_freedom, 4.0);
  // df = 4: F(t) = 1/2 + 3/8 * t / sqrt(1 + t^2/4) * (1 - t^2 / (12 (1 + t^2/4))).
  const double t = std::sqrt(10.0), x = 1.0 + t * t / 4.0;
  const double cdf = 0.5 + 0.375 * t / std::sqrt(x) * (1.0 - t * t / (12.0 * x));
  EXPECT_NEAR(r.p_two_tailed, 2.0 * (1.0 - cdf), 1e-12);
  EXPECT_NEAR(r.p_two_tailed, 0.0341094, 1e-6);
  EXPECT_NEAR(r.ci95_half_width, 2.7764451052 * std::sqrt(0.1), 1e-8);
  // Swapping the samples flips the sign, not the p-value.
  const PairedTTest s = paired_t_test(b, a);
  EXPECT_DOUBLE_EQ(s.mean_difference, -1.0);
  EXPECT_NEAR(s.t, -std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(s.p_two_tailed, r.p_two_tailed, 1e-15);
  // Two pairs, d = {1, 3}: mean 2, s = sqrt(2), se = 1, t = 2, df = 1.
  const PairedTTest two = paired_t_test({1, 3}, {0, 0});
  EXPECT_NEAR(two.t, 2.0, 1e-12);
  EXPECT_NEAR(two.p_two_tailed, 1.0 - 2.0 * std::atan(2.0) / kPi, 1e-12);
}

TEST(PairedStatistics, ZeroVarianceIsHandledExplicitly) {
  // Identical samples: no evidence of a difference.
  const std::vector<double> a{10, 20, 30};
  const PairedTTest same = paired_t_test(a, a);
  EXPECT_DOUBLE_EQ(same.mean_difference, 0.0);
  EXPECT_DOUBLE_EQ(same.t, 0.0);
  EXPECT_DOUBLE_EQ(same.p_two_tailed, 1.0);
  // A constant non-zero shift: certain.
  const PairedTTest shifted = paired_t_test({11, 21, 31}, a);
  EXPECT_DOUBLE_EQ(shifted.mean_difference, 1.0);
  EXPECT_TRUE(std::isinf(shifted.t) && shifted.t > 0);
  EXPECT_DOUBLE_EQ(shifted.p_two_tailed, 0.0);
  // Too few pairs: not computable.
  EXPECT_TRUE(std::isnan(paired_t_test({1}, {2}).p_two_tailed));
  EXPECT_TRUE(std::isnan(paired_t_test({}, {}).p_two_tailed));
  EXPECT_THROW(paired_t_test({1, 2}, {1}), std::invalid_argument);
}

TEST(PairedStatistics, ClusteredTestByHand) {
  // d = {1, 3 | -1, 1 | 2, 2} in three clusters: mean 4/3, residual sums
  // {4/3, -8/3, 4/3}, V = 3/2 * (96/9) / 36 = 4/9, se = 2/3, t = 2, df = 2.
  const std::vector<double> a{1, 3, -1, 1, 2, 2}, b(6, 0.0);
  const std::vector<long long> c{7, 7, 3, 3, 5, 5};
  const ClusteredPairedTTest r = clustered_paired_t_test(a, b, c);
  EXPECT_EQ(r.count, 6u);
  EXPECT_EQ(r.clusters, 3u);
  EXPECT_NEAR(r.mean_difference, 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(r.t, 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.degrees_of_freedom, 2.0);
  // df = 2: F(t) = 1/2 + t / (2 sqrt(2 + t^2)).
  EXPECT_NEAR(r.p_two_tailed, 2.0 * (0.5 - 2.0 / (2.0 * std::sqrt(6.0))), 1e-12);
  EXPECT_NEAR(r.ci95_half_width, 4.3026527297 * 2.0 / 3.0, 1e-8);
  EXPECT_NEAR(r.standard_error, 2.0 / 3.0, 1e-12);
  // The episode-level test on the same six pairs is surer than it should be.
  EXPECT_LT(paired_t_test(a, b).p_two_tailed, r.p_two_tailed);
}

TEST(PairedStatistics, ClusteredTestWithOnePairPerClusterIsThePairedTest) {
  const std::vector<double> a{3, 5, 4, 6, 7, 1.5}, b{2, 4, 4, 5, 5, 2};
  const PairedTTest plain = paired_t_test(a, b);
  const ClusteredPairedTTest r = clustered_paired_t_test(a, b, {0, 1, 2, 3, 4, 5});
  EXPECT_NEAR(r.t, plain.t, 1e-12);
  EXPECT_NEAR(r.p_two_tailed, plain.p_two_tailed, 1e-12);
  EXPECT_NEAR(r.ci95_half_width, plain.ci95_half_width, 1e-12);
  EXPECT_DOUBLE_EQ(r.degrees_of_freedom, plain.degrees_of_freedom);
}

TEST(PairedStatistics, RepeatingEveryEpisodeFoolsOnlyTheEpisodeLevelTest) {
  // Each of 5 pairs replayed 20 times (one cluster each): the clustered test
  // sees the 5 pairs it has, the episode-level one 100 "independent" pairs.
  const std::vector<double> a0{3, 5, 4, 6, 7}, b0{2, 4, 4, 5, 5};
  std::vector<double> a, b;
  std::vector<long long> c;
  for (int k = 0; k < 20; ++k) {
    for (std::size_t i = 0; i < a0.size(); ++i) {
      a.push_back(a0[i]);
      b.push_back(b0[i]);
      c.push_back(static_cast<long long>(i));
    }
  }
  const PairedTTest original = paired_t_test(a0, b0);
  const ClusteredPairedTTest clustered = clustered_paired_t_test(a, b, c);
  EXPECT_NEAR(clustered.t, original.t, 1e-9);
  EXPECT_NEAR(clustered.p_two_tailed, original.p_two_tailed, 1e-9);
  EXPECT_LT(paired_t_test(a, b).p_two_tailed, 1e-10);
}

TEST(PairedStatistics, ClusteredTestEdgeCases) {
  EXPECT_THROW(clustered_paired_t_test({1, 2}, {1, 2}, {0}), std::invalid_argument);
  EXPECT_THROW(clustered_paired_t_test({1, 2}, {1}, {0, 1}), std::invalid_argument);
  // One cluster: no spread between clusters can be estimated.
  const ClusteredPairedTTest one = clustered_paired_t_test({1, 2, 3}, {0, 0, 0}, {4, 4, 4});
  EXPECT_EQ(one.clusters, 1u);
  EXPECT_TRUE(std::isnan(one.p_two_tailed));
  // Identical samples: no difference; a constant shift: certain.
  const std::vector<double> x{10, 20, 30, 40};
  EXPECT_DOUBLE_EQ(clustered_paired_t_test(x, x, {0, 0, 1, 1}).p_two_tailed, 1.0);
  EXPECT_DOUBLE_EQ(clustered_paired_t_test({11, 21, 31, 41}, x, {0, 0, 1, 1}).p_two_tailed, 0.0);
}

TEST(PairedStatistics, RelativeMeans) {
  EXPECT_DOUBLE_EQ(relative_percent(50.0, 200.0), 25.0);
  EXPECT_TRUE(std::isnan(relative_percent(1.0, 0.0)));
  // a = b - {1, 1, 0, 1, 2} reversed roles of the hand example: mean(b) = 4, mean(a) = 5.
  const RelativeMean r = relative_mean({3, 5, 4, 6, 7}, {2, 4, 4, 5, 5});
  EXPECT_DOUBLE_EQ(r.percent, 125.0);
  EXPECT_NEAR(r.ci95_half_width_percent, 100.0 * 2.7764451052 * std::sqrt(0.1) / 4.0, 1e-6);
  const RelativeMean same = relative_mean({1, 2, 3}, {1, 2, 3});
  EXPECT_DOUBLE_EQ(same.percent, 100.0);
  EXPECT_DOUBLE_EQ(same.ci95_half_width_percent, 0.0);
}

}  // namespace
}  // namespace foresight

namespace foresight {
namespace {

TEST(PairedStatistics, PairedZTestUsesTheNormalTail) {
  // Same statistic as the t-test (sqrt(10)); p from the standard normal: 2 (1 - Phi(z)).
  const PairedZTest z = paired_z_test({3, 5, 4, 6, 7}, {2, 4, 4, 5, 5});
  EXPECT_EQ(z.count, 5u);
  EXPECT_NEAR(z.z, std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(z.p_two_tailed, 0.00156540, 1e-7);
  // z = 1.959964 gives p = 0.05.
  EXPECT_NEAR(paired_z_test({1.959964, 1.959964 + 2.0, 1.959964 - 2.0}, {0, 0, 0}).p_two_tailed,
              2.0 * (1.0 - 0.5 * std::erfc(-1.959964 * std::sqrt(3.0) / (2.0 * std::sqrt(2.0)))), 1e-9);
  EXPECT_EQ(paired_z_test({1, 1}, {1, 1}).p_two_tailed, 1.0);
  EXPECT_TRUE(std::isnan(paired_z_test({1}, {0}).p_two_tailed));
}

}  // namespace
}  // namespace foresight

#pragma once
// The statistics module: every test, interval and distribution the
// benchmarks report is computed here (the front ends in tools/ only print
// the evaluation layer's reports; tests/architecture/check_layers.py).
//
// Statistics of paired experiments (docs/design.md "Evaluation protocol"): every
// method runs on the same episodes, so method A's sample a_k and method B's
// sample b_k belong together and are compared through d_k = a_k - b_k.
//
// * mean, median;
// * 95 % confidence interval of the mean with Student's t:
//     half width = t_{0.975, n-1} * s / sqrt(n),  s = sample standard deviation (n - 1);
// * two-tailed paired t-test (the dissertation's test, 6.5.2):
//     t = mean(d) / (s_d / sqrt(n)),  df = n - 1,  p = 2 * (1 - F_t(|t|; df));
// * relative means in percent: 100 * mean(a) / mean(b).
//
// Edge cases are explicit rather than NaN by accident:
// * an empty sample has mean, median and CI NaN; one value has CI NaN (no
//   spread can be estimated);
// * paired t-test with fewer than 2 pairs: t and p NaN;
// * zero variance of the differences (s_d = 0): if every d_k is 0 the samples
//   are identical and there is no evidence of a difference: t = 0, p = 1; if
//   every d_k is the same non-zero value the difference is certain: t = ±inf,
//   p = 0.
// Student-t quantiles and tails come from Boost.Math (header-only).
#include <cstddef>
#include <utility>
#include <vector>

namespace foresight {

struct SampleSummary {
  std::size_t count = 0;
  double mean = 0.0;
  double median = 0.0;
  double stddev = 0.0;           // sample standard deviation (divisor n - 1); 0 for n = 1
  double ci95_half_width = 0.0;  // mean ± this is the 95 % CI of the mean; NaN for n < 2
};

double mean(const std::vector<double>& values);
// Middle value; the average of the two middle values for an even count.
double median(std::vector<double> values);
// Sample standard deviation (divisor n - 1); NaN for n < 2.
double sample_stddev(const std::vector<double>& values);
// t_{0.975, n-1} * s / sqrt(n); NaN for n < 2.
double ci95_half_width(const std::vector<double>& values);
SampleSummary summarize(const std::vector<double>& values);

// Two-sided 97.5 % quantile of Student's t with `degrees_of_freedom` > 0.
double student_t_975(double degrees_of_freedom);
// Two-tailed p-value of a t statistic: 2 * P(T > |t|). p(0) = 1, p(±inf) = 0.
double two_tailed_p(double t, double degrees_of_freedom);

struct PairedTTest {
  std::size_t count = 0;
  double mean_difference = 0.0;    // mean(a - b)
  double stddev_difference = 0.0;  // sample standard deviation of a - b
  double ci95_half_width = 0.0;    // of mean(a - b)
  double t = 0.0;
  double degrees_of_freedom = 0.0;  // n - 1
  double p_two_tailed = 1.0;
};

// Throws std::invalid_argument when a and b differ in size.
PairedTTest paired_t_test(const std::vector<double>& a, const std::vector<double>& b);

// Paired t-test when the pairs come in clusters that are not independent of
// each other: episodes that replay the same recorded walk (find-bench
// --replay --against), where 500 episodes may hold only 26 distinct walks.
// Cluster-robust (CR1) standard error of mean(d) over the G clusters:
//   V = G / (G - 1) * sum_g (sum_{i in g} (d_i - mean(d)))^2 / n^2,
//   t = mean(d) / sqrt(V), df = G - 1.
// With one pair per cluster (G = n) V = s_d^2 / n: exactly paired_t_test.
// `count` is n, `degrees_of_freedom` G - 1; ci95_half_width = t_{0.975, G-1} sqrt(V). Fewer than 2 clusters:
// t, p and the CI NaN. Zero V: as paired_t_test. Throws
// std::invalid_argument when a, b and clusters differ in size.
struct ClusteredPairedTTest : PairedTTest {
  std::size_t clusters = 0;     // G
  double standard_error = 0.0;  // sqrt(V); NaN for G < 2
};
ClusteredPairedTTest clustered_paired_t_test(const std::vector<double>& a, const std::vector<double>& b,
                                             const std::vector<long long>& clusters);

// Two-tailed paired z-test (Table 2's test, 5.5.2): the statistic of the
// paired t-test, z = mean(d) / (s_d / sqrt(n)), against the standard normal:
// p = erfc(|z| / sqrt 2). Same edge cases as paired_t_test.
struct PairedZTest {
  std::size_t count = 0;
  double mean_difference = 0.0;
  double z = 0.0;
  double p_two_tailed = 1.0;
};
PairedZTest paired_z_test(const std::vector<double>& a, const std::vector<double>& b);

// 100 * mean_a / mean_b; NaN when mean_b is 0 or either is NaN.
double relative_percent(double mean_a, double mean_b);

// Method A relative to baseline B on paired samples: 100 * mean(a) / mean(b)
// and the half width of its 95 % CI, 100 * ci95(a - b) / mean(b) (the paired
// differences' interval, the baseline mean taken as fixed; the bar of a
// method whose whisker does not reach 100 % differs from the baseline at the
// 5 % level, as in the paired t-test).
struct RelativeMean {
  double percent = 0.0;
  double ci95_half_width_percent = 0.0;
};
RelativeMean relative_mean(const std::vector<double>& a, const std::vector<double>& baseline);

// Wilson score 95 % interval (z = 1.96) of a proportion, in percent:
// `successes` of `trials` (the interval of a failure rate when counting
// failures). [0, 0] for no trials.
std::pair<double, double> wilson_interval_pct(int successes, int trials);

}  // namespace foresight

#include "foresight/planning/evaluation/paired_statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

namespace foresight {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Too few pairs (or clusters) to estimate a spread.
void set_untestable(PairedTTest& r) {
  r.ci95_half_width = kNaN;
  r.t = kNaN;
  r.degrees_of_freedom = 0.0;
  r.p_two_tailed = kNaN;
}

// No spread to test against: no evidence of a difference when the mean
// difference is 0, a certain one otherwise.
void set_without_spread(PairedTTest& r) {
  if (r.mean_difference == 0.0) {
    r.t = 0.0;
    r.p_two_tailed = 1.0;
  } else {
    r.t = std::copysign(std::numeric_limits<double>::infinity(), r.mean_difference);
    r.p_two_tailed = 0.0;
  }
}

}  // namespace

double mean(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  // Summed in order, so the result depends on the values alone (never on
  // which thread produced them).
  double sum = 0.0;
  for (const double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double sample_stddev(const std::vector<double>& values) {
  const std::size_t n = values.size();
  if (n < 2) return kNaN;
  const double m = mean(values);
  double ss = 0.0;
  for (const double v : values) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(n - 1));
}

double student_t_975(double degrees_of_freedom) {
  if (!(degrees_of_freedom > 0.0)) throw std::invalid_argument("student_t_975: degrees of freedom must be > 0");
  const boost::math::students_t dist(degrees_of_freedom);
  return boost::math::quantile(dist, 0.975);
}

double two_tailed_p(double t, double degrees_of_freedom) {
  if (std::isnan(t) || !(degrees_of_freedom > 0.0)) return kNaN;
  if (std::isinf(t)) return 0.0;
  const boost::math::students_t dist(degrees_of_freedom);
  // cdf(complement(...)) keeps precision for tiny tails (p far below 1e-16).
  const double p = 2.0 * boost::math::cdf(boost::math::complement(dist, std::fabs(t)));
  return std::min(1.0, p);
}

double ci95_half_width(const std::vector<double>& values) {
  const std::size_t n = values.size();
  if (n < 2) return kNaN;
  return student_t_975(static_cast<double>(n - 1)) * sample_stddev(values) / std::sqrt(static_cast<double>(n));
}

SampleSummary summarize(const std::vector<double>& values) {
  SampleSummary s;
  s.count = values.size();
  s.mean = mean(values);
  s.median = median(values);
  s.stddev = values.size() == 1 ? 0.0 : sample_stddev(values);
  s.ci95_half_width = ci95_half_width(values);
  return s;
}

PairedTTest paired_t_test(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("paired_t_test: samples differ in size (" + std::to_string(a.size()) + " vs " +
                                std::to_string(b.size()) + ")");
  }
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  PairedTTest r;
  r.count = d.size();
  r.mean_difference = mean(d);
  if (d.size() < 2) {
    r.stddev_difference = kNaN;
    set_untestable(r);
    return r;
  }
  r.degrees_of_freedom = static_cast<double>(d.size() - 1);
  r.stddev_difference = sample_stddev(d);
  r.ci95_half_width = ci95_half_width(d);
  if (r.stddev_difference == 0.0) {
    set_without_spread(r);  // every difference equal
    return r;
  }
  r.t = r.mean_difference / (r.stddev_difference / std::sqrt(static_cast<double>(d.size())));
  r.p_two_tailed = two_tailed_p(r.t, r.degrees_of_freedom);
  return r;
}

ClusteredPairedTTest clustered_paired_t_test(const std::vector<double>& a, const std::vector<double>& b,
                                             const std::vector<long long>& clusters) {
  if (a.size() != b.size() || a.size() != clusters.size()) {
    throw std::invalid_argument("clustered_paired_t_test: samples and clusters differ in size (" +
                                std::to_string(a.size()) + ", " + std::to_string(b.size()) + ", " +
                                std::to_string(clusters.size()) + ")");
  }
  ClusteredPairedTTest r;
  r.count = a.size();
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  r.mean_difference = mean(d);
  // Residual sums per cluster, in cluster-label order (a fixed order keeps
  // the sum of squares below bit-identical from run to run).
  std::map<long long, double> residual_sum;
  for (std::size_t i = 0; i < d.size(); ++i) residual_sum[clusters[i]] += d[i] - r.mean_difference;
  r.clusters = residual_sum.size();
  r.stddev_difference = d.size() >= 2 ? sample_stddev(d) : kNaN;
  if (r.clusters < 2) {
    r.standard_error = kNaN;
    set_untestable(r);
    return r;
  }
  const double g = static_cast<double>(r.clusters);
  const double n = static_cast<double>(d.size());
  double squares = 0.0;
  for (const auto& [cluster, sum] : residual_sum) squares += sum * sum;
  const double variance = g / (g - 1.0) * squares / (n * n);
  r.degrees_of_freedom = g - 1.0;
  const double se = std::sqrt(variance);
  r.standard_error = se;
  r.ci95_half_width = student_t_975(r.degrees_of_freedom) * se;
  if (!(se > 1e-12 * std::max(1.0, std::fabs(r.mean_difference)))) {
    set_without_spread(r);  // no spread between clusters
    return r;
  }
  r.t = r.mean_difference / se;
  r.p_two_tailed = two_tailed_p(r.t, r.degrees_of_freedom);
  return r;
}

PairedZTest paired_z_test(const std::vector<double>& a, const std::vector<double>& b) {
  const PairedTTest t = paired_t_test(a, b);
  PairedZTest z;
  z.count = t.count;
  z.mean_difference = t.mean_difference;
  z.z = t.t;
  z.p_two_tailed = std::isnan(t.t) ? kNaN : std::erfc(std::fabs(t.t) / std::sqrt(2.0));
  return z;
}

double relative_percent(double mean_a, double mean_b) {
  if (std::isnan(mean_a) || std::isnan(mean_b) || mean_b == 0.0) return kNaN;
  return 100.0 * mean_a / mean_b;
}

RelativeMean relative_mean(const std::vector<double>& a, const std::vector<double>& baseline) {
  const PairedTTest t = paired_t_test(a, baseline);
  const double mb = mean(baseline);
  RelativeMean r;
  r.percent = relative_percent(mean(a), mb);
  r.ci95_half_width_percent = (std::isnan(mb) || mb == 0.0) ? kNaN : 100.0 * t.ci95_half_width / std::fabs(mb);
  return r;
}

std::pair<double, double> wilson_interval_pct(int successes, int trials) {
  if (trials <= 0) return {0.0, 0.0};
  const double z = 1.959963984540054, n = trials, p = static_cast<double>(successes) / n;
  const double centre = (p + z * z / (2.0 * n)) / (1.0 + z * z / n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / (1.0 + z * z / n);
  return {100.0 * std::max(0.0, centre - half), 100.0 * std::min(1.0, centre + half)};
}

}  // namespace foresight

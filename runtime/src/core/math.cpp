#include "foresight/runtime/core/math.hpp"

#include <algorithm>
#include <cmath>

namespace foresight {

std::vector<double> stationary_distribution_l1(const std::vector<std::vector<double>>& t) {
  const std::size_t d = t.size();
  std::vector<double> pi(d, 1.0 / static_cast<double>(d));
  std::vector<double> next(d);
  for (int iteration = 0; iteration < 100000; ++iteration) {
    for (std::size_t b = 0; b < d; ++b) next[b] = 0.5 * pi[b];
    for (std::size_t a = 0; a < d; ++a) {
      for (std::size_t b = 0; b < d; ++b) next[b] += 0.5 * pi[a] * t[a][b];
    }
    double sum = 0.0;
    for (double x : next) sum += x;
    double change = 0.0;
    for (std::size_t b = 0; b < d; ++b) {
      next[b] /= sum;
      change += std::abs(next[b] - pi[b]);
    }
    pi.swap(next);
    if (change < 1e-15) break;
  }
  return pi;
}

std::vector<double> stationary_distribution_max(const std::vector<std::vector<double>>& t) {
  const std::size_t d = t.size();
  std::vector<double> pi(d, d == 0 ? 0.0 : 1.0 / static_cast<double>(d)), next(d);
  for (int sweep = 0; sweep < 100000 && d > 0; ++sweep) {
    std::fill(next.begin(), next.end(), 0.0);
    for (std::size_t a = 0; a < d; ++a) {
      next[a] += 0.5 * pi[a];
      for (std::size_t b = 0; b < d; ++b) next[b] += 0.5 * pi[a] * t[a][b];
    }
    double change = 0.0;
    for (std::size_t a = 0; a < d; ++a) change = std::max(change, std::fabs(next[a] - pi[a]));
    pi.swap(next);
    if (change < 1e-14) break;
  }
  return pi;
}

}  // namespace foresight

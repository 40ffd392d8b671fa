// Destination candidates grouped into places (destination_clusters.hpp).
#include "foresight/planning/learning/destination_clusters.hpp"

#include <boost/pending/disjoint_sets.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

#include "foresight/runtime/core/math.hpp"
#include "radius_index.hpp"

namespace foresight {
namespace {

// DBSCAN: cluster label per point, -1 for noise. The core points' connected
// components by union-find (Boost's disjoint sets).
std::vector<int> dbscan(const std::vector<Point2>& points, double radius, int min_count, int& clusters) {
  const detail::RadiusIndex near(points, radius);
  std::vector<char> core(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    int n = 0;
    near.for_each_within(i, [&n](std::size_t) { ++n; });
    core[i] = n >= min_count ? 1 : 0;
  }
  boost::disjoint_sets_with_storage<> components(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!core[i]) continue;
    near.for_each_within(i, [&](std::size_t j) {
      if (j > i && core[j]) components.union_set(i, j);
    });
  }
  // Renumber the core points' components 0.. in order of first core point;
  // a border point joins its nearest core neighbour's cluster (the lowest index on a tie).
  std::map<std::size_t, int> renumber;
  std::vector<int> label(points.size(), -1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!core[i]) continue;
    auto it = renumber.emplace(components.find_set(i), static_cast<int>(renumber.size())).first;
    label[i] = it->second;
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (core[i]) continue;
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_j = points.size();
    near.for_each_within(i, [&](std::size_t j) {
      if (!core[j]) return;
      const double d = distance_m(points[i], points[j]);
      if (d < best || (d == best && j < best_j)) {
        best = d;
        best_j = j;
      }
    });
    if (best_j < points.size()) label[i] = label[best_j];
  }
  clusters = static_cast<int>(renumber.size());
  return label;
}

Point2 mean_of(const std::vector<Point2>& points, const std::vector<std::size_t>& members) {
  Point2 mean{0.0, 0.0};
  for (std::size_t i : members) {
    mean.x_m += points[i].x_m;
    mean.y_m += points[i].y_m;
  }
  const double n = static_cast<double>(members.size());
  return Point2{mean.x_m / n, mean.y_m / n};
}

}  // namespace

CandidatePlaces cluster_destination_candidates(const std::vector<Point2>& candidates,
                                               const DestinationClusterOptions& options) {
  if (!(options.radius_m > 0.0)) throw std::invalid_argument("destination clusters: radius_m must be > 0");
  if (options.core_count < 1) throw std::invalid_argument("destination clusters: core_count must be >= 1");
  CandidatePlaces out;
  const std::vector<int> label = dbscan(candidates, options.radius_m, options.core_count, out.dbscan_clusters);
  std::vector<std::vector<std::size_t>> members(static_cast<std::size_t>(out.dbscan_clusters));
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (label[i] < 0) continue;
    members[static_cast<std::size_t>(label[i])].push_back(i);
    ++out.clustered;
  }
  for (std::size_t c = 0; c < members.size(); ++c) {
    if (options.clustering == Clustering::kDbscan || members[c].size() < 2) {
      out.places.push_back(CandidatePlace{mean_of(candidates, members[c]), members[c], static_cast<int>(c)});
      continue;
    }
    std::vector<Point2> points;
    points.reserve(members[c].size());
    for (std::size_t i : members[c]) points.push_back(candidates[i]);
    const GaussianMixture mixture = fit_gaussian_mixture_bic(points, options.mixture);
    const std::vector<int> component = most_likely_components(mixture, points);
    std::vector<std::vector<std::size_t>> split(mixture.components.size());
    for (std::size_t k = 0; k < points.size(); ++k)
      split[static_cast<std::size_t>(component[k])].push_back(members[c][k]);
    for (const std::vector<std::size_t>& part : split) {
      if (part.empty()) continue;
      out.places.push_back(CandidatePlace{mean_of(candidates, part), part, static_cast<int>(c)});
    }
  }
  return out;
}

}  // namespace foresight

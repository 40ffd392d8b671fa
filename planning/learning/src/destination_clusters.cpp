// Destination candidates grouped into places (destination_clusters.hpp).
#include "foresight/planning/learning/destination_clusters.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

#include "radius_index.hpp"

namespace foresight {
namespace {

using detail::RadiusIndex;

// The core points' graph with the connectivity of DBSCAN's (an edge between
// every two core points within the radius), but few edges: on a grid of
// cells of side radius / sqrt(2) the core points of one cell are all within
// the radius of each other, so they are chained, and two cells get one edge
// when any two of their core points are within the radius. Dense places
// (thousands of candidates within a metre) then cost no quadratic memory.
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;

Graph core_graph(const std::vector<Point2>& points, const std::vector<char>& core, double radius) {
  const double side = radius / std::sqrt(2.0);
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::size_t>> cells;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!core[i]) continue;
    cells[{static_cast<std::int64_t>(std::floor(points[i].x_m / side)),
           static_cast<std::int64_t>(std::floor(points[i].y_m / side))}]
        .push_back(i);
  }
  Graph g(points.size());
  for (const auto& [cell, members] : cells) {
    for (std::size_t k = 1; k < members.size(); ++k) boost::add_edge(members[k - 1], members[k], g);
    // Cells up to two away may hold points within the radius; each pair once (the later cell in map order).
    for (std::int64_t dx = -2; dx <= 2; ++dx) {
      for (std::int64_t dy = -2; dy <= 2; ++dy) {
        const std::pair<std::int64_t, std::int64_t> other{cell.first + dx, cell.second + dy};
        if (!(cell < other)) continue;
        const auto it = cells.find(other);
        if (it == cells.end()) continue;
        bool joined = false;
        for (std::size_t i : members) {
          for (std::size_t j : it->second) {
            if (distance_m(points[i], points[j]) <= radius) {
              boost::add_edge(i, j, g);
              joined = true;
              break;
            }
          }
          if (joined) break;
        }
      }
    }
  }
  return g;
}

// DBSCAN: cluster label per point, -1 for noise.
std::vector<int> dbscan(const std::vector<Point2>& points, double radius, int min_count, int& clusters) {
  const RadiusIndex index(points, radius);
  std::vector<char> core(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    core[i] = static_cast<int>(index.count_near(points[i])) >= min_count ? 1 : 0;
  }
  const Graph g = core_graph(points, core, radius);
  std::vector<int> component(points.size(), -1);
  boost::connected_components(g, component.data());
  // Renumber the core points' components 0.. in order of first core point;
  // a border point joins its nearest core neighbour's cluster (the first in index order on a tie).
  std::map<int, int> renumber;
  std::vector<int> label(points.size(), -1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!core[i]) continue;
    auto it = renumber.emplace(component[i], static_cast<int>(renumber.size())).first;
    label[i] = it->second;
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (core[i]) continue;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j : index.within(i)) {
      if (!core[j]) continue;
      const double d = distance_m(points[i], points[j]);
      if (d < best) {
        best = d;
        label[i] = label[j];
      }
    }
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

#pragma once
// Destination candidates (track ends and stay points) grouped into places
// (docs/habits.md, "Destinations"; habit_learning.hpp step 3).
//
// * DBSCAN (Ester et al. 1996): radius `radius_m`; a core point has at least
//   `core_count` candidates within it (itself included); the core points'
//   connected components (Boost.Graph) are the clusters, and a border point
//   joins its nearest core neighbour's. The rest is noise.
// * kGaussianMixture (the default) then fits Gaussian mixtures to each
//   DBSCAN cluster and keeps the one BIC chooses (gaussian_mixture.hpp):
//   density clustering chains neighbouring places through the candidates
//   spread between them (track ends along a wall or the edge of a camera's
//   view), a mixture tells the places apart again. Each component is a
//   place: its candidates are those it is the most likely component of.
// * kDbscan: the DBSCAN clusters as they are (the method as first written).
// Places are returned in order of their first candidate.
#include <vector>

#include "foresight/planning/learning/gaussian_mixture.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight {

enum class Clustering { kGaussianMixture, kDbscan };

struct DestinationClusterOptions {
  double radius_m = 1.0;
  int core_count = 3;
  Clustering clustering = Clustering::kGaussianMixture;
  GaussianMixtureOptions mixture;
};

struct CandidatePlace {
  Point2 mean;                          // of its candidates
  std::vector<std::size_t> candidates;  // indices, ascending
  int dbscan_cluster = -1;              // the DBSCAN cluster it came from
};

struct CandidatePlaces {
  std::vector<CandidatePlace> places;
  int dbscan_clusters = 0;
  int clustered = 0;  // candidates in a DBSCAN cluster (not noise)
};

// Throws std::invalid_argument for a radius <= 0 or a core count < 1.
CandidatePlaces cluster_destination_candidates(const std::vector<Point2>& candidates,
                                               const DestinationClusterOptions& options);

}  // namespace foresight

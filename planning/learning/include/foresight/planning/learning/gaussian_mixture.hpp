#pragma once
// Gaussian mixtures in the plane (docs/habits.md, "Destinations"): fitted by
// expectation-maximisation, the number of components chosen by the Bayesian
// information criterion (Schwarz 1978). Destination candidates that density
// clustering chained together (two exits and the track ends spread between
// them) are told apart this way.
//
// * fit_gaussian_mixture(points, k): EM with full covariances from a
//   deterministic start: one component from the points' mean and covariance;
//   each further component splits the widest one (largest principal
//   variance) in two along its principal axis, at mean +- one standard
//   deviation, and EM runs again. Every covariance gets min_sd_m^2 added on
//   its diagonal (a floor: repeated positions would make it singular). EM
//   stops when the log-likelihood gains less than `tolerance` per point, or
//   after max_iterations.
// * fit_gaussian_mixture_bic: k = 1 .. min(max_components, n /
//   min_points_per_component); each fit from the previous one's split; the
//   fit with the lowest BIC = -2 log L + (6k - 1) ln n wins, among the fits
//   whose components are told apart (components_apart). k = 1 always qualifies.
// * components_apart: every two component means are at least
//   min_separation_m apart, and the points thin out between them: a
//   mixture fits a place spread along a line (a wall, a camera's edge) as
//   well with two components as two places, so the split must show a
//   valley. Of the points within half the means' distance d of the line
//   through them, those whose projection lies within d/6 of the midpoint
//   must be at most `valley_ratio` times the fewer of those within d/6 of
//   either mean.
// Deterministic: the same points in the same order give the same fit.
#include <vector>

#include "foresight/runtime/core/point2.hpp"

namespace foresight {

struct PlaneGaussian {
  double weight = 1.0;
  Point2 mean;
  double var_xx_m2 = 0.0, cov_xy_m2 = 0.0, var_yy_m2 = 0.0;
};

struct GaussianMixtureOptions {
  int max_components = 6;
  int min_points_per_component = 5;
  double min_sd_m = 0.1;
  // 1.75 m and 0.6: the largest separation, then the smallest ratio, at which
  // every simulated open floor with exits 2 m apart or more holds
  // (scripts/calibrate-habit-clusters.sh, part 2; docs/results.md).
  double min_separation_m = 1.75;
  double valley_ratio = 0.6;
  int max_iterations = 200;
  double tolerance = 1e-7;
};

struct GaussianMixture {
  std::vector<PlaneGaussian> components;
  double log_likelihood = 0.0;
  double bic = 0.0;
  int iterations = 0;
};

// Throws std::invalid_argument for no points, k < 1, k > points, or bad options.
GaussianMixture fit_gaussian_mixture(const std::vector<Point2>& points, int components,
                                     const GaussianMixtureOptions& options = {});

// The fit the criterion chooses (rules above). Throws std::invalid_argument
// for no points or bad options.
GaussianMixture fit_gaussian_mixture_bic(const std::vector<Point2>& points, const GaussianMixtureOptions& options = {});

// Whether the mixture's components are told apart on `points` (rules above).
bool components_apart(const GaussianMixture& mixture, const std::vector<Point2>& points,
                      const GaussianMixtureOptions& options);

// For each point, the index of the component with the largest responsibility
// (ties: the lower index).
std::vector<int> most_likely_components(const GaussianMixture& mixture, const std::vector<Point2>& points);

}  // namespace foresight

// Gaussian mixtures by EM, chosen by BIC, and the test that tells two places
// from one place spread along a line.
#include "foresight/planning/learning/gaussian_mixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "foresight/runtime/core/math.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight {
namespace {

void blob(std::vector<Point2>& out, sim::Rng& rng, Point2 at, double sd_m, int n) {
  for (int i = 0; i < n; ++i) {
    const double dx = sd_m * standard_normal_box_muller(rng), dy = sd_m * standard_normal_box_muller(rng);
    out.push_back(Point2{at.x_m + dx, at.y_m + dy});
  }
}

// A uniform band along x from x0 to x1 at y, 0.1 m wide.
void band(std::vector<Point2>& out, sim::Rng& rng, double x0, double x1, double y, int n) {
  for (int i = 0; i < n; ++i) out.push_back(Point2{rng.uniform(x0, x1), y + 0.1 * standard_normal_box_muller(rng)});
}

double nearest_mean_m(const GaussianMixture& m, Point2 p) {
  double best = 1e9;
  for (const PlaneGaussian& g : m.components) best = std::min(best, distance_m(g.mean, p));
  return best;
}

// Two exits 3 m apart on one wall, with track ends spread along the wall
// between them (what lets DBSCAN chain them): two components, each at its exit.
TEST(GaussianMixture, TwoPlacesChainedByASpreadAreTwoComponents) {
  sim::Rng rng(3);
  std::vector<Point2> points;
  blob(points, rng, Point2{0.0, 0.0}, 0.3, 120);
  blob(points, rng, Point2{3.0, 0.0}, 0.3, 100);
  band(points, rng, 0.0, 3.0, 0.0, 25);
  const GaussianMixture m = fit_gaussian_mixture_bic(points);
  ASSERT_EQ(m.components.size(), 2u);
  EXPECT_LT(nearest_mean_m(m, Point2{0.0, 0.0}), 0.25);
  EXPECT_LT(nearest_mean_m(m, Point2{3.0, 0.0}), 0.25);
  EXPECT_TRUE(components_apart(m, points, GaussianMixtureOptions{}));
  const std::vector<int> label = most_likely_components(m, points);
  ASSERT_EQ(label.size(), points.size());
  EXPECT_NE(label.front(), label[120]);  // the first point of each blob
}

// One place spread along a wall (a uniform band 3 m long): a mixture fits it
// better with two components, but nothing thins out between them.
TEST(GaussianMixture, APlaceSpreadAlongALineStaysOne) {
  sim::Rng rng(5);
  std::vector<Point2> points;
  band(points, rng, 0.0, 3.0, 0.0, 240);
  const GaussianMixture one = fit_gaussian_mixture_bic(points);
  EXPECT_EQ(one.components.size(), 1u);
  const GaussianMixture two = fit_gaussian_mixture(points, 2);
  EXPECT_LT(two.bic, one.bic);  // BIC alone would split it
  EXPECT_FALSE(components_apart(two, points, GaussianMixtureOptions{}));
}

TEST(GaussianMixture, ComponentsCloserThanTheSeparationAreOne) {
  sim::Rng rng(7);
  std::vector<Point2> points;
  blob(points, rng, Point2{0.0, 0.0}, 0.2, 100);
  blob(points, rng, Point2{1.2, 0.0}, 0.2, 100);
  EXPECT_EQ(fit_gaussian_mixture_bic(points).components.size(), 1u);  // 1.2 m < 1.5 m
  GaussianMixtureOptions closer;
  closer.min_separation_m = 1.0;
  EXPECT_EQ(fit_gaussian_mixture_bic(points, closer).components.size(), 2u);
}

TEST(GaussianMixture, DeterministicWithAFloorOnTheVariance) {
  sim::Rng rng(9);
  std::vector<Point2> points(30, Point2{1.0, 2.0});  // repeated positions: singular without the floor
  blob(points, rng, Point2{5.0, 2.0}, 0.3, 40);
  const GaussianMixture a = fit_gaussian_mixture_bic(points), b = fit_gaussian_mixture_bic(points);
  ASSERT_EQ(a.components.size(), 2u);
  ASSERT_EQ(b.components.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(a.components[k].mean.x_m, b.components[k].mean.x_m);
    EXPECT_EQ(a.components[k].var_yy_m2, b.components[k].var_yy_m2);
  }
  EXPECT_EQ(a.bic, b.bic);
  EXPECT_LT(nearest_mean_m(a, Point2{1.0, 2.0}), 1e-9);
  EXPECT_THROW(fit_gaussian_mixture_bic({}), std::invalid_argument);
  EXPECT_THROW(fit_gaussian_mixture(points, 0), std::invalid_argument);
  GaussianMixtureOptions bad;
  bad.min_sd_m = 0.0;
  EXPECT_THROW(fit_gaussian_mixture_bic(points, bad), std::invalid_argument);
}

}  // namespace
}  // namespace foresight

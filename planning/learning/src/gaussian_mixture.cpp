// Gaussian mixtures in the plane by EM, chosen by BIC (gaussian_mixture.hpp).
#include "foresight/planning/learning/gaussian_mixture.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "foresight/runtime/core/math.hpp"

namespace foresight {
namespace {

constexpr double kLogTwoPi = 1.8378770664093453;  // ln(2 pi)

void check(const std::vector<Point2>& points, const GaussianMixtureOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("gaussian mixture: " + what); };
  if (points.empty()) fail("no points");
  if (o.max_components < 1) fail("max_components must be >= 1");
  if (o.min_points_per_component < 1) fail("min_points_per_component must be >= 1");
  if (!(o.min_sd_m > 0.0 && std::isfinite(o.min_sd_m))) fail("min_sd_m must be > 0");
  if (!(o.min_separation_m >= 0.0 && std::isfinite(o.min_separation_m))) fail("min_separation_m must be >= 0");
  if (!(o.valley_ratio >= 0.0 && std::isfinite(o.valley_ratio))) fail("valley_ratio must be >= 0");
  if (o.max_iterations < 1) fail("max_iterations must be >= 1");
  if (!(o.tolerance > 0.0)) fail("tolerance must be > 0");
}

struct Component {
  double weight = 1.0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
};

// log N(x; mean, covariance) for each component, from its inverse and log-determinant.
struct Density {
  Eigen::Matrix2d inverse;
  double log_norm = 0.0;  // -ln(2 pi) - ln|covariance| / 2
};

Density density_of(const Component& c) {
  Density d;
  d.inverse = c.covariance.inverse();
  d.log_norm = -kLogTwoPi - 0.5 * std::log(c.covariance.determinant());
  return d;
}

double log_density(const Component& c, const Density& d, const Eigen::Vector2d& x) {
  const Eigen::Vector2d r = x - c.mean;
  return d.log_norm - 0.5 * r.dot(d.inverse * r);
}

// log of the weighted densities of x, per component, and their log-sum.
double log_terms(const std::vector<Component>& cs, const std::vector<Density>& ds, const Eigen::Vector2d& x,
                 std::vector<double>& terms) {
  terms.resize(cs.size());
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < cs.size(); ++k) {
    terms[k] = std::log(cs[k].weight) + log_density(cs[k], ds[k], x);
    top = std::max(top, terms[k]);
  }
  double sum = 0.0;
  for (double t : terms) sum += std::exp(t - top);
  return top + std::log(sum);
}

struct Fit {
  std::vector<Component> components;
  double log_likelihood = 0.0;
  int iterations = 0;
  bool valid = true;  // no component lost all its points
};

// EM from `start` to convergence.
Fit expectation_maximisation(const std::vector<Eigen::Vector2d>& x, std::vector<Component> start,
                             const GaussianMixtureOptions& o) {
  const std::size_t n = x.size(), k_count = start.size();
  const double floor_m2 = o.min_sd_m * o.min_sd_m;
  Fit fit;
  fit.components = std::move(start);
  std::vector<double> terms;
  std::vector<std::vector<double>> resp(n, std::vector<double>(k_count, 0.0));
  double previous = -std::numeric_limits<double>::infinity();
  for (int it = 0; it < o.max_iterations; ++it) {
    // E step: responsibilities and the log-likelihood of the current parameters.
    std::vector<Density> ds;
    ds.reserve(k_count);
    for (const Component& c : fit.components) ds.push_back(density_of(c));
    double ll = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double total = log_terms(fit.components, ds, x[i], terms);
      ll += total;
      for (std::size_t k = 0; k < k_count; ++k) resp[i][k] = std::exp(terms[k] - total);
    }
    fit.log_likelihood = ll;
    fit.iterations = it + 1;
    if (ll - previous < o.tolerance * static_cast<double>(n)) break;
    previous = ll;
    // M step.
    for (std::size_t k = 0; k < k_count; ++k) {
      double nk = 0.0;
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (std::size_t i = 0; i < n; ++i) {
        nk += resp[i][k];
        mean += resp[i][k] * x[i];
      }
      if (!(nk > 1e-9)) {
        fit.valid = false;
        return fit;
      }
      mean /= nk;
      Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d r = x[i] - mean;
        cov += resp[i][k] * (r * r.transpose());
      }
      cov /= nk;
      cov(0, 0) += floor_m2;
      cov(1, 1) += floor_m2;
      fit.components[k] = Component{nk / static_cast<double>(n), mean, cov};
    }
  }
  return fit;
}

// The start for k + 1 components: the widest component split along its principal axis.
std::vector<Component> split_widest(const std::vector<Component>& cs) {
  std::size_t widest = 0;
  double widest_var = -1.0;
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();
  for (std::size_t k = 0; k < cs.size(); ++k) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cs[k].covariance);
    if (eig.eigenvalues()(1) > widest_var) {
      widest_var = eig.eigenvalues()(1);
      widest = k;
      axis = eig.eigenvectors().col(1);
    }
  }
  std::vector<Component> out = cs;
  const Component& parent = cs[widest];  // cs, not out: out[widest] is replaced below
  const double sd = std::sqrt(std::max(widest_var, 0.0));
  // Children: half the weight each, one standard deviation either side, the
  // principal variance quartered (two halves of a spread are narrower).
  Eigen::Matrix2d child = parent.covariance - 0.75 * widest_var * axis * axis.transpose();
  out[widest] = Component{parent.weight / 2.0, parent.mean - sd * axis, child};
  out.push_back(Component{parent.weight / 2.0, parent.mean + sd * axis, child});
  return out;
}

GaussianMixture to_mixture(const Fit& fit, std::size_t n) {
  GaussianMixture m;
  for (const Component& c : fit.components) {
    m.components.push_back(PlaneGaussian{c.weight, Point2{c.mean.x(), c.mean.y()}, c.covariance(0, 0),
                                         c.covariance(0, 1), c.covariance(1, 1)});
  }
  m.log_likelihood = fit.log_likelihood;
  const double parameters = 6.0 * static_cast<double>(fit.components.size()) - 1.0;
  m.bic = -2.0 * fit.log_likelihood + parameters * std::log(static_cast<double>(n));
  m.iterations = fit.iterations;
  return m;
}

std::vector<Eigen::Vector2d> as_vectors(const std::vector<Point2>& points) {
  std::vector<Eigen::Vector2d> x;
  x.reserve(points.size());
  for (Point2 p : points) x.emplace_back(p.x_m, p.y_m);
  return x;
}

Fit one_component(const std::vector<Eigen::Vector2d>& x, const GaussianMixtureOptions& o) {
  Component c;
  c.mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : x) c.mean += p;
  c.mean /= static_cast<double>(x.size());
  c.covariance = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : x) c.covariance += (p - c.mean) * (p - c.mean).transpose();
  c.covariance /= static_cast<double>(x.size());
  c.covariance(0, 0) += o.min_sd_m * o.min_sd_m;
  c.covariance(1, 1) += o.min_sd_m * o.min_sd_m;
  return expectation_maximisation(x, {c}, o);  // one E step: the log-likelihood
}

// The valley test of components_apart for two means.
bool valley_between(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::vector<Eigen::Vector2d>& x,
                    double valley_ratio) {
  const double d = (b - a).norm();
  const Eigen::Vector2d u = (b - a) / d;
  const double window = d / 6.0;
  int at_a = 0, at_b = 0, at_mid = 0;
  for (const Eigen::Vector2d& p : x) {
    const Eigen::Vector2d r = p - a;
    const double along = r.dot(u);
    if (std::abs(r.x() * u.y() - r.y() * u.x()) > d / 2.0) continue;
    if (std::abs(along) <= window) ++at_a;
    if (std::abs(along - d) <= window) ++at_b;
    if (std::abs(along - d / 2.0) <= window) ++at_mid;
  }
  return static_cast<double>(at_mid) <= valley_ratio * static_cast<double>(std::min(at_a, at_b));
}

bool apart(const std::vector<Component>& cs, const std::vector<Eigen::Vector2d>& x, const GaussianMixtureOptions& o) {
  for (std::size_t a = 0; a < cs.size(); ++a) {
    for (std::size_t b = a + 1; b < cs.size(); ++b) {
      if ((cs[a].mean - cs[b].mean).norm() < o.min_separation_m) return false;
      if (!valley_between(cs[a].mean, cs[b].mean, x, o.valley_ratio)) return false;
    }
  }
  return true;
}

}  // namespace

GaussianMixture fit_gaussian_mixture(const std::vector<Point2>& points, int components,
                                     const GaussianMixtureOptions& options) {
  check(points, options);
  if (components < 1 || static_cast<std::size_t>(components) > points.size()) {
    throw std::invalid_argument("gaussian mixture: components must be in [1, points]");
  }
  const std::vector<Eigen::Vector2d> x = as_vectors(points);
  Fit fit = one_component(x, options);
  for (int k = 2; k <= components && fit.valid; ++k)
    fit = expectation_maximisation(x, split_widest(fit.components), options);
  if (!fit.valid) throw std::invalid_argument("gaussian mixture: a component lost every point");
  return to_mixture(fit, points.size());
}

GaussianMixture fit_gaussian_mixture_bic(const std::vector<Point2>& points, const GaussianMixtureOptions& options) {
  check(points, options);
  const std::vector<Eigen::Vector2d> x = as_vectors(points);
  const int most =
      std::max(1, std::min(options.max_components, static_cast<int>(points.size()) / options.min_points_per_component));
  Fit fit = one_component(x, options);
  GaussianMixture best = to_mixture(fit, points.size());
  for (int k = 2; k <= most; ++k) {
    fit = expectation_maximisation(x, split_widest(fit.components), options);
    if (!fit.valid) break;
    const GaussianMixture m = to_mixture(fit, points.size());
    if (m.bic < best.bic && apart(fit.components, x, options)) best = m;
  }
  return best;
}

bool components_apart(const GaussianMixture& mixture, const std::vector<Point2>& points,
                      const GaussianMixtureOptions& options) {
  check(points, options);
  std::vector<Component> cs;
  for (const PlaneGaussian& g : mixture.components) {
    Component c;
    c.mean = Eigen::Vector2d(g.mean.x_m, g.mean.y_m);
    cs.push_back(c);
  }
  return apart(cs, as_vectors(points), options);
}

std::vector<int> most_likely_components(const GaussianMixture& mixture, const std::vector<Point2>& points) {
  std::vector<Component> cs;
  std::vector<Density> ds;
  for (const PlaneGaussian& g : mixture.components) {
    Component c;
    c.weight = g.weight;
    c.mean = Eigen::Vector2d(g.mean.x_m, g.mean.y_m);
    c.covariance << g.var_xx_m2, g.cov_xy_m2, g.cov_xy_m2, g.var_yy_m2;
    cs.push_back(c);
    ds.push_back(density_of(c));
  }
  std::vector<int> out;
  out.reserve(points.size());
  std::vector<double> terms;
  for (Point2 p : points) {
    log_terms(cs, ds, Eigen::Vector2d(p.x_m, p.y_m), terms);
    out.push_back(static_cast<int>(std::max_element(terms.begin(), terms.end()) - terms.begin()));
  }
  return out;
}

}  // namespace foresight

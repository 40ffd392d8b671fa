#pragma once
// Small maths used across the project, in one place (issue 29): π, degrees,
// angle wrapping, the point nearest on a segment, standard normal samplers and
// the stationary distribution of a small Markov chain.
//
// Every function is the exact sequence of floating-point operations of the
// code it replaced, so results stay the same bit for bit. Where two copies
// were different algorithms (they round differently), both are kept under
// distinct names: do not swap one for the other without checking the outputs
// (scripts/output-fingerprint.sh).
#include <algorithm>
#include <cmath>
#include <vector>

#include "foresight/runtime/core/point2.hpp"

namespace foresight {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;  // exact: doubling rounds nothing

// deg * π / 180, in that order.
inline double degrees_to_rad(double deg) { return deg * kPi / 180.0; }

// ---- Angle wrapping. Four conventions, each kept where it is used.

// a - 2πk in (-π, π], exactly (fmod rounds nothing).
inline double wrap_angle_rad(double a_rad) {
  a_rad = std::fmod(a_rad, kTwoPi);
  if (a_rad > kPi) a_rad -= kTwoPi;
  if (a_rad <= -kPi) a_rad += kTwoPi;
  return a_rad;
}

// std::remainder by 2π: in [-π, π], ±π by the even multiple. A turn between
// two headings the short way round.
inline double angle_remainder_rad(double a_rad) { return std::remainder(a_rad, kTwoPi); }

// Into OMPL's SO(2) range [-π, π).
inline double wrap_angle_so2_rad(double a_rad) {
  double y = angle_remainder_rad(a_rad);
  if (y >= kPi) y -= kTwoPi;
  if (y < -kPi) y = -kPi;
  return y;
}

// atan2(sin a, cos a): in [-π, π], through the rounding of sin and cos (not
// exact, unlike wrap_angle_rad).
inline double wrap_angle_atan2_rad(double a_rad) { return std::atan2(std::sin(a_rad), std::cos(a_rad)); }

// ---- Point and segment.

// The point of segment a-b nearest p: a + t (b - a), t in [0, 1] (0 when a == b).
struct SegmentProjection {
  double t = 0.0;
  Point2 point;
};

inline SegmentProjection project_onto_segment(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return {t, Point2{a.x_m + t * dx, a.y_m + t * dy}};
}

// Distance from p to the segment a-b.
inline double point_segment_distance_m(Point2 p, Point2 a, Point2 b) {
  const Point2 q = project_onto_segment(p, a, b).point;
  return std::hypot(p.x_m - q.x_m, p.y_m - q.y_m);
}

// ---- Standard normal draws. `source` is anything with double uniform01() in
// [0, 1) (sim::Rng): the transforms are written out here because the <random>
// distributions differ between standard libraries.

// Box-Muller, cosine branch only: two uniforms (u1 first, kept off 0) per draw.
template <class Uniform01Source>
double standard_normal_box_muller(Uniform01Source& source) {
  const double u1 = std::max(source.uniform01(), 1e-300);
  const double u2 = source.uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

// Marsaglia's polar method: each accepted pair of uniforms gives two normals;
// the second is kept for the next call. Rejection-sampled, so it draws a
// varying number of uniforms.
class PolarNormalSampler {
 public:
  template <class Uniform01Source>
  double next(Uniform01Source& source) {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u = 0.0, v = 0.0, q = 0.0;
    do {
      u = 2.0 * source.uniform01() - 1.0;
      v = 2.0 * source.uniform01() - 1.0;
      q = u * u + v * v;
    } while (q >= 1.0 || q == 0.0);
    const double k = std::sqrt(-2.0 * std::log(q) / q);
    spare_ = v * k;
    has_spare_ = true;
    return u * k;
  }

 private:
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// ---- Stationary distribution of a row-stochastic matrix t (t[a][b]: from a
// to b), by power iteration of the lazy chain (I + T) / 2 from uniform: the
// same stationary distributions as T, but aperiodic. Two variants that round
// differently (summation order, renormalisation, stopping rule):

// Each sweep next_b = π_b / 2 + Σ_a π_a t_ab / 2, renormalised to sum 1;
// stops when the L1 change is below 1e-15 (or after 100000 sweeps). The
// person model's destination occupancy (PersonHmm).
std::vector<double> stationary_distribution_l1(const std::vector<std::vector<double>>& t);

// Each sweep next = π / 2 + π T / 2 accumulated row by row, not renormalised;
// stops when the largest change is below 1e-14 (or after 100000 sweeps).
// Empty for an empty matrix. Habit learning's held-out check.
std::vector<double> stationary_distribution_max(const std::vector<std::vector<double>>& t);

}  // namespace foresight

#pragma once
// Small maths used across the project, in one place (issue 29): π, degrees
// and angle wrapping.
//
// Every function is the exact sequence of floating-point operations of the
// code it replaced, so results stay the same bit for bit. Where two copies
// were different algorithms (they round differently), both are kept under
// distinct names: do not swap one for the other without checking the outputs
// (scripts/output-fingerprint.sh).
#include <cmath>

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

}  // namespace foresight

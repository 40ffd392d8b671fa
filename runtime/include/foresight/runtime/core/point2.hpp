#pragma once
// A point in the world frame, metres (x right, y up; docs/maps-and-scenarios.md).
#include <cmath>

namespace foresight {

struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
};

inline double distance_m(Point2 a, Point2 b) { return std::hypot(b.x_m - a.x_m, b.y_m - a.y_m); }

}  // namespace foresight

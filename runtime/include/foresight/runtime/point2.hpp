#pragma once
// A point in the world frame, metres (x right, y up; docs/maps-and-scenarios.md).

namespace foresight {

struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
};

}  // namespace foresight

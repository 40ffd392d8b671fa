#pragma once
// The robot's pose in the map frame, as every session takes it.
#include "foresight/runtime/core/point2.hpp"

namespace foresight {

// Metres and radians: heading 0 looks along +x, counter-clockwise positive.
struct RobotPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;

  Point2 position() const { return {x_m, y_m}; }
};

}  // namespace foresight

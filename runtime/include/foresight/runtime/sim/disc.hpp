#pragma once
// A disc in the world frame: the footprint of a dynamic obstacle (another
// person, a trolley) as the robot's sensor sees it from above.
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::sim {

struct Disc {
  Point2 center;
  double radius_m = 0.0;
};

// Does the closed segment a-b come strictly closer than radius_m to the disc's
// centre? A segment that only touches the rim does not hit; a segment with an
// end inside the disc does.
bool segment_hits_disc(Point2 a, Point2 b, const Disc& disc);

}  // namespace foresight::sim

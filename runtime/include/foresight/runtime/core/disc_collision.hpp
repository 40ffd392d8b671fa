#pragma once
// A disc against the occupancy grid, exactly: the disc collides when a
// non-free cell (or the outside of the map) comes closer than its radius to
// its centre. Used to keep simulated people and robots (chapters 4 and 5)
// on free cells at the map's own resolution.
#include "foresight/runtime/core/occupancy_grid.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight {

bool disc_is_free(const OccupancyGrid& map, Point2 centre, double radius_m);
// The disc swept from a to b, sampled every `step_m` (both ends included).
bool segment_is_free(const OccupancyGrid& map, Point2 a, Point2 b, double radius_m, double step_m);
// Distance from `p` to the nearest non-free map cell (0 inside one), searched
// within `cap_m` (returned when nothing is nearer).
double clearance_m(const OccupancyGrid& map, Point2 p, double cap_m);

}  // namespace foresight

#pragma once
// Line of sight on the occupancy grid: does the straight segment a-b pass
// through free cells only? Exact cell traversal (Amanatides & Woo); a segment
// passing exactly through a cell corner must clear both cells beside it.
#include "foresight/runtime/compiled_map.hpp"
#include "foresight/runtime/occupancy_grid.hpp"

namespace foresight {

bool grid_line_of_sight(const OccupancyGrid& grid, Point2 a, Point2 b);

}  // namespace foresight

#include "foresight/runtime/core/grid_line_of_sight.hpp"

namespace foresight {

bool grid_line_of_sight(const OccupancyGrid& grid, Point2 a, Point2 b) {
  return segment_through_cells(grid, a, b, [&](int x, int y) { return grid.is_free(x, y); });
}

}  // namespace foresight

#pragma once
// Line of sight on the occupancy grid: does the straight segment a-b pass
// through free cells only? Exact cell traversal (Amanatides & Woo); a segment
// passing exactly through a cell corner must clear both cells beside it.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/occupancy_grid.hpp"

namespace foresight {

// True when every cell the segment a-b (world points) passes through
// satisfies `open(x, y)` (cell coordinates; called for out-of-range cells
// too), with the corner rule above. grid_line_of_sight is this with "the
// cell is free".
template <typename OpenCell>
bool segment_through_cells(const OccupancyGrid& grid, Point2 world_a, Point2 world_b, OpenCell&& open) {
  // Work in cell units, in the grid's own frame.
  const Point2 a = grid.to_grid_frame(world_a), b = grid.to_grid_frame(world_b);
  const double ax = (a.x_m - grid.origin_x_m) / grid.resolution_m;
  const double ay = (a.y_m - grid.origin_y_m) / grid.resolution_m;
  const double bx = (b.x_m - grid.origin_x_m) / grid.resolution_m;
  const double by = (b.y_m - grid.origin_y_m) / grid.resolution_m;
  int x = static_cast<int>(std::floor(ax));
  int y = static_cast<int>(std::floor(ay));
  const int end_x = static_cast<int>(std::floor(bx));
  const int end_y = static_cast<int>(std::floor(by));
  if (!open(x, y) || !open(end_x, end_y)) return false;
  const double dx = bx - ax, dy = by - ay;
  const int step_x = dx > 0 ? 1 : -1;
  const int step_y = dy > 0 ? 1 : -1;
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double t_delta_x = dx != 0 ? std::abs(1.0 / dx) : inf;
  const double t_delta_y = dy != 0 ? std::abs(1.0 / dy) : inf;
  double t_max_x = dx != 0 ? ((step_x > 0 ? (x + 1 - ax) : (ax - x)) * t_delta_x) : inf;
  double t_max_y = dy != 0 ? ((step_y > 0 ? (y + 1 - ay) : (ay - y)) * t_delta_y) : inf;
  const int max_steps = std::abs(end_x - x) + std::abs(end_y - y) + 2;
  for (int i = 0; i < max_steps && (x != end_x || y != end_y); ++i) {
    // The segment ends on this cell's boundary (an end point on a cell edge
    // or corner): the only cell left is the end cell, checked above.
    if (std::min(t_max_x, t_max_y) >= 1.0 - 1e-9) break;
    const double diff = t_max_x - t_max_y;
    if (std::abs(diff) < 1e-12) {
      // Through a corner: both side cells must be open, then step diagonally.
      if (!open(x + step_x, y) || !open(x, y + step_y)) return false;
      x += step_x;
      y += step_y;
      t_max_x += t_delta_x;
      t_max_y += t_delta_y;
    } else if (diff < 0) {
      x += step_x;
      t_max_x += t_delta_x;
    } else {
      y += step_y;
      t_max_y += t_delta_y;
    }
    if (!open(x, y)) return false;
  }
  return true;
}

bool grid_line_of_sight(const OccupancyGrid& grid, Point2 a, Point2 b);

}  // namespace foresight

#include "foresight/runtime/grid_line_of_sight.hpp"

#include <cmath>
#include <limits>

namespace foresight {

bool grid_line_of_sight(const OccupancyGrid& grid, Point2 a, Point2 b) {
  // Work in cell units.
  const double ax = (a.x_m - grid.origin_x_m) / grid.resolution_m;
  const double ay = (a.y_m - grid.origin_y_m) / grid.resolution_m;
  const double bx = (b.x_m - grid.origin_x_m) / grid.resolution_m;
  const double by = (b.y_m - grid.origin_y_m) / grid.resolution_m;
  int x = static_cast<int>(std::floor(ax));
  int y = static_cast<int>(std::floor(ay));
  const int end_x = static_cast<int>(std::floor(bx));
  const int end_y = static_cast<int>(std::floor(by));
  if (!grid.is_free(x, y) || !grid.is_free(end_x, end_y)) return false;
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
    const double diff = t_max_x - t_max_y;
    if (std::abs(diff) < 1e-12) {
      // Through a corner: both side cells must be free, then step diagonally.
      if (!grid.is_free(x + step_x, y) || !grid.is_free(x, y + step_y)) return false;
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
    if (!grid.is_free(x, y)) return false;
  }
  return true;
}

}  // namespace foresight

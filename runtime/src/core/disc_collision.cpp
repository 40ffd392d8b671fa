#include "foresight/runtime/core/disc_collision.hpp"

#include <algorithm>
#include <cmath>

namespace foresight {

namespace {

// Distance from p (grid frame) to the square of map cell (x, y).
double distance_to_cell(const OccupancyGrid& map, Point2 p, int x, int y) {
  const double x0 = map.origin_x_m + x * map.resolution_m, y0 = map.origin_y_m + y * map.resolution_m;
  const double dx = std::max({x0 - p.x_m, 0.0, p.x_m - (x0 + map.resolution_m)});
  const double dy = std::max({y0 - p.y_m, 0.0, p.y_m - (y0 + map.resolution_m)});
  return std::hypot(dx, dy);
}

}  // namespace

double clearance_m(const OccupancyGrid& map, Point2 world, double cap_m) {
  const Point2 p = map.to_grid_frame(world);
  const int cx = map.world_to_cell_x(p.x_m), cy = map.world_to_cell_y(p.y_m);
  const int k = static_cast<int>(std::ceil(cap_m / map.resolution_m)) + 1;
  double best = cap_m;
  for (int y = cy - k; y <= cy + k; ++y) {
    for (int x = cx - k; x <= cx + k; ++x) {
      if (map.is_free(x, y)) continue;  // outside the map counts as not free
      best = std::min(best, distance_to_cell(map, p, x, y));
    }
  }
  return best;
}

bool disc_is_free(const OccupancyGrid& map, Point2 world_centre, double radius_m) {
  const Point2 centre = map.to_grid_frame(world_centre);
  const int x0 = map.world_to_cell_x(centre.x_m - radius_m), x1 = map.world_to_cell_x(centre.x_m + radius_m);
  const int y0 = map.world_to_cell_y(centre.y_m - radius_m), y1 = map.world_to_cell_y(centre.y_m + radius_m);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      if (!map.is_free(x, y) && distance_to_cell(map, centre, x, y) < radius_m) return false;
    }
  }
  return true;
}

bool segment_is_free(const OccupancyGrid& map, Point2 a, Point2 b, double radius_m, double step_m) {
  const double length = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  const int samples = std::max(1, static_cast<int>(std::ceil(length / step_m)));
  for (int i = 0; i <= samples; ++i) {
    const double f = static_cast<double>(i) / samples;
    if (!disc_is_free(map, {a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m)}, radius_m)) return false;
  }
  return true;
}

}  // namespace foresight

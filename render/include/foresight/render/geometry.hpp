#pragma once
// Where the map lands in the picture: world metres -> picture pixels, with
// y pointing down in the picture and up in the world. Every layer draws
// through it, so a picture and the tests reading its pixels agree.
#include <algorithm>
#include <vector>

#include "foresight/render/cairo_fwd.hpp"
#include "foresight/runtime/core/occupancy_grid.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight::render {

struct RenderGeometry {
  double scale_px_per_m = 0.0;
  double map_left_px = 0.0;  // pixel x of the grid's left edge (world origin_x_m)
  double map_top_px = 0.0;   // pixel y of the grid's top edge (world origin_y_m + height_m)
  int width_px = 0;          // the whole picture
  int height_px = 0;
  double origin_x_m = 0.0;
  double top_y_m = 0.0;       // world y of the grid's top edge
  double map_width_px = 0.0;  // the grid's extent in the picture
  double map_height_px = 0.0;
  double x_px(double x_m) const { return map_left_px + (x_m - origin_x_m) * scale_px_per_m; }
  double y_px(double y_m) const { return map_top_px + (top_y_m - y_m) * scale_px_per_m; }
  // Size factor of dots, rings and lines: they grow a little with the scale.
  double mark() const { return std::clamp(scale_px_per_m / 40.0, 0.8, 1.6); }
};

// The grid's extent in the world: its own rectangle, or on a rotated map
// (nav2's origin yaw) the axis-aligned box round the turned rectangle. The
// picture shows the world frame, north up, so a rotated grid is drawn turned.
struct WorldBox {
  double min_x_m = 0.0, min_y_m = 0.0;
  double width_m = 0.0, height_m = 0.0;
};
WorldBox grid_world_box(const OccupancyGrid& grid);

// Largest picture side accepted (Cairo's image surfaces stop at 32767).
constexpr int kMaxImageSidePx = 30000;

// px/m that makes the longer side of the map's world box ~1600 px, at least 4 px per cell,
// and never more than kMaxImageSidePx; 0 for an empty grid.
double default_scale_px_per_m(const OccupancyGrid& grid);

// A closed path through the world points of `ring` (nothing for fewer than 2).
void polygon_path(cairo_t* cr, const RenderGeometry& geo, const std::vector<Point2>& ring);

}  // namespace foresight::render

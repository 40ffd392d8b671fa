#include "foresight/render/geometry.hpp"

#include <cairo.h>

#include <algorithm>

namespace foresight::render {

WorldBox grid_world_box(const OccupancyGrid& grid) {
  if (!grid.rotated()) return {grid.origin_x_m, grid.origin_y_m, grid.width_m(), grid.height_m()};
  const double x0 = grid.origin_x_m, y0 = grid.origin_y_m;
  double min_x = x0, max_x = x0, min_y = y0, max_y = y0;
  for (const Point2 corner : {Point2{x0 + grid.width_m(), y0}, Point2{x0, y0 + grid.height_m()},
                              Point2{x0 + grid.width_m(), y0 + grid.height_m()}}) {
    const Point2 w = grid.to_world(corner);
    min_x = std::min(min_x, w.x_m), max_x = std::max(max_x, w.x_m);
    min_y = std::min(min_y, w.y_m), max_y = std::max(max_y, w.y_m);
  }
  return {min_x, min_y, max_x - min_x, max_y - min_y};
}

double default_scale_px_per_m(const OccupancyGrid& grid) {
  const WorldBox box = grid_world_box(grid);
  const double longer_m = std::max(box.width_m, box.height_m);
  if (!(longer_m > 0.0)) return 0.0;
  double s = std::max(1600.0 / longer_m, 4.0 / grid.resolution_m);
  s = std::min(s, (kMaxImageSidePx - 64.0) / longer_m);
  return s;
}

void polygon_path(cairo_t* cr, const RenderGeometry& geo, const std::vector<Point2>& ring) {
  if (ring.size() < 2) return;
  cairo_move_to(cr, geo.x_px(ring[0].x_m), geo.y_px(ring[0].y_m));
  for (std::size_t i = 1; i < ring.size(); ++i) cairo_line_to(cr, geo.x_px(ring[i].x_m), geo.y_px(ring[i].y_m));
  cairo_close_path(cr);
}

}  // namespace foresight::render

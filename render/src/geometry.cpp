#include "foresight/render/geometry.hpp"

#include <cairo.h>

#include <algorithm>

namespace foresight::render {

double default_scale_px_per_m(const OccupancyGrid& grid) {
  const double longer_m = std::max(grid.width_m(), grid.height_m());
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

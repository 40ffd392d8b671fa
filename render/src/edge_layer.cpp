#include "foresight/render/edge_layer.hpp"

#include <cairo.h>

#include <vector>

#include "foresight/render/layer_style.hpp"
#include "foresight/runtime/core/edge_path.hpp"

namespace foresight::render {

void draw_edges(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, double alpha) {
  const double m = geo.mark();
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  // Impassable first (underneath), human-only last (on top: they matter most);
  // edges blocked only by the footprint's shape get their own dashes.
  for (const EdgeClass pass : kEdgeClasses) {
    for (std::size_t i = 0; i < map.edges.size(); ++i) {
      if (edge_class(map, i) != pass) continue;
      const std::vector<Point2> path = edge_polyline(map, EdgeId(static_cast<std::int32_t>(i)), map.edges[i].u);
      cairo_move_to(cr, geo.x_px(path.front().x_m), geo.y_px(path.front().y_m));
      for (std::size_t k = 1; k < path.size(); ++k) cairo_line_to(cr, geo.x_px(path[k].x_m), geo.y_px(path[k].y_m));
    }
    const EdgeStyle s = edge_style(pass);
    if (s.dotted) {
      const double dots[] = {0.01, s.gap * m};
      cairo_set_dash(cr, dots, 2, 0.0);
    } else if (s.dash > 0.0) {
      const double dashes[] = {s.dash * m, s.gap * m};
      cairo_set_dash(cr, dashes, 2, 0.0);
    } else {
      cairo_set_dash(cr, nullptr, 0, 0.0);
    }
    cairo_set_line_width(cr, s.width * m);
    if (s.fades) {
      set_color(cr, s.color, alpha);
    } else {
      set_color(cr, s.color);
    }
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

}  // namespace foresight::render

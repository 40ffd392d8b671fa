#include "render/edge_layer.hpp"

#include <cairo.h>

#include <vector>

#include "foresight/runtime/core/edge_path.hpp"
#include "render/graph_facts.hpp"
#include "render/palette.hpp"

namespace foresight::render {

void draw_edges(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, double alpha) {
  const double m = geo.mark();
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  // Impassable first (underneath), human-only last (on top: they matter most);
  // edges blocked only by the footprint's shape get their own dashes.
  for (int pass = 0; pass < 4; ++pass) {
    for (std::size_t i = 0; i < map.edges.size(); ++i) {
      const GraphEdge& e = map.edges[i];
      const int kind = shape_blocked(map, i) ? 3 : e.robot_passable ? 1 : e.human_passable ? 2 : 0;
      if (kind != pass) continue;
      const std::vector<Point2> path = edge_polyline(map, EdgeId(static_cast<std::int32_t>(i)), e.u);
      cairo_move_to(cr, geo.x_px(path.front().x_m), geo.y_px(path.front().y_m));
      for (std::size_t k = 1; k < path.size(); ++k) cairo_line_to(cr, geo.x_px(path[k].x_m), geo.y_px(path[k].y_m));
    }
    if (pass == 0) {
      const double dots[] = {0.01, 4.0 * m};
      cairo_set_dash(cr, dots, 2, 0.0);
      cairo_set_line_width(cr, 2.4 * m);
      set_color(cr, kColorImpassableEdge, alpha);
    } else if (pass == 1) {
      cairo_set_dash(cr, nullptr, 0, 0.0);
      cairo_set_line_width(cr, 2.0 * m);
      set_color(cr, kColorRobotEdge, alpha);
    } else if (pass == 2) {
      cairo_set_dash(cr, nullptr, 0, 0.0);
      cairo_set_line_width(cr, 3.2 * m);
      set_color(cr, kColorHumanOnlyEdge);
    } else {
      const double dashes[] = {6.0 * m, 3.0 * m};
      cairo_set_dash(cr, dashes, 2, 0.0);
      cairo_set_line_width(cr, 3.2 * m);
      set_color(cr, kColorShapeBlockedEdge);
    }
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

}  // namespace foresight::render

#include "foresight/render/visibility_layer.hpp"

#include <cairo.h>

#include <cmath>
#include <vector>

#include "foresight/render/palette.hpp"
#include "foresight/runtime/core/math.hpp"

namespace foresight::render {
namespace {

// The FOV wedge (apex at K, radius range) as a world-frame polygon.
std::vector<Point2> fov_wedge(const CompiledMap& map, const Focus& f) {
  const Point2 apex = map.nodes[f.node.index()].position;
  const double half = map.parameters.robot.fov_deg * kPi / 360.0;
  const double r = map.parameters.robot.range_m;
  std::vector<Point2> w{apex};
  const int steps = 48;
  for (int i = 0; i <= steps; ++i) {
    const double a = f.heading_rad - half + 2.0 * half * i / steps;
    w.push_back({apex.x_m + r * std::cos(a), apex.y_m + r * std::sin(a)});
  }
  return w;
}

}  // namespace

void draw_visibility_areas(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const Focus& f) {
  const std::vector<Point2>* poly =
      f.node.index() < map.visibility_polygons.size() ? &map.visibility_polygons[f.node.index()] : nullptr;
  if (poly && poly->size() >= 3) {
    polygon_path(cr, geo, *poly);
    set_color(cr, kColorVisibilityFill, 0.38);
    cairo_fill_preserve(cr);
    set_color(cr, kColorVisibilityLine, 0.9);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
  }
  if (f.has_edge) {
    cairo_save(cr);
    if (poly && poly->size() >= 3) {
      polygon_path(cr, geo, *poly);
      cairo_clip(cr);
    }
    polygon_path(cr, geo, fov_wedge(map, f));
    set_color(cr, kColorFov, 0.22);
    cairo_fill(cr);
    cairo_restore(cr);
  }
}

void draw_visibility_outlines(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const Focus& f) {
  const Point2 k = map.nodes[f.node.index()].position;
  const double dash[] = {6.0, 4.0};
  cairo_new_path(cr);
  cairo_arc(cr, geo.x_px(k.x_m), geo.y_px(k.y_m), map.parameters.robot.range_m * geo.scale_px_per_m, 0.0, 2.0 * kPi);
  set_color(cr, kColorVisibleRing, 0.8);
  cairo_set_line_width(cr, 1.2);
  cairo_set_dash(cr, dash, 2, 0.0);
  cairo_stroke(cr);
  if (f.has_edge) {
    polygon_path(cr, geo, fov_wedge(map, f));
    set_color(cr, kColorFov, 0.9);
    cairo_set_line_width(cr, 1.6);
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

}  // namespace foresight::render

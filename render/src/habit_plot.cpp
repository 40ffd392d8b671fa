#include "foresight/render/habit_plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "foresight/render/color.hpp"
#include "foresight/render/encoding.hpp"
#include "foresight/render/map_render.hpp"
#include "foresight/render/palette.hpp"
#include "foresight/render/text.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/math.hpp"

namespace foresight::render {
namespace {

Rgb destination_color(std::size_t d) { return kIslandColors[d % (sizeof(kIslandColors) / sizeof(kIslandColors[0]))]; }

// A curved arrow a -> b bowing to its left, so that a -> b and b -> a stay apart.
void arrow(cairo_t* cr, double ax, double ay, double bx, double by, double width, double inset) {
  const double dx = bx - ax, dy = by - ay;
  const double len = std::hypot(dx, dy);
  if (len < 2.0 * inset + 1.0) return;
  const double ux = dx / len, uy = dy / len;
  const double sx = ax + ux * inset, sy = ay + uy * inset;
  const double ex = bx - ux * inset, ey = by - uy * inset;
  const double bow = 0.12 * len;
  const double cx = (sx + ex) / 2.0 - uy * bow, cy = (sy + ey) / 2.0 + ux * bow;
  cairo_set_line_width(cr, width);
  cairo_move_to(cr, sx, sy);
  cairo_curve_to(cr, cx, cy, cx, cy, ex, ey);
  cairo_stroke(cr);
  const double hx = ex - cx, hy = ey - cy;
  const double hl = std::hypot(hx, hy);
  const double tx = hx / hl, ty = hy / hl;
  const double head = 6.0 + 1.5 * width;
  cairo_move_to(cr, ex, ey);
  cairo_line_to(cr, ex - tx * head - ty * head * 0.5, ey - ty * head + tx * head * 0.5);
  cairo_line_to(cr, ex - tx * head + ty * head * 0.5, ey - ty * head - tx * head * 0.5);
  cairo_close_path(cr);
  cairo_fill(cr);
}

}  // namespace

void render_habit_plot(const CompiledMap& map, const LearnedHabits& habits, const std::string& title,
                       const std::string& path) {
  const ImageFormat format = image_format_for(path);
  RenderOptions options;
  options.labels = false;
  options.title = title;
  const RenderGeometry geo = render_geometry(map, options);
  const PngPicture picture(render_map_bytes(map, options, ImageFormat::kPng));
  const int w = picture.width();
  const int h = picture.height();
  const std::size_t dest_count = habits.destinations.size();
  const std::string bytes = encode_image(w, h, format, [&](cairo_t* cr) {
    picture.paint(cr, 0.0, 0.0);
    const double mark = geo.mark();
    // Typical paths, one colour per origin destination.
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (const LearnedPath& p : habits.paths) {
      if (p.points.size() < 2) continue;
      set_color(cr, destination_color(static_cast<std::size_t>(p.from)), 0.55);
      cairo_set_line_width(cr, mark * (1.5 + 5.0 * p.share));
      cairo_move_to(cr, geo.x_px(p.points.front().x_m), geo.y_px(p.points.front().y_m));
      for (Point2 q : p.points) cairo_line_to(cr, geo.x_px(q.x_m), geo.y_px(q.y_m));
      cairo_stroke(cr);
    }
    // Transition arrows: width by probability.
    for (std::size_t a = 0; a < dest_count; ++a) {
      for (std::size_t b = 0; b < dest_count; ++b) {
        if (a == b || habits.transition.empty()) continue;
        const double prob = habits.transition[a][b];
        set_color(cr, hex(0x222222), 0.35 + 0.5 * prob);
        const Point2 pa = habits.destinations[a].position, pb = habits.destinations[b].position;
        arrow(cr, geo.x_px(pa.x_m), geo.y_px(pa.y_m), geo.x_px(pb.x_m), geo.y_px(pb.y_m), mark * (0.5 + 6.0 * prob),
              14.0 * mark);
      }
    }
    // Destinations.
    int most = 1;
    for (const LearnedDestination& d : habits.destinations) most = std::max(most, d.candidates);
    for (std::size_t d = 0; d < dest_count; ++d) {
      const LearnedDestination& dest = habits.destinations[d];
      const double x = geo.x_px(dest.position.x_m), y = geo.y_px(dest.position.y_m);
      const double r = mark * (6.0 + 6.0 * std::sqrt(static_cast<double>(dest.candidates) / most));
      set_color(cr, destination_color(d));
      cairo_arc(cr, x, y, r, 0.0, 2.0 * kPi);
      cairo_fill_preserve(cr);
      set_color(cr, hex(0x111111));
      cairo_set_line_width(cr, 1.2);
      cairo_stroke(cr);
      draw_text(cr, dest.name + " (" + std::to_string(dest.candidates) + ")", x + r + 3.0, y - r, 12.0 * mark, true,
                hex(0x111111));
    }
    draw_text(cr,
              std::to_string(dest_count) + " destinations, " + std::to_string(habits.walks.size()) + " walks, " +
                  std::to_string(habits.paths.size()) +
                  " typical paths; arrow width = P(next | here), line width = share of the pair's walks",
              10.0, static_cast<double>(h) - 10.0, 12.0, false, hex(0x333333));
  });
  write_file_atomically(path, bytes);
}

}  // namespace foresight::render

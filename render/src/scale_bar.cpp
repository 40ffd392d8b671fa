#include "foresight/render/scale_bar.hpp"

#include <cairo.h>

#include <string>

#include "foresight/render/palette.hpp"
#include "foresight/render/text.hpp"

namespace foresight::render {

double nice_scale_bar_m(double px_per_m, double max_px) {
  double best = 0.01;
  for (double decade = 0.01; decade <= 1e5; decade *= 10.0) {
    for (const double f : {1.0, 2.0, 5.0}) {
      if (f * decade * px_per_m <= max_px) best = f * decade;
    }
  }
  return best;
}

void draw_scale_bar(cairo_t* cr, const ScaleBar& bar, const RenderGeometry& geo) {
  const double len_px = bar.length_m * geo.scale_px_per_m;
  const double x = bar.x, y = bar.y, h = 7.0;
  const int segments = 4;
  for (int i = 0; i < segments; ++i) {
    cairo_rectangle(cr, x + len_px * i / segments, y, len_px / segments, h);
    set_color(cr, i % 2 == 0 ? kColorText : kColorWhite);
    cairo_fill(cr);
  }
  cairo_rectangle(cr, x, y, len_px, h);
  set_color(cr, kColorText);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  const double m = bar.length_m;
  const std::string label = m >= 1.0 ? fixed(m, 0) + " m" : fixed(m * 100.0, 0) + " cm";
  draw_text(cr, "0", x - 3.5, y + h + 15.0, 12.0, false, kColorText);
  const double w = text_width(cr, label, 12.0, true);
  draw_text(cr, label, x + len_px - w / 2.0, y + h + 15.0, 12.0, true, kColorText);
  const std::string res = fixed(geo.scale_px_per_m, geo.scale_px_per_m < 10.0 ? 1 : 0) + " px/m";
  draw_text(cr, res, x, y - 6.0, 11.0, false, kColorIdText);
}

}  // namespace foresight::render

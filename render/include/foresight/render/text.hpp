#pragma once
// Text on a Cairo canvas: Cairo's toy "sans-serif" face, measured and drawn
// with the same calls everywhere so that the map pictures and the result
// plots look alike.
#include <string>

#include "foresight/render/cairo_fwd.hpp"
#include "foresight/render/color.hpp"

namespace foresight::render {

void set_font(cairo_t* cr, double size_px, bool bold);

// Horizontal advance of `text` in that font (leaves the font selected).
double text_width(cairo_t* cr, const std::string& text, double size_px, bool bold);

// Text at baseline (x, y), optionally with a white halo so it reads over any
// background. Shown as text, not a filled path: SVG output then shares one
// glyph definition per character.
void draw_text(cairo_t* cr, const std::string& text, double x, double y, double size_px, bool bold, Rgb color,
               double alpha = 1.0, double halo_px = 0.0);

// Text placed by its width: `align` 0 starts it at x, 0.5 centres it, 1 ends it there.
void draw_aligned_text(cairo_t* cr, const std::string& text, double x, double y, double size_px, bool bold, Rgb color,
                       double align = 0.0);

// printf's "%.*f": numbers in pictures keep a fixed number of decimals.
std::string fixed(double v, int decimals);

}  // namespace foresight::render

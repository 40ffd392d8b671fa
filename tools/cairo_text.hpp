#pragma once
// Text helpers shared by the renderers (map pictures and result plots).
#include <cairo.h>

#include <string>

namespace foresight {

inline void set_font(cairo_t* cr, double size_px, bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
}

inline double text_width(cairo_t* cr, const std::string& text, double size_px, bool bold) {
  set_font(cr, size_px, bold);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  return ext.x_advance;
}

}  // namespace foresight

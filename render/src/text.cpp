#include "foresight/render/text.hpp"

#include <cairo.h>

#include <cstdio>

namespace foresight::render {
namespace {

void show_at(cairo_t* cr, const std::string& text, double x, double y, Rgb color, double alpha) {
  cairo_move_to(cr, x, y);
  set_color(cr, color, alpha);
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
}

}  // namespace

void set_font(cairo_t* cr, double size_px, bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
}

double text_width(cairo_t* cr, const std::string& text, double size_px, bool bold) {
  set_font(cr, size_px, bold);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  return ext.x_advance;
}

void draw_text(cairo_t* cr, const std::string& text, double x, double y, double size_px, bool bold, Rgb color,
               double alpha, double halo_px) {
  set_font(cr, size_px, bold);
  if (halo_px > 0.0) {
    cairo_move_to(cr, x, y);
    cairo_text_path(cr, text.c_str());
    set_color(cr, hex(0xffffff), 0.85 * alpha);
    cairo_set_line_width(cr, halo_px);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cr);
  }
  show_at(cr, text, x, y, color, alpha);
}

void draw_aligned_text(cairo_t* cr, const std::string& text, double x, double y, double size_px, bool bold, Rgb color,
                       double align) {
  const double w = text_width(cr, text, size_px, bold);  // selects the font too
  show_at(cr, text, x - align * w, y, color, 1.0);
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace foresight::render

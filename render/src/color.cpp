#include "foresight/render/color.hpp"

#include <cairo.h>

namespace foresight::render {

void set_color(cairo_t* cr, Rgb c, double alpha) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

}  // namespace foresight::render

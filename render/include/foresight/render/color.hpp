#pragma once
// Colours as Cairo takes them: r, g, b in [0, 1], written as 0xRRGGBB.
#include <cstdint>

#include "foresight/render/cairo_fwd.hpp"

namespace foresight::render {

struct Rgb {
  double r, g, b;
};

constexpr Rgb hex(std::uint32_t v) {
  return {((v >> 16) & 0xff) / 255.0, ((v >> 8) & 0xff) / 255.0, (v & 0xff) / 255.0};
}

// The source colour for what is drawn next.
void set_color(cairo_t* cr, Rgb c, double alpha = 1.0);

}  // namespace foresight::render

#pragma once
// Encodes a Cairo drawing as PNG or SVG bytes (shared by the result plots).
#include <cairo.h>

#include <functional>
#include <string>

#include "map_render.hpp"  // ImageFormat

namespace foresight {

// Draws with `draw` on a width x height surface of `format`; throws
// std::runtime_error naming the Cairo failure.
std::string encode_cairo_image(int width, int height, ImageFormat format, const std::function<void(cairo_t*)>& draw);

}  // namespace foresight

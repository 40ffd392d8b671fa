#pragma once
// PNG or SVG bytes from a drawing: the one encoder behind every picture the
// CLI writes (map pictures, find plots, learning curves, known-pose episodes).
#include <functional>
#include <string>

#include "render/cairo_fwd.hpp"

namespace foresight::render {

enum class ImageFormat { kPng, kSvg };

// Format from the extension of `path` (.png / .svg, any case), or throws
// std::invalid_argument ("-o: '<path>' must end in .png or .svg").
ImageFormat image_format_for(const std::string& path);

// Draws with `draw` on a fresh width x height surface of `format` (nothing
// painted yet: the drawing paints its own background) and encodes it.
// Throws std::runtime_error naming the Cairo failure.
std::string encode_image(int width, int height, ImageFormat format, const std::function<void(cairo_t*)>& draw);

}  // namespace foresight::render

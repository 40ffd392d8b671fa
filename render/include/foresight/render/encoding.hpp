#pragma once
// PNG or SVG bytes from a drawing: the one encoder behind every picture the
// CLI writes (map pictures, find plots, learning curves, known-pose episodes).
#include <functional>
#include <string>

#include "foresight/render/cairo_fwd.hpp"

namespace foresight::render {

enum class ImageFormat { kPng, kSvg };

// Format from the extension of `path` (.png / .svg, any case), or throws
// std::invalid_argument ("-o: '<path>' must end in .png or .svg").
ImageFormat image_format_for(const std::string& path);

// Draws with `draw` on a fresh width x height surface of `format` (nothing
// painted yet: the drawing paints its own background) and encodes it.
// Throws std::runtime_error naming the Cairo failure.
std::string encode_image(int width, int height, ImageFormat format, const std::function<void(cairo_t*)>& draw);

// A picture made of another one: PNG bytes (a map picture from
// encode_image) decoded once, to paint under or beside more drawing.
// Throws std::runtime_error for bytes that are not a PNG.
class PngPicture {
 public:
  explicit PngPicture(const std::string& png);
  ~PngPicture();
  PngPicture(const PngPicture&) = delete;
  PngPicture& operator=(const PngPicture&) = delete;
  int width() const { return width_; }
  int height() const { return height_; }
  // Paints it with its top-left corner at (x, y).
  void paint(cairo_t* cr, double x, double y) const;

 private:
  struct Surface;
  Surface* surface_;
  int width_ = 0, height_ = 0;
};

}  // namespace foresight::render

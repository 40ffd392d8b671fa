#pragma once
// Decoding the image of a ROS map with GraphicsMagick++, the library
// nav2_map_server reads map images with: PNM (PGM, PPM, PBM), PNG, BMP, TIFF,
// JPEG and GIF, told by the file's first bytes (not its extension), as RGBA
// samples scaled to 16 bits, top row first, so the map loader can apply
// nav2's per-pixel rules whatever the quantum depth of the library build.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace foresight::map_detail {

// The problem with an image, without the file name (the caller adds it).
class MapImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One pixel: red, green, blue and alpha on 0..65535 (alpha 65535 = opaque).
// A grey image has red = green = blue, as GraphicsMagick reports it.
struct Rgba16 {
  std::uint16_t red = 0;
  std::uint16_t green = 0;
  std::uint16_t blue = 0;
  std::uint16_t alpha = 65535;
};

class MapImage {
 public:
  // Decodes a whole image from memory. Images over `max_pixels` are refused
  // by GraphicsMagick before their pixels are allocated. Throws
  // MapImageError for anything that is not one complete image in a
  // supported format (GraphicsMagick's errors and warnings alike, as nav2's
  // Magick::Image constructor throws on both).
  static MapImage decode(const std::uint8_t* data, std::size_t size, std::int64_t max_pixels);

  int width() const { return width_; }
  int height() const { return height_; }
  bool has_alpha() const { return has_alpha_; }          // GraphicsMagick's matte flag
  const std::string& format() const { return format_; }  // "PGM", "PNG", ..., for messages
  // Image row `row` (0 = the top row), `width()` pixels.
  void read_row(int row, std::vector<Rgba16>& out) const;

 private:
  struct Decoded;
  std::shared_ptr<const Decoded> decoded_;
  int width_ = 0;
  int height_ = 0;
  bool has_alpha_ = false;
  std::string format_;
};

}  // namespace foresight::map_detail

#pragma once
// Decoding the image of a ROS map: PGM (P2 ASCII, P5 binary) and PNG (via
// libpng) into 8-bit samples, top row first, exactly as stored (no gamma, no
// colour conversion), so the map loader can apply nav2's per-pixel rules.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace foresight::map_detail {

// The problem with an image, without the file name (the caller adds it).
class MapImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MapImage {
  int width = 0;
  int height = 0;
  int colour_channels = 1;  // 1 = grey, 3 = RGB
  bool has_alpha = false;   // an alpha sample follows the colour samples
  std::string format;       // "PGM P2", "PGM P5" or "PNG", for messages
  // Row-major, row 0 = TOP image row; per pixel colour_channels samples then
  // the alpha sample if has_alpha. 16-bit and low-maxval sources are scaled to
  // 0..255 with rounding (v * 255 / maxval).
  std::vector<std::uint8_t> samples;

  int channels() const { return colour_channels + (has_alpha ? 1 : 0); }
};

// Decodes PGM or PNG, chosen by the file's signature (not its extension).
// `max_pixels` is checked against the header before any pixel is read.
// Throws MapImageError for anything that is not a complete, supported image.
MapImage decode_map_image(const std::uint8_t* data, std::size_t size, std::int64_t max_pixels);

}  // namespace foresight::map_detail

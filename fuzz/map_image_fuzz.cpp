// MapImage::decode (preprocess/src/map_image.hpp): the fuzz input is the
// image file itself, decoded by GraphicsMagick++ from memory, then every row
// read. Seeds (tests/fixtures/fuzz/map_image/seed, made by fuzz/make_seeds.py):
// every image of tests/fixtures/maps (PGM, PPM, PNG, BMP, TIFF, JPEG, broken
// ones too) and JPEG and GIF copies. Bad input: MapImageError.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "foresight/preprocess/map_source.hpp"
#include "fuzz_support.hpp"
#include "map_image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using foresight::map_detail::MapImage;
  try {
    const MapImage image = MapImage::decode(data, size, foresight::kMaxMapPixels);
    if (image.width() <= 0 || image.height() <= 0 ||
        static_cast<std::int64_t>(image.width()) * image.height() > foresight::kMaxMapPixels) {
      foresight::fuzz::finding("MapImage::decode returned an image of impossible size");
    }
    std::vector<foresight::map_detail::Rgba16> row;
    for (int y = 0; y < image.height(); ++y) {
      image.read_row(y, row);
      if (row.size() != static_cast<std::size_t>(image.width())) foresight::fuzz::finding("short row");
    }
  } catch (const foresight::map_detail::MapImageError& e) {
    foresight::fuzz::rejected(e);
  }
  return 0;
}

// PGM (P2/P5) and PNG decoding for ROS maps. Every malformed, truncated or
// oversized image becomes a MapImageError; nothing here may crash on input.
#include "map_image.hpp"

#include <png.h>

#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>

namespace foresight::map_detail {
namespace {

std::uint8_t scale_to_8bit(std::uint32_t value, std::uint32_t maxval) {
  if (maxval == 255) return static_cast<std::uint8_t>(value);
  return static_cast<std::uint8_t>((value * 255u + maxval / 2u) / maxval);
}

void check_pixel_count(std::int64_t width, std::int64_t height, std::int64_t max_pixels) {
  if (width <= 0 || height <= 0) {
    std::ostringstream out;
    out << "image has no pixels (" << width << " x " << height << ")";
    throw MapImageError(out.str());
  }
  if (width > max_pixels / height) {
    // Both are positive and at most 2^32 - 1 (PNG) here, so the product fits
    // in 64 unsigned bits, not always in 64 signed ones.
    const std::uint64_t pixels = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
    std::ostringstream out;
    out << "image is " << width << " x " << height << " = " << pixels << " pixels, more than the limit of "
        << max_pixels;
    throw MapImageError(out.str());
  }
}

// ---------------------------------------------------------------- PGM

class PgmReader {
 public:
  PgmReader(const std::uint8_t* data, std::size_t size) : bytes_(data), size_(size) {}

  MapImage read(std::int64_t max_pixels) {
    const char kind = static_cast<char>(bytes_[1]);
    pos_ = 2;
    const std::uint32_t width = header_number("width");
    const std::uint32_t height = header_number("height");
    const std::uint32_t maxval = header_number("maxval");
    check_pixel_count(width, height, max_pixels);
    if (maxval == 0 || maxval > 65535) {
      throw MapImageError("PGM maxval must be in 1..65535 (got " + std::to_string(maxval) + ")");
    }
    // Exactly one whitespace character separates the header from the raster.
    if (pos_ >= size_ || !is_space(bytes_[pos_])) {
      throw MapImageError("PGM header is truncated (no pixel data after maxval)");
    }
    ++pos_;

    MapImage image;
    image.width = static_cast<int>(width);
    image.height = static_cast<int>(height);
    image.colour_channels = 1;
    image.has_alpha = false;
    const std::size_t count = static_cast<std::size_t>(width) * height;
    image.samples.resize(count);
    if (kind == '5') {
      image.format = "PGM P5";
      read_binary(image.samples, maxval);
    } else {
      image.format = "PGM P2";
      read_ascii(image.samples, maxval);
    }
    return image;
  }

 private:
  static bool is_space(std::uint8_t c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  }
  static bool is_digit(std::uint8_t c) { return c >= '0' && c <= '9'; }

  void skip_space_and_comments() {
    while (pos_ < size_) {
      if (is_space(bytes_[pos_])) {
        ++pos_;
      } else if (bytes_[pos_] == '#') {
        while (pos_ < size_ && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
      } else {
        break;
      }
    }
  }

  // Reads a decimal number; returns false at the end of the data.
  bool number(std::uint32_t& value, const char* what) {
    if (pos_ >= size_) return false;
    if (!is_digit(bytes_[pos_])) {
      std::ostringstream out;
      out << "PGM " << what << " is not a number (byte " << pos_ << ")";
      throw MapImageError(out.str());
    }
    std::uint64_t v = 0;
    while (pos_ < size_ && is_digit(bytes_[pos_])) {
      v = v * 10 + (bytes_[pos_] - '0');
      if (v > std::numeric_limits<std::int32_t>::max()) {
        throw MapImageError(std::string("PGM ") + what + " is too large");
      }
      ++pos_;
    }
    value = static_cast<std::uint32_t>(v);
    return true;
  }

  std::uint32_t header_number(const char* what) {
    skip_space_and_comments();
    std::uint32_t v = 0;
    if (!number(v, what)) {
      throw MapImageError(std::string("PGM header is truncated (missing ") + what + ")");
    }
    if (pos_ < size_ && !is_space(bytes_[pos_]) && bytes_[pos_] != '#') {
      throw MapImageError(std::string("PGM ") + what + " is not a number");
    }
    return v;
  }

  void read_binary(std::vector<std::uint8_t>& out, std::uint32_t maxval) {
    const std::size_t bytes_per_sample = maxval > 255 ? 2 : 1;
    const std::size_t need = out.size() * bytes_per_sample;
    const std::size_t have = size_ - pos_;
    if (have < need) {
      std::ostringstream message;
      message << "truncated PGM: pixel data has " << have << " of " << need << " bytes";
      throw MapImageError(message.str());
    }
    const std::uint8_t* p = bytes_ + pos_;
    for (std::size_t i = 0; i < out.size(); ++i) {
      std::uint32_t v = bytes_per_sample == 2 ? (static_cast<std::uint32_t>(p[2 * i]) << 8) | p[2 * i + 1] : p[i];
      if (v > maxval) out_of_range(i, v, maxval);
      out[i] = scale_to_8bit(v, maxval);
    }
  }

  void read_ascii(std::vector<std::uint8_t>& out, std::uint32_t maxval) {
    for (std::size_t i = 0; i < out.size(); ++i) {
      skip_space_and_comments();
      std::uint32_t v = 0;
      if (!number(v, "pixel value")) {
        std::ostringstream message;
        message << "truncated PGM: found " << i << " of " << out.size() << " pixel values";
        throw MapImageError(message.str());
      }
      if (v > maxval) out_of_range(i, v, maxval);
      out[i] = scale_to_8bit(v, maxval);
    }
  }

  [[noreturn]] static void out_of_range(std::size_t index, std::uint32_t v, std::uint32_t maxval) {
    std::ostringstream message;
    message << "PGM pixel " << index << " has value " << v << ", above maxval " << maxval;
    throw MapImageError(message.str());
  }

  const std::uint8_t* bytes_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

// ---------------------------------------------------------------- PNG

struct PngSource {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::size_t pos = 0;
  char error[256] = {};
};

void foresight_png_read(png_structp png, png_bytep out, png_size_t length) {
  auto* source = static_cast<PngSource*>(png_get_io_ptr(png));
  if (source->size - source->pos < length) png_error(png, "truncated PNG (unexpected end of file)");
  std::memcpy(out, source->data + source->pos, length);
  source->pos += length;
}

void foresight_png_error(png_structp png, png_const_charp message) {
  auto* source = static_cast<PngSource*>(png_get_error_ptr(png));
  std::snprintf(source->error, sizeof(source->error), "%s", message ? message : "PNG error");
  png_longjmp(png, 1);
}

void foresight_png_warning(png_structp, png_const_charp) {}

struct PngHandles {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngHandles() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

enum class PngStatus { kOk, kLibpngError, kTooLarge };

// The only function with setjmp: it owns no C++ object with a destructor, so
// a longjmp out of libpng skips nothing. `image` belongs to the caller.
PngStatus decode_png_rows(png_structp png, png_infop info, std::int64_t max_pixels, MapImage* image,
                          png_uint_32* too_large_w, png_uint_32* too_large_h) {
  if (setjmp(png_jmpbuf(png))) return PngStatus::kLibpngError;

  png_set_sig_bytes(png, 0);
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  if (width == 0 || height == 0 || static_cast<std::int64_t>(width) > max_pixels / static_cast<std::int64_t>(height)) {
    *too_large_w = width;
    *too_large_h = height;
    return PngStatus::kTooLarge;
  }
  const int bit_depth = png_get_bit_depth(png, info);
  const int colour_type = png_get_color_type(png, info);
  if (bit_depth == 16) png_set_scale_16(png);
  if (colour_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colour_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);

  const int channels = png_get_channels(png, info);
  const png_size_t row_bytes = png_get_rowbytes(png, info);
  if (channels < 1 || channels > 4 || row_bytes != static_cast<png_size_t>(width) * channels) {
    png_error(png, "unsupported PNG pixel layout");
  }
  image->width = static_cast<int>(width);
  image->height = static_cast<int>(height);
  image->colour_channels = channels >= 3 ? 3 : 1;
  image->has_alpha = channels == 2 || channels == 4;
  image->samples.resize(static_cast<std::size_t>(row_bytes) * height);
  for (int pass = 0; pass < passes; ++pass) {
    for (png_uint_32 y = 0; y < height; ++y) {
      png_read_row(png, image->samples.data() + static_cast<std::size_t>(y) * row_bytes, nullptr);
    }
  }
  return PngStatus::kOk;
}

MapImage read_png(const std::uint8_t* data, std::size_t size, std::int64_t max_pixels) {
  // IHDR must be the first chunk: check the size before libpng reads on
  // (png_read_info reads every chunk up to the image data).
  if (size >= 24 && std::memcmp(data + 12, "IHDR", 4) == 0) {
    const auto be32 = [&](std::size_t at) {
      return (static_cast<std::uint32_t>(data[at]) << 24) | (static_cast<std::uint32_t>(data[at + 1]) << 16) |
             (static_cast<std::uint32_t>(data[at + 2]) << 8) | data[at + 3];
    };
    check_pixel_count(be32(16), be32(20), max_pixels);
  }
  PngSource source;
  source.data = data;
  source.size = size;
  PngHandles handles;
  handles.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &source, foresight_png_error, foresight_png_warning);
  if (!handles.png) throw MapImageError("libpng could not be initialised");
  handles.info = png_create_info_struct(handles.png);
  if (!handles.info) throw MapImageError("libpng could not be initialised");
  png_set_read_fn(handles.png, &source, foresight_png_read);

  MapImage image;
  image.format = "PNG";
  png_uint_32 w = 0, h = 0;
  switch (decode_png_rows(handles.png, handles.info, max_pixels, &image, &w, &h)) {
    case PngStatus::kOk:
      return image;
    case PngStatus::kTooLarge:
      check_pixel_count(w, h, max_pixels);
      throw MapImageError("PNG has an invalid size");
    case PngStatus::kLibpngError:
      break;
  }
  throw MapImageError(std::string("invalid PNG: ") + source.error);
}

}  // namespace

MapImage decode_map_image(const std::uint8_t* bytes, std::size_t size, std::int64_t max_pixels) {
  if (size == 0) throw MapImageError("empty file, not a PGM or PNG image");
  if (size >= 8 && png_sig_cmp(bytes, 0, 8) == 0) return read_png(bytes, size, max_pixels);
  if (size >= 2 && bytes[0] == 'P') {
    if (bytes[1] == '2' || bytes[1] == '5') return PgmReader(bytes, size).read(max_pixels);
    if (bytes[1] >= '1' && bytes[1] <= '7') {
      throw MapImageError(std::string("unsupported PNM type P") + static_cast<char>(bytes[1]) +
                          " (only greyscale PGM P2/P5 and PNG are supported)");
    }
  }
  throw MapImageError("not a PGM (P2/P5) or PNG image");
}

}  // namespace foresight::map_detail

// Map images through GraphicsMagick++ (Magick++), as nav2_map_server's
// map_io.cpp reads them. Every malformed, truncated, unsupported or oversized
// image becomes a MapImageError; nothing here may crash on input.
#include "map_image.hpp"

#include <Magick++.h>

#include <cstring>
#include <mutex>
#include <string_view>

#include "foresight/preprocess/map_source.hpp"

namespace foresight::map_detail {

struct MapImage::Decoded {
  Magick::Image image;
};

namespace {

// The raster formats accepted, by their first bytes. Anything else is refused
// before GraphicsMagick sees it: its other coders (vector formats, scripts,
// delegates to outside programs) have no business reading a map.
struct Signature {
  std::string_view bytes;
  const char* format;           // for messages
  const char* magick_prefixes;  // what GraphicsMagick must then report it read, '|'-separated
};

constexpr Signature kSignatures[] = {
    {"\x89PNG\r\n\x1a\n", "PNG", "PNG"},
    {"BM", "BMP", "BMP"},
    {std::string_view("II*\0", 4), "TIFF", "TIFF"},
    {std::string_view("MM\0*", 4), "TIFF", "TIFF"},
    {"\xff\xd8\xff", "JPEG", "JPEG"},
    {"GIF87a", "GIF", "GIF"},
    {"GIF89a", "GIF", "GIF"},
};

constexpr const char* kSupported = "PGM, PPM, PBM, PNG, BMP, TIFF, JPEG or GIF";

bool is_space(std::uint8_t c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

// The format the first bytes announce, or nullptr; `magick` gets what
// GraphicsMagick must report having decoded.
const char* sniff_format(const std::uint8_t* data, std::size_t size, std::string_view* magick) {
  // Netpbm: 'P', the type digit, then white space or a comment.
  if (size >= 3 && data[0] == 'P' && (is_space(data[2]) || data[2] == '#')) {
    switch (data[1]) {
      case '1':
      case '4':
        *magick = "PBM|PNM";
        return "PBM";
      case '2':
      case '5':
        *magick = "PGM|PNM";
        return "PGM";
      case '3':
      case '6':
        *magick = "PPM|PNM";
        return "PPM";
      default:
        return nullptr;
    }
  }
  for (const Signature& s : kSignatures) {
    if (size >= s.bytes.size() && std::memcmp(data, s.bytes.data(), s.bytes.size()) == 0) {
      *magick = s.magick_prefixes;
      return s.format;
    }
  }
  return nullptr;
}

bool magick_matches(const std::string& decoded, std::string_view allowed) {
  while (!allowed.empty()) {
    const std::size_t bar = allowed.find('|');
    if (decoded == allowed.substr(0, bar)) return true;
    if (bar == std::string_view::npos) break;
    allowed.remove_prefix(bar + 1);
  }
  return false;
}

// GraphicsMagick's message without its source location, on one line:
// "Magick: Unexpected end-of-file () reported by coders/pnm.c:1023 (ReadPNMImage)"
// -> "Unexpected end-of-file".
std::string reason(const std::exception& e) {
  std::string s = e.what();
  if (s.rfind("Magick: ", 0) == 0) s.erase(0, 8);
  if (const std::size_t at = s.find(" reported by "); at != std::string::npos) s.erase(at);
  for (std::size_t at; (at = s.find(" ()")) != std::string::npos;) s.erase(at, 3);
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s.empty() ? std::string("unknown GraphicsMagick error") : s;
}

void initialise_graphicsmagick() {
  static std::once_flag once;
  std::call_once(once, [] {
    Magick::InitializeMagick(nullptr);
    // Refused in the coders, from the header, before pixels are allocated.
    MagickLib::SetMagickResourceLimit(MagickLib::PixelsResource, kMaxMapPixels);
    // The compiler's threads are its own (--threads); decoding one map needs none.
    MagickLib::SetMagickResourceLimit(MagickLib::ThreadsResource, 1);
  });
}

std::uint16_t to_16_bit(Magick::Quantum q) {
  if constexpr (MaxRGB == 65535U) {
    return q;
  } else {
    return static_cast<std::uint16_t>((static_cast<std::uint64_t>(q) * 65535U + MaxRGB / 2) / MaxRGB);
  }
}

}  // namespace

MapImage MapImage::decode(const std::uint8_t* data, std::size_t size, std::int64_t max_pixels) {
  if (size == 0) throw MapImageError("empty file, not an image");
  std::string_view magick;
  const char* format = sniff_format(data, size, &magick);
  if (!format) {
    throw MapImageError(std::string("not an image in a supported format (") + kSupported +
                        ", told by the file's first bytes)");
  }
  initialise_graphicsmagick();
  const Magick::Blob blob(data, size);
  auto decoded = std::make_shared<Decoded>();
  try {
    decoded->image.read(blob);
  } catch (const Magick::Exception& e) {
    // The pixel limit comes as a resource-limit error from the pixel cache,
    // or as a coder error from coders that check it themselves (PNG).
    const std::string why = reason(e);
    if (dynamic_cast<const Magick::ErrorResourceLimit*>(&e) || dynamic_cast<const Magick::WarningResourceLimit*>(&e) ||
        why.find("resource limit") != std::string::npos) {
      throw MapImageError(std::string(format) + " image is larger than the limit of " + std::to_string(max_pixels) +
                          " pixels (" + why + ")");
    }
    // Warnings too: a truncated JPEG decodes with a warning and grey rows.
    throw MapImageError("invalid " + std::string(format) + " image: " + why);
  }
  const Magick::Image& image = decoded->image;
  if (!magick_matches(image.magick(), magick)) {
    throw MapImageError(std::string("the file starts like a ") + format + " image but decodes as " + image.magick());
  }
  const auto columns = static_cast<std::int64_t>(image.columns());
  const auto rows = static_cast<std::int64_t>(image.rows());
  if (columns <= 0 || rows <= 0) {
    throw MapImageError(std::string(format) + " image has no pixels (" + std::to_string(columns) + " x " +
                        std::to_string(rows) + ")");
  }
  if (columns > max_pixels / rows) {
    throw MapImageError(std::string(format) + " image is " + std::to_string(columns) + " x " + std::to_string(rows) +
                        " pixels, more than the limit of " + std::to_string(max_pixels));
  }
  MapImage out;
  out.width_ = static_cast<int>(columns);
  out.height_ = static_cast<int>(rows);
  out.has_alpha_ = image.matte();
  out.format_ = format;
  out.decoded_ = std::move(decoded);
  return out;
}

void MapImage::read_row(int row, std::vector<Rgba16>& out) const {
  out.resize(static_cast<std::size_t>(width_));
  const Magick::PixelPacket* pixels = nullptr;
  try {
    pixels = decoded_->image.getConstPixels(0, row, static_cast<unsigned>(width_), 1);
  } catch (const Magick::Exception& e) {
    throw MapImageError("invalid " + format_ + " image: row " + std::to_string(row) + ": " + reason(e));
  }
  if (!pixels) throw MapImageError("invalid " + format_ + " image: row " + std::to_string(row) + " cannot be read");
  for (std::size_t x = 0; x < out.size(); ++x) {
    const Magick::PixelPacket& p = pixels[x];
    Rgba16& o = out[x];
    o.red = to_16_bit(p.red);
    o.green = to_16_bit(p.green);
    o.blue = to_16_bit(p.blue);
    // GraphicsMagick stores opacity (0 = opaque); without matte it is not
    // meaningful (seen non-zero in P2 PGMs), so the pixel is opaque.
    o.alpha = has_alpha_ ? static_cast<std::uint16_t>(65535U - to_16_bit(p.opacity)) : std::uint16_t{65535};
  }
}

}  // namespace foresight::map_detail

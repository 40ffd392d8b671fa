#include "render/encoding.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <cctype>
#include <stdexcept>

#include "render/surface.hpp"

namespace foresight::render {
namespace {

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// The context is gone before the surface is encoded: Cairo flushes on destroy.
void draw_on(cairo_surface_t* surface, const std::function<void(cairo_t*)>& draw) {
  ContextPtr cr(cairo_create(surface), cairo_destroy);
  draw(cr.get());
  check_cairo(cairo_status(cr.get()), "drawing");
}

}  // namespace

ImageFormat image_format_for(const std::string& path) {
  auto ends_with = [&](const char* ext) {
    const std::string e(ext);
    if (path.size() < e.size()) return false;
    for (std::size_t i = 0; i < e.size(); ++i) {
      if (std::tolower(static_cast<unsigned char>(path[path.size() - e.size() + i])) != e[i]) return false;
    }
    return true;
  };
  if (ends_with(".png")) return ImageFormat::kPng;
  if (ends_with(".svg")) return ImageFormat::kSvg;
  throw std::invalid_argument("-o: '" + path + "' must end in .png or .svg");
}

std::string encode_image(int width, int height, ImageFormat format, const std::function<void(cairo_t*)>& draw) {
  std::string bytes;
  if (format == ImageFormat::kPng) {
    SurfacePtr s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height), cairo_surface_destroy);
    check_cairo(cairo_surface_status(s.get()), "image surface");
    draw_on(s.get(), draw);
    check_cairo(cairo_surface_write_to_png_stream(s.get(), append_bytes, &bytes), "PNG encoding");
  } else {
    SurfacePtr s(cairo_svg_surface_create_for_stream(append_bytes, &bytes, width, height), cairo_surface_destroy);
    check_cairo(cairo_surface_status(s.get()), "SVG surface");
    draw_on(s.get(), draw);
    cairo_surface_finish(s.get());
    check_cairo(cairo_surface_status(s.get()), "SVG encoding");
  }
  return bytes;
}

}  // namespace foresight::render

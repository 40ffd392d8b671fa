#include "cairo_image.hpp"

#include <cairo-svg.h>

#include <memory>
#include <stdexcept>

namespace foresight {
namespace {

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cairo: ") + what + ": " + cairo_status_to_string(status));
}

void draw_on(cairo_surface_t* surface, const std::function<void(cairo_t*)>& draw) {
  ContextPtr cr(cairo_create(surface), cairo_destroy);
  draw(cr.get());
  check(cairo_status(cr.get()), "drawing");
}

}  // namespace

std::string encode_cairo_image(int width, int height, ImageFormat format, const std::function<void(cairo_t*)>& draw) {
  std::string bytes;
  if (format == ImageFormat::kPng) {
    SurfacePtr s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height), cairo_surface_destroy);
    check(cairo_surface_status(s.get()), "image surface");
    draw_on(s.get(), draw);
    check(cairo_surface_write_to_png_stream(s.get(), append_bytes, &bytes), "PNG encoding");
  } else {
    SurfacePtr s(cairo_svg_surface_create_for_stream(append_bytes, &bytes, width, height), cairo_surface_destroy);
    check(cairo_surface_status(s.get()), "SVG surface");
    draw_on(s.get(), draw);
    cairo_surface_finish(s.get());
    check(cairo_surface_status(s.get()), "SVG encoding");
  }
  return bytes;
}

}  // namespace foresight

#include "foresight/render/encoding.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <cctype>
#include <cstring>
#include <stdexcept>

#include "foresight/render/surface.hpp"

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

struct PngPicture::Surface {
  cairo_surface_t* image = nullptr;
};

namespace {

struct PngReader {
  const std::string* bytes;
  std::size_t at = 0;
};

cairo_status_t read_png(void* closure, unsigned char* data, unsigned int length) {
  auto* r = static_cast<PngReader*>(closure);
  if (r->at + length > r->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, r->bytes->data() + r->at, length);
  r->at += length;
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

PngPicture::PngPicture(const std::string& png) : surface_(new Surface) {
  PngReader reader{&png};
  surface_->image = cairo_image_surface_create_from_png_stream(read_png, &reader);
  if (cairo_surface_status(surface_->image) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface_->image);
    delete surface_;
    throw std::runtime_error("could not decode the map picture");
  }
  width_ = cairo_image_surface_get_width(surface_->image);
  height_ = cairo_image_surface_get_height(surface_->image);
}

PngPicture::~PngPicture() {
  cairo_surface_destroy(surface_->image);
  delete surface_;
}

void PngPicture::paint(cairo_t* cr, double x, double y) const {
  cairo_set_source_surface(cr, surface_->image, x, y);
  cairo_paint(cr);
}

}  // namespace foresight::render

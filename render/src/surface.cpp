#include "foresight/render/surface.hpp"

#include <stdexcept>
#include <string>

namespace foresight::render {

void check_cairo(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cairo: ") + what + ": " + cairo_status_to_string(status));
  }
}

MeasuringCanvas::MeasuringCanvas()
    : surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1), cairo_surface_destroy),
      context(cairo_create(surface.get()), cairo_destroy) {}

}  // namespace foresight::render

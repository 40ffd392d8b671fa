#pragma once
// Owning handles for Cairo objects and the one way a Cairo failure is
// reported (std::runtime_error naming what failed).
#include <cairo.h>

#include <memory>

namespace foresight::render {

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;
using PatternPtr = std::unique_ptr<cairo_pattern_t, decltype(&cairo_pattern_destroy)>;

// Throws std::runtime_error("cairo: <what>: <Cairo's message>") unless `status` is success.
void check_cairo(cairo_status_t status, const char* what);

// A 1 x 1 image surface and its context, for measuring text before the
// picture's size is known.
struct MeasuringCanvas {
  MeasuringCanvas();
  SurfacePtr surface;
  ContextPtr context;
  cairo_t* get() const { return context.get(); }
};

}  // namespace foresight::render

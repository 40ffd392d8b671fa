#pragma once
// The scale bar right of the legend: a round length (1, 2 or 5 times a power
// of ten metres) in alternating dark and white quarters, and the px/m.
#include "foresight/render/cairo_fwd.hpp"
#include "foresight/render/geometry.hpp"

namespace foresight::render {

struct ScaleBar {
  double length_m = 1.0;
  double x = 0.0, y = 0.0;  // top-left of the bar
};

// The longest round length that fits in max_px at px_per_m.
double nice_scale_bar_m(double px_per_m, double max_px);

void draw_scale_bar(cairo_t* cr, const ScaleBar& bar, const RenderGeometry& geo);

}  // namespace foresight::render

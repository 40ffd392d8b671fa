#pragma once
// The layout of a map picture, computed before anything is drawn: the scale
// and where the map sits (geometry.hpp), the title lines shrunk to fit, the
// legend flowed under the map, the scale bar beside it — and the facts the
// layers need (the focus node's view, the islands, the overlay's value scale).
#include <string>

#include "foresight/render/cairo_fwd.hpp"
#include "foresight/render/focus_overlay.hpp"
#include "foresight/render/geometry.hpp"
#include "foresight/render/graph_facts.hpp"
#include "foresight/render/legend.hpp"
#include "foresight/render/map_options.hpp"
#include "foresight/render/scale_bar.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::render {

constexpr double kMarginPx = 16.0;  // round the picture; the title starts here

struct MapLayout {
  RenderGeometry geo;
  std::string title, subtitle;
  bool has_subtitle = false;  // a focus node or a belief overlay
  double title_size = 0.0, subtitle_size = 0.0;
  double title_baseline = 0.0, subtitle_baseline = 0.0;
  LegendBox legend;
  ScaleBar scale_bar;
  Focus focus;
  NodeComponents components;  // islands get their own colours when there are several
  double value_max = 0.0;     // the belief overlay's scale top (largest finite value)
};

// Text is measured on `measure`. Throws std::invalid_argument for an empty
// grid, a non-positive scale, a picture larger than kMaxImageSidePx, a focus
// node out of range, a route of fewer than 2 waypoints, or a belief overlay
// with the wrong number of values, a goal/route node out of range or
// together with a focus node.
MapLayout make_map_layout(const CompiledMap& map, const RenderOptions& options, cairo_t* measure);

}  // namespace foresight::render

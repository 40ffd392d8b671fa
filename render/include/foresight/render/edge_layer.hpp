#pragma once
// The graph's edges along their paths, by passability: green-grey
// robot-passable, orange human-only, dotted red too narrow for both, violet
// dashes robot-impassable for the footprint's shape.
#include "foresight/render/cairo_fwd.hpp"
#include "foresight/render/geometry.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::render {

// `alpha` fades robot-passable and impassable edges under an overlay;
// human-only and shape-blocked edges are never faded (they are what the
// picture is often about).
void draw_edges(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, double alpha);

}  // namespace foresight::render

#pragma once
// The areas behind `render --node K`: K's visibility polygon (yellow), the
// FOV cone along its first edge, the range circle of O_k. Two passes, so the
// free-space outline can sit between the fills and the lines.
#include "foresight/render/cairo_fwd.hpp"
#include "foresight/render/focus_overlay.hpp"
#include "foresight/render/geometry.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::render {

// The visibility polygon, and the cone's fill clipped to it: what the FOV actually sees.
void draw_visibility_areas(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const Focus& f);

// The dashed range circle and the cone's outline.
void draw_visibility_outlines(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const Focus& f);

}  // namespace foresight::render

#pragma once
// Debug pictures of a compiled map (`foresight render`, `route -o`): the
// occupancy grid, free-space outline and graph, and at most one overlay — a
// focus node's view (--node K), a search or following moment (--belief,
// --follow-episode) — plus a robot route. PNG or SVG, chosen by the
// extension. The pieces are in render/ (docs: render/layout.hpp for the
// layout, the *_layer.hpp and *_overlay.hpp headers for what is drawn).
#include <string>

#include "foresight/render/belief_overlay.hpp"
#include "foresight/render/encoding.hpp"
#include "foresight/render/geometry.hpp"
#include "foresight/render/map_options.hpp"
#include "foresight/render/route_overlay.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight {

// The commands and tests name these without the package's namespace.
using render::BeliefOverlay;
using render::default_scale_px_per_m;
using render::image_format_for;
using render::ImageFormat;
using render::kMaxImageSidePx;
using render::RenderGeometry;
using render::RenderOptions;
using render::RouteOverlay;

// The layout render_map() uses (a rotated map, nav2's origin yaw, is drawn
// turned in the world frame). Throws std::invalid_argument for an empty grid,
// a non-positive scale, a picture larger than kMaxImageSidePx, a focus node
// out of range, or a belief overlay with the wrong number of values, a
// goal/route node out of range or together with a focus node.
RenderGeometry render_geometry(const CompiledMap& map, const RenderOptions& options);

// The encoded picture (PNG or SVG bytes). Throws like render_geometry().
std::string render_map_bytes(const CompiledMap& map, const RenderOptions& options, ImageFormat format);

// Renders and writes `path` atomically (write_file_atomically); throws
// std::invalid_argument for bad options or extension, ArtifactError(kCannotWrite)
// when the file cannot be written (no partial file is left).
void render_map(const CompiledMap& map, const RenderOptions& options, const std::string& path);

}  // namespace foresight

#include "foresight/render/map_render.hpp"

#include <stdexcept>
#include <string>

#include "foresight/render/edge_layer.hpp"
#include "foresight/render/focus_overlay.hpp"
#include "foresight/render/grid_layer.hpp"
#include "foresight/render/layout.hpp"
#include "foresight/render/legend.hpp"
#include "foresight/render/node_layer.hpp"
#include "foresight/render/palette.hpp"
#include "foresight/render/scale_bar.hpp"
#include "foresight/render/surface.hpp"
#include "foresight/render/text.hpp"
#include "foresight/render/visibility_layer.hpp"
#include "foresight/runtime/core/artifact.hpp"

namespace foresight {
namespace {

using namespace render;

MapLayout layout_for(const CompiledMap& map, const RenderOptions& options) {
  const MeasuringCanvas measure;
  return make_map_layout(map, options, measure.get());
}

// The layers, bottom to top. Inside the map's frame (clipped): grid, the
// focus node's areas, the free-space outline, its range and cone lines,
// edges, the route. Then nodes and labels, which may reach a little past
// the border; the frame; title, legend and scale bar.
void draw_map(cairo_t* cr, const CompiledMap& map, const RenderOptions& options, const MapLayout& L,
              ImageFormat format) {
  const RenderGeometry& geo = L.geo;
  set_color(cr, kColorWhite);
  cairo_paint(cr);

  cairo_save(cr);
  cairo_rectangle(cr, geo.map_left_px, geo.map_top_px, geo.map_width_px, geo.map_height_px);
  cairo_clip(cr);
  draw_grid(cr, map, geo, grid_block_px(map, geo, format));
  if (L.focus.active) draw_visibility_areas(cr, map, geo, L.focus);
  draw_free_space_outline(cr, map, geo);
  if (L.focus.active) draw_visibility_outlines(cr, map, geo, L.focus);
  draw_edges(cr, map, geo, L.focus.active ? 0.7 : options.belief ? 0.55 : 1.0);
  if (options.route) draw_route(cr, map, geo, *options.route);
  cairo_restore(cr);

  if (options.belief) {
    draw_belief(cr, map, geo, *options.belief, L.value_max);
    if (options.labels) draw_belief_labels(cr, map, geo, *options.belief);
  } else {
    if (L.focus.active) draw_focus_rings(cr, map, geo, L.focus);
    draw_nodes(cr, map, geo, L.focus, L.components);
    if (L.focus.active) draw_focus_node(cr, map, geo, L.focus);
    if (options.labels) {
      draw_node_labels(cr, map, geo, L.focus);
      if (L.focus.active) draw_focus_label(cr, map, geo, L.focus);
    }
  }
  cairo_rectangle(cr, geo.map_left_px - 0.5, geo.map_top_px - 0.5, geo.map_width_px + 1.0, geo.map_height_px + 1.0);
  set_color(cr, kColorFrame);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);

  draw_text(cr, L.title, kMarginPx, L.title_baseline, L.title_size, true, kColorText);
  if (L.has_subtitle) draw_text(cr, L.subtitle, kMarginPx, L.subtitle_baseline, L.subtitle_size, true, kColorSubtitle);
  draw_legend(cr, L.legend);
  draw_scale_bar(cr, L.scale_bar, geo);
}

}  // namespace

RenderGeometry render_geometry(const CompiledMap& map, const RenderOptions& options) {
  return layout_for(map, options).geo;
}

std::string render_map_bytes(const CompiledMap& map, const RenderOptions& options, ImageFormat format) {
  const MapLayout L = layout_for(map, options);
  return encode_image(L.geo.width_px, L.geo.height_px, format,
                      [&](cairo_t* cr) { draw_map(cr, map, options, L, format); });
}

void render_map(const CompiledMap& map, const RenderOptions& options, const std::string& path) {
  const ImageFormat format = image_format_for(path);
  write_file_atomically(path, render_map_bytes(map, options, format));
}

}  // namespace foresight

#include "foresight/render/layout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "foresight/render/text.hpp"

namespace foresight::render {
namespace {

constexpr double kTitleSizePx = 17.0;
constexpr double kSubtitleSizePx = 15.0;
constexpr double kScaleBarReservePx = 250.0;  // right of the legend
constexpr double kMinCanvasWidthPx = 820.0;   // room for the legend on small maps

std::string title_line(const CompiledMap& map, const RenderOptions& options) {
  const OccupancyGrid& g = map.grid;
  const EdgeCounts c = count_edges(map);
  std::string t = options.title.empty() ? std::string("compiled map") : options.title;
  t += ": " + fixed(g.width_m(), 1) + " \u00d7 " + fixed(g.height_m(), 1) + " m (" + std::to_string(g.width_cells) +
       " \u00d7 " + std::to_string(g.height_cells) + " cells at " + fixed(g.resolution_m, 3) + " m)  \u00b7  " +
       std::to_string(map.nodes.size()) + " nodes (" + std::to_string(map.destinations.size()) +
       (map.destinations.size() == 1 ? " destination), " : " destinations), ") + std::to_string(map.edges.size()) +
       " edges: " + std::to_string(c.robot) + " robot, " + std::to_string(c.human_only) + " human-only, " +
       std::to_string(c.impassable) + " impassable";
  return t;
}

void check_belief(const CompiledMap& map, const RenderOptions& options) {
  const BeliefOverlay& b = *options.belief;
  if (options.focus.valid()) throw std::invalid_argument("a belief overlay cannot be drawn with a focus node");
  if (b.node_values.size() != map.nodes.size()) {
    throw std::invalid_argument("belief overlay: " + std::to_string(b.node_values.size()) + " values for " +
                                std::to_string(map.nodes.size()) + " nodes");
  }
  auto check_node = [&](NodeId id, const char* what) {
    if (id.valid() && id.index() >= map.nodes.size()) {
      throw std::invalid_argument(std::string("belief overlay: ") + what + " node " + std::to_string(id.value) +
                                  " out of range");
    }
  };
  check_node(b.goal, "goal");
  for (const NodeId id : b.route) check_node(id, "route");
  for (const NodeId id : b.rotate_at) check_node(id, "rotation");
}

// A title line's size: `size_px`, shrunk (to at least 8 px) until it fits `room`.
double fitted_size(cairo_t* measure, const std::string& text, double size_px, double room) {
  const double w = text_width(measure, text, size_px, true);
  return w > room ? std::max(8.0, size_px * room / w) : size_px;
}

}  // namespace

MapLayout make_map_layout(const CompiledMap& map, const RenderOptions& options, cairo_t* measure) {
  const OccupancyGrid& g = map.grid;
  if (g.width_cells <= 0 || g.height_cells <= 0 || !(g.resolution_m > 0.0)) {
    throw std::invalid_argument("the compiled map has an empty grid");
  }
  if (options.focus.valid() && options.focus.index() >= map.nodes.size()) {
    throw std::invalid_argument("--node: " + std::to_string(options.focus.value) + " out of range (0.." +
                                std::to_string(static_cast<long>(map.nodes.size()) - 1) + ")");
  }
  MapLayout L;
  const double s = options.scale_px_per_m > 0.0 ? options.scale_px_per_m : default_scale_px_per_m(g);
  if (!(s > 0.0) || !std::isfinite(s)) throw std::invalid_argument("--scale must be a positive number of px per m");
  const WorldBox box = grid_world_box(g);
  L.geo.map_width_px = box.width_m * s;
  L.geo.map_height_px = box.height_m * s;
  if (L.geo.map_width_px > kMaxImageSidePx || L.geo.map_height_px > kMaxImageSidePx) {
    throw std::invalid_argument("--scale " + fixed(s, 2) + " px/m makes a " + fixed(L.geo.map_width_px, 0) + " x " +
                                fixed(L.geo.map_height_px, 0) + " px picture; the limit is " +
                                std::to_string(kMaxImageSidePx) + " px a side");
  }
  L.focus = make_focus(map, options.focus);
  L.components = human_components(map);
  if (options.route && options.route->waypoints.size() < 2) {
    throw std::invalid_argument("route overlay: needs at least 2 waypoints");
  }
  if (options.belief) {
    check_belief(map, options);
    L.value_max = largest_value(*options.belief);
  }
  L.has_subtitle = L.focus.active || options.belief.has_value();

  const double width = std::ceil(std::max(L.geo.map_width_px + 2.0 * kMarginPx, kMinCanvasWidthPx));
  const double text_room = width - 2.0 * kMarginPx;

  // Title lines, shrunk to fit the width.
  L.title = title_line(map, options);
  L.title_size = fitted_size(measure, L.title, kTitleSizePx, text_room);
  double y = kMarginPx;
  L.title_baseline = y + L.title_size;
  y += L.title_size * 1.4;
  L.subtitle_size = kSubtitleSizePx;
  if (L.has_subtitle) {
    L.subtitle = options.belief ? options.belief->subtitle : focus_subtitle(map, L.focus);
    L.subtitle_size = fitted_size(measure, L.subtitle, kSubtitleSizePx, text_room);
    L.subtitle_baseline = y + L.subtitle_size;
    y += L.subtitle_size * 1.4;
  }
  y += 6.0;

  L.geo.scale_px_per_m = s;
  L.geo.map_left_px = std::round((width - L.geo.map_width_px) / 2.0);
  L.geo.map_top_px = std::round(y);
  L.geo.origin_x_m = box.min_x_m;
  L.geo.top_y_m = box.min_y_m + box.height_m;
  y = L.geo.map_top_px + L.geo.map_height_px + 12.0;

  // Legend: swatches with labels, flowed into rows; the scale bar to its right.
  L.legend.items = map_legend_items(map, options, L.focus, L.components, L.value_max);
  L.legend.x = kMarginPx;
  L.legend.y = y;
  L.legend.w = width - 2.0 * kMarginPx - kScaleBarReservePx;
  flow_legend(L.legend, measure);
  const double band_h = std::max(L.legend.h, 48.0);

  L.scale_bar.length_m = nice_scale_bar_m(s, kScaleBarReservePx - 40.0);
  L.scale_bar.x = width - kMarginPx - kScaleBarReservePx + 24.0;
  L.scale_bar.y = L.legend.y + band_h / 2.0 - 6.0;

  L.geo.width_px = static_cast<int>(width);
  L.geo.height_px = static_cast<int>(std::ceil(L.legend.y + band_h + kMarginPx));
  return L;
}

}  // namespace foresight::render

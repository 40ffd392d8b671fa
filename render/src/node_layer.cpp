#include "foresight/render/node_layer.hpp"

#include <cairo.h>

#include <string>

#include "foresight/render/markers.hpp"
#include "foresight/render/palette.hpp"
#include "foresight/render/text.hpp"

namespace foresight::render {

void draw_nodes(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const Focus& f,
                const NodeComponents& components) {
  const double m = geo.mark();
  for (std::size_t i = 0; i < map.nodes.size(); ++i) {
    const GraphNode& n = map.nodes[i];
    const NodeId id(static_cast<std::int32_t>(i));
    const bool faded = f.active && id != f.node && !focus_sees(f, id);
    const int rank = i < components.rank.size() ? components.rank[i] : 0;
    const Rgb* island = rank > 0 ? &kIslandColors[static_cast<std::size_t>(rank - 1) % kIslandColorCount] : nullptr;
    node_marker(cr, n.kind, geo.x_px(n.position.x_m), geo.y_px(n.position.y_m), m, faded ? 0.3 : 1.0, island);
  }
}

void draw_node_labels(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const Focus& f) {
  const double m = geo.mark();
  // Node ids, small, up-right of each dot.
  for (std::size_t i = 0; i < map.nodes.size(); ++i) {
    const GraphNode& n = map.nodes[i];
    const NodeId id(static_cast<std::int32_t>(i));
    if (n.kind == NodeKind::kDestination || id == f.node) continue;
    const bool faded = f.active && !focus_sees(f, id);
    // Outside the O_k / FOV rings when the node has them.
    const double off = (!f.active || faded ? 3.5 : focus_in_fov(f, id) ? 8.5 : 5.5) * m;
    draw_text(cr, std::to_string(i), geo.x_px(n.position.x_m) + off, geo.y_px(n.position.y_m) - off, 9.5, false,
              kColorIdText, faded ? 0.45 : 1.0, 2.5);
  }
  // Destination names, bold, above-right of the marker, clear of horizontal
  // edges; above-left near the right border, below near the top.
  for (std::size_t i = 0; i < map.nodes.size(); ++i) {
    const GraphNode& n = map.nodes[i];
    if (n.kind != NodeKind::kDestination && n.name.empty()) continue;
    const std::string text = (n.name.empty() ? std::string("destination") : n.name) + " (" + std::to_string(i) + ")";
    const double w = text_width(cr, text, 13.0, true);
    double x = geo.x_px(n.position.x_m) + 7.0 * m;
    if (x + w > geo.width_px - 2.0) x = geo.x_px(n.position.x_m) - 7.0 * m - w;
    double y = geo.y_px(n.position.y_m) - 8.0 * m;
    if (y - 13.0 < 0.0) y = geo.y_px(n.position.y_m) + 8.0 * m + 13.0;
    draw_text(cr, text, x, y, 13.0, true, kColorText, 1.0, 3.5);
  }
}

}  // namespace foresight::render

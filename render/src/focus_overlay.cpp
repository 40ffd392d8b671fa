#include "foresight/render/focus_overlay.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "foresight/render/markers.hpp"
#include "foresight/render/palette.hpp"
#include "foresight/render/text.hpp"
#include "foresight/runtime/core/edge_path.hpp"

namespace foresight::render {
namespace {

bool contains(const std::vector<NodeId>& ids, NodeId id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); }

}  // namespace

Focus make_focus(const CompiledMap& map, NodeId k) {
  Focus f;
  if (!k.valid()) return f;
  f.active = true;
  f.node = k;
  if (k.index() < map.visible_nodes.size()) f.visible = map.visible_nodes[k.index()];
  // The first outgoing edge, in adjacency order (= the lowest edge id touching K).
  EdgeId first;
  if (k.index() < map.adjacency.size() && !map.adjacency[k.index()].empty()) {
    first = map.adjacency[k.index()].front().edge;
  } else {
    for (std::size_t e = 0; e < map.edges.size(); ++e) {
      if (map.edges[e].u == k || map.edges[e].v == k) {
        first = EdgeId(static_cast<std::int32_t>(e));
        break;
      }
    }
  }
  if (first.valid() && first.index() < map.edges.size()) {
    const GraphEdge& e = map.edges[first.index()];
    const bool from_u = e.u == k;
    f.has_edge = true;
    f.toward = from_u ? e.v : e.u;
    // Along the first piece of the edge's path, as the FOV set (fov_sets.hpp).
    const std::vector<Point2> path = edge_polyline(map, first, k);
    const Point2 a = map.nodes[k.index()].position;
    const Point2 b = path.size() >= 2 ? path[1] : map.nodes[f.toward.index()].position;
    f.heading_rad = std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
    if (first.index() * 2 + 1 < map.fov_nodes.size()) f.fov = map.fov_set(first, from_u);
  }
  return f;
}

bool focus_sees(const Focus& f, NodeId id) { return contains(f.visible, id); }
bool focus_in_fov(const Focus& f, NodeId id) { return contains(f.fov, id); }

std::string focus_subtitle(const CompiledMap& map, const Focus& f) {
  const GraphNode& n = map.nodes[f.node.index()];
  const RobotParameters& r = map.parameters.robot;
  std::string t = "node " + std::to_string(f.node.value) + ": " + std::to_string(f.visible.size()) + " visible, " +
                  std::to_string(f.fov.size()) + " in FOV  \u00b7  " + to_string(n.kind);
  if (!n.name.empty()) t += " '" + n.name + "'";
  t += " at (" + fixed(n.position.x_m, 2) + ", " + fixed(n.position.y_m, 2) + ") m; O_k = 360\u00b0 within " +
       fixed(r.range_m, 1) + " m";
  if (f.has_edge) {
    t += "; FOV " + fixed(r.fov_deg, 0) + "\u00b0 along the edge toward node " + std::to_string(f.toward.value);
  } else {
    t += "; no edges, so no FOV set";
  }
  return t;
}

void draw_focus_rings(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const Focus& f) {
  const double m = geo.mark();
  for (const NodeId id : f.visible) {
    const Point2 p = map.nodes[id.index()].position;
    ring(cr, geo.x_px(p.x_m), geo.y_px(p.y_m), 6.0 * m, 2.2 * m, kColorVisibleRing);
  }
  for (const NodeId id : f.fov) {
    const Point2 p = map.nodes[id.index()].position;
    ring(cr, geo.x_px(p.x_m), geo.y_px(p.y_m), 9.5 * m, 2.4 * m, kColorFov);
  }
}

void draw_focus_node(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const Focus& f) {
  const Point2 p = map.nodes[f.node.index()].position;
  focus_marker(cr, geo.x_px(p.x_m), geo.y_px(p.y_m), geo.mark());
}

void draw_focus_label(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const Focus& f) {
  const double m = geo.mark();
  const Point2 p = map.nodes[f.node.index()].position;
  draw_text(cr, "K=" + std::to_string(f.node.value), geo.x_px(p.x_m) + 9.0 * m, geo.y_px(p.y_m) + 9.0 * m + 12.0, 14.0,
            true, kColorFocus, 1.0, 3.5);
}

}  // namespace foresight::render

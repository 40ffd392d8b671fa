#include "map_render.hpp"

#include "cairo_text.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <vector>

#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/edge_path.hpp"
#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/core/robot_footprint.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight {

namespace {

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------- colours
struct Rgb {
  double r, g, b;
};
constexpr Rgb hex(std::uint32_t v) {
  return {((v >> 16) & 0xff) / 255.0, ((v >> 8) & 0xff) / 255.0, (v & 0xff) / 255.0};
}

constexpr std::uint8_t kFreeGrey = 0xff;
constexpr std::uint8_t kOccupiedGrey = 0x3c;
constexpr std::uint8_t kUnknownGrey = 0xd4;
constexpr Rgb kColorUnknownHatch = hex(0xb4b4b4);
constexpr Rgb kColorOutline = hex(0x1e5bd8);        // free-space boundary
constexpr Rgb kColorRobotEdge = hex(0x7d9a86);      // green-grey
constexpr Rgb kColorHumanOnlyEdge = hex(0xff8c00);  // orange, as in the dissertation's Fig. 13/19
constexpr Rgb kColorImpassableEdge = hex(0xe53935); // dotted red
constexpr Rgb kColorShapeBlockedEdge = hex(0x6a1b9a);  // violet dashes: too awkward for the footprint's shape
constexpr Rgb kColorFootprint = hex(0x00838f);       // the body along a route
constexpr Rgb kColorCorridor = hex(0x455a64);
constexpr Rgb kColorJunction = hex(0x8e24aa);
constexpr Rgb kColorRoom = hex(0x00897b);
constexpr Rgb kColorDestination = hex(0xc62828);
constexpr Rgb kColorVisibilityFill = hex(0xffd600);
constexpr Rgb kColorVisibilityLine = hex(0xc9a400);
constexpr Rgb kColorVisibleRing = hex(0xb8860b);  // O_k
constexpr Rgb kColorFov = hex(0x0091ea);          // FOV cone and FOV set (blue: never mixes to orange)
constexpr Rgb kColorFocus = hex(0x000000);
constexpr Rgb kColorText = hex(0x202020);
constexpr Rgb kColorIdText = hex(0x505a60);
constexpr Rgb kColorWhite = hex(0xffffff);
constexpr Rgb kColorRobot = hex(0x0d47a1);     // belief overlay: robot and its FOV
constexpr Rgb kColorPerson = hex(0xd81b60);    // the (hidden) person
constexpr Rgb kColorGoal = hex(0x000000);      // selected search location
constexpr Rgb kColorRoute = hex(0x1565c0);
constexpr Rgb kColorNoValue = hex(0x9e9e9e);
constexpr Rgb kColorLost = hex(0xb71c1c);       // following: the person lost here
constexpr Rgb kColorSeenAgain = hex(0x2e7d32);  // and seen again here

// Sequential scale of the belief overlay (ColorBrewer YlOrRd-like), 5 stops.
constexpr Rgb kScaleStops[] = {hex(0xffffcc), hex(0xfed976), hex(0xfd8d3c), hex(0xe31a1c), hex(0x800026)};

Rgb scale_color(double fraction) {
  const double f = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
  const double pos = f * 4.0;
  const int i = std::min(3, static_cast<int>(pos));
  const double t = pos - i;
  const Rgb a = kScaleStops[i], b = kScaleStops[i + 1];
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

Rgb kind_color(NodeKind kind) {
  switch (kind) {
    case NodeKind::kCorridor: return kColorCorridor;
    case NodeKind::kJunction: return kColorJunction;
    case NodeKind::kRoom: return kColorRoom;
    case NodeKind::kDestination: return kColorDestination;
  }
  return kColorCorridor;
}

void set_color(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

// ---------------------------------------------------------------- text


// Text at baseline (x, y), optionally with a white halo so it reads over any background.
void draw_text(cairo_t* cr, const std::string& text, double x, double y, double size_px, bool bold, Rgb color,
               double alpha = 1.0, double halo_px = 0.0) {
  set_font(cr, size_px, bold);
  if (halo_px > 0.0) {
    cairo_move_to(cr, x, y);
    cairo_text_path(cr, text.c_str());
    set_color(cr, kColorWhite, 0.85 * alpha);
    cairo_set_line_width(cr, halo_px);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cr);
  }
  // show_text, not a filled path: SVG output then shares one glyph definition per character.
  cairo_move_to(cr, x, y);
  set_color(cr, color, alpha);
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// Islands (human-graph components other than the largest), one colour each,
// cycled: distinct from the node-kind colours and from each other.
constexpr Rgb kIslandColors[] = {hex(0xd81b60), hex(0x1e88e5), hex(0xfdd835), hex(0x43a047), hex(0xf4511e),
                                 hex(0x5e35b1), hex(0x00acc1), hex(0x6d4c41), hex(0xc0ca33), hex(0x3949ab)};

// ---------------------------------------------------------------- graph facts
// Human-graph component per node, ranked by size (0 = largest, ties by the
// smallest node id), and how many there are.
struct NodeComponents {
  std::vector<int> rank;
  int count = 0;
  double largest_share = 0.0;
};

NodeComponents human_components(const CompiledMap& map) {
  const std::size_t n = map.nodes.size();
  std::vector<int> label(n, -1);
  std::vector<std::size_t> size;
  for (std::size_t start = 0; start < n; ++start) {
    if (label[start] >= 0) continue;
    const int id = static_cast<int>(size.size());
    std::vector<std::size_t> stack{start};
    label[start] = id;
    std::size_t count = 0;
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      ++count;
      if (k >= map.adjacency.size()) continue;
      for (const Neighbor& nb : map.adjacency[k]) {
        if (!map.edges[nb.edge.index()].human_passable || label[nb.node.index()] >= 0) continue;
        label[nb.node.index()] = id;
        stack.push_back(nb.node.index());
      }
    }
    size.push_back(count);
  }
  std::vector<int> order(size.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return size[a] > size[b]; });
  std::vector<int> rank_of(size.size());
  for (std::size_t r = 0; r < order.size(); ++r) rank_of[static_cast<std::size_t>(order[r])] = static_cast<int>(r);
  NodeComponents out;
  out.count = static_cast<int>(size.size());
  out.rank.resize(n);
  for (std::size_t k = 0; k < n; ++k) out.rank[k] = rank_of[static_cast<std::size_t>(label[k])];
  out.largest_share = n ? static_cast<double>(size[static_cast<std::size_t>(order[0])]) / static_cast<double>(n) : 0.0;
  return out;
}

struct EdgeCounts {
  std::size_t robot = 0, human_only = 0, impassable = 0;
  std::size_t shape_blocked = 0;  // of human_only + impassable: blocked by the footprint's shape
};

bool shape_blocked(const CompiledMap& map, std::size_t edge) {
  return map.edge_routes.size() == map.edges.size() && map.edge_routes[edge].footprint_blocked;
}

EdgeCounts count_edges(const CompiledMap& map) {
  EdgeCounts c;
  for (std::size_t i = 0; i < map.edges.size(); ++i) {
    const GraphEdge& e = map.edges[i];
    if (shape_blocked(map, i)) ++c.shape_blocked;
    if (e.robot_passable) {
      ++c.robot;
    } else if (e.human_passable) {
      ++c.human_only;
    } else {
      ++c.impassable;
    }
  }
  return c;
}

// Node K's view for the picture: O_k, and the FOV along its first edge.
struct Focus {
  bool active = false;
  NodeId node;
  bool has_edge = false;
  NodeId toward;
  double heading_rad = 0.0;  // world frame, counter-clockwise from +x
  std::vector<NodeId> visible;
  std::vector<NodeId> fov;
};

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

bool contains(const std::vector<NodeId>& sorted_or_not, NodeId id) {
  return std::find(sorted_or_not.begin(), sorted_or_not.end(), id) != sorted_or_not.end();
}

// ---------------------------------------------------------------- layout
enum class Swatch {
  kFree, kOccupied, kUnknown, kOutline, kRobotEdge, kHumanOnlyEdge, kImpassableEdge, kCorridor, kJunction, kRoom,
  kDestination, kVisibility, kRange, kVisibleRing, kFovCone, kFovRing, kFocusNode, kFaded,
  kGradient, kNoValue, kRobot, kPerson, kPersonPath, kGoal, kRoute, kRotateAt, kShapeBlockedEdge, kFootprint,
  kIsland, kLostAt, kSeenAgainAt,
};

struct LegendItem {
  Swatch swatch;
  std::string label;
  double x = 0.0, y = 0.0;  // top-left of the swatch, filled by the layout
};

constexpr double kMarginPx = 16.0;
constexpr double kTitleSizePx = 17.0;
constexpr double kSubtitleSizePx = 15.0;
constexpr double kLegendSizePx = 13.0;
constexpr double kSwatchW = 30.0;
constexpr double kGradientW = 130.0;  // the belief overlay's colour scale
double swatch_width(Swatch s) { return s == Swatch::kGradient ? kGradientW : kSwatchW; }
constexpr double kSwatchH = 14.0;
constexpr double kLegendRowH = 22.0;
constexpr double kLegendPad = 10.0;
constexpr double kScaleBarReservePx = 250.0;
constexpr double kMinCanvasWidthPx = 820.0;

struct Layout {
  RenderGeometry geo;
  double map_w_px = 0.0, map_h_px = 0.0;
  std::string title, subtitle;
  double title_size = kTitleSizePx, subtitle_size = kSubtitleSizePx;
  double title_baseline = 0.0, subtitle_baseline = 0.0;
  std::vector<LegendItem> legend;
  double legend_x = 0.0, legend_y = 0.0, legend_w = 0.0, legend_h = 0.0;
  double scale_bar_m = 1.0, scale_bar_x = 0.0, scale_bar_y = 0.0;
  double mark = 1.0;  // size factor for dots, rings and lines
  Focus focus;
  NodeComponents components;              // islands get their own colours when there are several
  const BeliefOverlay* belief = nullptr;  // options.belief, when drawn
  double value_max = 0.0;                 // the scale's top (largest finite value)
  bool has_subtitle() const { return focus.active || belief != nullptr; }
};

double nice_scale_bar_m(double px_per_m, double max_px) {
  double best = 0.01;
  for (double decade = 0.01; decade <= 1e5; decade *= 10.0) {
    for (const double f : {1.0, 2.0, 5.0}) {
      if (f * decade * px_per_m <= max_px) best = f * decade;
    }
  }
  return best;
}

std::string title_line(const CompiledMap& map, const RenderOptions& options) {
  const OccupancyGrid& g = map.grid;
  const EdgeCounts c = count_edges(map);
  std::string t = options.title.empty() ? std::string("compiled map") : options.title;
  t += ": " + fixed(g.width_m(), 1) + " \u00d7 " + fixed(g.height_m(), 1) + " m (" + std::to_string(g.width_cells) +
       " \u00d7 " + std::to_string(g.height_cells) + " cells at " + fixed(g.resolution_m, 3) + " m)  \u00b7  " +
       std::to_string(map.nodes.size()) + " nodes (" + std::to_string(map.destinations.size()) +
       (map.destinations.size() == 1 ? " destination), " : " destinations), ") + std::to_string(map.edges.size()) + " edges: " + std::to_string(c.robot) + " robot, " +
       std::to_string(c.human_only) + " human-only, " + std::to_string(c.impassable) + " impassable";
  return t;
}

std::string subtitle_line(const CompiledMap& map, const Focus& f) {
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

Layout make_layout(const CompiledMap& map, const RenderOptions& options, cairo_t* measure) {
  const OccupancyGrid& g = map.grid;
  if (g.width_cells <= 0 || g.height_cells <= 0 || !(g.resolution_m > 0.0)) {
    throw std::invalid_argument("the compiled map has an empty grid");
  }
  if (options.focus.valid() && options.focus.index() >= map.nodes.size()) {
    throw std::invalid_argument("--node: " + std::to_string(options.focus.value) + " out of range (0.." +
                                std::to_string(static_cast<long>(map.nodes.size()) - 1) + ")");
  }
  Layout L;
  const double s = options.scale_px_per_m > 0.0 ? options.scale_px_per_m : default_scale_px_per_m(g);
  if (!(s > 0.0) || !std::isfinite(s)) throw std::invalid_argument("--scale must be a positive number of px per m");
  L.map_w_px = g.width_m() * s;
  L.map_h_px = g.height_m() * s;
  if (L.map_w_px > kMaxImageSidePx || L.map_h_px > kMaxImageSidePx) {
    throw std::invalid_argument("--scale " + fixed(s, 2) + " px/m makes a " + fixed(L.map_w_px, 0) + " x " +
                                fixed(L.map_h_px, 0) + " px picture; the limit is " +
                                std::to_string(kMaxImageSidePx) + " px a side");
  }
  L.mark = std::clamp(s / 40.0, 0.8, 1.6);
  L.focus = make_focus(map, options.focus);
  L.components = human_components(map);
  if (options.route && options.route->waypoints.size() < 2) {
    throw std::invalid_argument("route overlay: needs at least 2 waypoints");
  }
  if (options.belief) {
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
    L.belief = &b;
    for (const double v : b.node_values) {
      if (std::isfinite(v)) L.value_max = std::max(L.value_max, v);
    }
  }

  const double width = std::ceil(std::max(L.map_w_px + 2.0 * kMarginPx, kMinCanvasWidthPx));
  const double text_room = width - 2.0 * kMarginPx;

  // Title lines, shrunk to fit the width.
  L.title = title_line(map, options);
  const double tw = text_width(measure, L.title, kTitleSizePx, true);
  if (tw > text_room) L.title_size = std::max(8.0, kTitleSizePx * text_room / tw);
  double y = kMarginPx;
  L.title_baseline = y + L.title_size;
  y += L.title_size * 1.4;
  if (L.has_subtitle()) {
    L.subtitle = L.belief ? L.belief->subtitle : subtitle_line(map, L.focus);
    const double sw = text_width(measure, L.subtitle, kSubtitleSizePx, true);
    if (sw > text_room) L.subtitle_size = std::max(8.0, kSubtitleSizePx * text_room / sw);
    L.subtitle_baseline = y + L.subtitle_size;
    y += L.subtitle_size * 1.4;
  }
  y += 6.0;

  L.geo.scale_px_per_m = s;
  L.geo.map_left_px = std::round((width - L.map_w_px) / 2.0);
  L.geo.map_top_px = std::round(y);
  L.geo.origin_x_m = g.origin_x_m;
  L.geo.top_y_m = g.origin_y_m + g.height_m();
  y = L.geo.map_top_px + L.map_h_px + 12.0;

  // Legend: swatches with labels, flowed into rows.
  const EdgeCounts c = count_edges(map);
  std::vector<LegendItem>& items = L.legend;
  items.push_back({Swatch::kFree, "free"});
  items.push_back({Swatch::kOccupied, "occupied"});
  items.push_back({Swatch::kUnknown, "unknown"});
  items.push_back({Swatch::kOutline, "free-space outline"});
  items.push_back({Swatch::kRobotEdge, "edge, robot-passable (" + std::to_string(c.robot) + ")"});
  items.push_back({Swatch::kHumanOnlyEdge, "edge, human-only (" + std::to_string(c.human_only) + ")"});
  items.push_back({Swatch::kImpassableEdge, "edge, too narrow for both (" + std::to_string(c.impassable) + ")"});
  if (!map.parameters.robot.footprint.empty() || c.shape_blocked > 0) {
    items.push_back({Swatch::kShapeBlockedEdge,
                     "edge, robot-impassable for the footprint's shape (" + std::to_string(c.shape_blocked) + ")"});
  }
  if (options.route) {
    items.push_back({Swatch::kRoute, "route " + fixed(options.route->length_m, 2) + " m (" +
                                         std::to_string(options.route->waypoints.size()) + " waypoints)"});
    items.push_back({Swatch::kFootprint, "footprint along the route"});
  }
  if (L.belief) {
    const std::string top = L.value_max >= 0.01 ? fixed(L.value_max, 3) : [&] {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.2e", L.value_max);
      return std::string(buf);
    }();
    items.push_back({Swatch::kGradient, L.belief->value_label + ": 0 \u2026 " + top});
    items.push_back({Swatch::kNoValue, "no value (not a candidate)"});
    items.push_back({Swatch::kDestination, "destination (diamond)"});
    items.push_back({Swatch::kRobot, "robot + FOV " + fixed(map.parameters.robot.fov_deg, 0) + "\u00b0"});
    items.push_back({Swatch::kPerson, "person (unseen)"});
    const BeliefOverlay& b = *L.belief;
    const auto or_default = [](const std::string& label, const char* fallback) {
      return label.empty() ? std::string(fallback) : label;
    };
    if (!b.person_path.empty()) items.push_back({Swatch::kPersonPath, "person's path"});
    if (!b.lost_at.empty()) items.push_back({Swatch::kLostAt, "person lost (last seen here)"});
    if (!b.seen_again_at.empty()) items.push_back({Swatch::kSeenAgainAt, "person seen again"});
    if (b.goal.valid()) items.push_back({Swatch::kGoal, or_default(b.goal_label, "selected goal")});
    if (b.route.size() >= 2) items.push_back({Swatch::kRoute, or_default(b.route_label, "planned route")});
    if (!b.rotate_at.empty())
      items.push_back({Swatch::kRotateAt, or_default(b.rotate_label, "360\u00b0 observation on the way")});
  } else {
    items.push_back({Swatch::kCorridor, "corridor node"});
    items.push_back({Swatch::kJunction, "junction node"});
    items.push_back({Swatch::kRoom, "room node"});
    items.push_back({Swatch::kDestination, "destination"});
    if (L.components.count > 1) {
      items.push_back({Swatch::kIsland, "islands: " + std::to_string(L.components.count - 1) +
                                            " human-graph components apart from the largest (" +
                                            fixed(100.0 * L.components.largest_share, 1) + " % of nodes)"});
    }
  }
  if (L.focus.active) {
    const std::string k = std::to_string(L.focus.node.value);
    items.push_back({Swatch::kFocusNode, "node K = " + k});
    items.push_back({Swatch::kVisibility, "visibility polygon of K"});
    items.push_back({Swatch::kRange, "range " + fixed(map.parameters.robot.range_m, 1) + " m"});
    items.push_back({Swatch::kVisibleRing, "visible from K: O_k (" + std::to_string(L.focus.visible.size()) + ")"});
    if (L.focus.has_edge) {
      items.push_back({Swatch::kFovCone, "FOV cone " + fixed(map.parameters.robot.fov_deg, 0) + "\u00b0"});
      items.push_back({Swatch::kFovRing, "in FOV (" + std::to_string(L.focus.fov.size()) + ")"});
    }
    items.push_back({Swatch::kFaded, "faded: not visible from K"});
  }
  L.legend_x = kMarginPx;
  L.legend_y = y;
  L.legend_w = width - 2.0 * kMarginPx - kScaleBarReservePx;
  const double row_limit = L.legend_x + L.legend_w - kLegendPad;
  double cx = L.legend_x + kLegendPad;
  double cy = L.legend_y + kLegendPad;
  int rows = 1;
  for (LegendItem& it : items) {
    const double w = swatch_width(it.swatch) + 6.0 + text_width(measure, it.label, kLegendSizePx, false);
    if (cx + w > row_limit && cx > L.legend_x + kLegendPad) {
      cx = L.legend_x + kLegendPad;
      cy += kLegendRowH;
      ++rows;
    }
    it.x = cx;
    it.y = cy + (kLegendRowH - kSwatchH) / 2.0 - 2.0;
    cx += w + 18.0;
  }
  L.legend_h = 2.0 * kLegendPad + rows * kLegendRowH - 4.0;
  const double band_h = std::max(L.legend_h, 48.0);

  L.scale_bar_m = nice_scale_bar_m(s, kScaleBarReservePx - 40.0);
  L.scale_bar_x = width - kMarginPx - kScaleBarReservePx + 24.0;
  L.scale_bar_y = L.legend_y + band_h / 2.0 - 6.0;

  L.geo.width_px = static_cast<int>(width);
  L.geo.height_px = static_cast<int>(std::ceil(L.legend_y + band_h + kMarginPx));
  return L;
}

// ---------------------------------------------------------------- drawing
using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;
using PatternPtr = std::unique_ptr<cairo_pattern_t, decltype(&cairo_pattern_destroy)>;

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cairo: ") + what + ": " + cairo_status_to_string(status));
  }
}

// The occupancy grid, one image pixel per cell, rows flipped so the image's
// top row is the world's top; painted scaled with nearest-neighbour filtering.
// `block` image pixels per cell: 1 for raster output; more for SVG, whose
// viewers smooth embedded images when they scale them up.
void draw_grid(cairo_t* cr, const CompiledMap& map, const Layout& L, int block) {
  const OccupancyGrid& g = map.grid;
  SurfacePtr img(cairo_image_surface_create(CAIRO_FORMAT_RGB24, g.width_cells * block, g.height_cells * block),
                 cairo_surface_destroy);
  SurfacePtr unknown(cairo_image_surface_create(CAIRO_FORMAT_A8, g.width_cells * block, g.height_cells * block),
                     cairo_surface_destroy);
  check(cairo_surface_status(img.get()), "grid image");
  check(cairo_surface_status(unknown.get()), "unknown mask");
  cairo_surface_flush(img.get());
  cairo_surface_flush(unknown.get());
  unsigned char* data = cairo_image_surface_get_data(img.get());
  unsigned char* mask = cairo_image_surface_get_data(unknown.get());
  const int stride = cairo_image_surface_get_stride(img.get());
  const int mask_stride = cairo_image_surface_get_stride(unknown.get());
  bool any_unknown = false;
  for (int row = 0; row < g.height_cells * block; ++row) {
    const int cy = g.height_cells - 1 - row / block;
    auto* px = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(row) * stride);
    unsigned char* m = mask + static_cast<std::ptrdiff_t>(row) * mask_stride;
    for (int col = 0; col < g.width_cells * block; ++col) {
      const CellState state = g.at(col / block, cy);
      const std::uint32_t v =
          state == CellState::kFree ? kFreeGrey : state == CellState::kOccupied ? kOccupiedGrey : kUnknownGrey;
      px[col] = 0xff000000u | (v << 16) | (v << 8) | v;
      m[col] = state == CellState::kUnknown ? 0xff : 0x00;
      any_unknown = any_unknown || state == CellState::kUnknown;
    }
  }
  cairo_surface_mark_dirty(img.get());
  cairo_surface_mark_dirty(unknown.get());

  const double image_px = L.geo.scale_px_per_m * g.resolution_m / block;
  cairo_matrix_t to_cells;  // device -> grid image space
  cairo_matrix_init_scale(&to_cells, 1.0 / image_px, 1.0 / image_px);
  cairo_matrix_translate(&to_cells, -L.geo.map_left_px, -L.geo.map_top_px);

  PatternPtr grid_pattern(cairo_pattern_create_for_surface(img.get()), cairo_pattern_destroy);
  cairo_pattern_set_filter(grid_pattern.get(), CAIRO_FILTER_NEAREST);
  cairo_pattern_set_matrix(grid_pattern.get(), &to_cells);
  cairo_set_source(cr, grid_pattern.get());
  cairo_rectangle(cr, L.geo.map_left_px, L.geo.map_top_px, L.map_w_px, L.map_h_px);
  cairo_fill(cr);

  if (any_unknown) {
    // Diagonal hatching over unknown cells, in screen space (8 px period).
    SurfacePtr hatch(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 8, 8), cairo_surface_destroy);
    {
      ContextPtr hc(cairo_create(hatch.get()), cairo_destroy);
      set_color(hc.get(), kColorUnknownHatch);
      cairo_set_line_width(hc.get(), 1.2);
      for (const double o : {-8.0, 0.0, 8.0}) {
        cairo_move_to(hc.get(), o, 8.0);
        cairo_line_to(hc.get(), o + 8.0, 0.0);
      }
      cairo_stroke(hc.get());
    }
    PatternPtr hatch_pattern(cairo_pattern_create_for_surface(hatch.get()), cairo_pattern_destroy);
    cairo_pattern_set_extend(hatch_pattern.get(), CAIRO_EXTEND_REPEAT);
    PatternPtr mask_pattern(cairo_pattern_create_for_surface(unknown.get()), cairo_pattern_destroy);
    cairo_pattern_set_filter(mask_pattern.get(), CAIRO_FILTER_NEAREST);
    cairo_pattern_set_matrix(mask_pattern.get(), &to_cells);
    cairo_set_source(cr, hatch_pattern.get());
    cairo_mask(cr, mask_pattern.get());
  }
}

void polygon_path(cairo_t* cr, const RenderGeometry& geo, const std::vector<Point2>& ring) {
  if (ring.size() < 2) return;
  cairo_move_to(cr, geo.x_px(ring[0].x_m), geo.y_px(ring[0].y_m));
  for (std::size_t i = 1; i < ring.size(); ++i) cairo_line_to(cr, geo.x_px(ring[i].x_m), geo.y_px(ring[i].y_m));
  cairo_close_path(cr);
}

// The FOV wedge (apex at K, radius range) as a world-frame polygon.
std::vector<Point2> fov_wedge(const CompiledMap& map, const Focus& f) {
  const Point2 apex = map.nodes[f.node.index()].position;
  const double half = map.parameters.robot.fov_deg * kPi / 360.0;
  const double r = map.parameters.robot.range_m;
  std::vector<Point2> w{apex};
  const int steps = 48;
  for (int i = 0; i <= steps; ++i) {
    const double a = f.heading_rad - half + 2.0 * half * i / steps;
    w.push_back({apex.x_m + r * std::cos(a), apex.y_m + r * std::sin(a)});
  }
  return w;
}

void draw_focus_areas(cairo_t* cr, const CompiledMap& map, const Layout& L) {
  const Focus& f = L.focus;
  const RenderGeometry& geo = L.geo;
  const std::vector<Point2>* poly =
      f.node.index() < map.visibility_polygons.size() ? &map.visibility_polygons[f.node.index()] : nullptr;
  if (poly && poly->size() >= 3) {
    polygon_path(cr, geo, *poly);
    set_color(cr, kColorVisibilityFill, 0.38);
    cairo_fill_preserve(cr);
    set_color(cr, kColorVisibilityLine, 0.9);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
  }
  if (f.has_edge) {
    // The cone's fill shows what the FOV actually sees: the wedge clipped to the visibility polygon.
    cairo_save(cr);
    if (poly && poly->size() >= 3) {
      polygon_path(cr, geo, *poly);
      cairo_clip(cr);
    }
    polygon_path(cr, geo, fov_wedge(map, f));
    set_color(cr, kColorFov, 0.22);
    cairo_fill(cr);
    cairo_restore(cr);
  }
}

void draw_focus_outlines(cairo_t* cr, const CompiledMap& map, const Layout& L) {
  const Focus& f = L.focus;
  const RenderGeometry& geo = L.geo;
  const Point2 k = map.nodes[f.node.index()].position;
  const double dash[] = {6.0, 4.0};
  // Range circle of O_k.
  cairo_new_path(cr);
  cairo_arc(cr, geo.x_px(k.x_m), geo.y_px(k.y_m), map.parameters.robot.range_m * geo.scale_px_per_m, 0.0, 2.0 * kPi);
  set_color(cr, kColorVisibleRing, 0.8);
  cairo_set_line_width(cr, 1.2);
  cairo_set_dash(cr, dash, 2, 0.0);
  cairo_stroke(cr);
  if (f.has_edge) {
    polygon_path(cr, geo, fov_wedge(map, f));
    set_color(cr, kColorFov, 0.9);
    cairo_set_line_width(cr, 1.6);
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

void draw_edges(cairo_t* cr, const CompiledMap& map, const Layout& L) {
  const RenderGeometry& geo = L.geo;
  const double m = L.mark;
  const double alpha = L.focus.active ? 0.7 : L.belief ? 0.55 : 1.0;
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  // Impassable first (underneath), human-only last (on top: they matter most);
  // edges blocked only by the footprint's shape get their own dashes.
  for (int pass = 0; pass < 4; ++pass) {
    for (std::size_t i = 0; i < map.edges.size(); ++i) {
      const GraphEdge& e = map.edges[i];
      const int kind = shape_blocked(map, i) ? 3 : e.robot_passable ? 1 : e.human_passable ? 2 : 0;
      if (kind != pass) continue;
      const std::vector<Point2> path = edge_polyline(map, EdgeId(static_cast<std::int32_t>(i)), e.u);
      cairo_move_to(cr, geo.x_px(path.front().x_m), geo.y_px(path.front().y_m));
      for (std::size_t k = 1; k < path.size(); ++k) cairo_line_to(cr, geo.x_px(path[k].x_m), geo.y_px(path[k].y_m));
    }
    if (pass == 0) {
      const double dots[] = {0.01, 4.0 * m};
      cairo_set_dash(cr, dots, 2, 0.0);
      cairo_set_line_width(cr, 2.4 * m);
      set_color(cr, kColorImpassableEdge, alpha);
    } else if (pass == 1) {
      cairo_set_dash(cr, nullptr, 0, 0.0);
      cairo_set_line_width(cr, 2.0 * m);
      set_color(cr, kColorRobotEdge, alpha);
    } else if (pass == 2) {
      cairo_set_dash(cr, nullptr, 0, 0.0);
      cairo_set_line_width(cr, 3.2 * m);
      set_color(cr, kColorHumanOnlyEdge);  // never faded: they are what the picture is often about
    } else {
      const double dashes[] = {6.0 * m, 3.0 * m};
      cairo_set_dash(cr, dashes, 2, 0.0);
      cairo_set_line_width(cr, 3.2 * m);
      set_color(cr, kColorShapeBlockedEdge);
    }
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

void diamond_path(cairo_t* cr, double x, double y, double r) {
  cairo_move_to(cr, x, y - r);
  cairo_line_to(cr, x + r, y);
  cairo_line_to(cr, x, y + r);
  cairo_line_to(cr, x - r, y);
  cairo_close_path(cr);
}

// `fill` replaces the kind's colour (islands, human_components()).
void draw_node_marker(cairo_t* cr, NodeKind kind, double x, double y, double m, double alpha,
                      const Rgb* fill = nullptr) {
  if (kind == NodeKind::kDestination) {
    diamond_path(cr, x, y, 7.5 * m);
    set_color(cr, fill ? *fill : kColorDestination, alpha);
    cairo_fill_preserve(cr);
    set_color(cr, kColorWhite, alpha);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    return;
  }
  cairo_new_path(cr);
  cairo_arc(cr, x, y, 3.4 * m, 0.0, 2.0 * kPi);
  set_color(cr, fill ? *fill : kind_color(kind), alpha);
  cairo_fill_preserve(cr);
  set_color(cr, kColorWhite, alpha);
  cairo_set_line_width(cr, 0.8);
  cairo_stroke(cr);
}

void ring(cairo_t* cr, double x, double y, double r, double width, Rgb color) {
  cairo_new_path(cr);
  cairo_arc(cr, x, y, r, 0.0, 2.0 * kPi);
  set_color(cr, color);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
}

void draw_focus_node(cairo_t* cr, double x, double y, double m) {
  cairo_new_path(cr);
  cairo_arc(cr, x, y, 9.0 * m, 0.0, 2.0 * kPi);
  set_color(cr, kColorWhite);
  cairo_fill_preserve(cr);
  set_color(cr, kColorFocus);
  cairo_set_line_width(cr, 3.0 * m);
  cairo_stroke(cr);
  cairo_new_path(cr);
  cairo_arc(cr, x, y, 3.5 * m, 0.0, 2.0 * kPi);
  set_color(cr, kColorFov);
  cairo_fill(cr);
}

void draw_nodes(cairo_t* cr, const CompiledMap& map, const Layout& L, bool labels) {
  const RenderGeometry& geo = L.geo;
  const Focus& f = L.focus;
  const double m = L.mark;
  // Rings first so the dots sit on top of them.
  if (f.active) {
    for (const NodeId id : f.visible) {
      const Point2 p = map.nodes[id.index()].position;
      ring(cr, geo.x_px(p.x_m), geo.y_px(p.y_m), 6.0 * m, 2.2 * m, kColorVisibleRing);
    }
    for (const NodeId id : f.fov) {
      const Point2 p = map.nodes[id.index()].position;
      ring(cr, geo.x_px(p.x_m), geo.y_px(p.y_m), 9.5 * m, 2.4 * m, kColorFov);
    }
  }
  for (std::size_t i = 0; i < map.nodes.size(); ++i) {
    const GraphNode& n = map.nodes[i];
    const NodeId id(static_cast<std::int32_t>(i));
    const bool faded = f.active && id != f.node && !contains(f.visible, id);
    const int rank = i < L.components.rank.size() ? L.components.rank[i] : 0;
    const Rgb* island = rank > 0 ? &kIslandColors[(rank - 1) % std::size(kIslandColors)] : nullptr;
    draw_node_marker(cr, n.kind, geo.x_px(n.position.x_m), geo.y_px(n.position.y_m), m, faded ? 0.3 : 1.0, island);
  }
  if (f.active) {
    const Point2 p = map.nodes[f.node.index()].position;
    draw_focus_node(cr, geo.x_px(p.x_m), geo.y_px(p.y_m), m);
  }
  if (!labels) return;
  // Node ids, small, up-right of each dot (the number to pass to --node).
  for (std::size_t i = 0; i < map.nodes.size(); ++i) {
    const GraphNode& n = map.nodes[i];
    const NodeId id(static_cast<std::int32_t>(i));
    if (n.kind == NodeKind::kDestination || id == f.node) continue;
    const bool faded = f.active && !contains(f.visible, id);
    // Outside the O_k / FOV rings when the node has them.
    const double off = (!f.active || faded ? 3.5 : contains(f.fov, id) ? 8.5 : 5.5) * m;
    draw_text(cr, std::to_string(i), geo.x_px(n.position.x_m) + off, geo.y_px(n.position.y_m) - off, 9.5, false,
              kColorIdText, faded ? 0.45 : 1.0, 2.5);
  }
  // Destination names, bold, right of the marker (left when it would leave the picture).
  for (std::size_t i = 0; i < map.nodes.size(); ++i) {
    const GraphNode& n = map.nodes[i];
    if (n.kind != NodeKind::kDestination && n.name.empty()) continue;
    const std::string text = (n.name.empty() ? std::string("destination") : n.name) + " (" + std::to_string(i) + ")";
    // Above-right of the marker, clear of horizontal edges; above-left near the right border.
    const double w = text_width(cr, text, 13.0, true);
    double x = geo.x_px(n.position.x_m) + 7.0 * m;
    if (x + w > geo.width_px - 2.0) x = geo.x_px(n.position.x_m) - 7.0 * m - w;
    double y = geo.y_px(n.position.y_m) - 8.0 * m;
    if (y - 13.0 < 0.0) y = geo.y_px(n.position.y_m) + 8.0 * m + 13.0;
    draw_text(cr, text, x, y, 13.0, true, kColorText, 1.0, 3.5);
  }
  if (f.active) {
    // "K" below-right of the focus marker (destination names sit above-right).
    const Point2 p = map.nodes[f.node.index()].position;
    draw_text(cr, "K=" + std::to_string(f.node.value), geo.x_px(p.x_m) + 9.0 * m, geo.y_px(p.y_m) + 9.0 * m + 12.0,
              14.0, true, kColorFocus, 1.0, 3.5);
  }
}

// ---------------------------------------------------------------- belief overlay
void robot_marker(cairo_t* cr, double x, double y, double r, double heading_rad) {
  cairo_new_path(cr);
  cairo_arc(cr, x, y, r, 0.0, 2.0 * kPi);
  set_color(cr, kColorRobot);
  cairo_fill_preserve(cr);
  set_color(cr, kColorWhite);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  // Heading: picture y points down, world y up.
  cairo_move_to(cr, x, y);
  cairo_line_to(cr, x + 1.9 * r * std::cos(heading_rad), y - 1.9 * r * std::sin(heading_rad));
  set_color(cr, kColorRobot);
  cairo_set_line_width(cr, 2.5);
  cairo_stroke(cr);
}

void person_marker(cairo_t* cr, double x, double y, double r) {
  cairo_new_path(cr);
  cairo_arc(cr, x, y, r, 0.0, 2.0 * kPi);
  set_color(cr, kColorPerson);
  cairo_fill_preserve(cr);
  set_color(cr, kColorWhite);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  cairo_new_path(cr);
  cairo_arc(cr, x, y, r * 0.35, 0.0, 2.0 * kPi);
  set_color(cr, kColorWhite);
  cairo_fill(cr);
}

// A cross with a white halo: where the person was lost.
void lost_marker(cairo_t* cr, double x, double y, double r) {
  for (const auto& [color, width] : {std::pair<Rgb, double>{kColorWhite, 4.6}, {kColorLost, 2.4}}) {
    cairo_new_path(cr);
    cairo_move_to(cr, x - r, y - r);
    cairo_line_to(cr, x + r, y + r);
    cairo_move_to(cr, x - r, y + r);
    cairo_line_to(cr, x + r, y - r);
    set_color(cr, color);
    cairo_set_line_width(cr, width);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_stroke(cr);
  }
}

// A thick ring with a white halo: where the person was seen again.
void seen_again_marker(cairo_t* cr, double x, double y, double r) {
  ring(cr, x, y, r, 4.6, kColorWhite);
  ring(cr, x, y, r, 2.6, kColorSeenAgain);
}

void goal_marker(cairo_t* cr, double x, double y, double r) {
  ring(cr, x, y, r, 2.6, kColorWhite);
  ring(cr, x, y, r, 1.6, kColorGoal);
  ring(cr, x, y, r + 4.0, 1.6, kColorGoal);
}

void value_dot(cairo_t* cr, NodeKind kind, double x, double y, double m, double value, double value_max) {
  const bool has = std::isfinite(value);
  cairo_new_path(cr);
  if (kind == NodeKind::kDestination) {
    diamond_path(cr, x, y, 7.0 * m);
  } else {
    cairo_arc(cr, x, y, (has ? 4.6 : 2.8) * m, 0.0, 2.0 * kPi);
  }
  if (has) {
    set_color(cr, scale_color(value_max > 0.0 ? value / value_max : 0.0));
    cairo_fill_preserve(cr);
    set_color(cr, hex(0x5d4037));
    cairo_set_line_width(cr, 0.9);
  } else {
    set_color(cr, kColorWhite);
    cairo_fill_preserve(cr);
    set_color(cr, kColorNoValue);
    cairo_set_line_width(cr, 1.1);
  }
  cairo_stroke(cr);
}

void draw_belief(cairo_t* cr, const CompiledMap& map, const Layout& L, bool labels) {
  const BeliefOverlay& b = *L.belief;
  const RenderGeometry& geo = L.geo;
  const double m = L.mark;
  const double rx = geo.x_px(b.robot.x_m), ry = geo.y_px(b.robot.y_m);
  const double range_px = map.parameters.robot.range_m * geo.scale_px_per_m;
  // What the robot sees this step: its cone, or the full range while rotating; clipped to the map.
  cairo_save(cr);
  cairo_rectangle(cr, geo.map_left_px, geo.map_top_px, L.map_w_px, L.map_h_px);
  cairo_clip(cr);
  cairo_new_path(cr);
  if (b.robot_rotating) {
    cairo_arc(cr, rx, ry, range_px, 0.0, 2.0 * kPi);
  } else {
    const double half = map.parameters.robot.fov_deg * kPi / 360.0;
    cairo_move_to(cr, rx, ry);
    // Picture angles run clockwise: negate the world heading.
    cairo_arc(cr, rx, ry, range_px, -b.robot_heading_rad - half, -b.robot_heading_rad + half);
    cairo_close_path(cr);
  }
  set_color(cr, kColorRobot, 0.12);
  cairo_fill_preserve(cr);
  set_color(cr, kColorRobot, 0.7);
  cairo_set_line_width(cr, 1.2);
  cairo_stroke(cr);
  cairo_restore(cr);
  // The person's walk (following episodes).
  if (b.person_path.size() >= 2) {
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (std::size_t i = 0; i < b.person_path.size(); ++i) {
      const Point2 p = b.person_path[i];
      (i == 0 ? cairo_move_to : cairo_line_to)(cr, geo.x_px(p.x_m), geo.y_px(p.y_m));
    }
    set_color(cr, kColorPerson, 0.75);
    cairo_set_line_width(cr, 2.4 * m);
    cairo_stroke(cr);
  }
  // The plan's route.
  if (b.route.size() >= 2) {
    const double dash[] = {8.0, 5.0};
    cairo_set_dash(cr, dash, 2, 0.0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (std::size_t i = 0; i < b.route.size(); ++i) {
      const Point2 p = map.nodes[b.route[i].index()].position;
      if (i == 0) {
        cairo_move_to(cr, geo.x_px(p.x_m), geo.y_px(p.y_m));
      } else {
        cairo_line_to(cr, geo.x_px(p.x_m), geo.y_px(p.y_m));
      }
    }
    set_color(cr, kColorRoute, 0.9);
    cairo_set_line_width(cr, 3.0 * m);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  // Nodes, the larger values on top.
  std::vector<std::size_t> order(map.nodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto key = [&](std::size_t i) { return std::isfinite(b.node_values[i]) ? b.node_values[i] : -1.0; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) { return key(a) < key(c); });
  for (const std::size_t i : order) {
    const GraphNode& n = map.nodes[i];
    value_dot(cr, n.kind, geo.x_px(n.position.x_m), geo.y_px(n.position.y_m), m, b.node_values[i], L.value_max);
  }
  for (const NodeId id : b.rotate_at) {
    const Point2 p = map.nodes[id.index()].position;
    ring(cr, geo.x_px(p.x_m), geo.y_px(p.y_m), 8.0 * m, 2.2 * m, kColorRoute);
  }
  if (b.goal.valid()) {
    const Point2 p = map.nodes[b.goal.index()].position;
    goal_marker(cr, geo.x_px(p.x_m), geo.y_px(p.y_m), 10.0 * m);
  }
  for (const Point2 p : b.lost_at) lost_marker(cr, geo.x_px(p.x_m), geo.y_px(p.y_m), 6.0 * m);
  for (const Point2 p : b.seen_again_at) seen_again_marker(cr, geo.x_px(p.x_m), geo.y_px(p.y_m), 6.5 * m);
  const double person_r = std::max(5.0, map.parameters.human.radius_m * geo.scale_px_per_m);
  person_marker(cr, geo.x_px(b.person.x_m), geo.y_px(b.person.y_m), person_r);
  const double robot_r = std::max(6.0, map.parameters.robot.radius_m * geo.scale_px_per_m);
  robot_marker(cr, rx, ry, robot_r, b.robot_heading_rad);
  if (!labels) return;
  for (std::size_t i = 0; i < map.nodes.size(); ++i) {
    const GraphNode& n = map.nodes[i];
    if (n.kind != NodeKind::kDestination && n.name.empty()) continue;
    const std::string text = n.name.empty() ? std::string("destination") : n.name;
    const double w = text_width(cr, text, 12.0, true);
    double x = geo.x_px(n.position.x_m) + 8.0 * m;
    if (x + w > geo.width_px - 2.0) x = geo.x_px(n.position.x_m) - 8.0 * m - w;
    draw_text(cr, text, x, geo.y_px(n.position.y_m) - 8.0 * m, 12.0, true, kColorText, 1.0, 3.5);
  }
  if (b.goal.valid()) {
    const Point2 p = map.nodes[b.goal.index()].position;
    const std::string text = "goal " + std::to_string(b.goal.value);
    draw_text(cr, text, geo.x_px(p.x_m) + 12.0 * m, geo.y_px(p.y_m) + 14.0 * m + 10.0, 13.0, true, kColorGoal, 1.0,
              3.5);
  }
  draw_text(cr, "robot", rx + robot_r + 4.0, ry + robot_r + 12.0, 12.0, true, kColorRobot, 1.0, 3.5);
  draw_text(cr, "person", geo.x_px(b.person.x_m) + person_r + 4.0, geo.y_px(b.person.y_m) + person_r + 12.0, 12.0,
            true, kColorPerson, 1.0, 3.5);
}

void outlined_box(cairo_t* cr, double x, double y, double w, double h, Rgb fill, double fill_alpha, Rgb line,
                  double line_width) {
  cairo_rectangle(cr, x, y, w, h);
  set_color(cr, fill, fill_alpha);
  cairo_fill_preserve(cr);
  set_color(cr, line);
  cairo_set_line_width(cr, line_width);
  cairo_stroke(cr);
}

void draw_swatch(cairo_t* cr, const LegendItem& it) {
  const double x = it.x, y = it.y, w = kSwatchW, h = kSwatchH;
  const double cx = x + w / 2.0, cy = y + h / 2.0;
  auto box = [&](std::uint8_t grey) {
    cairo_rectangle(cr, x + 0.5, y + 0.5, w - 1.0, h - 1.0);
    cairo_set_source_rgb(cr, grey / 255.0, grey / 255.0, grey / 255.0);
    cairo_fill_preserve(cr);
    set_color(cr, hex(0x808080));
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
  };
  auto line = [&](Rgb c, double width, bool dotted) {
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    if (dotted) {
      const double dots[] = {0.01, 4.0};
      cairo_set_dash(cr, dots, 2, 0.0);
    }
    cairo_move_to(cr, x + 3.0, cy);
    cairo_line_to(cr, x + w - 3.0, cy);
    set_color(cr, c);
    cairo_set_line_width(cr, width);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  };
  switch (it.swatch) {
    case Swatch::kFree: box(kFreeGrey); break;
    case Swatch::kOccupied: box(kOccupiedGrey); break;
    case Swatch::kUnknown:
      box(kUnknownGrey);
      cairo_save(cr);
      cairo_rectangle(cr, x + 1.0, y + 1.0, w - 2.0, h - 2.0);
      cairo_clip(cr);
      for (double o = -h; o < w; o += 8.0) {
        cairo_move_to(cr, x + o, y + h);
        cairo_line_to(cr, x + o + h, y);
      }
      set_color(cr, kColorUnknownHatch);
      cairo_set_line_width(cr, 1.2);
      cairo_stroke(cr);
      cairo_restore(cr);
      break;
    case Swatch::kOutline: line(kColorOutline, 1.4, false); break;
    case Swatch::kRobotEdge: line(kColorRobotEdge, 2.4, false); break;
    case Swatch::kHumanOnlyEdge: line(kColorHumanOnlyEdge, 3.4, false); break;
    case Swatch::kImpassableEdge: line(kColorImpassableEdge, 2.6, true); break;
    case Swatch::kCorridor: draw_node_marker(cr, NodeKind::kCorridor, cx, cy, 1.2, 1.0); break;
    case Swatch::kFaded: draw_node_marker(cr, NodeKind::kCorridor, cx, cy, 1.2, 0.3); break;
    case Swatch::kJunction: draw_node_marker(cr, NodeKind::kJunction, cx, cy, 1.2, 1.0); break;
    case Swatch::kRoom: draw_node_marker(cr, NodeKind::kRoom, cx, cy, 1.2, 1.0); break;
    case Swatch::kIsland:
      for (int i = 0; i < 3; ++i) draw_node_marker(cr, NodeKind::kCorridor, cx - 8.0 + 8.0 * i, cy, 1.0, 1.0, &kIslandColors[i]);
      break;
    case Swatch::kDestination: draw_node_marker(cr, NodeKind::kDestination, cx, cy, 1.0, 1.0); break;
    case Swatch::kVisibility:
      outlined_box(cr, x + 0.5, y + 0.5, w - 1.0, h - 1.0, kColorVisibilityFill, 0.45, kColorVisibilityLine, 1.0);
      break;
    case Swatch::kRange: {
      const double dash[] = {6.0, 4.0};
      cairo_set_dash(cr, dash, 2, 0.0);
      line(kColorVisibleRing, 1.4, false);
      break;
    }
    case Swatch::kVisibleRing:
      ring(cr, cx, cy, 6.0, 2.2, kColorVisibleRing);
      draw_node_marker(cr, NodeKind::kCorridor, cx, cy, 1.0, 1.0);
      break;
    case Swatch::kFovCone:
      cairo_move_to(cr, x + 2.0, cy);
      cairo_line_to(cr, x + w - 2.0, y);
      cairo_line_to(cr, x + w - 2.0, y + h);
      cairo_close_path(cr);
      set_color(cr, kColorFov, 0.25);
      cairo_fill_preserve(cr);
      set_color(cr, kColorFov);
      cairo_set_line_width(cr, 1.4);
      cairo_stroke(cr);
      break;
    case Swatch::kFovRing:
      ring(cr, cx, cy, 9.0, 2.2, kColorFov);
      ring(cr, cx, cy, 5.6, 2.0, kColorVisibleRing);
      draw_node_marker(cr, NodeKind::kCorridor, cx, cy, 1.0, 1.0);
      break;
    case Swatch::kFocusNode: draw_focus_node(cr, cx, cy, 0.8); break;
    case Swatch::kGradient: {
      const int steps = 64;
      const double gw = kGradientW;
      for (int i = 0; i < steps; ++i) {
        cairo_rectangle(cr, x + gw * i / steps, y, gw / steps + 0.6, h);
        set_color(cr, scale_color((i + 0.5) / steps));
        cairo_fill(cr);
      }
      cairo_rectangle(cr, x + 0.5, y + 0.5, gw - 1.0, h - 1.0);
      set_color(cr, hex(0x808080));
      cairo_set_line_width(cr, 1.0);
      cairo_stroke(cr);
      break;
    }
    case Swatch::kNoValue: value_dot(cr, NodeKind::kCorridor, cx, cy, 1.2, std::nan(""), 1.0); break;
    case Swatch::kRobot: robot_marker(cr, cx - 4.0, cy, 5.0, 0.0); break;
    case Swatch::kPerson: person_marker(cr, cx, cy, 5.5); break;
    case Swatch::kPersonPath: line(kColorPerson, 2.4, false); break;
    case Swatch::kGoal: goal_marker(cr, cx, cy, 4.0); break;
    case Swatch::kRoute: {
      const double dash[] = {8.0, 5.0};
      cairo_set_dash(cr, dash, 2, 0.0);
      line(kColorRoute, 3.0, false);
      break;
    }
    case Swatch::kRotateAt:
      ring(cr, cx, cy, 6.5, 2.2, kColorRoute);
      value_dot(cr, NodeKind::kCorridor, cx, cy, 1.0, 0.5, 1.0);
      break;
    case Swatch::kShapeBlockedEdge: {
      const double dashes[] = {6.0, 3.0};
      cairo_set_dash(cr, dashes, 2, 0.0);
      line(kColorShapeBlockedEdge, 3.2, false);
      break;
    }
    case Swatch::kLostAt: lost_marker(cr, cx, cy, 5.0); break;
    case Swatch::kSeenAgainAt: seen_again_marker(cr, cx, cy, 5.5); break;
    case Swatch::kFootprint:
      outlined_box(cr, x + 6.5, y + 2.5, w - 13.0, h - 5.0, kColorFootprint, 0.18, kColorFootprint, 1.4);
      break;
  }
}

// The body's outline at a pose, in picture coordinates.
void footprint_path(cairo_t* cr, const RenderGeometry& geo, const RobotFootprint& f, const Waypoint& pose) {
  if (f.is_circle()) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, geo.x_px(pose.x_m), geo.y_px(pose.y_m), f.radius_m() * geo.scale_px_per_m, 0.0, 2.0 * kPi);
    return;
  }
  polygon_path(cr, geo, f.placed(pose));
}

// The route as a line with the footprint every ~0.5 m (and at both ends),
// a tick from each body's origin along its heading.
void draw_route(cairo_t* cr, const CompiledMap& map, const RouteOverlay& route, const Layout& L) {
  const RenderGeometry& geo = L.geo;
  const RobotFootprint f = RobotFootprint::from_parameters(map.parameters.robot);
  const auto& w = route.waypoints;
  std::vector<Waypoint> poses{w.front()};
  const double spacing_m = std::max(0.5, route.length_m / 60.0);
  double travelled = 0.0, next = spacing_m;
  for (std::size_t i = 1; i < w.size(); ++i) {
    const double seg = std::hypot(w[i].x_m - w[i - 1].x_m, w[i].y_m - w[i - 1].y_m);
    const double turn = std::remainder(w[i].yaw_rad - w[i - 1].yaw_rad, 2.0 * kPi);
    for (; seg > 0.0 && next < travelled + seg; next += spacing_m) {
      const double t = (next - travelled) / seg;
      poses.push_back({w[i - 1].x_m + t * (w[i].x_m - w[i - 1].x_m), w[i - 1].y_m + t * (w[i].y_m - w[i - 1].y_m),
                       w[i - 1].yaw_rad + t * turn});
    }
    travelled += seg;
  }
  poses.push_back(w.back());
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const bool end = i == 0 || i + 1 == poses.size();
    footprint_path(cr, geo, f, poses[i]);
    set_color(cr, kColorFootprint, end ? 0.35 : 0.08);
    cairo_fill_preserve(cr);
    set_color(cr, kColorFootprint, end ? 1.0 : 0.6);
    cairo_set_line_width(cr, end ? 1.8 : 1.0);
    cairo_stroke(cr);
    const double tick_m = std::max(0.15, 0.6 * f.circumscribed_radius_m());
    cairo_move_to(cr, geo.x_px(poses[i].x_m), geo.y_px(poses[i].y_m));
    cairo_line_to(cr, geo.x_px(poses[i].x_m + tick_m * std::cos(poses[i].yaw_rad)),
                  geo.y_px(poses[i].y_m + tick_m * std::sin(poses[i].yaw_rad)));
    set_color(cr, kColorFootprint, end ? 1.0 : 0.6);
    cairo_stroke(cr);
  }
  cairo_move_to(cr, geo.x_px(w.front().x_m), geo.y_px(w.front().y_m));
  for (const Waypoint& p : w) cairo_line_to(cr, geo.x_px(p.x_m), geo.y_px(p.y_m));
  const double dash[] = {8.0, 5.0};
  cairo_set_dash(cr, dash, 2, 0.0);
  set_color(cr, kColorRoute);
  cairo_set_line_width(cr, 2.6 * L.mark);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

void draw_legend(cairo_t* cr, const Layout& L) {
  cairo_rectangle(cr, L.legend_x + 0.5, L.legend_y + 0.5, L.legend_w - 1.0, L.legend_h - 1.0);
  set_color(cr, hex(0xf7f7f7));
  cairo_fill_preserve(cr);
  set_color(cr, hex(0x9e9e9e));
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  for (const LegendItem& it : L.legend) {
    draw_swatch(cr, it);
    draw_text(cr, it.label, it.x + swatch_width(it.swatch) + 6.0, it.y + kSwatchH - 2.0, kLegendSizePx, false,
              kColorText);
  }
}

void draw_scale_bar(cairo_t* cr, const Layout& L) {
  const double len_px = L.scale_bar_m * L.geo.scale_px_per_m;
  const double x = L.scale_bar_x, y = L.scale_bar_y, h = 7.0;
  const int segments = 4;
  for (int i = 0; i < segments; ++i) {
    cairo_rectangle(cr, x + len_px * i / segments, y, len_px / segments, h);
    set_color(cr, i % 2 == 0 ? kColorText : kColorWhite);
    cairo_fill(cr);
  }
  cairo_rectangle(cr, x, y, len_px, h);
  set_color(cr, kColorText);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  const double m = L.scale_bar_m;
  const std::string label = m >= 1.0 ? fixed(m, 0) + " m" : fixed(m * 100.0, 0) + " cm";
  draw_text(cr, "0", x - 3.5, y + h + 15.0, 12.0, false, kColorText);
  const double w = text_width(cr, label, 12.0, true);
  draw_text(cr, label, x + len_px - w / 2.0, y + h + 15.0, 12.0, true, kColorText);
  const std::string res = fixed(L.geo.scale_px_per_m, L.geo.scale_px_per_m < 10.0 ? 1 : 0) + " px/m";
  draw_text(cr, res, x, y - 6.0, 11.0, false, kColorIdText);
}

void draw(cairo_t* cr, const CompiledMap& map, const RenderOptions& options, const Layout& L, ImageFormat format) {
  const RenderGeometry& geo = L.geo;
  set_color(cr, kColorWhite);
  cairo_paint(cr);

  cairo_save(cr);
  cairo_rectangle(cr, geo.map_left_px, geo.map_top_px, L.map_w_px, L.map_h_px);
  cairo_clip(cr);
  int block = 1;
  if (format == ImageFormat::kSvg) {
    const int longest = std::max(map.grid.width_cells, map.grid.height_cells);
    const int cell_px = static_cast<int>(std::lround(L.geo.scale_px_per_m * map.grid.resolution_m));
    block = std::clamp(cell_px, 1, std::max(1, 8192 / longest));
  }
  draw_grid(cr, map, L, block);
  if (L.focus.active) draw_focus_areas(cr, map, L);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const auto& r : map.free_space_rings) polygon_path(cr, geo, r);
  set_color(cr, kColorOutline, 0.9);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  if (L.focus.active) draw_focus_outlines(cr, map, L);
  draw_edges(cr, map, L);
  if (options.route) draw_route(cr, map, *options.route, L);
  cairo_restore(cr);

  // Nodes and labels may reach a little past the map's border.
  if (L.belief) {
    draw_belief(cr, map, L, options.labels);
  } else {
    draw_nodes(cr, map, L, options.labels);
  }
  cairo_rectangle(cr, geo.map_left_px - 0.5, geo.map_top_px - 0.5, L.map_w_px + 1.0, L.map_h_px + 1.0);
  set_color(cr, hex(0x9e9e9e));
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);

  draw_text(cr, L.title, kMarginPx, L.title_baseline, L.title_size, true, kColorText);
  if (L.has_subtitle()) draw_text(cr, L.subtitle, kMarginPx, L.subtitle_baseline, L.subtitle_size, true, hex(0x01579b));
  draw_legend(cr, L);
  draw_scale_bar(cr, L);
}

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

Layout layout_for(const CompiledMap& map, const RenderOptions& options) {
  SurfacePtr scratch(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1), cairo_surface_destroy);
  ContextPtr cr(cairo_create(scratch.get()), cairo_destroy);
  return make_layout(map, options, cr.get());
}

}  // namespace

double default_scale_px_per_m(const OccupancyGrid& grid) {
  const double longer_m = std::max(grid.width_m(), grid.height_m());
  if (!(longer_m > 0.0)) return 0.0;
  double s = std::max(1600.0 / longer_m, 4.0 / grid.resolution_m);
  s = std::min(s, (kMaxImageSidePx - 64.0) / longer_m);
  return s;
}

ScaleColor belief_scale_color(double fraction) {
  const Rgb c = scale_color(fraction);
  return {c.r, c.g, c.b};
}

RenderGeometry render_geometry(const CompiledMap& map, const RenderOptions& options) {
  return layout_for(map, options).geo;
}

ImageFormat image_format_for(const std::string& path) {
  auto ends_with = [&](const char* ext) {
    const std::string e(ext);
    if (path.size() < e.size()) return false;
    for (std::size_t i = 0; i < e.size(); ++i) {
      if (std::tolower(static_cast<unsigned char>(path[path.size() - e.size() + i])) != e[i]) return false;
    }
    return true;
  };
  if (ends_with(".png")) return ImageFormat::kPng;
  if (ends_with(".svg")) return ImageFormat::kSvg;
  throw std::invalid_argument("-o: '" + path + "' must end in .png or .svg");
}

std::string render_map_bytes(const CompiledMap& map, const RenderOptions& options, ImageFormat format) {
  const Layout L = layout_for(map, options);
  std::string bytes;
  if (format == ImageFormat::kPng) {
    SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, L.geo.width_px, L.geo.height_px),
                       cairo_surface_destroy);
    check(cairo_surface_status(surface.get()), "image surface");
    {
      ContextPtr cr(cairo_create(surface.get()), cairo_destroy);
      draw(cr.get(), map, options, L, format);
      check(cairo_status(cr.get()), "drawing");
    }
    check(cairo_surface_write_to_png_stream(surface.get(), append_bytes, &bytes), "PNG encoding");
  } else {
    SurfacePtr surface(cairo_svg_surface_create_for_stream(append_bytes, &bytes, L.geo.width_px, L.geo.height_px),
                       cairo_surface_destroy);
    check(cairo_surface_status(surface.get()), "SVG surface");
    {
      ContextPtr cr(cairo_create(surface.get()), cairo_destroy);
      draw(cr.get(), map, options, L, format);
      check(cairo_status(cr.get()), "drawing");
    }
    cairo_surface_finish(surface.get());
    check(cairo_surface_status(surface.get()), "SVG encoding");
  }
  return bytes;
}

void render_map(const CompiledMap& map, const RenderOptions& options, const std::string& path) {
  const ImageFormat format = image_format_for(path);
  write_file_atomically(path, render_map_bytes(map, options, format));
}

namespace {

NodeId nearest_node(const CompiledMap& map, Point2 p) {
  const NodeId at = map.node_at(p.x_m, p.y_m);
  if (at.valid()) return at;
  NodeId best;
  double best_d = 0.0;
  for (std::size_t i = 0; i < map.nodes.size(); ++i) {
    const double d = std::hypot(map.nodes[i].position.x_m - p.x_m, map.nodes[i].position.y_m - p.y_m);
    if (!best.valid() || d < best_d) {
      best = NodeId(static_cast<std::int32_t>(i));
      best_d = d;
    }
  }
  return best;
}

std::string seconds_text(double s) { return fixed(s, 1) + " s"; }

}  // namespace

EpisodeSnapshot episode_snapshot(const CompiledMap& map, const search::PersonHmm& hmm, const EpisodeSnapshotOptions& options) {
  using search::SelectorKind;
  if (options.method != SelectorKind::kLimited && options.method != SelectorKind::kFull) {
    throw std::invalid_argument(std::string("--method: '") + search::to_string(options.method) +
                                "' has no l_k to show (limited or full)");
  }
  if (options.step < 0) throw std::invalid_argument("--episode-step must be >= 0");
  const double dt = step_seconds(map.parameters);
  search::EpisodeOptions eo = options.episode_options;
  eo.max_time_s = static_cast<double>(options.step) * dt;
  const std::uint64_t seed = sim::episode_seed(options.seed, options.episode);
  std::vector<search::EpisodeStep> trace;
  const search::EpisodeResult result = search::run_search_episode(map, hmm, options.method, seed, eo, &trace);
  if (trace.empty()) throw std::runtime_error("the episode recorded no steps");

  EpisodeSnapshot snap;
  const std::size_t shown = std::min<std::size_t>(static_cast<std::size_t>(options.step), trace.size() - 1);
  snap.shown_step = static_cast<std::int64_t>(shown);
  snap.found = result.found && shown + 1 == trace.size();
  // The last selection at or before the shown step.
  std::size_t sel = 1;
  for (std::size_t s = shown; s >= 1; --s) {
    if (trace[s].goal != trace[s - 1].goal) {
      sel = s;
      break;
    }
  }
  snap.selection_step = static_cast<std::int64_t>(sel);
  const search::EpisodeStep& before = trace[sel - 1];
  const NodeId robot_node = sel == 1 ? nearest_node(map, trace[0].robot) : trace[sel - 1].goal;
  snap.selection_robot_node = robot_node;
  snap.after_switch = before.time_s >= options.episode_options.switch_to_greedy_after_s;
  const search::SearchContext context{map, hmm, before.belief, robot_node, before.time_s};
  const std::vector<search::CandidateScore> scores =
      search::score_candidates(context, options.method, options.episode_options.selector);

  // The goal: the episode's when it selected one, else the argmax (step 0: the coming selection).
  NodeId argmax;
  for (const search::CandidateScore& c : scores) {
    if (c.candidate && (!argmax.valid() || c.score > scores[argmax.index()].score + 1e-12)) argmax = c.node;
  }
  const NodeId goal = shown >= sel && trace[sel].goal.valid() ? trace[sel].goal : argmax;
  snap.selection_matches = argmax.valid() && goal.valid() &&
                           scores[goal.index()].score >= scores[argmax.index()].score - 1e-12;
  snap.goal_score = goal.valid() ? scores[goal.index()].score : 0.0;

  BeliefOverlay& o = snap.overlay;
  const search::EpisodeStep& now = trace[shown];
  o.robot = now.robot;
  o.robot_heading_rad = now.robot_heading_rad;
  o.robot_rotating = now.rotating;
  o.person = now.person;
  o.goal = goal;
  if (goal.valid()) {
    const search::CandidateScore& g = scores[goal.index()];
    o.route = !g.route.empty() ? g.route : robot_route(map, robot_node, goal);
    o.rotate_at = g.rotate_at;
  }
  const char* eq = options.method == SelectorKind::kFull ? "Eq. 36" : "Eq. 34";
  o.node_values.assign(map.nodes.size(), std::nan(""));
  switch (options.value) {
    case BeliefValue::kLikelihood:
      for (const search::CandidateScore& c : scores) {
        if (c.candidate) o.node_values[c.node.index()] = c.score;
      }
      o.value_label = std::string("l_k (") + eq + ") at step " + std::to_string(sel);
      break;
    case BeliefValue::kPredicted: {
      const int arrival = goal.valid() ? std::max(1, scores[goal.index()].arrival_step) : 1;
      const std::vector<search::Belief> predicted = hmm.predict_steps(before.belief, arrival);
      const search::Belief& b = predicted.back();
      for (Eigen::Index i = 0; i < b.size(); ++i) o.node_values[static_cast<std::size_t>(i)] = b[i];
      o.value_label = "predicted belief Bel(t+" + std::to_string(arrival) + ") at the goal's arrival";
      break;
    }
    case BeliefValue::kCurrent:
      for (Eigen::Index i = 0; i < now.belief.size(); ++i) o.node_values[static_cast<std::size_t>(i)] = now.belief[i];
      o.value_label = "belief at step " + std::to_string(shown);
      break;
  }
  o.subtitle = std::string(search::to_string(options.method)) + " \u00b7 seed " + std::to_string(options.seed) +
               " episode " + std::to_string(options.episode) + " \u00b7 step " + std::to_string(shown) + " (" +
               seconds_text(now.time_s) + ")" + (snap.found ? ", person found" : "") + " \u00b7 selection at step " +
               std::to_string(sel) + " from node " + std::to_string(robot_node.value) +
               (goal.valid() ? ": goal " + std::to_string(goal.value) + ", l_k = " + fixed(snap.goal_score, 4) : "") +
               (snap.after_switch ? " (after the switch to greedy: not this selector's plan)" : "");
  return snap;
}

}  // namespace foresight

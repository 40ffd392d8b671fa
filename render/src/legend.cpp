#include "foresight/render/legend.hpp"

#include <cairo.h>

#include <cmath>
#include <cstdio>

#include "foresight/render/markers.hpp"
#include "foresight/render/palette.hpp"
#include "foresight/render/team_overlay.hpp"
#include "foresight/render/text.hpp"

namespace foresight::render {
namespace {

constexpr double kLegendSizePx = 13.0;
constexpr double kSwatchW = 30.0;
constexpr double kGradientW = 130.0;  // the belief overlay's colour scale
constexpr double kSwatchH = 14.0;
constexpr double kLegendRowH = 22.0;
constexpr double kLegendPad = 10.0;

double swatch_width(Swatch s) { return s == Swatch::kGradient ? kGradientW : kSwatchW; }

void draw_swatch(cairo_t* cr, const LegendItem& it) {
  const double x = it.x, y = it.y, w = kSwatchW, h = kSwatchH;
  const double cx = x + w / 2.0, cy = y + h / 2.0;
  auto box = [&](std::uint8_t grey) {
    cairo_rectangle(cr, x + 0.5, y + 0.5, w - 1.0, h - 1.0);
    cairo_set_source_rgb(cr, grey / 255.0, grey / 255.0, grey / 255.0);
    cairo_fill_preserve(cr);
    set_color(cr, kColorSwatchLine);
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
    case Swatch::kFree:
      box(kFreeGrey);
      break;
    case Swatch::kOccupied:
      box(kOccupiedGrey);
      break;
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
    case Swatch::kOutline:
      line(kColorOutline, 1.4, false);
      break;
    case Swatch::kRobotEdge:
      line(kColorRobotEdge, 2.4, false);
      break;
    case Swatch::kHumanOnlyEdge:
      line(kColorHumanOnlyEdge, 3.4, false);
      break;
    case Swatch::kImpassableEdge:
      line(kColorImpassableEdge, 2.6, true);
      break;
    case Swatch::kCorridor:
      node_marker(cr, NodeKind::kCorridor, cx, cy, 1.2, 1.0);
      break;
    case Swatch::kFaded:
      node_marker(cr, NodeKind::kCorridor, cx, cy, 1.2, 0.3);
      break;
    case Swatch::kJunction:
      node_marker(cr, NodeKind::kJunction, cx, cy, 1.2, 1.0);
      break;
    case Swatch::kRoom:
      node_marker(cr, NodeKind::kRoom, cx, cy, 1.2, 1.0);
      break;
    case Swatch::kIsland:
      for (int i = 0; i < 3; ++i)
        node_marker(cr, NodeKind::kCorridor, cx - 8.0 + 8.0 * i, cy, 1.0, 1.0, &kIslandColors[i]);
      break;
    case Swatch::kDestination:
      node_marker(cr, NodeKind::kDestination, cx, cy, 1.0, 1.0);
      break;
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
      node_marker(cr, NodeKind::kCorridor, cx, cy, 1.0, 1.0);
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
      node_marker(cr, NodeKind::kCorridor, cx, cy, 1.0, 1.0);
      break;
    case Swatch::kFocusNode:
      focus_marker(cr, cx, cy, 0.8);
      break;
    case Swatch::kGradient: {
      const int steps = 64;
      const double gw = kGradientW;
      for (int i = 0; i < steps; ++i) {
        cairo_rectangle(cr, x + gw * i / steps, y, gw / steps + 0.6, h);
        set_color(cr, scale_color((i + 0.5) / steps));
        cairo_fill(cr);
      }
      cairo_rectangle(cr, x + 0.5, y + 0.5, gw - 1.0, h - 1.0);
      set_color(cr, kColorSwatchLine);
      cairo_set_line_width(cr, 1.0);
      cairo_stroke(cr);
      break;
    }
    case Swatch::kNoValue:
      value_dot(cr, NodeKind::kCorridor, cx, cy, 1.2, std::nan(""), 1.0);
      break;
    case Swatch::kRobot:
      if (it.tint) {
        line(*it.tint, 3.5, false);
        robot_marker(cr, cx, cy, 5.0, 0.0, *it.tint);
      } else {
        robot_marker(cr, cx - 4.0, cy, 5.0, 0.0);
      }
      break;
    case Swatch::kPerson:
      person_marker(cr, cx, cy, 5.5);
      break;
    case Swatch::kPersonPath:
      line(kColorPerson, 2.4, false);
      break;
    case Swatch::kGoal:
      goal_marker(cr, cx, cy, 4.0);
      break;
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
    case Swatch::kLostAt:
      lost_marker(cr, cx, cy, 5.0);
      break;
    case Swatch::kSeenAgainAt:
      seen_again_marker(cr, cx, cy, 5.5);
      break;
    case Swatch::kFootprint:
      outlined_box(cr, x + 6.5, y + 2.5, w - 13.0, h - 5.0, kColorFootprint, 0.18, kColorFootprint, 1.4);
      break;
  }
}

// The scale's top value: 3 decimals, or scientific when that would read 0.000.
std::string scale_top(double value_max) {
  if (value_max >= 0.01) return fixed(value_max, 3);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2e", value_max);
  return buf;
}

}  // namespace

namespace {

// Each swatch's stable name and its words (nullptr: words that carry the
// map's range or FOV, made in swatch_wording()).
struct SwatchText {
  Swatch swatch;
  const char* name;
  const char* words;
};
constexpr SwatchText kSwatchTexts[] = {
    {Swatch::kFree, "free", "free"},
    {Swatch::kOccupied, "occupied", "occupied"},
    {Swatch::kUnknown, "unknown", "unknown"},
    {Swatch::kOutline, "outline", "free-space outline"},
    {Swatch::kRobotEdge, "robot_edge", "edge, robot-passable"},
    {Swatch::kHumanOnlyEdge, "human_only_edge", "edge, human-only"},
    {Swatch::kImpassableEdge, "impassable_edge", "edge, too narrow for both"},
    {Swatch::kCorridor, "corridor", "corridor node"},
    {Swatch::kJunction, "junction", "junction node"},
    {Swatch::kRoom, "room", "room node"},
    {Swatch::kDestination, "destination", "destination"},
    {Swatch::kVisibility, "visibility", "visibility polygon of K"},
    {Swatch::kRange, "range", nullptr},  // with the map's figures, below
    {Swatch::kVisibleRing, "visible_ring", "visible from K: O_k"},
    {Swatch::kFovCone, "fov_cone", nullptr},  // with the map's figures, below
    {Swatch::kFovRing, "fov_ring", "in FOV"},
    {Swatch::kFocusNode, "focus_node", "node K"},
    {Swatch::kFaded, "faded", "faded: not visible from K"},
    {Swatch::kGradient, "gradient", "value"},
    {Swatch::kNoValue, "no_value", "no value (not a candidate)"},
    {Swatch::kRobot, "robot", nullptr},  // with the map's figures, below
    {Swatch::kPerson, "person", "person (unseen)"},
    {Swatch::kPersonPath, "person_path", "person's path"},
    {Swatch::kGoal, "goal", "selected goal"},
    {Swatch::kRoute, "route", "planned route"},
    {Swatch::kRotateAt, "rotate_at", "360\u00b0 observation on the way"},
    {Swatch::kShapeBlockedEdge, "shape_blocked_edge", "edge, robot-impassable for the footprint's shape"},
    {Swatch::kFootprint, "footprint", "footprint along the route"},
    {Swatch::kIsland, "island", "islands"},
    {Swatch::kLostAt, "lost_at", "person lost (last seen here)"},
    {Swatch::kSeenAgainAt, "seen_again_at", "person seen again"},
};

const SwatchText& text_of(Swatch s) {
  for (const SwatchText& t : kSwatchTexts) {
    if (t.swatch == s) return t;
  }
  return kSwatchTexts[0];
}

}  // namespace

const char* swatch_name(Swatch s) { return text_of(s).name; }

std::vector<Swatch> all_swatches() {
  std::vector<Swatch> out;
  for (const SwatchText& t : kSwatchTexts) out.push_back(t.swatch);
  return out;
}

std::string swatch_wording(Swatch s, const CompiledMap& map) {
  const RobotParameters& robot = map.parameters.robot;
  switch (s) {
    case Swatch::kRobot:
      return "robot + FOV " + fixed(robot.fov_deg, 0) + "\u00b0";
    case Swatch::kRange:
      return "range " + fixed(robot.range_m, 1) + " m";
    case Swatch::kFovCone:
      return "FOV cone " + fixed(robot.fov_deg, 0) + "\u00b0";
    default:
      return text_of(s).words;
  }
}

std::vector<LegendItem> map_legend_items(const CompiledMap& map, const RenderOptions& options, const Focus& focus,
                                         const NodeComponents& components, double value_max) {
  const EdgeCounts c = count_edges(map);
  const auto word = [&](Swatch s) { return swatch_wording(s, map); };
  const auto counted = [&](Swatch s, std::size_t n) { return word(s) + " (" + std::to_string(n) + ")"; };
  std::vector<LegendItem> items;
  for (Swatch s : {Swatch::kFree, Swatch::kOccupied, Swatch::kUnknown, Swatch::kOutline}) items.push_back({s, word(s)});
  items.push_back({Swatch::kRobotEdge, counted(Swatch::kRobotEdge, c.robot)});
  items.push_back({Swatch::kHumanOnlyEdge, counted(Swatch::kHumanOnlyEdge, c.human_only)});
  items.push_back({Swatch::kImpassableEdge, counted(Swatch::kImpassableEdge, c.impassable)});
  if (!map.parameters.robot.footprint.empty() || c.shape_blocked > 0) {
    items.push_back({Swatch::kShapeBlockedEdge, counted(Swatch::kShapeBlockedEdge, c.shape_blocked)});
  }
  if (options.route) {
    items.push_back({Swatch::kRoute, "route " + fixed(options.route->length_m, 2) + " m (" +
                                         std::to_string(options.route->waypoints.size()) + " waypoints)"});
    items.push_back({Swatch::kFootprint, word(Swatch::kFootprint)});
  }
  if (options.belief) {
    const BeliefOverlay& b = *options.belief;
    items.push_back({Swatch::kGradient, b.value_label + ": 0 \u2026 " + scale_top(value_max)});
    items.push_back({Swatch::kNoValue, word(Swatch::kNoValue)});
    items.push_back({Swatch::kDestination, word(Swatch::kDestination) + " (diamond)"});
    if (b.team.empty()) items.push_back({Swatch::kRobot, word(Swatch::kRobot)});
    for (std::size_t r = 0; r < b.team.size(); ++r) {
      LegendItem robot{Swatch::kRobot, b.team[r].label};
      robot.tint = team_robot_color(r);
      items.push_back(robot);
    }
    items.push_back({Swatch::kPerson, word(Swatch::kPerson)});
    const auto or_default = [&](const std::string& label, Swatch s) { return label.empty() ? word(s) : label; };
    if (!b.trail.person_path.empty()) items.push_back({Swatch::kPersonPath, word(Swatch::kPersonPath)});
    if (!b.trail.lost_at.empty()) items.push_back({Swatch::kLostAt, word(Swatch::kLostAt)});
    if (!b.trail.seen_again_at.empty()) items.push_back({Swatch::kSeenAgainAt, word(Swatch::kSeenAgainAt)});
    if (b.goal.valid()) items.push_back({Swatch::kGoal, or_default(b.goal_label, Swatch::kGoal)});
    if (b.route.size() >= 2) items.push_back({Swatch::kRoute, or_default(b.route_label, Swatch::kRoute)});
    if (!b.rotate_at.empty()) items.push_back({Swatch::kRotateAt, or_default(b.rotate_label, Swatch::kRotateAt)});
  } else {
    for (Swatch s : {Swatch::kCorridor, Swatch::kJunction, Swatch::kRoom, Swatch::kDestination})
      items.push_back({s, word(s)});
    if (components.count > 1) {
      items.push_back({Swatch::kIsland, word(Swatch::kIsland) + ": " + std::to_string(components.count - 1) +
                                            " human-graph components apart from the largest (" +
                                            fixed(100.0 * components.largest_share, 1) + " % of nodes)"});
    }
  }
  if (focus.active) {
    items.push_back({Swatch::kFocusNode, word(Swatch::kFocusNode) + " = " + std::to_string(focus.node.value)});
    items.push_back({Swatch::kVisibility, word(Swatch::kVisibility)});
    items.push_back({Swatch::kRange, word(Swatch::kRange)});
    items.push_back({Swatch::kVisibleRing, counted(Swatch::kVisibleRing, focus.visible.size())});
    if (focus.has_edge) {
      items.push_back({Swatch::kFovCone, word(Swatch::kFovCone)});
      items.push_back({Swatch::kFovRing, counted(Swatch::kFovRing, focus.fov.size())});
    }
    items.push_back({Swatch::kFaded, word(Swatch::kFaded)});
  }
  return items;
}

void flow_legend(LegendBox& box, cairo_t* measure) {
  const double row_limit = box.x + box.w - kLegendPad;
  double cx = box.x + kLegendPad;
  double cy = box.y + kLegendPad;
  int rows = 1;
  for (LegendItem& it : box.items) {
    const double w = swatch_width(it.swatch) + 6.0 + text_width(measure, it.label, kLegendSizePx, false);
    if (cx + w > row_limit && cx > box.x + kLegendPad) {
      cx = box.x + kLegendPad;
      cy += kLegendRowH;
      ++rows;
    }
    it.x = cx;
    it.y = cy + (kLegendRowH - kSwatchH) / 2.0 - 2.0;
    cx += w + 18.0;
  }
  box.h = 2.0 * kLegendPad + rows * kLegendRowH - 4.0;
}

void draw_legend(cairo_t* cr, const LegendBox& box) {
  cairo_rectangle(cr, box.x + 0.5, box.y + 0.5, box.w - 1.0, box.h - 1.0);
  set_color(cr, kColorLegendFill);
  cairo_fill_preserve(cr);
  set_color(cr, kColorFrame);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  for (const LegendItem& it : box.items) {
    draw_swatch(cr, it);
    draw_text(cr, it.label, it.x + swatch_width(it.swatch) + 6.0, it.y + kSwatchH - 2.0, kLegendSizePx, false,
              kColorText);
  }
}

}  // namespace foresight::render

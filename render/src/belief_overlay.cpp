#include "foresight/render/belief_overlay.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "foresight/render/markers.hpp"
#include "foresight/render/palette.hpp"
#include "foresight/render/text.hpp"
#include "foresight/runtime/core/math.hpp"

namespace foresight::render {
namespace {

double person_radius_px(const CompiledMap& map, const RenderGeometry& geo) {
  return std::max(5.0, map.parameters.human.radius_m * geo.scale_px_per_m);
}
double robot_radius_px(const CompiledMap& map, const RenderGeometry& geo) {
  return std::max(6.0, map.parameters.robot.radius_m * geo.scale_px_per_m);
}

// What the robot sees this step: its cone, or the full range while rotating; clipped to the map.
void draw_robot_view(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const BeliefOverlay& b) {
  const double rx = geo.x_px(b.robot.x_m), ry = geo.y_px(b.robot.y_m);
  const double range_px = map.parameters.robot.range_m * geo.scale_px_per_m;
  cairo_save(cr);
  cairo_rectangle(cr, geo.map_left_px, geo.map_top_px, geo.map_width_px, geo.map_height_px);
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
}

void draw_plan_route(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const std::vector<NodeId>& route) {
  if (route.size() < 2) return;
  const double dash[] = {8.0, 5.0};
  cairo_set_dash(cr, dash, 2, 0.0);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (std::size_t i = 0; i < route.size(); ++i) {
    const Point2 p = map.nodes[route[i].index()].position;
    if (i == 0) {
      cairo_move_to(cr, geo.x_px(p.x_m), geo.y_px(p.y_m));
    } else {
      cairo_line_to(cr, geo.x_px(p.x_m), geo.y_px(p.y_m));
    }
  }
  set_color(cr, kColorRoute, 0.9);
  cairo_set_line_width(cr, 3.0 * geo.mark());
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

}  // namespace

double largest_value(const BeliefOverlay& b) {
  double top = 0.0;
  for (const double v : b.node_values) {
    if (std::isfinite(v)) top = std::max(top, v);
  }
  return top;
}

void draw_belief(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const BeliefOverlay& b,
                 double value_max) {
  const double m = geo.mark();
  if (b.team.empty()) draw_robot_view(cr, map, geo, b);
  draw_person_path(cr, geo, b.trail);
  draw_team_paths(cr, geo, b.team);
  draw_plan_route(cr, map, geo, b.route);
  // Nodes, the larger values on top.
  std::vector<std::size_t> order(map.nodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto key = [&](std::size_t i) { return std::isfinite(b.node_values[i]) ? b.node_values[i] : -1.0; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) { return key(a) < key(c); });
  for (const std::size_t i : order) {
    const GraphNode& n = map.nodes[i];
    value_dot(cr, n.kind, geo.x_px(n.position.x_m), geo.y_px(n.position.y_m), m, b.node_values[i], value_max);
  }
  for (const NodeId id : b.rotate_at) {
    const Point2 p = map.nodes[id.index()].position;
    ring(cr, geo.x_px(p.x_m), geo.y_px(p.y_m), 8.0 * m, 2.2 * m, kColorRoute);
  }
  if (b.goal.valid()) {
    const Point2 p = map.nodes[b.goal.index()].position;
    goal_marker(cr, geo.x_px(p.x_m), geo.y_px(p.y_m), 10.0 * m);
  }
  draw_trail_events(cr, geo, b.trail);
  person_marker(cr, geo.x_px(b.person.x_m), geo.y_px(b.person.y_m), person_radius_px(map, geo));
  if (!b.team.empty()) {
    draw_team_robots(cr, map, geo, b.team);
    return;
  }
  robot_marker(cr, geo.x_px(b.robot.x_m), geo.y_px(b.robot.y_m), robot_radius_px(map, geo), b.robot_heading_rad);
}

void draw_belief_labels(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const BeliefOverlay& b) {
  const double m = geo.mark();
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
  const double rx = geo.x_px(b.robot.x_m), ry = geo.y_px(b.robot.y_m);
  const double robot_r = robot_radius_px(map, geo), person_r = person_radius_px(map, geo);
  if (b.team.empty()) {
    draw_text(cr, "robot", rx + robot_r + 4.0, ry + robot_r + 12.0, 12.0, true, kColorRobot, 1.0, 3.5);
  } else {
    draw_team_labels(cr, map, geo, b.team);
  }
  draw_text(cr, "person", geo.x_px(b.person.x_m) + person_r + 4.0, geo.y_px(b.person.y_m) + person_r + 12.0, 12.0, true,
            kColorPerson, 1.0, 3.5);
}

}  // namespace foresight::render

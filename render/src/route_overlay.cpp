#include "foresight/render/route_overlay.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "foresight/render/palette.hpp"
#include "foresight/runtime/core/math.hpp"
#include "foresight/runtime/core/robot_footprint.hpp"

namespace foresight::render {
namespace {

// The body's outline at a pose, in picture coordinates.
void footprint_path(cairo_t* cr, const RenderGeometry& geo, const RobotFootprint& f, const Waypoint& pose) {
  if (f.is_circle()) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, geo.x_px(pose.x_m), geo.y_px(pose.y_m), f.radius_m() * geo.scale_px_per_m, 0.0, 2.0 * kPi);
    return;
  }
  polygon_path(cr, geo, f.placed(pose));
}

}  // namespace

void draw_route(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const RouteOverlay& route) {
  const RobotFootprint f = RobotFootprint::from_parameters(map.parameters.robot);
  const auto& w = route.waypoints;
  std::vector<Waypoint> poses{w.front()};
  const double spacing_m = std::max(0.5, route.length_m / 60.0);
  double travelled = 0.0, next = spacing_m;
  for (std::size_t i = 1; i < w.size(); ++i) {
    const double seg = std::hypot(w[i].x_m - w[i - 1].x_m, w[i].y_m - w[i - 1].y_m);
    const double turn = angle_remainder_rad(w[i].yaw_rad - w[i - 1].yaw_rad);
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
  cairo_set_line_width(cr, 2.6 * geo.mark());
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

}  // namespace foresight::render

#include "foresight/render/markers.hpp"

#include <cairo.h>

#include <cmath>
#include <utility>

#include "foresight/render/geometry.hpp"
#include "foresight/render/layer_style.hpp"
#include "foresight/render/palette.hpp"
#include "foresight/runtime/core/math.hpp"

namespace foresight::render {

void diamond_path(cairo_t* cr, double x, double y, double r) {
  cairo_move_to(cr, x, y - r);
  cairo_line_to(cr, x + r, y);
  cairo_line_to(cr, x, y + r);
  cairo_line_to(cr, x - r, y);
  cairo_close_path(cr);
}

void node_marker(cairo_t* cr, NodeKind kind, double x, double y, double m, double alpha, const Rgb* fill) {
  if (kind == NodeKind::kDestination) {
    diamond_path(cr, x, y, kDestinationRadius * m);
    set_color(cr, fill ? *fill : kColorDestination, alpha);
    cairo_fill_preserve(cr);
    set_color(cr, kColorWhite, alpha);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    return;
  }
  cairo_new_path(cr);
  cairo_arc(cr, x, y, kNodeDotRadius * m, 0.0, 2.0 * kPi);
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

void focus_marker(cairo_t* cr, double x, double y, double m) {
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

void robot_marker(cairo_t* cr, double x, double y, double r, double heading_rad) {
  robot_marker(cr, x, y, r, heading_rad, kColorRobot);
}

void robot_marker(cairo_t* cr, double x, double y, double r, double heading_rad, Rgb color) {
  cairo_new_path(cr);
  cairo_arc(cr, x, y, r, 0.0, 2.0 * kPi);
  set_color(cr, color);
  cairo_fill_preserve(cr);
  set_color(cr, kColorWhite);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  // Heading: picture y points down, world y up.
  cairo_move_to(cr, x, y);
  cairo_line_to(cr, x + 1.9 * r * std::cos(heading_rad), y - 1.9 * r * std::sin(heading_rad));
  set_color(cr, color);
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

void goal_marker(cairo_t* cr, double x, double y, double r) {
  ring(cr, x, y, r, 2.6, kColorWhite);
  ring(cr, x, y, r, 1.6, kColorGoal);
  ring(cr, x, y, r + 4.0, 1.6, kColorGoal);
}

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

void seen_again_marker(cairo_t* cr, double x, double y, double r) {
  ring(cr, x, y, r, 4.6, kColorWhite);
  ring(cr, x, y, r, 2.6, kColorSeenAgain);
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
    set_color(cr, kColorValueEdge);
    cairo_set_line_width(cr, 0.9);
  } else {
    set_color(cr, kColorWhite);
    cairo_fill_preserve(cr);
    set_color(cr, kColorNoValue);
    cairo_set_line_width(cr, 1.1);
  }
  cairo_stroke(cr);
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

}  // namespace foresight::render

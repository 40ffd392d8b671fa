#pragma once
// The glyphs of a map picture, in picture pixels: the layers draw them at
// world positions and the legend draws the same ones as its swatches, so the
// two always match. `m` scales dots, rings and lines with the map's scale.
#include "foresight/render/cairo_fwd.hpp"
#include "foresight/render/color.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::render {

void diamond_path(cairo_t* cr, double x, double y, double r);

// A node by kind: a dot, a diamond for destinations. `fill` replaces the
// kind's colour (islands, human_components()).
void node_marker(cairo_t* cr, NodeKind kind, double x, double y, double m, double alpha, const Rgb* fill = nullptr);

void ring(cairo_t* cr, double x, double y, double r, double width, Rgb color);

// The focus node K: a white disc with a black ring and a blue centre.
void focus_marker(cairo_t* cr, double x, double y, double m);

// A disc with a heading tick (heading: world frame, counter-clockwise from +x).
void robot_marker(cairo_t* cr, double x, double y, double r, double heading_rad);
// The same in `color` (a team's robots, team_overlay.hpp).
void robot_marker(cairo_t* cr, double x, double y, double r, double heading_rad, Rgb color);
void person_marker(cairo_t* cr, double x, double y, double r);
// Double ring: the selected search location (or the predicted node).
void goal_marker(cairo_t* cr, double x, double y, double r);
// A cross with a white halo: where the person was lost.
void lost_marker(cairo_t* cr, double x, double y, double r);
// A thick ring with a white halo: where the person was seen again.
void seen_again_marker(cairo_t* cr, double x, double y, double r);

// A node coloured by value / value_max on scale_color(); NaN: a small hollow grey dot.
void value_dot(cairo_t* cr, NodeKind kind, double x, double y, double m, double value, double value_max);

void outlined_box(cairo_t* cr, double x, double y, double w, double h, Rgb fill, double fill_alpha, Rgb line,
                  double line_width);

}  // namespace foresight::render

#include "render/follow_overlay.hpp"

#include <cairo.h>

#include "render/markers.hpp"
#include "render/palette.hpp"

namespace foresight::render {

void draw_person_path(cairo_t* cr, const RenderGeometry& geo, const FollowTrail& trail) {
  if (trail.person_path.size() < 2) return;
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t i = 0; i < trail.person_path.size(); ++i) {
    const Point2 p = trail.person_path[i];
    (i == 0 ? cairo_move_to : cairo_line_to)(cr, geo.x_px(p.x_m), geo.y_px(p.y_m));
  }
  set_color(cr, kColorPerson, 0.75);
  cairo_set_line_width(cr, 2.4 * geo.mark());
  cairo_stroke(cr);
}

void draw_trail_events(cairo_t* cr, const RenderGeometry& geo, const FollowTrail& trail) {
  const double m = geo.mark();
  for (const Point2 p : trail.lost_at) lost_marker(cr, geo.x_px(p.x_m), geo.y_px(p.y_m), 6.0 * m);
  for (const Point2 p : trail.seen_again_at) seen_again_marker(cr, geo.x_px(p.x_m), geo.y_px(p.y_m), 6.5 * m);
}

}  // namespace foresight::render

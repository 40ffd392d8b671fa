#include "foresight/render/follow_overlay.hpp"

#include <cairo.h>

#include "foresight/render/markers.hpp"
#include "foresight/render/palette.hpp"

namespace foresight::render {

std::vector<SightChange> sight_changes(const std::vector<Point2>& person, const std::vector<bool>& visible) {
  std::vector<SightChange> changes;
  bool was_visible = false, seen_before = false;
  Point2 last_seen;
  for (std::size_t i = 0; i < person.size() && i < visible.size(); ++i) {
    const bool seen = visible[i];
    if (was_visible && !seen) changes.push_back({i, true, false, last_seen});
    if (!was_visible && seen) changes.push_back({i, false, !seen_before, person[i]});
    if (seen) last_seen = person[i];
    seen_before = seen_before || seen;
    was_visible = seen;
  }
  return changes;
}

FollowTrail follow_trail(const std::vector<Point2>& person, const std::vector<bool>& visible) {
  FollowTrail trail;
  trail.person_path = person;
  for (const SightChange& c : sight_changes(person, visible)) {
    if (c.lost) {
      trail.lost_at.push_back(c.at);
    } else if (!c.first) {
      trail.seen_again_at.push_back(c.at);
    }
  }
  return trail;
}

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

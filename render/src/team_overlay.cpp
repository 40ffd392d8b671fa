#include "foresight/render/team_overlay.hpp"

#include <cairo.h>

#include <algorithm>

#include "foresight/render/markers.hpp"
#include "foresight/render/palette.hpp"
#include "foresight/render/text.hpp"

namespace foresight::render {
namespace {

double team_robot_radius_px(const CompiledMap& map, const RenderGeometry& geo) {
  return std::max(6.0, map.parameters.robot.radius_m * geo.scale_px_per_m);
}

}  // namespace

Rgb team_robot_color(std::size_t robot) { return kTeamRobotColors[robot % kTeamRobotColorCount]; }

void draw_team_paths(cairo_t* cr, const RenderGeometry& geo, const std::vector<TeamRobotTrack>& team) {
  if (team.empty()) return;
  cairo_save(cr);  // the caps and joins stay the paths' own
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t r = 0; r < team.size(); ++r) {
    const std::vector<Point2>& path = team[r].path;
    if (path.size() < 2) continue;
    cairo_new_path(cr);
    cairo_move_to(cr, geo.x_px(path.front().x_m), geo.y_px(path.front().y_m));
    for (const Point2& p : path) cairo_line_to(cr, geo.x_px(p.x_m), geo.y_px(p.y_m));
    // Opaque, so that every robot's colour shows as itself where the paths do not cross.
    set_color(cr, team_robot_color(r));
    cairo_set_line_width(cr, 3.5 * geo.mark());
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

void draw_team_robots(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo,
                      const std::vector<TeamRobotTrack>& team) {
  const double m = geo.mark();
  for (std::size_t r = 0; r < team.size(); ++r) {
    if (!team[r].goal.valid()) continue;
    const Point2 g = map.nodes[team[r].goal.index()].position;
    // Several robots may share a goal: each ring a little wider than the one before.
    ring(cr, geo.x_px(g.x_m), geo.y_px(g.y_m), (10.0 + 4.0 * static_cast<double>(r)) * m, 2.6 * m, team_robot_color(r));
  }
  const double radius = team_robot_radius_px(map, geo);
  for (std::size_t r = 0; r < team.size(); ++r) {
    if (team[r].path.empty()) continue;
    const Point2 at = team[r].path.back();
    robot_marker(cr, geo.x_px(at.x_m), geo.y_px(at.y_m), radius, team[r].heading_rad, team_robot_color(r));
  }
}

void draw_team_labels(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo,
                      const std::vector<TeamRobotTrack>& team) {
  const double radius = team_robot_radius_px(map, geo);
  for (std::size_t r = 0; r < team.size(); ++r) {
    if (team[r].path.empty()) continue;
    const Point2 at = team[r].path.back();
    draw_text(cr, "robot " + std::to_string(r), geo.x_px(at.x_m) + radius + 4.0, geo.y_px(at.y_m) + radius + 12.0, 12.0,
              true, team_robot_color(r), 1.0, 3.5);
  }
}

}  // namespace foresight::render

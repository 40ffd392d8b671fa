#pragma once
// What a team episode adds to the belief overlay (`render --team-episode`):
// every robot's path up to the shown step in its own colour, its current
// search location as a ring of that colour, and the robot itself with its
// heading. The shared belief is the overlay's node colouring.
#include <string>
#include <vector>

#include "foresight/render/cairo_fwd.hpp"
#include "foresight/render/color.hpp"
#include "foresight/render/geometry.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::render {

struct TeamRobotTrack {
  std::vector<Point2> path;  // the robot's positions, step by step, up to the shown step (last: where it is)
  double heading_rad = 0.0;  // world frame, counter-clockwise from +x
  NodeId goal;               // its current search location; invalid: none
  std::string label;         // legend words, e.g. "robot 1: 12.5 m driven"
};

// Robot r's colour (kTeamRobotColors, cycled).
Rgb team_robot_color(std::size_t robot);

// The paths, under the node values.
void draw_team_paths(cairo_t* cr, const RenderGeometry& geo, const std::vector<TeamRobotTrack>& team);
// The search locations and the robots, over the node values.
void draw_team_robots(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo,
                      const std::vector<TeamRobotTrack>& team);
// "robot r" beside each robot, in its colour.
void draw_team_labels(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo,
                      const std::vector<TeamRobotTrack>& team);

}  // namespace foresight::render

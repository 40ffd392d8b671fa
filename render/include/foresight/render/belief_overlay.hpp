#pragma once
// A moment of a simulated search or following episode drawn over the map
// (`render --belief`, the dissertation's Fig. 20; `render --follow-episode`,
// Fig. 12/17): every node coloured by a value (the observability likelihood
// l_k of the last selection, a belief, a share of particles), the robot with
// its FOV cone, the person, the goal and the route being driven.
#include <string>
#include <vector>

#include "foresight/render/cairo_fwd.hpp"
#include "foresight/render/follow_overlay.hpp"
#include "foresight/render/geometry.hpp"
#include "foresight/render/team_overlay.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::render {

struct BeliefOverlay {
  std::vector<double> node_values;  // one per node, >= 0; NaN: no value (drawn as a hollow grey dot)
  std::string value_label;          // what the colours mean, for the legend
  std::string subtitle;             // one line under the title: method, episode, step
  Point2 robot;
  double robot_heading_rad = 0.0;  // world frame, counter-clockwise from +x
  bool robot_rotating = false;     // draw the 360° range instead of the cone
  Point2 person;
  NodeId goal;                    // invalid: none
  std::vector<NodeId> route;      // the plan being driven, robot's node first
  std::vector<NodeId> rotate_at;  // intermediate 360° observations of the plan
  FollowTrail trail;              // a following episode's; empty for a search
  // A team episode's robots (render --team-episode); non-empty: drawn
  // instead of `robot`, its view, `goal` and `route`.
  std::vector<TeamRobotTrack> team;
  // Legend wording; empty: the search wording ("selected goal", "planned route", ...).
  std::string goal_label, route_label, rotate_label;
};

// The scale's top: the largest finite value (0 when there is none).
double largest_value(const BeliefOverlay& b);

// Everything but the labels: the robot's view, the trail, the route, the
// value dots (larger values on top), the plan's observations, goal, person, robot.
void draw_belief(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const BeliefOverlay& b,
                 double value_max);

// Destination names, "goal K", "robot", "person".
void draw_belief_labels(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const BeliefOverlay& b);

}  // namespace foresight::render

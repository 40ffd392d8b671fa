#pragma once
// Debug pictures of a compiled map with Cairo: occupancy grid, free-space
// outline, graph (edges coloured by passability, nodes by kind, destinations
// named) and, for one focus node K, its visibility polygon, O_k, a FOV cone
// along its first edge and the FOV set; or a belief overlay (nodes coloured
// by a value, robot, person, goal). PNG or SVG, chosen by the extension.
#include <optional>
#include <string>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/edge_route.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/search/search_episode.hpp"
#include "foresight/runtime/search/search_selector.hpp"

namespace foresight {

// A moment of a simulated search drawn over the map (render --belief, like
// the dissertation's Fig. 20): every node coloured by a value (the
// observability likelihood l_k of the last selection, or a belief), the
// robot with its FOV cone, the person, the selected goal and its route.
struct BeliefOverlay {
  std::vector<double> node_values;  // one per node, >= 0; NaN: no value (drawn as a hollow grey dot)
  std::string value_label;          // what the colours mean, for the legend
  std::string subtitle;             // one line under the title: method, episode, step
  Point2 robot;
  double robot_heading_rad = 0.0;   // world frame, counter-clockwise from +x
  bool robot_rotating = false;      // draw the 360° range instead of the cone
  Point2 person;
  NodeId goal;                      // invalid: none
  std::vector<NodeId> route;        // the plan being driven, robot's node first
  std::vector<NodeId> rotate_at;    // intermediate 360° observations of the plan
  std::vector<Point2> person_path;  // the person's walk (a following episode); empty: not drawn
  std::vector<Point2> lost_at;       // where the person was last seen before a loss (a cross)
  std::vector<Point2> seen_again_at; // where they were detected again after it (a ring)
  // Legend wording; empty: the search wording ("selected goal", "planned route", ...).
  std::string goal_label, route_label, rotate_label;
};

// A robot route drawn over the map (`foresight route -o`, `render --route`):
// the path and the footprint at poses along it.
struct RouteOverlay {
  std::vector<Waypoint> waypoints;  // at least 2
  double length_m = 0.0;
};

struct RenderOptions {
  double scale_px_per_m = 0.0;  // 0: automatic (longer side ~1600 px, at least 4 px per cell)
  NodeId focus;                 // invalid: no focus node
  bool labels = true;           // node ids and destination names
  std::string title;            // first words of the title line, e.g. the map's file name
  std::optional<BeliefOverlay> belief;  // not together with `focus`
  std::optional<RouteOverlay> route;    // footprint from map.parameters.robot
};

enum class ImageFormat { kPng, kSvg };

// Where the map lands in the picture: world (x_m, y_m) -> pixel (x_px, y_px),
// y pointing down in the picture and up in the world.
struct RenderGeometry {
  double scale_px_per_m = 0.0;
  double map_left_px = 0.0;  // pixel x of the grid's left edge (world origin_x_m)
  double map_top_px = 0.0;   // pixel y of the grid's top edge (world origin_y_m + height_m)
  int width_px = 0;
  int height_px = 0;
  double origin_x_m = 0.0;
  double top_y_m = 0.0;  // world y of the grid's top edge
  double x_px(double x_m) const { return map_left_px + (x_m - origin_x_m) * scale_px_per_m; }
  double y_px(double y_m) const { return map_top_px + (top_y_m - y_m) * scale_px_per_m; }
};

// Colour of a value in [0, 1] on the overlay's sequential scale (light
// yellow -> orange -> dark red), as r, g, b in [0, 1]; clamped.
struct ScaleColor {
  double r = 0.0, g = 0.0, b = 0.0;
};
ScaleColor belief_scale_color(double fraction);

// Largest picture side accepted (Cairo's image surfaces stop at 32767).
constexpr int kMaxImageSidePx = 30000;

// px/m that makes the longer side of the map ~1600 px, at least 4 px per cell,
// and never more than kMaxImageSidePx.
double default_scale_px_per_m(const OccupancyGrid& grid);

// The layout render_map() uses. Throws std::invalid_argument for an empty grid,
// a non-positive scale, a picture larger than kMaxImageSidePx, a focus node
// out of range, or a belief overlay with the wrong number of values, a
// goal/route node out of range or together with a focus node.
RenderGeometry render_geometry(const CompiledMap& map, const RenderOptions& options);

// The encoded picture (PNG or SVG bytes). Throws like render_geometry().
std::string render_map_bytes(const CompiledMap& map, const RenderOptions& options, ImageFormat format);

// Format from the extension of `path` (.png / .svg, any case), or throws
// std::invalid_argument.
ImageFormat image_format_for(const std::string& path);

// Renders and writes `path` atomically (write_file_atomically); throws
// std::invalid_argument for bad options, ArtifactError(kCannotWrite) when the
// file cannot be written (no partial file is left).
void render_map(const CompiledMap& map, const RenderOptions& options, const std::string& path);

// ---------------------------------------------------------------- render --belief

// What the nodes of a belief picture show.
enum class BeliefValue {
  kLikelihood,  // l_k of the last selection (Eq. 34 limited, Eq. 36 full): what the selector maximised
  kPredicted,   // Bel_{t+J}: the belief predicted for the selected goal's arrival time index
  kCurrent,     // the belief at the shown step
};

struct EpisodeSnapshotOptions {
  search::SelectorKind method = search::SelectorKind::kFull;  // kLimited or kFull
  std::uint64_t seed = 1;     // master seed, as `find-bench --seed`
  std::uint64_t episode = 0;  // episode index k: the world of sim::episode_seed(seed, k)
  std::int64_t step = 0;      // the step to show (>= 0)
  BeliefValue value = BeliefValue::kLikelihood;
  search::EpisodeOptions episode_options;  // max_time_s is set from `step`
};

struct EpisodeSnapshot {
  BeliefOverlay overlay;
  std::int64_t shown_step = 0;      // `step`, or the step the person was found at if earlier
  bool found = false;               // the person was detected at shown_step
  std::int64_t selection_step = 0;  // the step whose plan is being driven (selected with the belief of step - 1)
  NodeId selection_robot_node;      // n_r of that selection
  bool after_switch = false;        // that plan came from greedy (after the time limit)
  bool selection_matches = true;    // recomputed argmax l_k == the episode's goal
  double goal_score = 0.0;          // l_k of the goal
};

// Runs the episode (with a trace) up to `step` and rebuilds the last
// selection: the last step s <= step whose goal differs from step s-1's
// (limited and full never re-select the node they stand on, so every
// selection changes the goal); n_r = the previous goal (the robot's start
// node for the first selection), belief = that of step s-1; the l_k are
// search::score_candidates of that context. Before the first selection
// (step 0) the selection the robot is about to make is shown.
// Throws std::invalid_argument for another method, a negative step, or a map
// and HMM that do not match.
EpisodeSnapshot episode_snapshot(const CompiledMap& map, const search::PersonHmm& hmm, const EpisodeSnapshotOptions& options);

}  // namespace foresight

#pragma once
// One SE(2) route for the robot's body with OMPL: RRTConnect inside a
// corridor around a guide polyline, validity from FootprintChecker, then
// OMPL's PathSimplifier (vertex reduction, shortcutting, B-spline smoothing).
//
// Deterministic for a seed: every random number OMPL draws here comes from
// RNGs we re-seed per query (RNG::setLocalSeed on our state sampler and on
// the simplifier), so results do not depend on the process-global seed,
// on what was planned before, or on other threads planning at the same time.
// The budget is a number of RRTConnect iterations (deterministic); a wall
// clock cap only guards against hangs and is reported when it fires.
// No OMPL type appears in this header.
#include <cstdint>
#include <vector>

#include "foresight/planning/routes/footprint_checker.hpp"
#include "foresight/runtime/core/edge_route.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight {

struct Se2PlanOptions {
  int max_iterations = 3000;           // RRTConnect iterations before giving up
  double time_cap_s = 2.0;             // safety net only (never hangs); see time_capped
  double corridor_half_width_m = 1.0;  // the body's origin stays this close to the guide
  double range_m = 0.0;                // RRTConnect step; 0: max(0.5 m, corridor half width)
  bool simplify = true;                // PathSimplifier: reduceVertices + shortcutPath
  bool smooth = true;                  // and smoothBSpline
};

struct Se2Problem {
  std::vector<Waypoint> starts;  // candidate start poses (any one may be used)
  std::vector<Waypoint> goals;   // candidate goal poses
  std::vector<Point2> guide;     // polyline the corridor follows (>= 1 point)
};

enum class Se2Status { kSolved, kNoValidStart, kNoValidGoal, kNoRoute };

struct Se2Result {
  Se2Status status = Se2Status::kNoRoute;
  std::vector<Waypoint> waypoints;  // first = a start pose, last = a goal pose
  double length_m = 0.0;            // (x, y) length
  int iterations = 0;               // RRTConnect iterations used (0: the direct motion was free)
  bool time_capped = false;         // the wall-clock cap ended planning (result may vary between runs)
};

// Distance travelled by any point of the body between two poses is at most
// the (x, y) distance plus reach * |yaw change|; the planner checks motions
// with steps of `motion_step_m(checker)` of that bound and grows the body by
// half a step, so the continuous motion between checked poses is free.
double motion_step_m(const OccupancyGrid& grid);

Se2Result plan_se2(const FootprintChecker& checker, const Se2Problem& problem, std::uint64_t seed,
                   const Se2PlanOptions& options = {});

// Poses at `p` with `count` evenly spaced yaws, starting at `preferred_yaw_rad`
// and alternating around it (preferred, +1, -1, +2, ... steps), keeping the
// collision-free ones.
std::vector<Waypoint> free_headings(const FootprintChecker& checker, Point2 p, double preferred_yaw_rad, int count);

// A checker for planning: the body grown by half a motion step.
FootprintChecker planning_checker(const ClearanceField& field, const RobotFootprint& footprint);

}  // namespace foresight

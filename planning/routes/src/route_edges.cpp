#include "foresight/planning/routes/route_edges.hpp"

#include <cmath>

#include "foresight/planning/routes/footprint_checker.hpp"
#include "foresight/runtime/core/parallel_for_indexed.hpp"
#include "foresight/runtime/core/robot_footprint.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight {
namespace {

std::vector<Point2> guide_of(const std::vector<GraphNode>& nodes, const GraphEdge& e) {
  if (e.path.size() >= 2) return e.path;
  return {nodes[e.u.index()].position, nodes[e.v.index()].position};
}

}  // namespace

std::vector<EdgeRoute> route_edges(const ClearanceField& field, const std::vector<GraphNode>& nodes,
                                   std::vector<GraphEdge>& edges, const RobotParameters& robot,
                                   const EdgeRoutingOptions& options, ProgressSink& progress,
                                   EdgeRoutingReport* report) {
  EdgeRoutingReport local;
  if (!report) report = &local;
  *report = {};
  std::vector<EdgeRoute> routes(edges.size());
  const RobotFootprint footprint = RobotFootprint::from_parameters(robot);
  // The edge's path (the straight segment for hand-built edges), each pose
  // facing along the segment it starts, the last along the one it ends.
  auto along_path = [&](const GraphEdge& e) {
    const std::vector<Point2> path = guide_of(nodes, e);
    EdgeRoute r;
    for (std::size_t k = 0; k < path.size(); ++k) {
      const Point2 a = path[k == 0 ? 0 : (k + 1 < path.size() ? k : k - 1)];
      const Point2 b = path[k + 1 < path.size() ? k + 1 : k];
      r.waypoints.push_back({path[k].x_m, path[k].y_m, std::atan2(b.y_m - a.y_m, b.x_m - a.x_m)});
      if (k > 0) r.length_m += distance_m(path[k - 1], path[k]);
    }
    return r;
  };
  if (footprint.is_circle()) {
    for (std::size_t i = 0; i < edges.size(); ++i) {
      if (edges[i].robot_passable) {
        routes[i] = along_path(edges[i]);
        ++report->straight;
      } else {
        ++report->impassable;
      }
    }
    return routes;
  }

  const FootprintChecker checker = planning_checker(field, footprint);
  std::vector<Se2Result> results(edges.size());
  SharedProgress shared(progress, "edge routes", edges.size());  // the caller reports the stage's start
  parallel_for_indexed(
      options.threads, edges.size(),
      [&](std::size_t i) {
        const GraphEdge& e = edges[i];
        const std::vector<Point2> guide = guide_of(nodes, e);
        const Point2 a = guide.front(), a1 = guide[1], b0 = guide[guide.size() - 2], b = guide.back();
        Se2Problem problem;
        problem.starts = free_headings(checker, a, std::atan2(a1.y_m - a.y_m, a1.x_m - a.x_m), options.headings);
        problem.goals = free_headings(checker, b, std::atan2(b.y_m - b0.y_m, b.x_m - b0.x_m), options.headings);
        problem.guide = guide;
        Se2PlanOptions planning = options.planning;
        planning.smooth = false;  // keep stored routes short; `foresight route` smooths the whole route
        results[i] = plan_se2(checker, problem, sim::derive_seed(options.seed, i), planning);
      },
      &shared);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    GraphEdge& e = edges[i];
    Se2Result& r = results[i];
    if (r.time_capped) ++report->time_capped;
    e.robot_passable = r.status == Se2Status::kSolved;
    if (e.robot_passable) {
      routes[i].waypoints = std::move(r.waypoints);
      routes[i].length_m = r.length_m;
      ++(r.iterations == 0 ? report->straight : report->planned);
    } else {
      ++report->impassable;
      // A disc as wide as the body's narrowest extent would have passed.
      routes[i].footprint_blocked = e.clearance_m >= footprint.inscribed_radius_m();
      if (routes[i].footprint_blocked) ++report->footprint_blocked;
    }
  }
  return routes;
}

}  // namespace foresight

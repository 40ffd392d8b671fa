#include "foresight/planning/route_edges.hpp"

#include <atomic>
#include <cmath>
#include <mutex>

#include "foresight/planning/footprint_checker.hpp"
#include "foresight/planning/thread_pool.hpp"
#include "foresight/runtime/robot_footprint.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight {

std::vector<EdgeRoute> route_edges(const ClearanceField& field, const std::vector<GraphNode>& nodes,
                                   std::vector<GraphEdge>& edges, const RobotParameters& robot,
                                   const EdgeRoutingOptions& options, ProgressSink& progress,
                                   EdgeRoutingReport* report) {
  EdgeRoutingReport local;
  if (!report) report = &local;
  *report = {};
  std::vector<EdgeRoute> routes(edges.size());
  const RobotFootprint footprint = RobotFootprint::from_parameters(robot);
  auto straight = [&](const GraphEdge& e) {
    const Point2 a = nodes[e.u.index()].position, b = nodes[e.v.index()].position;
    const double yaw = std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
    EdgeRoute r;
    r.waypoints = {{a.x_m, a.y_m, yaw}, {b.x_m, b.y_m, yaw}};
    r.length_m = distance_m(a, b);
    return r;
  };
  if (footprint.is_circle()) {
    for (std::size_t i = 0; i < edges.size(); ++i) {
      if (edges[i].robot_passable) {
        routes[i] = straight(edges[i]);
        ++report->straight;
      } else {
        ++report->impassable;
      }
    }
    return routes;
  }

  const FootprintChecker checker = planning_checker(field, footprint);
  std::vector<Se2Result> results(edges.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex progress_mutex;
  run_on_threads(options.threads, [&] {
    for (std::size_t i = next++; i < edges.size(); i = next++) {
      const GraphEdge& e = edges[i];
      const Point2 a = nodes[e.u.index()].position, b = nodes[e.v.index()].position;
      const double yaw = std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
      Se2Problem problem;
      problem.starts = free_headings(checker, a, yaw, options.headings);
      problem.goals = free_headings(checker, b, yaw, options.headings);
      problem.guide = {a, b};
      Se2PlanOptions planning = options.planning;
      planning.smooth = false;  // keep stored routes short; `foresight route` smooths the whole route
      results[i] = plan_se2(checker, problem, sim::derive_seed(options.seed, i), planning);
      const std::size_t finished = ++done;
      if (finished % 16 == 0 && finished < edges.size()) {  // the caller reports the stage's start and end
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress.report("edge routes", static_cast<double>(finished) / static_cast<double>(edges.size()));
      }
    }
  });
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

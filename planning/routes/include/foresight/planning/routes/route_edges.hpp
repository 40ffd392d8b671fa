#pragma once
// Robot passability and routes for every graph edge (compile time).
// Circle robots keep the graph builder's test (edge.robot_passable: the
// edge's path stays on cells where the robot fits) and drive the edge's path
// as their route. For a polygon footprint an edge is robot-passable iff OMPL
// (plan_se2) finds a collision-free route between its end nodes, any heading
// at either end, inside a corridor around the edge's path within the
// iteration budget.
#include <cstdint>
#include <vector>

#include "foresight/planning/routes/se2_planner.hpp"
#include "foresight/runtime/core/agent_parameters.hpp"
#include "foresight/runtime/core/clearance_field.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/edge_route.hpp"
#include "foresight/runtime/core/progress.hpp"

namespace foresight {

struct EdgeRoutingOptions {
  Se2PlanOptions planning = [] {
    Se2PlanOptions o;
    o.max_iterations = 20000;
    o.time_cap_s = 2.0;
    o.corridor_half_width_m = 0.75;
    return o;
  }();
  int headings = 16;       // candidate yaws at each end node
  std::uint64_t seed = 1;  // edge e plans with sim::derive_seed(seed, e)
  int threads = 2;         // the result does not depend on it
};

struct EdgeRoutingReport {
  std::size_t straight = 0;           // passable along the edge's own path
  std::size_t planned = 0;            // passable with an OMPL route
  std::size_t footprint_blocked = 0;  // wide enough for the inscribed circle, no route for the polygon
  std::size_t impassable = 0;         // all impassable edges (including footprint_blocked)
  std::size_t time_capped = 0;        // edges whose planning hit the wall-clock cap
};

// One route per edge. For polygon footprints also sets edges[i].robot_passable.
std::vector<EdgeRoute> route_edges(const ClearanceField& field, const std::vector<GraphNode>& nodes,
                                   std::vector<GraphEdge>& edges, const RobotParameters& robot,
                                   const EdgeRoutingOptions& options, ProgressSink& progress,
                                   EdgeRoutingReport* report = nullptr);

}  // namespace foresight

#pragma once
// `foresight route`: an executable, smoothed SE(2) route for the robot's
// footprint between a start pose and a goal (node or point). The shortest
// graph path over robot-passable edges (robot_route) is the guide; OMPL
// (plan_se2) plans the metric route inside a corridor around it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "foresight/planning/routes/footprint_checker.hpp"
#include "foresight/planning/routes/se2_planner.hpp"
#include "foresight/runtime/core/clearance_field.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight {

struct RouteQuery {
  Point2 start;
  std::optional<double> start_yaw_rad;  // none: any heading
  std::optional<NodeId> goal_node;      // set: the goal is this node's position
  Point2 goal;                          // used when goal_node is not set
  std::uint64_t seed = 1;
  Se2PlanOptions planning = [] {
    Se2PlanOptions o;
    o.max_iterations = 100000;
    o.time_cap_s = 5.0;
    o.corridor_half_width_m = 1.0;
    return o;
  }();
  int headings = 16;  // candidate yaws where the heading is free
};

enum class RouteQueryStatus {
  kFound,
  kBadInput,  // start/goal outside the map or not in free space, start pose collides, unknown node
  kNoRoute,   // no graph path, no heading fits at the goal, or OMPL found none within the budget
};

struct RouteQueryResult {
  RouteQueryStatus status = RouteQueryStatus::kNoRoute;
  std::string message;              // one line for kBadInput / kNoRoute
  std::vector<Waypoint> waypoints;  // start pose first, goal last
  double length_m = 0.0;            // (x, y) length of the waypoints
  std::vector<NodeId> guide_nodes;  // the graph path used as the guide
  double guide_length_m = 0.0;      // start -> guide nodes (along their edges' paths) -> goal
  double straight_length_m = 0.0;   // |goal - start|
  int iterations = 0;
  bool time_capped = false;
};

// Builds the clearance field and footprint checker once; plan() is const
// and thread-safe. `map` must outlive the planner.
class RoutePlanner {
 public:
  explicit RoutePlanner(const CompiledMap& map);
  RouteQueryResult plan(const RouteQuery& query) const;
  const FootprintChecker& checker() const { return checker_; }

 private:
  const CompiledMap* map_;
  ClearanceField field_;
  FootprintChecker checker_;
};

}  // namespace foresight

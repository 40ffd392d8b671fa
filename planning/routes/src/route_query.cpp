#include "foresight/planning/routes/route_query.hpp"

#include <cmath>
#include <cstdio>

#include "foresight/runtime/core/edge_path.hpp"
#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/core/robot_footprint.hpp"

namespace foresight {
namespace {

std::string format_point(Point2 p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f)", p.x_m, p.y_m);
  return buf;
}

// Empty when the point is fine, else why not.
std::string free_point_problem(const OccupancyGrid& grid, Point2 p) {
  const CellCoord c = grid.cell_of(p);
  if (!grid.in_bounds(c.x, c.y)) return format_point(p) + " is outside the map";
  if (grid.at(c.x, c.y) == CellState::kOccupied) return format_point(p) + " is inside a wall";
  if (grid.at(c.x, c.y) == CellState::kUnknown) return format_point(p) + " is in unknown space";
  return "";
}

}  // namespace

RoutePlanner::RoutePlanner(const CompiledMap& map)
    : map_(&map),
      field_(map.grid),
      checker_(planning_checker(field_, RobotFootprint::from_parameters(map.parameters.robot))) {}

RouteQueryResult RoutePlanner::plan(const RouteQuery& query) const {
  const CompiledMap& map = *map_;
  RouteQueryResult result;
  auto fail = [&](RouteQueryStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    return result;
  };
  if (query.goal_node && (!query.goal_node->valid() || query.goal_node->index() >= map.node_count())) {
    return fail(RouteQueryStatus::kBadInput, "goal node " + std::to_string(query.goal_node->value) +
                                                 " out of range (0.." +
                                                 std::to_string(static_cast<long long>(map.node_count()) - 1) + ")");
  }
  const Point2 goal = query.goal_node ? map.nodes[query.goal_node->index()].position : query.goal;
  if (std::string p = free_point_problem(map.grid, query.start); !p.empty()) {
    return fail(RouteQueryStatus::kBadInput, "start " + p);
  }
  if (std::string p = free_point_problem(map.grid, goal); !p.empty()) {
    return fail(RouteQueryStatus::kBadInput, "goal " + p);
  }
  const NodeId from = map.node_at(query.start.x_m, query.start.y_m);
  const NodeId to = query.goal_node ? *query.goal_node : map.node_at(goal.x_m, goal.y_m);
  if (!from.valid())
    return fail(RouteQueryStatus::kNoRoute,
                "start " + format_point(query.start) + " is not reachable from any graph node");
  if (!to.valid())
    return fail(RouteQueryStatus::kNoRoute, "goal " + format_point(goal) + " is not reachable from any graph node");
  result.guide_nodes = robot_route(map, from, to);
  if (result.guide_nodes.empty()) {
    return fail(RouteQueryStatus::kNoRoute, "no robot-passable graph path from node " + std::to_string(from.value) +
                                                " to node " + std::to_string(to.value));
  }
  std::vector<Point2> guide{query.start};
  const std::vector<Point2> along_edges = node_route_polyline(map, result.guide_nodes, /*robot=*/true);
  guide.insert(guide.end(), along_edges.begin(), along_edges.end());
  guide.push_back(goal);
  for (std::size_t i = 1; i < guide.size(); ++i) result.guide_length_m += distance_m(guide[i - 1], guide[i]);
  result.straight_length_m = distance_m(query.start, goal);

  // Preferred headings: along the first and last guide segments that have a length.
  auto heading = [&](Point2 a, Point2 b) { return std::atan2(b.y_m - a.y_m, b.x_m - a.x_m); };
  double start_yaw = 0.0, goal_yaw = 0.0;
  for (std::size_t i = 1; i < guide.size(); ++i) {
    if (distance_m(guide[0], guide[i]) > 1e-6) {
      start_yaw = heading(guide[0], guide[i]);
      break;
    }
  }
  for (std::size_t i = guide.size() - 1; i-- > 0;) {
    if (distance_m(guide[i], guide.back()) > 1e-6) {
      goal_yaw = heading(guide[i], guide.back());
      break;
    }
  }
  Se2Problem problem;
  problem.guide = guide;
  if (query.start_yaw_rad) {
    const Waypoint s{query.start.x_m, query.start.y_m, *query.start_yaw_rad};
    if (!checker_.is_free(s)) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "%.3f", *query.start_yaw_rad);
      return fail(RouteQueryStatus::kBadInput, "start pose " + format_point(query.start) + " yaw " + buf +
                                                   " rad: the footprint overlaps a non-free cell");
    }
    problem.starts = {s};
  } else {
    problem.starts = free_headings(checker_, query.start, start_yaw, query.headings);
    if (problem.starts.empty()) {
      return fail(RouteQueryStatus::kBadInput,
                  "start " + format_point(query.start) + ": the footprint overlaps a non-free cell at every heading");
    }
  }
  problem.goals = free_headings(checker_, goal, goal_yaw, query.headings);
  if (problem.goals.empty()) {
    return fail(RouteQueryStatus::kNoRoute, "the footprint fits at the goal " + format_point(goal) + " at no heading");
  }
  const Se2Result planned = plan_se2(checker_, problem, query.seed, query.planning);
  result.iterations = planned.iterations;
  result.time_capped = planned.time_capped;
  if (planned.status != Se2Status::kSolved) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "OMPL found no collision-free route for the footprint within %d iterations%s",
                  query.planning.max_iterations, planned.time_capped ? " (time cap reached)" : "");
    return fail(RouteQueryStatus::kNoRoute, buf);
  }
  result.status = RouteQueryStatus::kFound;
  result.waypoints = planned.waypoints;
  result.length_m = planned.length_m;
  return result;
}

}  // namespace foresight

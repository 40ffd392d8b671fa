#pragma once
// Small synthetic occupancy grids for the footprint and route tests, and an
// independent collision check (dense points inside the body, each looked up
// in the grid) that shares no code with FootprintChecker.
#include <cmath>
#include <utility>
#include <vector>

#include "foresight/runtime/core/edge_route.hpp"
#include "foresight/runtime/core/math.hpp"
#include "foresight/runtime/core/occupancy_grid.hpp"
#include "foresight/runtime/core/robot_footprint.hpp"

namespace foresight::test {

// A grid of `w` x `h` metres at `res`, all occupied; carve() frees boxes.
inline OccupancyGrid solid_grid(double w_m, double h_m, double res_m) {
  OccupancyGrid g;
  g.resolution_m = res_m;
  g.width_cells = static_cast<int>(std::lround(w_m / res_m));
  g.height_cells = static_cast<int>(std::lround(h_m / res_m));
  g.cells.assign(static_cast<std::size_t>(g.width_cells) * g.height_cells, CellState::kOccupied);
  return g;
}

// Frees every cell whose centre lies in [x0, x1] x [y0, y1].
inline void carve(OccupancyGrid& g, double x0, double y0, double x1, double y1) {
  for (int y = 0; y < g.height_cells; ++y) {
    for (int x = 0; x < g.width_cells; ++x) {
      const double cx = g.cell_center_x_m(x), cy = g.cell_center_y_m(y);
      if (cx >= x0 && cx <= x1 && cy >= y0 && cy <= y1) g.cells[g.index(x, y)] = CellState::kFree;
    }
  }
}

// Two 3 m rooms joined by a wall with a 0.6 m door at y in [1.2, 1.8].
inline OccupancyGrid door_map(double res_m = 0.05) {
  OccupancyGrid g = solid_grid(6.6, 3.0, res_m);
  carve(g, 0.1, 0.1, 3.1, 2.9);
  carve(g, 3.5, 0.1, 6.5, 2.9);
  carve(g, 3.0, 1.2, 3.6, 1.8);
  return g;
}

// Two 0.6 m corridors meeting at a right angle: x in [0.2, 4.0] at
// y in [0.2, 0.8], then y in [0.2, 4.0] at x in [3.4, 4.0].
inline OccupancyGrid corner_map(double res_m = 0.05) {
  OccupancyGrid g = solid_grid(4.2, 4.2, res_m);
  carve(g, 0.2, 0.2, 4.0, 0.8);
  carve(g, 3.4, 0.2, 4.0, 4.0);
  return g;
}

// An open 12 x 8 m hall with a 2 x 2 m pillar in the middle.
inline OccupancyGrid open_map(double res_m = 0.05) {
  OccupancyGrid g = solid_grid(12.0, 8.0, res_m);
  carve(g, 0.1, 0.1, 11.9, 7.9);
  for (int y = 0; y < g.height_cells; ++y) {
    for (int x = 0; x < g.width_cells; ++x) {
      const double cx = g.cell_center_x_m(x), cy = g.cell_center_y_m(y);
      if (cx >= 5.0 && cx <= 7.0 && cy >= 3.0 && cy <= 5.0) g.cells[g.index(x, y)] = CellState::kOccupied;
    }
  }
  return g;
}

inline RobotFootprint cart_1_0_by_0_4() {
  return RobotFootprint::polygon({{0.5, 0.2}, {-0.5, 0.2}, {-0.5, -0.2}, {0.5, -0.2}}, 0.0);
}

// Points every `step_m` inside the placed body (and on its outline), each
// must fall in a free cell.
inline bool body_hits_grid(const OccupancyGrid& g, const RobotFootprint& f, const Waypoint& pose, double step_m) {
  auto blocked = [&](double x, double y) { return !g.is_free(g.world_to_cell_x(x), g.world_to_cell_y(y)); };
  if (f.is_circle()) {
    const double r = f.radius_m();
    for (double dy = -r; dy <= r; dy += step_m) {
      for (double dx = -r; dx <= r; dx += step_m) {
        if (dx * dx + dy * dy <= r * r && blocked(pose.x_m + dx, pose.y_m + dy)) return true;
      }
    }
    return false;
  }
  const std::vector<Point2> body = f.placed(pose);
  double x0 = body[0].x_m, x1 = x0, y0 = body[0].y_m, y1 = y0;
  for (const Point2& p : body) {
    x0 = std::min(x0, p.x_m);
    x1 = std::max(x1, p.x_m);
    y0 = std::min(y0, p.y_m);
    y1 = std::max(y1, p.y_m);
  }
  for (double y = y0; y <= y1; y += step_m) {
    for (double x = x0; x <= x1; x += step_m) {
      if (polygon_contains(body, {x, y}) && blocked(x, y)) return true;
    }
  }
  for (std::size_t i = 0; i < body.size(); ++i) {
    const Point2 a = body[i], b = body[(i + 1) % body.size()];
    const int n = static_cast<int>(std::ceil(distance_m(a, b) / step_m));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      if (blocked(a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m))) return true;
    }
  }
  return false;
}

// Samples the route every `step_m` of body motion (linear x, y; shortest
// turn) and checks each pose with body_hits_grid.
inline bool route_hits_grid(const OccupancyGrid& g, const RobotFootprint& f, const std::vector<Waypoint>& route,
                            double step_m) {
  const double reach = f.circumscribed_radius_m();
  for (std::size_t i = 0; i + 1 < route.size(); ++i) {
    const Waypoint a = route[i], b = route[i + 1];
    const double turn = angle_remainder_rad(b.yaw_rad - a.yaw_rad);
    const double motion = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) + reach * std::abs(turn);
    const int n = std::max(1, static_cast<int>(std::ceil(motion / step_m)));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      const Waypoint p{a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m), a.yaw_rad + t * turn};
      if (body_hits_grid(g, f, p, step_m)) return true;
    }
  }
  return false;
}

}  // namespace foresight::test

#include "foresight/planning/routes/distance_tables.hpp"
#include "foresight/planning/routes/route_edges.hpp"
#include "foresight/runtime/core/clearance_field.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/progress.hpp"

namespace foresight::test {

// A compiled map by hand: nodes, edges (clearance from the field, robot
// passability and routes from route_edges), nearest-node cell table,
// distance tables.
inline CompiledMap hand_compiled(const OccupancyGrid& grid, const std::vector<Point2>& nodes,
                                 const std::vector<std::pair<int, int>>& edges, const RobotParameters& robot) {
  CompiledMap m;
  m.grid = grid;
  m.parameters.robot = robot;
  const ClearanceField field(m.grid);
  for (const Point2& p : nodes) {
    GraphNode n;
    n.position = p;
    m.nodes.push_back(n);
  }
  for (const auto& [u, v] : edges) {
    GraphEdge e;
    e.u = NodeId(u);
    e.v = NodeId(v);
    const Point2 a = nodes[static_cast<std::size_t>(u)], b = nodes[static_cast<std::size_t>(v)];
    e.length_m = distance_m(a, b);
    e.clearance_m = field.segment_clearance_m(a, b, 5.0);
    e.robot_passable = e.clearance_m >= robot.radius_m;
    e.human_passable = true;
    m.edges.push_back(e);
  }
  NullProgress quiet;
  m.edge_routes = route_edges(field, m.nodes, m.edges, robot, EdgeRoutingOptions{}, quiet);
  m.cell_to_node.assign(grid.cell_count(), -1);
  for (int y = 0; y < grid.height_cells; ++y) {
    for (int x = 0; x < grid.width_cells; ++x) {
      if (!grid.is_free(x, y)) continue;
      const Point2 c{grid.cell_center_x_m(x), grid.cell_center_y_m(y)};
      int best = 0;
      for (std::size_t k = 1; k < nodes.size(); ++k) {
        if (distance_m(c, nodes[k]) < distance_m(c, nodes[static_cast<std::size_t>(best)])) best = static_cast<int>(k);
      }
      m.cell_to_node[grid.index(x, y)] = best;
    }
  }
  m.robot_distance_m = all_pairs_distances(m.nodes, m.edges, Traveller::kRobot);
  m.human_distance_m = all_pairs_distances(m.nodes, m.edges, Traveller::kHuman);
  return CompiledMap::from_parts(std::move(m));  // the rules every hand-built map meets
}

inline RobotParameters cart_robot() {
  RobotParameters r;
  r.footprint = {{0.5, 0.2}, {-0.5, 0.2}, {-0.5, -0.2}, {0.5, -0.2}};
  return r;
}

inline RobotParameters disc_robot(double radius_m) {
  RobotParameters r;
  r.radius_m = radius_m;
  return r;
}

}  // namespace foresight::test

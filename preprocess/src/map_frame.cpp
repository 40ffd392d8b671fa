#include "map_frame.hpp"

#include <cmath>

#include "foresight/runtime/core/math.hpp"

namespace foresight::detail {

Point2 grid_frame_position(const OccupancyGrid& world_grid, Point2 world) {
  if (!world_grid.rotated()) return world;
  constexpr double kPerMetre = 1e9;
  const Point2 p = world_grid.to_grid_frame(world);
  return {std::round(p.x_m * kPerMetre) / kPerMetre, std::round(p.y_m * kPerMetre) / kPerMetre};
}

Scenario scenario_in_grid_frame(const Scenario& scenario, const OccupancyGrid& world_grid) {
  Scenario framed = scenario;
  for (auto& d : framed.destinations) d.position = grid_frame_position(world_grid, d.position);
  for (auto& path : framed.paths) {
    for (auto& p : path.points) p = grid_frame_position(world_grid, p);
  }
  return framed;
}

void place_in_world(CompiledMap& map, const OccupancyGrid& world_grid) {
  const auto turn = [&](std::vector<Point2>& points) {
    for (auto& p : points) p = world_grid.to_world(p);
  };
  for (auto& node : map.nodes) node.position = world_grid.to_world(node.position);
  for (auto& edge : map.edges) turn(edge.path);
  for (auto& route : map.edge_routes) {
    for (auto& w : route.waypoints) {
      const Point2 p = world_grid.to_world({w.x_m, w.y_m});
      w = {p.x_m, p.y_m, wrap_angle_rad(w.yaw_rad + world_grid.origin_yaw_rad)};
    }
  }
  for (auto& polygon : map.visibility_polygons) turn(polygon);
  for (auto& ring : map.free_space_rings) turn(ring);
  for (auto& path : map.person.paths) turn(path.points);
  map.grid.origin_yaw_rad = world_grid.origin_yaw_rad;
}

}  // namespace foresight::detail

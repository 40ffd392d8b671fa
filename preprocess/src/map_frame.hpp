#pragma once
// Rotated maps (nav2's origin yaw): the compiler works in the grid's own
// frame, where the grid is axis-aligned, and turns its results into the world
// at the end. Private to preprocess/src.
#include "foresight/preprocess/scenario.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::detail {

// A world position in the grid frame of `world_grid`. When the grid is
// rotated the result is rounded to the nanometre: turning a point and back
// leaves about 1e-15 m of noise, enough to move a point on a cell boundary
// (a destination typed as 30.25 on a 0.25 m grid) into the next cell, so a
// rotated copy of a scenario would compile to another graph. Not rotated:
// the position itself, bit for bit.
Point2 grid_frame_position(const OccupancyGrid& world_grid, Point2 world);

// The scenario's positions (destinations, typical path points) in the grid
// frame of `world_grid` (grid_frame_position).
Scenario scenario_in_grid_frame(const Scenario& scenario, const OccupancyGrid& world_grid);

// Turns a map compiled in the grid frame into the world of `world_grid`:
// every position (nodes, edge paths, robot routes, visibility polygons,
// free-space rings, typical paths) goes through world_grid.to_world(), route
// headings turn by its yaw, and the grid takes its yaw. Lengths, distances
// and every node, edge and cell table stay as they are.
void place_in_world(CompiledMap& map, const OccupancyGrid& world_grid);

}  // namespace foresight::detail

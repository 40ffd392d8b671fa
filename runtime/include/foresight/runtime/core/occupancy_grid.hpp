#pragma once
// A 2D occupancy grid in the ROS map_server convention (REP-103): metres,
// x right, y up; cell (0, 0) is the lower-left cell and `origin_*_m` is the
// world position of its lower-left corner. Rows are stored bottom-up.
//
// The grid is axis-aligned in its own frame; nav2's origin yaw turns it
// about that corner in the world (docs/maps-and-scenarios.md, "Rotated
// maps"). Positions everywhere else (nodes, paths, observations) are world
// positions: cell_of() and cell_center() convert; to_grid_frame() gives the
// coordinates in which the per-axis helpers below hold. With yaw 0 the two
// frames are one and every conversion is the identity, bit for bit.
#include <cmath>
#include <cstdint>
#include <vector>

#include "foresight/runtime/core/point2.hpp"

namespace foresight {

enum class CellState : std::uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

// Column and row of a cell (may be out of bounds).
struct CellCoord {
  int x = 0;
  int y = 0;
};

struct OccupancyGrid {
  int width_cells = 0;
  int height_cells = 0;
  double resolution_m = 0.0;  // edge length of one square cell
  double origin_x_m = 0.0;    // world x of the lower-left corner of cell (0, 0)
  double origin_y_m = 0.0;
  double origin_yaw_rad = 0.0;   // counter-clockwise turn of the grid about (origin_x_m, origin_y_m)
  std::vector<CellState> cells;  // row-major, index = y * width + x, y = 0 at the bottom

  std::size_t cell_count() const { return cells.size(); }
  bool in_bounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_cells && y < height_cells; }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_cells) + static_cast<std::size_t>(x);
  }
  CellState at(int x, int y) const { return cells[index(x, y)]; }
  bool is_free(int x, int y) const { return in_bounds(x, y) && at(x, y) == CellState::kFree; }

  bool rotated() const { return origin_yaw_rad != 0.0; }
  // World point -> the grid's own frame (same origin corner, axes along the
  // columns and rows), and back.
  Point2 to_grid_frame(Point2 world) const { return rotated() ? turn(world, -origin_yaw_rad) : world; }
  Point2 to_world(Point2 grid_frame) const { return rotated() ? turn(grid_frame, origin_yaw_rad) : grid_frame; }
  // Cell containing a world point; may be out of bounds (check in_bounds).
  CellCoord cell_of(Point2 world) const {
    const Point2 g = to_grid_frame(world);
    return {world_to_cell_x(g.x_m), world_to_cell_y(g.y_m)};
  }
  // World position of a cell's centre.
  Point2 cell_center(int x, int y) const { return to_world({cell_center_x_m(x), cell_center_y_m(y)}); }

  // Per axis, in the grid's own frame (the world frame when not rotated).
  double cell_center_x_m(int x) const { return origin_x_m + (x + 0.5) * resolution_m; }
  double cell_center_y_m(int y) const { return origin_y_m + (y + 0.5) * resolution_m; }
  int world_to_cell_x(double x_m) const { return static_cast<int>(std::floor((x_m - origin_x_m) / resolution_m)); }
  int world_to_cell_y(double y_m) const { return static_cast<int>(std::floor((y_m - origin_y_m) / resolution_m)); }
  double width_m() const { return width_cells * resolution_m; }
  double height_m() const { return height_cells * resolution_m; }

 private:
  Point2 turn(Point2 p, double angle_rad) const {
    const double c = std::cos(angle_rad), s = std::sin(angle_rad);
    const double dx = p.x_m - origin_x_m, dy = p.y_m - origin_y_m;
    return {origin_x_m + c * dx - s * dy, origin_y_m + s * dx + c * dy};
  }
};

}  // namespace foresight

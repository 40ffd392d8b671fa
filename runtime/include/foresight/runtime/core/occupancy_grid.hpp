#pragma once
// A 2D occupancy grid in the ROS map_server convention (REP-103): metres,
// x right, y up; cell (0, 0) is the lower-left cell and `origin_*_m` is the
// world position of its lower-left corner. Rows are stored bottom-up.
#include <cmath>
#include <cstdint>
#include <vector>

namespace foresight {

enum class CellState : std::uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

struct OccupancyGrid {
  int width_cells = 0;
  int height_cells = 0;
  double resolution_m = 0.0;  // edge length of one square cell
  double origin_x_m = 0.0;    // world x of the lower-left corner of cell (0, 0)
  double origin_y_m = 0.0;
  std::vector<CellState> cells;  // row-major, index = y * width + x, y = 0 at the bottom

  std::size_t cell_count() const { return cells.size(); }
  bool in_bounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_cells && y < height_cells; }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_cells) + static_cast<std::size_t>(x);
  }
  CellState at(int x, int y) const { return cells[index(x, y)]; }
  bool is_free(int x, int y) const { return in_bounds(x, y) && at(x, y) == CellState::kFree; }

  double cell_center_x_m(int x) const { return origin_x_m + (x + 0.5) * resolution_m; }
  double cell_center_y_m(int y) const { return origin_y_m + (y + 0.5) * resolution_m; }
  // Cell containing a world point; may be out of bounds (check in_bounds).
  int world_to_cell_x(double x_m) const { return static_cast<int>(std::floor((x_m - origin_x_m) / resolution_m)); }
  int world_to_cell_y(double y_m) const { return static_cast<int>(std::floor((y_m - origin_y_m) / resolution_m)); }
  double width_m() const { return width_cells * resolution_m; }
  double height_m() const { return height_cells * resolution_m; }
};

}  // namespace foresight

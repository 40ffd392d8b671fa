#pragma once
// Small occupancy grids for the chapter-4 tests: an empty room at the
// dissertation's 3 cm collision resolution unless told otherwise.
#include <cmath>
#include <cstddef>

#include "foresight/runtime/core/occupancy_grid.hpp"

namespace foresight::test {

inline OccupancyGrid free_room(double w_m, double h_m, double res_m = 0.03) {
  OccupancyGrid g;
  g.resolution_m = res_m;
  g.width_cells = static_cast<int>(std::lround(w_m / res_m));
  g.height_cells = static_cast<int>(std::lround(h_m / res_m));
  g.cells.assign(static_cast<std::size_t>(g.width_cells) * static_cast<std::size_t>(g.height_cells), CellState::kFree);
  return g;
}

}  // namespace foresight::test

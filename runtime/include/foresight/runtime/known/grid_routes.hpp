#pragma once
// Shortest robot paths on the chapter-4 grid, read off an all-pairs distance
// table (planning/known_grid_distances.hpp fills it with A*, Eq. 29's
// A*(x_r, x_h)); the robot itself never searches at run time.
#include <vector>

#include "foresight/runtime/known/grid_world.hpp"

namespace foresight::known {

struct GridDistances {
  int cell_count = 0;
  std::vector<double> metres;  // row-major cell_count^2; +inf where unreachable or not passable

  double at(int from, int to) const {
    return metres[static_cast<std::size_t>(from) * static_cast<std::size_t>(cell_count) + static_cast<std::size_t>(to)];
  }
};

// The first action of a shortest path from `from` to `to` (kStay when
// already there or when `to` is unreachable): the allowed action minimising
// length + distance(next, to), ties to the lower action index.
int shortest_path_action(const GridWorld& grid, const GridDistances& distances, int from, int to);

}  // namespace foresight::known

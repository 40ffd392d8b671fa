#include "foresight/preprocess/free_components.hpp"

#include <cmath>

namespace foresight {

std::vector<std::int32_t> label_4_connected(const OccupancyGrid& grid, const std::vector<char>& inside,
                                            std::int64_t min_cells, std::vector<std::int64_t>* kept_sizes,
                                            std::size_t* dropped, std::int64_t* dropped_cells) {
  const std::size_t n = grid.cell_count();
  std::vector<std::int32_t> label(n, -1);
  std::vector<std::int64_t> sizes;
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < n; ++start) {
    if (!inside[start] || label[start] >= 0) continue;
    const auto id = static_cast<std::int32_t>(sizes.size());
    std::int64_t size = 0;
    label[start] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      ++size;
      const int x = static_cast<int>(c % grid.width_cells), y = static_cast<int>(c / grid.width_cells);
      const int nx[4] = {x + 1, x - 1, x, x};
      const int ny[4] = {y, y, y + 1, y - 1};
      for (int k = 0; k < 4; ++k) {
        if (!grid.in_bounds(nx[k], ny[k])) continue;
        const std::size_t m = grid.index(nx[k], ny[k]);
        if (inside[m] && label[m] < 0) {
          label[m] = id;
          stack.push_back(m);
        }
      }
    }
    sizes.push_back(size);
  }
  // Keep the large components, renumbered densely in scan order.
  std::vector<std::int32_t> remap(sizes.size(), -1);
  std::int32_t next = 0;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    if (sizes[i] >= min_cells) {
      remap[i] = next++;
      if (kept_sizes) kept_sizes->push_back(sizes[i]);
    } else {
      if (dropped) ++*dropped;
      if (dropped_cells) *dropped_cells += sizes[i];
    }
  }
  for (auto& l : label) {
    if (l >= 0) l = remap[static_cast<std::size_t>(l)];
  }
  return label;
}

FreeComponents label_free_components(const OccupancyGrid& grid, double min_area_m2) {
  std::vector<char> free(grid.cell_count(), 0);
  for (std::size_t c = 0; c < free.size(); ++c) free[c] = grid.cells[c] == CellState::kFree;
  const double cell_area = grid.resolution_m * grid.resolution_m;
  // Sizes in cells compared with the area as before: size * cell_area >= min_area_m2.
  const auto min_cells = static_cast<std::int64_t>(std::ceil(min_area_m2 / cell_area - 1e-9));
  FreeComponents out;
  out.label = label_4_connected(grid, free, min_cells, &out.cell_count);
  return out;
}

}  // namespace foresight

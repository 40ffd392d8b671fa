#include "foresight/preprocess/free_components.hpp"

namespace foresight {

FreeComponents label_free_components(const OccupancyGrid& grid, double min_area_m2) {
  FreeComponents out;
  const std::size_t n = grid.cell_count();
  out.label.assign(n, -1);
  std::vector<std::int32_t> raw(n, -1);
  std::vector<std::size_t> stack;
  std::vector<std::int64_t> sizes;
  const double cell_area = grid.resolution_m * grid.resolution_m;
  for (std::size_t start = 0; start < n; ++start) {
    if (raw[start] >= 0 || grid.cells[start] != CellState::kFree) continue;
    const auto id = static_cast<std::int32_t>(sizes.size());
    std::int64_t size = 0;
    raw[start] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      ++size;
      const int x = static_cast<int>(c % grid.width_cells);
      const int y = static_cast<int>(c / grid.width_cells);
      const int nx[4] = {x + 1, x - 1, x, x};
      const int ny[4] = {y, y, y + 1, y - 1};
      for (int k = 0; k < 4; ++k) {
        if (!grid.is_free(nx[k], ny[k])) continue;
        const std::size_t m = grid.index(nx[k], ny[k]);
        if (raw[m] < 0) {
          raw[m] = id;
          stack.push_back(m);
        }
      }
    }
    sizes.push_back(size);
  }
  // Keep the large components, renumbered densely in scan order.
  std::vector<std::int32_t> remap(sizes.size(), -1);
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    if (sizes[i] * cell_area >= min_area_m2) {
      remap[i] = out.count();
      out.cell_count.push_back(sizes[i]);
    }
  }
  for (std::size_t c = 0; c < n; ++c) {
    if (raw[c] >= 0) out.label[c] = remap[raw[c]];
  }
  return out;
}

}  // namespace foresight

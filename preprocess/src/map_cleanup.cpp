#include "foresight/preprocess/map_cleanup.hpp"

#include <cmath>
#include <vector>

namespace foresight {

SpeckCleanup remove_specks(const OccupancyGrid& grid, double speck_area_m2) {
  SpeckCleanup out;
  out.skeleton_grid = grid;
  const double cell_area = grid.resolution_m * grid.resolution_m;
  if (!(speck_area_m2 > 0.0)) return out;
  const std::size_t n = grid.cell_count();
  std::vector<char> seen(n, 0);
  std::vector<std::size_t> stack, blob;
  for (std::size_t start = 0; start < n; ++start) {
    if (seen[start] || grid.cells[start] == CellState::kFree) continue;
    bool touches_border = false;
    blob.clear();
    seen[start] = 1;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      blob.push_back(c);
      const int x = static_cast<int>(c % grid.width_cells), y = static_cast<int>(c / grid.width_cells);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy) continue;
          if (!grid.in_bounds(x + dx, y + dy)) {
            touches_border = true;
            continue;
          }
          const std::size_t m = grid.index(x + dx, y + dy);
          if (seen[m] || grid.cells[m] == CellState::kFree) continue;
          seen[m] = 1;
          stack.push_back(m);
        }
      }
    }
    if (touches_border || static_cast<double>(blob.size()) * cell_area >= speck_area_m2) continue;
    ++out.specks;
    out.speck_cells += static_cast<std::int64_t>(blob.size());
    for (std::size_t c : blob) out.skeleton_grid.cells[c] = CellState::kFree;
  }
  return out;
}

UnknownCleanup apply_unknown_policy(OccupancyGrid& grid, const MapCleanupParameters& cleanup) {
  UnknownCleanup out;
  const double cell_area = grid.resolution_m * grid.resolution_m;
  if (cleanup.unknown_speck_area_m2 > 0.0) {
    const std::size_t n = grid.cell_count();
    std::vector<char> seen(n, 0);
    std::vector<std::size_t> blob;
    for (std::size_t start = 0; start < n; ++start) {
      if (seen[start] || grid.cells[start] != CellState::kUnknown) continue;
      bool enclosed = true;  // by free cells only, inside the map
      blob.assign(1, start);
      seen[start] = 1;
      for (std::size_t i = 0; i < blob.size(); ++i) {
        const int x = static_cast<int>(blob[i] % grid.width_cells), y = static_cast<int>(blob[i] / grid.width_cells);
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            if (!dx && !dy) continue;
            if (!grid.in_bounds(x + dx, y + dy)) {
              enclosed = false;
              continue;
            }
            const std::size_t m = grid.index(x + dx, y + dy);
            if (grid.cells[m] == CellState::kOccupied) enclosed = false;
            if (grid.cells[m] == CellState::kUnknown && !seen[m]) {
              seen[m] = 1;
              blob.push_back(m);
            }
          }
        }
      }
      if (!enclosed || static_cast<double>(blob.size()) * cell_area >= cleanup.unknown_speck_area_m2) continue;
      ++out.specks;
      out.cells_made_free += static_cast<std::int64_t>(blob.size());
      for (std::size_t c : blob) grid.cells[c] = CellState::kFree;
    }
  }
  if (cleanup.unknown_is_free) {
    for (auto& c : grid.cells) {
      if (c == CellState::kUnknown) {
        c = CellState::kFree;
        ++out.cells_made_free;
      }
    }
  }
  return out;
}

}  // namespace foresight

#include "foresight/preprocess/map_cleanup.hpp"

#include <cmath>
#include <vector>

namespace foresight {
namespace {

// Visits every 8-connected blob of cells with member(state): the blob's
// cells, whether it touches the map border, and whether any cell around it
// (neither member nor outside the map) satisfies `breaks(state)`.
template <typename Member, typename Breaks, typename Visit>
void for_each_blob(const OccupancyGrid& grid, Member&& member, Breaks&& breaks, Visit&& visit) {
  const std::size_t n = grid.cell_count();
  std::vector<char> seen(n, 0);
  std::vector<std::size_t> blob;
  for (std::size_t start = 0; start < n; ++start) {
    if (seen[start] || !member(grid.cells[start])) continue;
    bool touches_border = false, broken = false;
    blob.assign(1, start);
    seen[start] = 1;
    for (std::size_t i = 0; i < blob.size(); ++i) {
      const int x = static_cast<int>(blob[i] % grid.width_cells), y = static_cast<int>(blob[i] / grid.width_cells);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy) continue;
          if (!grid.in_bounds(x + dx, y + dy)) {
            touches_border = true;
            continue;
          }
          const std::size_t m = grid.index(x + dx, y + dy);
          if (!member(grid.cells[m])) {
            broken = broken || breaks(grid.cells[m]);
            continue;
          }
          if (seen[m]) continue;
          seen[m] = 1;
          blob.push_back(m);
        }
      }
    }
    visit(blob, touches_border, broken);
  }
}

}  // namespace

SpeckCleanup remove_specks(const OccupancyGrid& grid, double speck_area_m2) {
  SpeckCleanup out;
  out.skeleton_grid = grid;
  if (!(speck_area_m2 > 0.0)) return out;
  const double cell_area = grid.resolution_m * grid.resolution_m;
  for_each_blob(
      grid, [](CellState s) { return s != CellState::kFree; }, [](CellState) { return false; },
      [&](const std::vector<std::size_t>& blob, bool touches_border, bool) {
        if (touches_border || static_cast<double>(blob.size()) * cell_area >= speck_area_m2) return;
        ++out.specks;
        out.speck_cells += static_cast<std::int64_t>(blob.size());
        for (std::size_t c : blob) out.skeleton_grid.cells[c] = CellState::kFree;
      });
  return out;
}

UnknownCleanup apply_unknown_policy(OccupancyGrid& grid, const MapCleanupParameters& cleanup) {
  UnknownCleanup out;
  const double cell_area = grid.resolution_m * grid.resolution_m;
  if (cleanup.unknown_speck_area_m2 > 0.0) {
    std::vector<std::size_t> filled;
    // Enclosed by free cells only (an occupied neighbour makes it part of a wall), inside the map.
    for_each_blob(
        grid, [](CellState s) { return s == CellState::kUnknown; },
        [](CellState s) { return s == CellState::kOccupied; },
        [&](const std::vector<std::size_t>& blob, bool touches_border, bool touches_occupied) {
          if (touches_border || touches_occupied ||
              static_cast<double>(blob.size()) * cell_area >= cleanup.unknown_speck_area_m2) {
            return;
          }
          ++out.specks;
          filled.insert(filled.end(), blob.begin(), blob.end());
        });
    out.cells_made_free += static_cast<std::int64_t>(filled.size());
    for (std::size_t c : filled) grid.cells[c] = CellState::kFree;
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

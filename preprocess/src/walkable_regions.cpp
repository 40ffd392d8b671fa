#include "foresight/preprocess/walkable_regions.hpp"

#include <cmath>

namespace foresight {
namespace {

// 4-connected components of the cells with `inside(c)`; components smaller
// than `min_cells` get -1. Labels are dense, in scan order of first cells.
std::vector<std::int32_t> label_components(const OccupancyGrid& grid, const std::vector<char>& inside,
                                           std::int64_t min_cells, std::vector<std::int64_t>* kept_sizes,
                                           std::size_t* dropped, std::int64_t* dropped_cells) {
  const std::size_t n = grid.cell_count();
  std::vector<std::int32_t> raw(n, -1);
  std::vector<std::int64_t> sizes;
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < n; ++start) {
    if (!inside[start] || raw[start] >= 0) continue;
    const auto id = static_cast<std::int32_t>(sizes.size());
    std::int64_t size = 0;
    raw[start] = id;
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
        if (inside[m] && raw[m] < 0) {
          raw[m] = id;
          stack.push_back(m);
        }
      }
    }
    sizes.push_back(size);
  }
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
  for (auto& label : raw) {
    if (label >= 0) label = remap[static_cast<std::size_t>(label)];
  }
  return raw;
}

}  // namespace

bool body_fits_cell(const ClearanceField& clearance, int x, int y, double radius_m) {
  const OccupancyGrid& g = clearance.grid();
  if (!g.is_free(x, y)) return false;
  // cell_clearance_m is (centre-to-centre distance - half a cell).
  return clearance.cell_clearance_m(x, y) + 0.5 * g.resolution_m >= radius_m - 1e-6;
}

bool robot_fits_cell(const ClearanceField& clearance, int x, int y, double radius_m) {
  return clearance.grid().is_free(x, y) && clearance.cell_clearance_m(x, y) >= radius_m - 1e-6;
}

WalkableRegions label_walkable_regions(const OccupancyGrid& grid, double human_radius_m, double robot_radius_m,
                                       double min_region_area_m2) {
  WalkableRegions out;
  const ClearanceField clearance(grid, /*border_is_obstacle=*/false);
  const std::size_t n = grid.cell_count();
  const double cell_area = grid.resolution_m * grid.resolution_m;
  const auto min_cells = static_cast<std::int64_t>(std::ceil(min_region_area_m2 / cell_area - 1e-9));
  std::vector<char> walkable(n, 0);
  for (int y = 0; y < grid.height_cells; ++y) {
    for (int x = 0; x < grid.width_cells; ++x) {
      if (!grid.is_free(x, y)) continue;
      const bool fits = body_fits_cell(clearance, x, y, human_radius_m);
      walkable[grid.index(x, y)] = fits;
      out.narrow_free_cells += fits ? 0 : 1;
    }
  }
  out.region = label_components(grid, walkable, min_cells, &out.region_cells, &out.dropped_regions,
                                &out.dropped_region_cells);
  // The robot is held to the exact clearance of the cell centre (to the
  // nearest non-free cell's square, the map border included).
  const ClearanceField exact(grid);
  std::vector<char> drivable(n, 0);
  for (int y = 0; y < grid.height_cells; ++y) {
    for (int x = 0; x < grid.width_cells; ++x) {
      const std::size_t c = grid.index(x, y);
      drivable[c] = out.region[c] >= 0 && robot_fits_cell(exact, x, y, robot_radius_m);
    }
  }
  std::vector<std::int64_t> robot_sizes;
  out.robot_region = label_components(grid, drivable, min_cells, &robot_sizes, nullptr, nullptr);
  out.robot_region_count = static_cast<std::int32_t>(robot_sizes.size());
  return out;
}

}  // namespace foresight

#include "foresight/preprocess/walkable_regions.hpp"

#include <cmath>

#include "foresight/preprocess/free_components.hpp"

namespace foresight {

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
  out.region =
      label_4_connected(grid, walkable, min_cells, &out.region_cells, &out.dropped_regions, &out.dropped_region_cells);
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
  out.robot_region = label_4_connected(grid, drivable, min_cells, &robot_sizes);
  out.robot_region_count = static_cast<std::int32_t>(robot_sizes.size());
  return out;
}

}  // namespace foresight

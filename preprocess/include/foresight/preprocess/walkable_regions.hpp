#pragma once
// Where a person fits, and where the robot does (docs/map-compiler.md,
// "Walkable regions"). A free cell is walkable when its centre lies at least
// the human radius from the centre of every non-free cell of the map (nav2's
// inflation convention: a body centred anywhere in the cell fits to within
// half a cell; the map border is no obstacle), a generous test so that no
// passage a person can use is lost to the grid. Walkable regions are the
// 4-connected sets of walkable cells; those smaller than
// cleanup.min_region_area_m2 are dropped (no nodes). The robot is held to
// the exact test: a cell is drivable when its centre is at least the robot's
// (inscribed) radius from every non-free cell's square, the map border
// included; robot regions are the 4-connected drivable cells of kept
// walkable regions, dropped below the same area.
#include <cstdint>
#include <vector>

#include "foresight/runtime/core/clearance_field.hpp"
#include "foresight/runtime/core/occupancy_grid.hpp"

namespace foresight {

// Does a person of `radius_m` centred in cell (x, y) fit, by the convention
// above? `clearance` built with border_is_obstacle = false.
bool body_fits_cell(const ClearanceField& clearance, int x, int y, double radius_m);

// Does the robot of `radius_m` fit at the centre of cell (x, y)? `clearance`
// built with border_is_obstacle = true.
bool robot_fits_cell(const ClearanceField& clearance, int x, int y, double radius_m);

struct WalkableRegions {
  std::vector<std::int32_t> region;        // per cell: kept walkable region id, -1 elsewhere
  std::vector<std::int64_t> region_cells;  // per kept region
  std::vector<std::int32_t> robot_region;  // per cell: kept robot region id, -1 elsewhere
  std::int32_t robot_region_count = 0;
  // Cleanup report: free cells where no person fits, and dropped pockets.
  std::int64_t narrow_free_cells = 0;
  std::size_t dropped_regions = 0;
  std::int64_t dropped_region_cells = 0;

  std::int32_t count() const { return static_cast<std::int32_t>(region_cells.size()); }
  bool walkable(std::size_t cell) const { return region[cell] >= 0; }
  bool drivable(std::size_t cell) const { return robot_region[cell] >= 0; }
};

WalkableRegions label_walkable_regions(const OccupancyGrid& grid, double human_radius_m, double robot_radius_m,
                                       double min_region_area_m2);

}  // namespace foresight

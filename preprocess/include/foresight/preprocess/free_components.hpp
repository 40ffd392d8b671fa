#pragma once
// 4-connected components of the free cells. Components smaller than a minimum
// area (sensor speckle, pockets no one fits in) are dropped.
#include <cstdint>
#include <vector>

#include "foresight/runtime/occupancy_grid.hpp"

namespace foresight {

struct FreeComponents {
  std::vector<std::int32_t> label;  // per cell: component id, -1 if not free or dropped
  std::vector<std::int64_t> cell_count;  // per kept component
  std::int32_t count() const { return static_cast<std::int32_t>(cell_count.size()); }
  bool kept(std::size_t cell) const { return label[cell] >= 0; }
};

FreeComponents label_free_components(const OccupancyGrid& grid, double min_area_m2);

}  // namespace foresight

#pragma once
// 4-connected components of the free cells. Components smaller than a minimum
// area (sensor speckle, pockets no one fits in) are dropped.
#include <cstdint>
#include <vector>

#include "foresight/runtime/core/occupancy_grid.hpp"

namespace foresight {

struct FreeComponents {
  std::vector<std::int32_t> label;       // per cell: component id, -1 if not free or dropped
  std::vector<std::int64_t> cell_count;  // per kept component
  std::int32_t count() const { return static_cast<std::int32_t>(cell_count.size()); }
  bool kept(std::size_t cell) const { return label[cell] >= 0; }
};

FreeComponents label_free_components(const OccupancyGrid& grid, double min_area_m2);

// The 4-connected components of the cells with inside[c] != 0, labelled
// densely in scan order of their first cells; those of fewer than
// `min_cells` cells get -1. Sizes of the kept ones go to `kept_sizes`, the
// number and cells of the dropped ones to `dropped` and `dropped_cells`
// (each may be null).
std::vector<std::int32_t> label_4_connected(const OccupancyGrid& grid, const std::vector<char>& inside,
                                            std::int64_t min_cells, std::vector<std::int64_t>* kept_sizes,
                                            std::size_t* dropped = nullptr, std::int64_t* dropped_cells = nullptr);

}  // namespace foresight

#pragma once
// Geodesic nearest-node partition of the free cells: a multi-source Dijkstra
// over 8-connected free cells (diagonal moves only when both side cells are
// free, so paths never squeeze between two walls touching at a corner).
#include <cstdint>
#include <vector>

#include "foresight/preprocess/free_components.hpp"
#include "foresight/runtime/occupancy_grid.hpp"

namespace foresight {

class GeodesicPartition {
 public:
  GeodesicPartition(const OccupancyGrid& grid, const FreeComponents& components);

  // Adds a source at `cell` labelled `node` and relaxes only cells it now reaches first.
  void add_source(std::size_t cell, std::int32_t node);

  const std::vector<std::int32_t>& nearest_node() const { return nearest_; }
  const std::vector<float>& distance_m() const { return distance_m_; }
  // The reachable cell farthest from every source, and its distance (-1 when none).
  std::size_t farthest_cell(double* distance_m) const;

 private:
  const OccupancyGrid* grid_;
  const FreeComponents* components_;
  std::vector<std::int32_t> nearest_;
  std::vector<float> distance_m_;
};

}  // namespace foresight

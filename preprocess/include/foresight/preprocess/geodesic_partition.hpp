#pragma once
// Geodesic nearest-node partition of a set of cells (a walkable region
// labelling: cells with label >= 0 are traversable): a multi-source Dijkstra
// over 8-connected cells, diagonal moves only when both side cells are
// traversable, so paths never squeeze between two walls touching at a
// corner. Each cell keeps its parent towards its node, so the shortest path
// from any cell back to its node can be read off.
#include <cstdint>
#include <utility>
#include <vector>

#include "foresight/runtime/core/occupancy_grid.hpp"

namespace foresight {

class GeodesicPartition {
 public:
  // `traversable[c] >= 0` for cells the partition covers; the labelling must
  // outlive the partition.
  GeodesicPartition(const OccupancyGrid& grid, const std::vector<std::int32_t>& traversable);

  // Adds a source at `cell` labelled `node` and relaxes only cells it now
  // reaches first (ties go to the smaller node id: the earlier one when
  // nodes are added in ascending order). `cell` must be traversable.
  void add_source(std::size_t cell, std::int32_t node);
  // Many sources at once, as one multi-source Dijkstra (ties go to the
  // smaller node id): the same partition as adding them one by one in
  // ascending node order, without flooding cells a later source takes back.
  void add_sources(const std::vector<std::pair<std::size_t, std::int32_t>>& cell_nodes);

  const std::vector<std::int32_t>& nearest_node() const { return nearest_; }
  const std::vector<float>& distance_m() const { return distance_m_; }
  // The next cell towards the cell's node (the source cell itself at the
  // source); meaningful only where nearest_node() >= 0.
  std::size_t parent(std::size_t cell) const { return static_cast<std::size_t>(parent_[cell]); }
  // Cells from `cell` back to its node's source cell, `cell` first.
  std::vector<std::size_t> path_to_source(std::size_t cell) const;
  // The traversable cell farthest from every source, and its distance (-1 when none).
  std::size_t farthest_cell(double* distance_m) const;
  bool traversable(std::size_t cell) const { return (*traversable_)[cell] >= 0; }

  // The partition extended to every other free cell of the grid: each gets
  // the node of the nearest partition cell, by a path that leaves the
  // traversable cells once and never re-enters them (so a cell at the foot
  // of a wall takes a node of the room it belongs to, not one behind the
  // wall). Free cells no such path reaches get -1.
  std::vector<std::int32_t> nearest_over_free_cells() const;

 private:
  const OccupancyGrid* grid_;
  const std::vector<std::int32_t>* traversable_;
  std::vector<std::int32_t> nearest_;
  std::vector<float> distance_m_;
  std::vector<std::int64_t> parent_;

  struct Item;
  template <typename Queue>
  void run(Queue& queue);
};

}  // namespace foresight

#pragma once
// Edge paths through free space (private to preprocess). Between two nodes
// whose geodesic partition cells touch, the shortest path inside the union
// of the two cells crosses their common boundary once: it is the tree path
// from the node to the crossing cell on each side, read off the partition's
// parents. String pulling then shortens the cell path into a polyline that
// stays on the cells of one labelling (walkable or drivable).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "foresight/preprocess/geodesic_partition.hpp"
#include "foresight/runtime/core/occupancy_grid.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight::detail {

struct BoundaryCrossing {
  std::int32_t a = -1, b = -1;         // nodes, a < b
  std::size_t cell_a = 0, cell_b = 0;  // 4-neighbours, cell_a in a's cell, cell_b in b's
  float length_m = 0.0f;               // geodesic length of the path through the crossing
};

// One crossing per pair of touching partition cells (the shortest), sorted by (a, b).
std::vector<BoundaryCrossing> boundary_crossings(const OccupancyGrid& grid, const GeodesicPartition& partition);

// The cells from a's source cell to b's through the crossing.
std::vector<std::size_t> crossing_cells(const GeodesicPartition& partition, const BoundaryCrossing& crossing);

// Shortest 8-connected cell path (diagonals only where both side cells are
// open) from `start` to `goal` over cells with open(cell); empty when none.
std::vector<std::size_t> shortest_cell_path(const OccupancyGrid& grid, std::size_t start, std::size_t goal,
                                            const std::function<bool(std::size_t)>& open);

// The polyline from `from` (inside cells.front()) through the centres of the
// inner cells to `to` (inside cells.back()), with every vertex dropped that
// the straight segment from the last kept vertex can skip while staying on
// cells labelled >= 0 in `labels` (and, when given, passing
// `shortcut_ok(a, b)`). Empty when the unshortened polyline itself leaves
// those cells.
std::vector<Point2> pull_string(const OccupancyGrid& grid, const std::vector<std::int32_t>& labels, Point2 from,
                                const std::vector<std::size_t>& cells, Point2 to,
                                const std::function<bool(Point2, Point2)>& shortcut_ok = nullptr);

// Does every segment of the polyline stay on cells labelled >= 0? False for
// an empty polyline.
bool polyline_on_cells(const OccupancyGrid& grid, const std::vector<std::int32_t>& labels,
                       const std::vector<Point2>& points);

// Length of a cell path (straight and diagonal steps).
double cell_path_length_m(const OccupancyGrid& grid, const std::vector<std::size_t>& cells);

}  // namespace foresight::detail

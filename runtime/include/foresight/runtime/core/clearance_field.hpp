#pragma once
// Clearance: distance from a free point to the nearest cell that is not free
// (occupied, unknown or outside the map). A robot of radius r fits where the
// clearance is at least r. Shared by the map compiler (edge clearance) and
// the route planner (footprint collision checks, planning/footprint_checker.hpp).
#include <vector>

#include "foresight/runtime/core/occupancy_grid.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight {

class ClearanceField {
 public:
  // Exact Euclidean distance transform (Felzenszwalb & Huttenlocher) of the
  // non-free cells; `cell_clearance_m` is measured from each cell's centre to
  // the nearest non-free cell's boundary.
  // `border_is_obstacle`: cells outside the map count as not free (the
  // default, for collision checks); false measures to the map's own non-free
  // cells only, as nav2's inflation does (walkable_regions.hpp).
  explicit ClearanceField(const OccupancyGrid& grid, bool border_is_obstacle = true);

  // 0 for cells that are not free. An upper bound of the exact distance from
  // the cell centre; the exact distance is at least this minus
  // kCentreSlackCells * resolution (the Euclidean transform runs between cell
  // centres, the nearest obstacle square can reach (sqrt 2 - 1) / 2 cell nearer).
  float cell_clearance_m(int x, int y) const { return clearance_m_[grid_->index(x, y)]; }
  static constexpr double kCentreSlackCells = 0.2072;
  const OccupancyGrid& grid() const { return *grid_; }
  // Exact distance from a world point to the nearest non-free cell square,
  // searched within `cap_m`; returns cap_m when nothing is nearer, 0 inside a
  // non-free cell.
  double point_clearance_m(Point2 p, double cap_m) const;
  // Smallest point clearance along the segment a-b (sampled every quarter cell).
  double segment_clearance_m(Point2 a, Point2 b, double cap_m) const;

 private:
  const OccupancyGrid* grid_;
  std::vector<float> clearance_m_;
};

}  // namespace foresight

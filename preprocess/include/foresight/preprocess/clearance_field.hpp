#pragma once
// Clearance: distance from a free point to the nearest cell that is not free
// (occupied, unknown or outside the map). A robot of radius r fits where the
// clearance is at least r.
#include <vector>

#include "foresight/runtime/compiled_map.hpp"
#include "foresight/runtime/occupancy_grid.hpp"

namespace foresight {

class ClearanceField {
 public:
  // Exact Euclidean distance transform (Felzenszwalb & Huttenlocher) of the
  // non-free cells; `cell_clearance_m` is measured from each cell's centre to
  // the nearest non-free cell's boundary.
  explicit ClearanceField(const OccupancyGrid& grid);

  float cell_clearance_m(int x, int y) const { return clearance_m_[grid_->index(x, y)]; }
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

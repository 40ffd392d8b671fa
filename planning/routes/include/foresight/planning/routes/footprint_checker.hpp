#pragma once
// Is the robot's body at a pose clear of every non-free cell? Checked
// against the occupancy grid at its own resolution (cells are squares), with
// the clearance field for the common cases: a pose whose nearest obstacle is
// beyond the circumscribed radius is free, one with an obstacle inside the
// inscribed disc is not; only poses in between look at the cells under the
// (inflated) polygon. Const methods are thread-safe.
#include <vector>

#include "foresight/runtime/core/clearance_field.hpp"
#include "foresight/runtime/core/edge_route.hpp"
#include "foresight/runtime/core/robot_footprint.hpp"

namespace foresight {

class FootprintChecker {
 public:
  // `extra_margin_m` grows the body further (the planner uses it to cover
  // the motion between two checked poses). `field` must outlive the checker.
  FootprintChecker(const ClearanceField& field, RobotFootprint footprint, double extra_margin_m = 0.0);

  // True when no non-free cell (occupied, unknown, outside the map) is within
  // the footprint's inflation + extra margin of the body at `pose` (world frame).
  bool is_free(const Waypoint& pose) const;
  // The world point's cell is free.
  bool point_is_free(Point2 p) const;

  const RobotFootprint& footprint() const { return footprint_; }
  const ClearanceField& field() const { return *field_; }
  double extra_margin_m() const { return extra_margin_m_; }
  // Largest distance from the origin to a point of the checked body.
  double reach_m() const { return footprint_.circumscribed_radius_m() + extra_margin_m_; }

 private:
  bool polygon_is_free(const Waypoint& grid_frame_pose) const;

  const ClearanceField* field_;
  RobotFootprint footprint_;
  double extra_margin_m_ = 0.0;
  double polygon_margin_m_ = 0.0;        // inflation + extra (polygon only)
  std::vector<unsigned char> boundary_;  // non-free cell with a free 8-neighbour
};

}  // namespace foresight

#pragma once
// The robot's own route along one graph edge, computed at compile time
// (planning/route_edges.hpp: the edge's path, or an OMPL SE(2) route
// for polygon footprints) and carried in the artifact so the robot needs no
// planner to drive an edge (waypoints.hpp).
#include <vector>

namespace foresight {

// A pose in the world frame: metres, yaw counter-clockwise from +x in radians.
struct Waypoint {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

struct EdgeRoute {
  // Collision-free poses from edge.u to edge.v (first at u's position, last
  // at v's); empty when the edge is not robot-passable. Between two poses the
  // robot moves linearly in x, y and turns the shorter way.
  std::vector<Waypoint> waypoints;
  double length_m = 0.0;  // sum of the (x, y) distances between consecutive waypoints
  // Wide enough for the footprint's inscribed circle, yet no collision-free
  // route was found for the polygon: impassable because of its shape.
  bool footprint_blocked = false;
};

}  // namespace foresight

#pragma once
// One chapter-4 environment ready for learning and evaluation: the robot's
// and the person's grid worlds over the map (0.6 m cells, 3 cm collision
// checks), the robot's all-pairs A* distances, the designated locations and
// the motion classes (start -> destination) the person walks.
//
// Motion classes (4.4.2): with a fixed start location (Fig. 7a: the location
// named `fixed_start`) the person walks from it to every other location;
// otherwise (Fig. 7b) between every ordered pair of locations.
#include <string>
#include <vector>

#include "foresight/runtime/core/occupancy_grid.hpp"
#include "foresight/runtime/core/point2.hpp"
#include "foresight/runtime/known/grid_routes.hpp"
#include "foresight/runtime/known/grid_world.hpp"

namespace foresight {

struct KnownLocation {
  std::string name;
  Point2 position;
};

struct KnownEnvironmentSpec {
  std::string name;
  OccupancyGrid map;
  double robot_radius_m = 0.225;
  double human_radius_m = 0.2;
  double robot_speed_mps = 1.0;
  double human_speed_min_mps = 0.9;  // the person's speed is drawn per trajectory
  double human_speed_max_mps = 1.1;
  std::vector<KnownLocation> locations;
  std::string fixed_start;  // empty: every location is a start
  known::GridWorldOptions grid;
};

struct KnownMotionClass {
  int from = 0;  // location indices
  int to = 0;
};

struct KnownWorld {
  KnownEnvironmentSpec spec;
  known::GridWorld robot_grid;   // CellRule::kCentre, robot radius
  known::GridWorld person_grid;  // CellRule::kAnywhere, person radius
  known::GridDistances robot_distances;
  std::vector<int> location_cells;  // person-grid cell of each location
  std::vector<KnownMotionClass> classes;
  std::vector<int> starts;  // location indices that start a class, ascending

  // Index of the robot cell nearest to `cell` (itself when the robot fits there).
  int robot_proxy(int cell) const { return robot_grid.nearest_passable(cell); }
};

// Builds the grids and distances. Throws std::invalid_argument naming the
// problem (unknown fixed start, fewer than two locations, a location outside
// the grid or where the person does not fit, a disconnected robot grid).
KnownWorld build_known_world(const KnownEnvironmentSpec& spec);

// All-pairs shortest robot paths on the grid world with Boost.Graph's A*
// (Euclidean heuristic, one search per pair): the A*(x_r, x) of Eq. 29.
known::GridDistances known_grid_distances(const known::GridWorld& grid);

}  // namespace foresight

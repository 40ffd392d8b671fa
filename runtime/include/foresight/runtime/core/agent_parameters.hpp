#pragma once
// Robot, human, sensor and graph parameters from the scenario, carried in the
// compiled artifact so run-time code uses the values the map was compiled for.
// Defaults: docs/maps-and-scenarios.md, "Scenario".
#include <vector>

namespace foresight {

struct RobotParameters {
  double radius_m = 0.25;
  double speed_mps = 1.0;
  double fov_deg = 58.0;
  double range_m = 10.0;
  double rotate_s = 6.0;
  // Polygon footprint in the robot frame (Nav2 convention); empty = circle of radius_m.
  std::vector<std::vector<double>> footprint;
  // Safety margin added around the polygon footprint (docs/routes.md).
  double footprint_inflation_m = 0.0;
};

struct HumanParameters {
  double radius_m = 0.20;
  double speed_min_mps = 0.5;
  double speed_max_mps = 1.2;
  double wait_min_s = 10.0;
  double wait_max_s = 60.0;
  int visits = 4;
};

struct SensorParameters {
  double false_negative_near = 0.05;  // at distance 0
  double false_negative_far = 0.15;   // at robot.range_m
};

struct DynamicObstacleParameters {
  int count_min = 3;
  int count_max = 5;
  double speed_min_mps = 0.5;
  double speed_max_mps = 1.2;
  double radius_m = 0.3;
};

struct GraphParameters {
  double node_spacing_m = 1.5;
  // Free-space components smaller than this are ignored (sensor speckle).
  double min_component_area_m2 = 0.5;
  // Boundary simplification tolerance in cells (CGAL Polyline_simplification_2).
  double simplify_tolerance_cells = 0.75;
};

// What the compiler ignores or drops before it builds the graph
// (docs/map-compiler.md, "Map cleanup"). Cleanup never turns an occupied
// cell into a free one; unknown cells become free only through
// `unknown_speck_area_m2` and `unknown_is_free`.
struct MapCleanupParameters {
  // Non-free blobs (occupied or unknown, 8-connected, not touching the map
  // border) smaller than this are left out of the skeleton (SLAM specks,
  // chair legs): they still block paths and sight.
  double speck_area_m2 = 0.1;
  // Walkable regions (where a person fits) smaller than this carry no nodes.
  double min_region_area_m2 = 1.0;
  // Unknown blobs enclosed by free cells (8-connected, every neighbour free)
  // smaller than this read as free: columns an OctoMap's sensor never saw
  // in the height band, unobserved cells inside a SLAM map's rooms. The
  // scenario loader defaults it by map type (kUnknownSpeckAreaOctomapM2 for
  // OctoMaps, 0 for ROS maps, whose unknown cells nav2 keeps unknown).
  double unknown_speck_area_m2 = 0.0;
  // Unknown cells read as free (nav2's static layer with
  // track_unknown_space: false); by default they are not traversable.
  bool unknown_is_free = false;
};

constexpr double kUnknownSpeckAreaOctomapM2 = 0.25;

struct AgentParameters {
  RobotParameters robot;
  HumanParameters human;
  SensorParameters sensor;
  DynamicObstacleParameters dynamic_obstacles;
  GraphParameters graph;
  MapCleanupParameters cleanup;
};

}  // namespace foresight

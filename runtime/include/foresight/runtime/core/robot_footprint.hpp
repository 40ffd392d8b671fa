#pragma once
// The robot's body in its own frame (Nav2 convention: metres, x forward,
// y left, origin = the point that follows the route): a circle of radius_m,
// or a polygon grown by an inflation margin. Built once from the scenario's
// RobotParameters; docs/routes.md.
#include <vector>

#include "foresight/runtime/core/agent_parameters.hpp"
#include "foresight/runtime/core/edge_route.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight {

class RobotFootprint {
 public:
  // robot.footprint (polygon) when given, else the circle robot.radius_m.
  static RobotFootprint from_parameters(const RobotParameters& robot);
  static RobotFootprint circle(double radius_m);
  // Vertices in order (either orientation); inflation_m >= 0.
  static RobotFootprint polygon(std::vector<Point2> vertices, double inflation_m);

  bool is_circle() const { return polygon_.empty(); }
  const std::vector<Point2>& vertices() const { return polygon_; }  // empty for a circle
  double radius_m() const { return radius_m_; }                     // circle only
  double inflation_m() const { return inflation_m_; }               // polygon only
  // Largest distance from the origin to a point of the (inflated) body.
  double circumscribed_radius_m() const { return circumscribed_m_; }
  // Radius of the largest origin-centred disc inside the (inflated) body; 0
  // when the origin lies outside the polygon.
  double inscribed_radius_m() const { return inscribed_m_; }
  // The polygon's vertices placed at a world pose (empty for a circle).
  std::vector<Point2> placed(const Waypoint& pose) const;

 private:
  std::vector<Point2> polygon_;
  double radius_m_ = 0.0;
  double inflation_m_ = 0.0;
  double circumscribed_m_ = 0.0;
  double inscribed_m_ = 0.0;
};

// The radius the map compiler holds the robot to (robot regions, drivable
// edges): the inscribed radius of the footprint, robot.radius_m for a
// circle or for a polygon whose origin lies outside it. docs/map-compiler.md.
double inscribed_robot_radius_m(const RobotParameters& robot);

// Even-odd point-in-polygon test.
bool polygon_contains(const std::vector<Point2>& polygon, Point2 p);

}  // namespace foresight

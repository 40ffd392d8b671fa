#include "foresight/runtime/core/robot_footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "foresight/runtime/core/math.hpp"

namespace foresight {

bool polygon_contains(const std::vector<Point2>& polygon, Point2 p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Point2 a = polygon[i], b = polygon[j];
    if ((a.y_m > p.y_m) != (b.y_m > p.y_m) && p.x_m < (b.x_m - a.x_m) * (p.y_m - a.y_m) / (b.y_m - a.y_m) + a.x_m) {
      inside = !inside;
    }
  }
  return inside;
}

RobotFootprint RobotFootprint::from_parameters(const RobotParameters& robot) {
  if (robot.footprint.empty()) return circle(robot.radius_m);
  std::vector<Point2> vertices;
  for (const auto& p : robot.footprint) vertices.push_back({p.size() > 0 ? p[0] : 0.0, p.size() > 1 ? p[1] : 0.0});
  return polygon(std::move(vertices), robot.footprint_inflation_m);
}

RobotFootprint RobotFootprint::circle(double radius_m) {
  if (!(radius_m > 0.0)) throw std::invalid_argument("footprint circle radius must be > 0");
  RobotFootprint f;
  f.radius_m_ = radius_m;
  f.circumscribed_m_ = f.inscribed_m_ = radius_m;
  return f;
}

RobotFootprint RobotFootprint::polygon(std::vector<Point2> vertices, double inflation_m) {
  if (vertices.size() < 3) throw std::invalid_argument("footprint polygon needs at least 3 points");
  if (!(inflation_m >= 0.0)) throw std::invalid_argument("footprint inflation must be >= 0");
  RobotFootprint f;
  f.polygon_ = std::move(vertices);
  f.inflation_m_ = inflation_m;
  double far = 0.0, near = std::numeric_limits<double>::infinity();
  const Point2 origin{0.0, 0.0};
  for (std::size_t i = 0; i < f.polygon_.size(); ++i) {
    const Point2 a = f.polygon_[i], b = f.polygon_[(i + 1) % f.polygon_.size()];
    far = std::max(far, std::hypot(a.x_m, a.y_m));
    near = std::min(near, point_segment_distance_m(origin, a, b));
  }
  f.circumscribed_m_ = far + inflation_m;
  f.inscribed_m_ = polygon_contains(f.polygon_, origin) ? near + inflation_m : 0.0;
  return f;
}

std::vector<Point2> RobotFootprint::placed(const Waypoint& pose) const {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  std::vector<Point2> out;
  out.reserve(polygon_.size());
  for (const Point2& p : polygon_) out.push_back({pose.x_m + c * p.x_m - s * p.y_m, pose.y_m + s * p.x_m + c * p.y_m});
  return out;
}

double inscribed_robot_radius_m(const RobotParameters& robot) {
  const double inscribed = RobotFootprint::from_parameters(robot).inscribed_radius_m();
  return inscribed > 0.0 ? inscribed : robot.radius_m;
}

}  // namespace foresight

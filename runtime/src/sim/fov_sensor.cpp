#include "foresight/runtime/sim/fov_sensor.hpp"

#include <algorithm>
#include <cmath>

#include "foresight/runtime/core/grid_line_of_sight.hpp"
#include "foresight/runtime/core/math.hpp"

namespace foresight::sim {
namespace {

// The camera's cone from one pose: its trigonometry once per pose, not once
// per node tested (the same numbers either way).
class ViewCone {
 public:
  ViewCone(const RobotPose& robot, double fov_deg)
      : all_round_(fov_deg >= 360.0),
        cos_heading_(std::cos(robot.heading_rad)),
        sin_heading_(std::sin(robot.heading_rad)),
        min_cos_(std::cos(degrees_to_rad(0.5 * fov_deg)) - 1e-12) {}
  bool contains(double dx, double dy, double distance_m) const {
    if (all_round_ || distance_m <= 0.0) return true;
    // cos of the angle between the heading and the direction to the target.
    const double cos_angle = (dx * cos_heading_ + dy * sin_heading_) / distance_m;
    return cos_angle >= min_cos_;
  }

 private:
  bool all_round_;
  double cos_heading_, sin_heading_, min_cos_;
};

bool hidden_by_obstacle(Point2 from, Point2 to, const std::vector<Disc>& obstacles) {
  for (const Disc& d : obstacles) {
    if (segment_hits_disc(from, to, d)) return true;
  }
  return false;
}

}  // namespace

bool segment_hits_disc(Point2 a, Point2 b, const Disc& disc) {
  const Point2 q = project_onto_segment(disc.center, a, b).point;
  const double px = q.x_m - disc.center.x_m;
  const double py = q.y_m - disc.center.y_m;
  return px * px + py * py < disc.radius_m * disc.radius_m;
}

const char* to_string(Detection detection) {
  switch (detection) {
    case Detection::kSeen:
      return "seen";
    case Detection::kOutOfRange:
      return "out_of_range";
    case Detection::kOutsideCone:
      return "outside_cone";
    case Detection::kBlockedByWall:
      return "blocked_by_wall";
    case Detection::kBlockedByObstacle:
      return "blocked_by_obstacle";
    case Detection::kFalseNegative:
      return "false_negative";
  }
  return "unknown";
}

Detection visibility_of(const RobotPose& robot, Point2 target, const std::vector<Disc>& obstacles,
                        const CompiledMap& map, ViewMode mode) {
  const double dx = target.x_m - robot.x_m, dy = target.y_m - robot.y_m;
  const double distance_m = std::hypot(dx, dy);
  if (distance_m > map.parameters.robot.range_m) return Detection::kOutOfRange;
  if (mode == ViewMode::kCone && !ViewCone(robot, map.parameters.robot.fov_deg).contains(dx, dy, distance_m)) {
    return Detection::kOutsideCone;
  }
  if (!grid_line_of_sight(map.grid, robot.position(), target)) return Detection::kBlockedByWall;
  if (hidden_by_obstacle(robot.position(), target, obstacles)) return Detection::kBlockedByObstacle;
  return Detection::kSeen;
}

Detection detect_person(const RobotPose& robot, Point2 person, const std::vector<Disc>& obstacles,
                        const CompiledMap& map, ViewMode mode, double noise_u) {
  const Detection geometric = visibility_of(robot, person, obstacles, map, mode);
  if (geometric != Detection::kSeen) return geometric;
  const double distance_m = std::hypot(person.x_m - robot.x_m, person.y_m - robot.y_m);
  if (noise_u < false_negative_probability(map.parameters, distance_m)) return Detection::kFalseNegative;
  return Detection::kSeen;
}

bool sees_person(const RobotPose& robot, Point2 person, const std::vector<Disc>& obstacles, const CompiledMap& map,
                 ViewMode mode, Rng& rng) {
  const double u = rng.uniform01();
  return detect_person(robot, person, obstacles, map, mode, u) == Detection::kSeen;
}

std::vector<NodeId> nodes_in_view(const RobotPose& robot, const std::vector<Disc>& obstacles, const CompiledMap& map,
                                  ViewMode mode, const NodesInViewOptions& options) {
  std::vector<NodeId> out;
  const NodeId here = map.node_at(robot.x_m, robot.y_m);
  if (!here.valid() || here.index() >= map.node_count()) return out;
  const bool compiled = map.visible_nodes.size() == map.node_count();
  const bool check_walls = options.check_grid_line_of_sight || !compiled;
  const double range_m = map.parameters.robot.range_m;
  const ViewCone cone(robot, map.parameters.robot.fov_deg);

  auto consider = [&](NodeId k) {
    const Point2 p = map.nodes[k.index()].position;
    const double dx = p.x_m - robot.x_m, dy = p.y_m - robot.y_m;
    const double distance_m = std::hypot(dx, dy);
    if (distance_m > range_m) return;
    if (mode == ViewMode::kCone && !cone.contains(dx, dy, distance_m)) return;
    if (hidden_by_obstacle(robot.position(), p, obstacles)) return;
    if (check_walls && !grid_line_of_sight(map.grid, robot.position(), p)) return;
    out.push_back(k);
  };
  if (compiled) {
    for (NodeId k : map.visible_nodes[here.index()]) consider(k);
    std::sort(out.begin(), out.end());
  } else {
    for (std::size_t k = 0; k < map.node_count(); ++k) consider(NodeId(static_cast<std::int32_t>(k)));
  }
  return out;
}

}  // namespace foresight::sim

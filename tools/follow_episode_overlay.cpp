#include "follow_episode_overlay.hpp"

#include "follow_episode_file.hpp"
#include "foresight/render/follow_overlay.hpp"

namespace foresight::cli {

BeliefOverlay follow_episode_overlay(const CompiledMap& map, const std::string& path) {
  const FollowEpisodeFile f = read_follow_episode(map, path);
  BeliefOverlay o;
  o.node_values.assign(map.node_count(), 0.0);
  for (const Point2& p : f.particles) {
    const NodeId k = map.node_at(p.x_m, p.y_m);
    if (k.valid()) o.node_values[k.index()] += 1.0 / static_cast<double>(f.particles.size());
  }
  o.value_label = "share of particles";
  const follow::FollowStepRecord* at = &f.steps.front();
  std::vector<Point2> person;
  std::vector<bool> visible;
  for (const follow::FollowStepRecord& s : f.steps) {
    if (o.route.empty() || o.route.back() != s.robot_node) o.route.push_back(s.robot_node);
    if (s.action == follow::FollowActionKind::kObserve && (o.rotate_at.empty() || o.rotate_at.back() != s.robot_node))
      o.rotate_at.push_back(s.robot_node);
    if (s.step == f.particles_step) at = &s;
    person.push_back(s.person);
    visible.push_back(s.person_visible);
  }
  // Losses and reacquisitions along the walk, at the person's positions.
  o.trail = render::follow_trail(person, visible);
  o.robot = at->robot.position();
  o.robot_heading_rad = at->robot.heading_rad;
  o.robot_rotating = at->rotating;
  o.person = at->person;
  if (at->predicted_node.valid()) o.goal = at->predicted_node;
  o.goal_label = "predicted node (3 steps ahead)";
  o.route_label = "robot's path";
  o.rotate_label = "360\u00b0 observation";
  o.subtitle = f.method + " following, " + f.trajectory + " (" + f.from + " -> " + f.to +
               "), particles and poses at step " + std::to_string(f.particles_step) + ", " +
               (f.met ? "met" : "not met");
  return o;
}

}  // namespace foresight::cli

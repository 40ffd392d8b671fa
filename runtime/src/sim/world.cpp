#include "foresight/runtime/sim/world.hpp"

#include <utility>

namespace foresight::sim {
namespace {

constexpr std::uint64_t kPersonStream = 1;
constexpr std::uint64_t kObstacleStream = 2;
constexpr std::uint64_t kSensorStream = 3;

}  // namespace

PersonStartOptions World::start_options(const CompiledMap& map, const WorldOptions& options) {
  PersonStartOptions start = options.person;
  if (!options.robot_start) return start;
  const RobotPose robot = *options.robot_start;
  const ViewMode mode = options.robot_start_view;
  const std::vector<Disc> none;
  auto outside_view = [&map, robot, mode, none](Point2 p) {
    return visibility_of(robot, p, none, map, mode) != Detection::kSeen;
  };
  if (start.accept) {
    start.accept = [outside_view, user = std::move(start.accept)](Point2 p) { return outside_view(p) && user(p); };
  } else {
    start.accept = outside_view;
  }
  return start;
}

World::World(const CompiledMap& map, const PersonModel& model, std::uint64_t seed, const WorldOptions& options)
    : map_(&map),
      model_(&model),
      seed_(seed),
      dt_s_(step_seconds(map.parameters)),
      person_(map, model, start_options(map, options), Rng(seed).split(kPersonStream)),
      obstacles_(options.dynamic_obstacles ? DynamicObstacles(map, Rng(seed).split(kObstacleStream))
                                           : DynamicObstacles()),
      sensor_rng_(Rng(seed).split(kSensorStream)) {
  sensor_noise_ = sensor_rng_.uniform01();
}

void World::step() {
  person_.step();
  obstacles_.step(dt_s_);
  sensor_noise_ = sensor_rng_.uniform01();
  ++step_count_;
}

Detection World::detect_person(const RobotPose& robot, ViewMode mode) const {
  return foresight::sim::detect_person(robot, person_.position(), obstacles_.discs(), *map_, mode, sensor_noise_);
}

std::vector<NodeId> World::nodes_in_view(const RobotPose& robot, ViewMode mode,
                                         const NodesInViewOptions& options) const {
  return foresight::sim::nodes_in_view(robot, obstacles_.discs(), *map_, mode, options);
}

}  // namespace foresight::sim

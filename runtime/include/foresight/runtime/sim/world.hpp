#pragma once
// One simulated episode (dissertation 6.5.1): the person, the dynamic
// obstacles and the sensor noise, all drawn from one seed.
//
// Everything in a World depends on (map, model, seed, options) only: the same
// seed gives bit-for-bit the same person and obstacle trajectories and the
// same sensor noise, whatever the robot does, so every method of a paired
// comparison meets the same episode. Episode k of an experiment uses
// episode_seed(master_seed, k) and so does not depend on the other episodes
// or on the thread that runs it. Components draw from separate streams split
// from the seed (person, obstacles, sensor).
//
// Clock (docs/design.md): one step() lasts dt_s() = step_seconds(map.parameters).
// The sensor noise is one uniform draw per step, shared by every query in
// that step: a person in view at distance d is missed when the draw is below
// false_negative_probability(d).
//
// A World is a value: copies continue identically (copy one per method to
// replay an episode). The map and the model must outlive it. const member
// functions do not modify it and may run concurrently.
#include <cstdint>
#include <optional>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/person_model.hpp"
#include "foresight/runtime/sim/dynamic_obstacles.hpp"
#include "foresight/runtime/sim/fov_sensor.hpp"
#include "foresight/runtime/sim/person_walker.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight::sim {

struct WorldOptions {
  // Start, route and initial wait of the person (see PersonStartOptions).
  PersonStartOptions person;
  // When set, the person starts outside this pose's view: not visible in
  // `robot_start_view` by range, cone and walls (obstacles and false
  // negatives are not counted). Combined with person.accept if both are set.
  std::optional<RobotPose> robot_start;
  ViewMode robot_start_view = ViewMode::kCone;
  bool dynamic_obstacles = true;
};

class World {
 public:
  World(const CompiledMap& map, const PersonModel& model, std::uint64_t seed, const WorldOptions& options = {});

  // Advances the person and the obstacles by one dt and draws the new step's sensor noise.
  void step();

  std::int64_t step_count() const { return step_count_; }
  double time_s() const { return static_cast<double>(step_count_) * dt_s_; }
  double dt_s() const { return dt_s_; }
  std::uint64_t seed() const { return seed_; }

  const CompiledMap& map() const { return *map_; }
  const PersonModel& model() const { return *model_; }
  const PersonWalker& person() const { return person_; }
  const DynamicObstacles& obstacles() const { return obstacles_; }
  // This step's uniform draw in [0, 1) for the false-negative model.
  double sensor_noise() const { return sensor_noise_; }

  // Sensor queries against the current state (see fov_sensor.hpp).
  Detection detect_person(const RobotPose& robot, ViewMode mode) const;
  bool sees_person(const RobotPose& robot, ViewMode mode) const {
    return detect_person(robot, mode) == Detection::kSeen;
  }
  std::vector<NodeId> nodes_in_view(const RobotPose& robot, ViewMode mode,
                                    const NodesInViewOptions& options = {}) const;

 private:
  static PersonStartOptions start_options(const CompiledMap& map, const WorldOptions& options);

  const CompiledMap* map_;
  const PersonModel* model_;
  std::uint64_t seed_;
  double dt_s_;
  PersonWalker person_;
  DynamicObstacles obstacles_;
  Rng sensor_rng_;
  double sensor_noise_ = 0.0;
  std::int64_t step_count_ = 0;
};

}  // namespace foresight::sim

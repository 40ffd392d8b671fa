#pragma once
// Shared by the training and the benchmark tests: walks on the loop map and
// a quick training configuration.
#include <cstdint>
#include <vector>

#include "foresight/planning/learning/follow_training.hpp"
#include "foresight/planning/learning/follow_trajectories.hpp"

namespace foresight::test {

// Trajectories from a (destination 0) to b and c on the loop map.
inline std::vector<follow::PersonTrajectory> trajectories_from_a(const CompiledMap& m) {
  FollowTrajectoryOptions o;
  for (std::size_t i = 0; i < m.person.paths.size(); ++i)
    if (m.person.paths[i].from == 0 && m.person.paths[i].to != 3) o.routes.push_back(static_cast<std::int32_t>(i));
  o.per_route = 10;
  o.seed = 2;
  return generate_follow_trajectories(m, o);
}

inline FollowTrainingOptions quick(int episodes, int threads) {
  FollowTrainingOptions o;
  o.sarsa.max_episodes = episodes;
  o.sarsa.seed = 9;
  o.simulation.filter.particle_count = 100;
  o.threads = threads;
  return o;
}

}  // namespace foresight::test

#pragma once
// Simulated person trajectories for the following experiments (dissertation
// 5.5.2: 105 trajectories, 15 for each of 7 routes, 60 % for training).
//
// A trajectory of route r walks the metric polyline of map.person.paths[r]:
// * every interior vertex is moved by a Gaussian offset (vertex_jitter_m per
//   axis, clipped to 2 sigma); an offset is redrawn (up to 20 times, then 0)
//   when either segment next to the vertex would bring the person's disc
//   (human.radius_m) onto a non-free cell, so a jittered trajectory stays as
//   passable as its route (the human-only passage keeps its centre line);
// * the walking speed v is uniform in [human.speed_min_mps,
//   human.speed_max_mps]; each step advances v (1 + N(0, speed_jitter^2))
//   dt metres (at least 0.2 v dt), dt = step_seconds(map.parameters);
// * samples are taken every dt from the start destination's position to the
//   end of the polyline (the last sample is the arrival).
// Split: within each route, a seeded shuffle; the first
// round(train_fraction * per_route) trajectories are for training.
// Deterministic: trajectory j of route r uses Rng(seed).split(r).split(j).
#include <cstdint>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/follow/person_trajectory.hpp"

namespace foresight {

struct FollowTrajectoryOptions {
  std::vector<std::int32_t> routes;  // indices into map.person.paths; empty = every path
  int per_route = 15;                // >= 1
  double train_fraction = 0.6;       // in [0, 1]
  double vertex_jitter_m = 0.25;     // >= 0
  double speed_jitter = 0.1;         // >= 0
  std::uint64_t seed = 1;
};

// Throws std::invalid_argument naming the bad option or route.
std::vector<follow::PersonTrajectory> generate_follow_trajectories(const CompiledMap& map,
                                                                   const FollowTrajectoryOptions& options);

}  // namespace foresight

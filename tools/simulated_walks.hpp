#pragma once
// Walks of a scenario's own person model as a trajectory CSV
// (`foresight simulate-walks`, docs/habits.md): what learn-habits' round trip
// learns back, and what find-bench --replay can replay as held-out walks of
// known habits.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::cli {

struct SimulatedWalkOptions {
  int people = 100;        // walkers, one track each
  int visits = 5;          // legs per walker
  std::uint64_t seed = 1;  // walker k: Rng(seed).split(k); its noise: Rng(seed + 1).split(k)
  // Real people do not walk on the graph's skeleton and trackers are noisy:
  // each sample is offset by an AR(1) drift (0.9 per step) of this
  // stationary standard deviation per axis, plus white noise.
  double drift_m = 0.34;
  double noise_m = 0.1;
  // Trackers lose people mid-walk: with this hazard per second the walker
  // is lost for a gap drawn uniformly in [track_gap_min_s, track_gap_max_s]
  // (its samples dropped) and comes back under a new id, p<k>.<n>. Draws
  // from Rng(seed + 2).split(k); 0 loses nobody and leaves the rest unchanged.
  double track_loss_per_s = 0.0;
  double track_gap_min_s = 1.0, track_gap_max_s = 5.0;
  // A camera sees part of the floor: samples outside this rectangle (map
  // frame) are not written; a walker who leaves it ends its track and comes
  // back in view under a new id. Empty: everything is seen.
  std::optional<std::array<double, 4>> view;  // x_min, y_min, x_max, y_max
  // Each sample is missed with this probability (a detector's misses: the
  // track goes on after the gap). Draws from Rng(seed + 3).split(k).
  double missed_detection = 0.0;
  // Walkers are out of sight while they wait at a destination (an open space
  // that people cross between exits): each walk is its own track, from the
  // last sample at the exit it leaves to the first at the one it reaches.
  bool hide_waits = false;
  std::int64_t max_steps = 5000;  // per walker
};

// The generic CSV (`t,person_id,x,y`, person ids p0, p1, ...): one row per
// step of each walker, from its start (waiting a whole wait at a destination
// drawn from the model's occupation) to its last leg's end. Throws
// std::invalid_argument for people < 1, visits < 1, max_steps < 1, a
// negative or non-finite drift_m, noise_m or track_loss_per_s, a gap
// range that is not 0 <= min <= max (finite), a missed_detection outside
// [0, 1) or a view rectangle that is not finite with min < max.
struct SimulatedWalks {
  std::string csv;
  std::size_t rows = 0;    // data rows, without the header
  std::size_t tracks = 0;  // ids written: walkers plus their returns after a loss
  double longest_s = 0.0;  // the longest track's duration
};
SimulatedWalks simulated_walks_csv(const CompiledMap& map, const SimulatedWalkOptions& options);

}  // namespace foresight::cli

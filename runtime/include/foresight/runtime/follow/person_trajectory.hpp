#pragma once
// One walk of the followed person from a start destination to a final
// destination (dissertation 5.5.2: the 105 simulated trajectories), sampled
// once per step of dt = step_seconds(map.parameters). positions[0] is where
// the person stands when they set off; the last sample is the arrival, after
// which the person stays there. Recorded trajectories with another sample
// period are resampled by resample_trajectory().
#include <cstdint>
#include <string>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight::follow {

enum class TrajectorySplit : std::uint8_t { kTrain = 0, kTest = 1 };
const char* to_string(TrajectorySplit split);

struct PersonTrajectory {
  std::string name;                    // unique, e.g. "route3-07"
  std::int32_t route = -1;             // index into map.person.paths it follows; -1 if unknown (recorded)
  std::int32_t from_destination = -1;  // index into map.destinations
  std::int32_t to_destination = -1;
  TrajectorySplit split = TrajectorySplit::kTrain;
  double speed_mps = 0.0;         // nominal walking speed (informative)
  std::vector<Point2> positions;  // one per step, at least 2

  std::int64_t arrival_step() const { return static_cast<std::int64_t>(positions.size()) - 1; }
  // Position at `step` (>= 0); the arrival position from arrival_step() on.
  Point2 position_at(std::int64_t step) const;
  double length_m() const;
};

// Throws std::invalid_argument naming the trajectory and the problem: fewer
// than 2 samples, destinations out of range, a first/last sample farther than
// `tolerance_m` from its destination's node, a sample outside the map or on a
// cell without a graph node.
void validate_trajectory(const PersonTrajectory& trajectory, const CompiledMap& map, double tolerance_m = 1.0);

// Linear resampling of positions recorded every `from_dt_s` to every `to_dt_s` (both > 0).
std::vector<Point2> resample_trajectory(const std::vector<Point2>& positions, double from_dt_s, double to_dt_s);

// Trajectories of one split, in order.
std::vector<PersonTrajectory> select_split(const std::vector<PersonTrajectory>& all, TrajectorySplit split);

}  // namespace foresight::follow

#pragma once
// The person-trajectory file of the following commands (JSON; format in
// docs/following.md): written by `foresight follow-trajectories`, read by
// follow-train / follow-bench. Recorded trajectories with another sample
// period are resampled to the map's step on load.
#include <string>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/follow/person_trajectory.hpp"

namespace foresight::cli {

// Atomic write (temp file + rename); the manifest goes under "generator".
void save_trajectories(const std::string& path, const CompiledMap& map,
                       const std::vector<follow::PersonTrajectory>& trajectories,
                       const std::vector<std::pair<std::string, std::string>>& generator);

// Throws InputError naming the file, the field (e.g. "trajectories[3].from")
// and the problem: unreadable or malformed JSON, wrong format/version,
// unknown destination, bad split, fewer than 2 positions, a sample off the
// free space, duplicate names.
std::vector<follow::PersonTrajectory> load_trajectories(const std::string& path, const CompiledMap& map);

// <directory of the scenario or compiled map>/trajectories.json
std::string default_trajectories_path(const std::string& input);

}  // namespace foresight::cli

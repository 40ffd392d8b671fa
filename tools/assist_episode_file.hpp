#pragma once
// One recorded assist run as JSON (`assist-bench --episode-json`), read back
// by `render --assist-episode`: every step's poses, mode and detection, the
// mode changes, and the belief at each change.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foresight/runtime/assist/assist_simulation.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::cli {

nlohmann::ordered_json assist_episode_json(const CompiledMap& map, const std::string& environment,
                                           assist::AssistMethod method, std::size_t run, std::uint64_t seed,
                                           double step_s, const assist::AssistEpisodeResult& episode);

struct AssistEpisodeFile {
  std::string environment, method;
  std::size_t run = 0;
  double step_s = 0.0, duration_s = 0.0;
  std::vector<assist::AssistStepRecord> steps;
  std::vector<assist::AssistSnapshot> snapshots;
};

// Throws InputError naming the file and field for a malformed file or one
// that does not fit the map (a belief of another length).
AssistEpisodeFile read_assist_episode(const CompiledMap& map, const std::string& path);

}  // namespace foresight::cli

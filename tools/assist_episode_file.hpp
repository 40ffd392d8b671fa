#pragma once
// One recorded assist run as JSON (`assist-bench --episode-json`), read back
// by `render --assist-episode` and `view --episode`: every step's poses, mode
// and detection, the mode changes, the belief at each change, and the
// checksum of the artifact it ran on.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foresight/render/assist_episode.hpp"
#include "foresight/runtime/assist/assist_simulation.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::cli {

nlohmann::ordered_json assist_episode_json(const CompiledMap& map, const std::string& environment,
                                           assist::AssistMethod method, std::size_t run, std::uint64_t seed,
                                           double step_s, const assist::AssistEpisodeResult& episode);

using AssistEpisodeFile = render::AssistEpisode;

// Throws InputError naming the file and field for a malformed file or one
// that does not fit the map (a belief of another length).
AssistEpisodeFile read_assist_episode(const CompiledMap& map, const std::string& path);

}  // namespace foresight::cli

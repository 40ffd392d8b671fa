#pragma once
// `foresight render --team-episode EPISODE.json` (the file of `find-bench
// --robots K --episode-json`): nodes coloured by the shared belief at the
// shown step, every robot's path up to that step in its own colour, its
// current search location and the person.
#include <optional>

#include "foresight/render/map_render.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "team_episode_file.hpp"

namespace foresight::cli {

// `step` indexes episode.steps (nullopt: the last). Throws UsageError for a
// step past the episode's end.
BeliefOverlay team_episode_overlay(const CompiledMap& map, const TeamEpisodeFile& episode,
                                   std::optional<long long> step);

}  // namespace foresight::cli

#pragma once
// `foresight render --follow-episode EPISODE.json` (the file of
// `follow-bench --episode-json`), like the dissertation's Fig. 12 / 17:
// nodes coloured by the share of particles on them at the recorded step,
// the robot and the person at that step, the robot's path over the episode
// (as the drawn route), the nodes where it made 360° observations, and
// where the person was lost (last seen) and seen again.
#include <string>

#include "foresight/render/map_render.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::cli {

// Throws InputError naming the file and field for a malformed episode or one
// that does not fit the map (node ids out of range).
BeliefOverlay follow_episode_overlay(const CompiledMap& map, const std::string& episode_path);

}  // namespace foresight::cli

#pragma once
// `foresight render --assist-episode EPISODE.json`: one assist run as a
// timeline (a strip of modes over time, when the person was in view, when
// they stood at a destination, the hand-off shown) above the map with the
// belief at that hand-off (the filter's particles per node after search ->
// follow, the search belief after follow -> re-find), the person's walk and
// the robot's path around it. PNG or SVG by the extension.
#include <string>

#include "foresight/render/assist_episode.hpp"
#include "foresight/render/map_render.hpp"

namespace foresight::render {

// `snapshot` indexes episode.snapshots; < 0 picks the first follow ->
// re-find hand-off (else the first hand-off). Throws UsageError-free
// std::invalid_argument for an index out of range or an episode without
// hand-offs.
void render_assist_episode(const CompiledMap& map, const AssistEpisode& episode, int snapshot, RenderOptions options,
                           const std::string& path);

}  // namespace foresight::render

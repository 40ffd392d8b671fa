#pragma once
// `foresight view --episode FILE`: any episode file the benches write
// (follow-bench, assist-bench, find-bench --episode-json), read into the
// viewer's timeline (render/view_episode.hpp) after checking that it was
// recorded on this map: the artifact checksum the file records must equal
// the map's (artifact_checksum()).
#include <cstdint>
#include <string>

#include "foresight/render/view_episode.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::cli {

// Throws InputError naming the file and field: not an episode file, a
// malformed one, one without a recorded checksum, one of another map.
render::ViewEpisode read_view_episode(const CompiledMap& map, std::uint32_t map_checksum, const std::string& path);

}  // namespace foresight::cli

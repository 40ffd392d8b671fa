#pragma once
// The interactive map viewer (`foresight view`): one self-contained HTML
// file with the map, graph, visibility and FOV sets, and optionally an
// episode to play back and a follow policy to inspect. Script, style and
// data are inlined (render/web/ holds the page's sources; the data is one
// JSON object whose large arrays are typed arrays in base64 and the grid
// run-length encoded, packed_arrays.hpp), so the page makes no network
// request and opens from file:// in any current browser. The page's
// scripting surface, window.foresight, is described in docs/viewer.md.
#include <string>

#include "foresight/render/view_episode.hpp"
#include "foresight/render/view_policy.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::render {

struct ViewPageOptions {
  std::string map_name;                  // the title, and info().map
  const ViewEpisode* episode = nullptr;  // optional
  const ViewPolicy* policy = nullptr;    // optional; tables of N * N entries
};

// The page's bytes. Throws std::invalid_argument naming the problem for an
// episode or a policy that does not fit the map (check_view_episode; a
// policy table or move list of the wrong size).
std::string view_page_html(const CompiledMap& map, const ViewPageOptions& options);

}  // namespace foresight::render

#pragma once
// The picture's colours, edge styles, layers and legend wording as the
// viewer page takes them (one JSON object): the page draws with the same
// palette (palette.hpp), layer styles (layer_style.hpp) and legend words
// (legend.hpp) as `foresight render`.
#include <nlohmann/json.hpp>

#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::render {

nlohmann::ordered_json view_style_json(const CompiledMap& map);

}  // namespace foresight::render

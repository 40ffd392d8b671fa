#pragma once
// What `foresight info --json` prints about a compiled map, apart from the
// load's timing: shared by the CLI and the Python module (Map.info,
// Map.graph_quality), so both give the same dictionary.
#include <nlohmann/json.hpp>

#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::cli {

// The manifest's "quality.*" entries (docs/map-compiler.md, "Graph
// quality") as numbers, "cleanup.*" ones under "cleanup"; empty for maps
// compiled without them.
nlohmann::ordered_json graph_quality_json(const CompiledMap& map);

// The summary: counts, grid, graph quality, manifest, distance tables.
nlohmann::ordered_json map_info_json(const CompiledMap& map);

}  // namespace foresight::cli

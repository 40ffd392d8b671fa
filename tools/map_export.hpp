#pragma once
// Exports of a compiled map for other tools: the graph with its attributes and
// the per-node visibility sets, as JSON (own schema, below) or GraphML
// (readable by networkx.read_graphml, yEd, Gephi).
//
// JSON schema (all lengths in metres, world frame of docs/, ids = node indices):
//   {"format_version", "resolution_m",
//    "nodes": [{"id", "x", "y", "kind", "name" (destinations only), "clearance_m"}],
//    "edges": [{"id", "u", "v", "length_m", "clearance_m", "robot", "human"}],
//    "visibility": {"<node id>": [O_k ids, sorted]},
//    "fov": [{"edge", "from", "to", "nodes": [ids]}],   // 2 per edge: u->v, v->u
//    "destinations": [{"name", "node"}]}
#include <string>

#include "foresight/render/markup.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight {

std::string export_json(const CompiledMap& map);
std::string export_graphml(const CompiledMap& map);

using render::xml_escape;  // GraphML text (foresight/render/markup.hpp)

}  // namespace foresight

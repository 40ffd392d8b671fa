#include "map_info_json.hpp"

#include <string>

#include "foresight/runtime/core/map_summary.hpp"

namespace foresight::cli {

nlohmann::ordered_json graph_quality_json(const CompiledMap& map) {
  nlohmann::ordered_json q = nlohmann::ordered_json::object();
  const std::string prefix = "quality.", cleanup = "cleanup.";
  for (const auto& [key, value] : map.manifest) {
    if (key.compare(0, prefix.size(), prefix) != 0) continue;
    std::string name = key.substr(prefix.size());
    nlohmann::ordered_json number = nlohmann::ordered_json::parse(value, nullptr, /*allow_exceptions=*/false);
    if (number.is_discarded()) number = value;
    if (name.compare(0, cleanup.size(), cleanup) == 0) {
      q["cleanup"][name.substr(cleanup.size())] = number;
    } else {
      q[name] = number;
    }
  }
  return q;
}

nlohmann::ordered_json map_info_json(const CompiledMap& map) {
  const MapSummary s = summarize(map);
  nlohmann::ordered_json j;
  j["format_version"] = s.format_version;
  j["nodes"] = s.nodes;
  j["edges"] = s.edges;
  j["robot_edges"] = s.robot_edges;
  j["human_only_edges"] = s.human_only_edges;
  j["impassable_edges"] = s.impassable_edges;
  j["destinations"] = s.destinations;
  j["free_cells"] = s.free_cells;
  j["components"] = s.components;
  j["max_cell_to_node_m"] = s.max_cell_to_node_m;
  j["mean_visible_nodes"] = s.mean_visible_nodes;
  j["mean_fov_nodes"] = s.mean_fov_nodes;
  j["grid"] = {{"width_cells", s.width_cells}, {"height_cells", s.height_cells}, {"resolution_m", s.resolution_m}};
  j["graph_quality"] = graph_quality_json(map);
  nlohmann::ordered_json manifest;
  for (const auto& [k, v] : map.manifest) manifest[k] = v;
  j["manifest"] = manifest;
  j["distance_tables"] = map.has_dense_distances() ? "dense" : "on-demand";
  return j;
}

}  // namespace foresight::cli

#include "foresight/runtime/core/map_summary.hpp"

#include <cstdlib>

namespace foresight {

std::string manifest_value(const CompiledMap& map, const std::string& key, const std::string& fallback) {
  for (const auto& [k, v] : map.manifest) {
    if (k == key) return v;
  }
  return fallback;
}

MapSummary summarize(const CompiledMap& map) {
  MapSummary s;
  s.format_version = map.format_version;
  s.nodes = map.nodes.size();
  s.edges = map.edges.size();
  for (const auto& e : map.edges) {
    if (e.robot_passable)
      ++s.robot_edges;
    else if (e.human_passable)
      ++s.human_only_edges;
    else
      ++s.impassable_edges;
  }
  s.destinations = map.destinations.size();
  s.free_cells = map.mapped_cell_count();
  s.components = map.component_count;
  s.max_cell_to_node_m = std::atof(manifest_value(map, "max_cell_to_node_m", "0").c_str());
  std::size_t visible = 0, fov = 0;
  for (const auto& o : map.visible_nodes) visible += o.size();
  for (const auto& f : map.fov_nodes) fov += f.size();
  s.mean_visible_nodes = map.nodes.empty() ? 0.0 : static_cast<double>(visible) / static_cast<double>(map.nodes.size());
  s.mean_fov_nodes = map.fov_nodes.empty() ? 0.0 : static_cast<double>(fov) / static_cast<double>(map.fov_nodes.size());
  s.width_cells = map.grid.width_cells;
  s.height_cells = map.grid.height_cells;
  s.resolution_m = map.grid.resolution_m;
  return s;
}

}  // namespace foresight

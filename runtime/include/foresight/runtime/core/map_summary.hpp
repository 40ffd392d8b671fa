#pragma once
// Headline numbers of a compiled map (what `foresight info` prints).
#include <cstdint>
#include <string>

#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight {

struct MapSummary {
  std::uint32_t format_version = 0;
  std::size_t nodes = 0;
  std::size_t edges = 0;
  std::size_t robot_edges = 0;       // robot-passable (hence human-passable too)
  std::size_t human_only_edges = 0;  // passable by a person only
  std::size_t impassable_edges = 0;  // too narrow for both (kept for visibility and connectivity)
  std::size_t destinations = 0;
  std::size_t free_cells = 0;  // free cells that map to a node
  std::int32_t components = 0;
  double max_cell_to_node_m = 0.0;  // geodesic, computed at compile time
  double mean_visible_nodes = 0.0;  // mean |O_k|
  double mean_fov_nodes = 0.0;      // mean FOV set size over directed edges
  int width_cells = 0, height_cells = 0;
  double resolution_m = 0.0;
};

MapSummary summarize(const CompiledMap& map);

// A manifest value by key, or `fallback`.
std::string manifest_value(const CompiledMap& map, const std::string& key, const std::string& fallback = "");

}  // namespace foresight

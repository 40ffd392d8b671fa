#pragma once
// How well the compiled graph covers the building (docs/map-compiler.md,
// "Graph quality"): one human-graph component per walkable region, one robot
// component per robot region, no node outside a walkable region, every
// walkable cell near a node of its own region. `compile` stores these in
// the manifest ("quality.*"), `info --json` prints them as `graph_quality`.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "foresight/preprocess/walkable_regions.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight {

struct GraphQuality {
  std::int32_t walkable_regions = 0;
  std::int32_t robot_regions = 0;
  std::int32_t human_components = 0;                // over human-passable edges, all nodes
  std::int32_t robot_components = 0;                // over robot-passable edges, nodes on drivable cells
  std::int32_t regions_with_split_graph = 0;        // walkable regions whose nodes form > 1 human component
  std::int32_t robot_regions_with_split_graph = 0;  // the same for robot regions and robot components
  double largest_component_node_share = 0.0;        // of all nodes, in the largest human component
  std::size_t impassable_edges = 0;                 // too narrow for both
  std::size_t nodes_outside_walkable = 0;
  double max_cell_to_node_m = 0.0;  // geodesic, over walkable cells
  // Cleanup (what the compiler ignored or dropped).
  std::size_t specks_ignored = 0;
  double speck_area_m2 = 0.0;
  std::size_t pockets_dropped = 0;
  double pocket_area_m2 = 0.0;
  double narrow_free_area_m2 = 0.0;       // free cells where no person fits
  std::size_t unknown_specks_filled = 0;  // enclosed unknown holes read as free
  std::int64_t unknown_cells_read_as_free = 0;
  std::size_t destinations_moved = 0;  // snapped into a walkable cell
};

// Everything but the cleanup counts, which the compiler fills in.
GraphQuality measure_graph_quality(const CompiledMap& map, const WalkableRegions& regions, double max_cell_to_node_m);

// (key, value) pairs for the manifest, keys prefixed "quality.".
std::vector<std::pair<std::string, std::string>> quality_manifest(const GraphQuality& quality);

}  // namespace foresight

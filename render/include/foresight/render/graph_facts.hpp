#pragma once
// Counts and components of the graph that several parts of a map picture
// show: the title and legend count edges, the node layer colours islands.
#include <cstddef>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::render {

// Human-graph component per node, ranked by size (0 = largest, ties by the
// smallest node id), and how many there are.
struct NodeComponents {
  std::vector<int> rank;
  int count = 0;
  double largest_share = 0.0;  // of all nodes, in the largest component
};
NodeComponents human_components(const CompiledMap& map);

struct EdgeCounts {
  std::size_t robot = 0, human_only = 0, impassable = 0;
  std::size_t shape_blocked = 0;  // of human_only + impassable: blocked by the footprint's shape
};
EdgeCounts count_edges(const CompiledMap& map);

// The robot's footprint cannot take edge `edge` although its width would do.
bool shape_blocked(const CompiledMap& map, std::size_t edge);

}  // namespace foresight::render

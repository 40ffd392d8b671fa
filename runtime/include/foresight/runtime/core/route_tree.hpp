#pragma once
// The robot's shortest routes from one node to every node, as a tree (one
// distance row): each node's parent is its smallest-id robot-passable
// neighbour on a shortest route from the root (within graph_route's metre-
// scale tolerance). Selectors that score every node (the full selector on
// maps without dense tables) walk this tree once instead of reconstructing
// one route per node, which would cost one distance row per node.
//
// The routes are shortest routes, like robot_route()'s; where two routes are
// equally long within 1 mm the two can pick different ones (robot_route()
// takes the smallest-id next node from the start, the tree the smallest-id
// previous node from the end). On data/find2, 116 of its 102,720 node pairs.
#include <cstdint>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/ids.hpp"

namespace foresight {

struct RouteTree {
  NodeId root;
  std::vector<NodeId> parent;       // invalid for the root and for nodes no route reaches
  std::vector<EdgeId> parent_edge;  // the edge from parent to node
  // Children of each node, ascending (CSR: children[child_offset[k] .. child_offset[k + 1])).
  std::vector<std::size_t> child_offset;
  std::vector<NodeId> children;

  bool reached(NodeId n) const { return n == root || parent[n.index()].valid(); }
  // Root first, `to` last; empty when `to` is not reached.
  std::vector<NodeId> route_to(NodeId to) const;
};

// Requires map.adjacency (rebuild_adjacency()).
RouteTree robot_route_tree(const CompiledMap& map, NodeId root);

}  // namespace foresight

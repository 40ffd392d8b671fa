#pragma once
// The robot's shortest routes from one node to every node, as a tree (one
// distance row): each node's parent is its smallest-id robot-passable
// neighbour on a shortest route from the root (within graph_route's metre-
// scale tolerance). Selectors that score every node (the full selector) walk
// this tree once instead of reconstructing one route per node, which would
// cost one distance row per node on maps without dense tables.
//
// The routes are shortest routes, like robot_route()'s; where two routes are
// equally long within 1 mm the two can pick different ones (robot_route()
// takes the smallest-id next node from the start, the tree the smallest-id
// previous node from the end). On data/find2, 116 of its 102,720 node pairs.
// sole_route() tells the routes where that cannot happen: no other route is
// within twice graph_route's tolerance of the shortest, so robot_route(map,
// root, k) is the tree's route (why: route_tree.cpp).
#include <cstdint>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/distance_rows.hpp"
#include "foresight/runtime/core/ids.hpp"

namespace foresight {

struct RouteTree {
  NodeId root;
  std::vector<NodeId> parent;       // invalid for the root and for nodes no route reaches
  std::vector<EdgeId> parent_edge;  // the edge from parent to node
  // Children of each node, ascending (CSR: children[child_offset[k] .. child_offset[k + 1])).
  std::vector<std::size_t> child_offset;
  std::vector<NodeId> children;
  // Per node: 1 when exactly one (neighbour, edge) pair leads into it within
  // twice graph_route's tolerance of its shortest distance, over an edge
  // longer than that; 0 for the root and for nodes not reached.
  std::vector<char> one_way_in;

  bool reached(NodeId n) const { return n == root || parent[n.index()].valid(); }
  // Root first, `to` last; empty when `to` is not reached.
  std::vector<NodeId> route_to(NodeId to) const;
  // The same into a caller's buffer (cleared first); false when not reached.
  bool route_to(NodeId to, std::vector<NodeId>& route) const;
  // True when `to` is reached, not the root, and one_way_in holds all along
  // its route: the route is the only near-shortest one, robot_route() gives it.
  bool sole_route(NodeId to) const;
};

// The robot-passable edges around each node, in adjacency order, as flat
// arrays: what the tree reads, built once per map by callers that build
// many trees.
struct RobotArcs {
  std::vector<std::uint32_t> start;  // node k's arcs: [start[k], start[k + 1])
  std::vector<NodeId> node;          // the neighbour
  std::vector<EdgeId> edge;
  std::vector<double> length_m;
};
// Requires map.adjacency (rebuild_adjacency()).
RobotArcs robot_arcs(const CompiledMap& map);

// Requires map.adjacency (rebuild_adjacency()).
RouteTree robot_route_tree(const CompiledMap& map, NodeId root);
// The same into `tree`, reusing its buffers (a selector builds one per
// decision); `arcs` = robot_arcs(map).
void robot_route_tree_into(const CompiledMap& map, const RobotArcs& arcs, NodeId root, RouteTree& tree);

// robot_route()'s step at every node toward every node, on maps with dense
// distance tables: what a selector needs to tell, for each node k, whether
// robot_route(root, k) is the tree's route without walking it against k's
// row (the deg-many tests per route node that robot_route() repeats).
// |nodes|^2 bytes (at most 4 MiB: dense tables stop at 2,048 nodes by
// default, the float table beside it is 4 bytes per pair).
struct RobotRouteSteps {
  static constexpr std::uint8_t kNone = 0xff;  // no first-try step fits (or x == k)
  std::size_t node_count = 0;
  // slot[k * node_count + x]: robot_route_step(map, row of k, x) as its
  // position among x's arcs (RobotArcs), or kNone.
  std::vector<std::uint8_t> slot;

  bool empty() const { return slot.empty(); }
  // Whether robot_route(tree.root, k) is tree.route_to(k) (k reached, not the root).
  bool gives_tree_route(const RobotArcs& arcs, const RouteTree& tree, NodeId k) const;
  // robot_route(from, to) into the buffers (cleared first) when its first try
  // succeeds, read off the table; false otherwise, and the caller asks
  // robot_route() (which then walks with a visited set, or finds no route).
  bool route(const RobotArcs& arcs, NodeId from, NodeId to, std::vector<NodeId>& nodes,
             std::vector<EdgeId>& edges) const;
};
// Empty when the map has no dense tables or a node has 255 or more robot arcs.
RobotRouteSteps robot_route_steps(const CompiledMap& map, const RobotArcs& arcs);

// Every node's route tree with robot_route()'s verdicts, for maps small
// enough to keep them all (a selector then builds no tree per decision).
struct RobotRouteForest {
  std::vector<RouteTree> tree;  // by root
  // plan_is_tree[root * n + k]: robot_route(root, k) is tree[root]'s route to k.
  std::vector<char> plan_is_tree;
  std::size_t node_count = 0;

  bool empty() const { return tree.empty(); }
  // The bytes it takes for `node_count` nodes (about), to decide whether to build it.
  static double bytes_for(std::size_t node_count);
};
// From `steps` = robot_route_steps(map, arcs) (not empty).
RobotRouteForest robot_route_forest(const CompiledMap& map, const RobotArcs& arcs, const RobotRouteSteps& steps);

// The tree's route from `root` to `to` alone, read off `from_root` (the
// root's distance row) and `arcs` = robot_arcs(map), without building the
// tree: true, with the route in `route` (root first), when it is the sole
// near-shortest route, which robot_route(map, root, to) then gives too;
// false otherwise (ties, or `to` not reached), and the caller asks
// robot_route(). O(route length x degree), where robot_route() needs the
// distance row of `to` (a Dijkstra on maps without dense tables).
bool sole_tree_route(const CompiledMap& map, const RobotArcs& arcs, const DistanceRow& from_root, NodeId root,
                     NodeId to, std::vector<NodeId>& route);

}  // namespace foresight

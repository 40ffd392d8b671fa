#pragma once
// Robot (and person) routes on the compiled graph, read off the distances to
// the route's end (one row: the dense table's, or one on-demand Dijkstra row
// on maps stored without tables): from each node take the neighbour v over a
// robot-passable edge with length(node, v) + dist(v, to) == dist(node, to)
// (within a metre-scale float tolerance), ties by the smaller node id.
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/ids.hpp"

namespace foresight {

// The shortest route over robot-passable edges, `from` first and `to` last;
// `{from}` when from == to; empty when `to` is unreachable for the robot, an
// id is out of range, or the distance table does not match the edges.
// Requires map.adjacency (rebuild_adjacency()).
std::vector<NodeId> robot_route(const CompiledMap& map, NodeId from, NodeId to);

// The same route into caller-owned buffers (cleared first), with the edge
// driven between consecutive nodes (edges.size() == nodes.size() - 1), for
// hot loops that reconstruct many routes. Returns false (buffers empty) when
// robot_route() would be empty.
bool robot_route(const CompiledMap& map, NodeId from, NodeId to, std::vector<NodeId>& nodes,
                 std::vector<EdgeId>& edges);

// robot_route()'s step from `at` toward the route's end whose distance row
// is `to_row` (first try: strictly nearer neighbours only): the neighbour and
// the edge, both invalid when none fits (robot_route() then walks again with
// a visited set). For tables of many routes' steps (route_tree.hpp).
Neighbor robot_route_step(const CompiledMap& map, const DistanceRow& to_row, NodeId at);

// The person's shortest walk over human-passable edges, read off the human
// distance table by the same rule (map matching of recorded walks).
bool human_route(const CompiledMap& map, NodeId from, NodeId to, std::vector<NodeId>& nodes,
                 std::vector<EdgeId>& edges);

// The shortest robot-passable edge joining a and b (either direction), or an
// invalid id when there is none. The edge robot_route() drives between two
// consecutive route nodes.
EdgeId robot_edge_between(const CompiledMap& map, NodeId a, NodeId b);

// Sum of the edge lengths along `route` (robot_edge_between for each pair);
// +inf if two consecutive nodes are not joined by a robot-passable edge.
double route_length_m(const CompiledMap& map, const std::vector<NodeId>& route);

// Nodes of the largest component over robot-passable edges, ascending; the
// component of the smallest node id wins a tie (where a simulated robot starts).
std::vector<NodeId> largest_robot_component(const CompiledMap& map);

}  // namespace foresight

#pragma once
// Walking an edge: its path through free space (GraphEdge::path, or the
// straight segment for hand-built graphs) in either direction, and node
// routes turned into one metric polyline. Everything that moves a person, a
// particle or the simulated robot between nodes goes through here, so no
// one cuts a corner the compiler routed around.
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/ids.hpp"

namespace foresight {

// The edge's path driven from `from` (one of its end nodes) to the other end:
// first point at `from`'s position, last at the other node's. Empty when
// `from` is not an end node of `edge`.
std::vector<Point2> edge_polyline(const CompiledMap& map, EdgeId edge, NodeId from);

// Appends edge_polyline(map, edge, from) without its first point (the caller
// already stands there).
void append_edge_polyline(const CompiledMap& map, EdgeId edge, NodeId from, std::vector<Point2>& out);

// The shortest human-passable edge joining a and b, or an invalid id.
EdgeId human_edge_between(const CompiledMap& map, NodeId a, NodeId b);

// How far a person walks from a to its neighbour b: the shortest
// human-passable edge's length; 0 when a == b; the straight distance when no
// such edge joins them (hand-built maps without adjacency).
double hop_length_m(const CompiledMap& map, NodeId a, NodeId b);

// The polyline through consecutive `nodes` along their human-passable edges
// (robot-passable when `robot`), repeated nodes collapsed; consecutive nodes
// without such an edge are joined by the straight segment. Needs map.adjacency.
std::vector<Point2> node_route_polyline(const CompiledMap& map, const std::vector<NodeId>& nodes, bool robot);

}  // namespace foresight

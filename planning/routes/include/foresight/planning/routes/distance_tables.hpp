#pragma once
// All-pairs shortest-path distances over the graph's robot-passable and
// human-passable edges (Boost.Graph Dijkstra from every node).
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight {

// Traveller (robot or person) is declared with the on-demand rows (runtime/core/distance_rows.hpp).
// Row-major N x N metres; kUnreachable where no path exists. `threads` > 1
// splits sources across threads; the result does not depend on it.
std::vector<float> all_pairs_distances(const std::vector<GraphNode>& nodes, const std::vector<GraphEdge>& edges,
                                       Traveller who, int threads = 1);

}  // namespace foresight

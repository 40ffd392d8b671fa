#pragma once
// Topo-metric graph from the medial axis (dissertation 5.4.1, 6.2): nodes
// about node_spacing_m apart along the skeleton, junctions at branch points,
// extra nodes where open areas stay uncovered; edges between nodes whose
// geodesic cells touch and that see each other; passability from clearance.
#include <string>
#include <vector>

#include "foresight/runtime/clearance_field.hpp"
#include "foresight/preprocess/free_components.hpp"
#include "foresight/runtime/agent_parameters.hpp"
#include "foresight/runtime/compiled_map.hpp"
#include "free_space_geometry.hpp"

namespace foresight::detail {

struct FixedNode {  // a scenario destination
  std::string name;
  Point2 position;
};

struct BuiltGraph {
  std::vector<GraphNode> nodes;
  std::vector<GraphEdge> edges;
  std::vector<std::int32_t> cell_to_node;
  double max_cell_to_node_m = 0.0;
  std::size_t skeleton_vertices = 0;    // after pruning
  std::size_t skeleton_branches = 0;
  std::size_t coverage_nodes = 0;       // added where the skeleton left areas uncovered
  std::size_t bridge_nodes = 0;         // added to keep a component's graph connected
};

BuiltGraph build_graph(const OccupancyGrid& grid, const FreeComponents& components, const ClearanceField& clearance,
                       const std::vector<SkeletonSegment>& skeleton, const std::vector<FixedNode>& fixed,
                       const AgentParameters& parameters);

}  // namespace foresight::detail

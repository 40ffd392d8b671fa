#pragma once
// Topo-metric graph from the medial axis (dissertation 5.4.1, 6.2), on the
// walkable regions (walkable_regions.hpp): nodes about node_spacing_m apart
// along the skeleton, junctions at branch points, extra nodes where the
// skeleton leaves walkable cells uncovered; an edge between every two nodes
// whose geodesic cells touch, along the shortest walkable path between them
// (docs/map-compiler.md).
#include <string>
#include <vector>

#include "foresight/preprocess/walkable_regions.hpp"
#include "foresight/runtime/core/agent_parameters.hpp"
#include "foresight/runtime/core/clearance_field.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "free_space_geometry.hpp"

namespace foresight::detail {

struct FixedNode {  // a scenario destination, already inside a walkable region
  std::string name;
  Point2 position;
};

struct BuiltGraph {
  std::vector<GraphNode> nodes;
  std::vector<GraphEdge> edges;  // every edge with its path (GraphEdge::path)
  std::vector<std::int32_t> cell_to_node;
  std::vector<std::int32_t> node_region;  // walkable region per node
  double max_cell_to_node_m = 0.0;        // over walkable cells, geodesic
  std::size_t skeleton_vertices = 0;      // after pruning
  std::size_t skeleton_branches = 0;
  std::size_t coverage_nodes = 0;      // added where the skeleton left walkable cells uncovered
  std::size_t robot_region_nodes = 0;  // added to robot regions that had none
  std::size_t merged_nodes = 0;        // removed for lying within half a spacing of another
  std::size_t robot_detours = 0;       // edges whose path leaves the shortest one to stay drivable
  std::size_t robot_links = 0;         // edges added or widened to connect a robot region
};

BuiltGraph build_graph(const OccupancyGrid& grid, const WalkableRegions& regions, const ClearanceField& clearance,
                       const std::vector<SkeletonSegment>& skeleton, const std::vector<FixedNode>& fixed,
                       const AgentParameters& parameters);

}  // namespace foresight::detail

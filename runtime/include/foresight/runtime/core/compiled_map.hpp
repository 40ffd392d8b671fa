#pragma once
// The compiled map: everything the robot needs at run time, computed once by
// `foresight compile` (preprocess/) and read by load_artifact() in
// milliseconds. Plain data; see docs/artifact-format.md for the file layout.
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "foresight/runtime/core/agent_parameters.hpp"
#include "foresight/runtime/core/cell_node_runs.hpp"
#include "foresight/runtime/core/distance_rows.hpp"
#include "foresight/runtime/core/edge_route.hpp"
#include "foresight/runtime/core/ids.hpp"
#include "foresight/runtime/core/occupancy_grid.hpp"
#include "foresight/runtime/core/person_model.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight {

enum class NodeKind : std::uint8_t { kCorridor = 0, kJunction = 1, kRoom = 2, kDestination = 3 };

const char* to_string(NodeKind kind);

struct GraphNode {
  Point2 position;
  NodeKind kind = NodeKind::kCorridor;
  double clearance_m = 0.0;  // distance from the node to the nearest non-free cell
  std::string name;          // destination name; empty for other kinds
};

struct GraphEdge {
  NodeId u, v;
  double length_m = 0.0;     // length of `path` (of the straight segment u-v when `path` is empty)
  double clearance_m = 0.0;  // smallest distance to a non-free cell along the path
  bool robot_passable = false;
  bool human_passable = false;
  // The walkable path from u's position to v's through free space (first
  // point = u, last = v), as the compiler found it; empty for hand-built
  // graphs, where the edge is the straight segment (edge_path.hpp).
  std::vector<Point2> path;
};

// One directed traversal of an edge, used to key the FOV sets.
struct Neighbor {
  NodeId node;
  EdgeId edge;
};

struct Destination {
  std::string name;
  NodeId node;
};

struct CompiledMap {
  std::uint32_t format_version = 0;
  std::uint64_t source_hash = 0;                              // hash of the map image, map YAML and scenario text
  std::vector<std::pair<std::string, std::string>> manifest;  // parameters, tool version, inputs

  AgentParameters parameters;
  OccupancyGrid grid;

  std::vector<GraphNode> nodes;
  std::vector<GraphEdge> edges;
  std::vector<Destination> destinations;

  // cell_to_node[grid.index(x, y)]: geodesically nearest node, -1 for cells that
  // are not free or not reachable from any node. Dense as the compiler (or a
  // test) builds it; a loaded map keeps the artifact's runs instead
  // (cell_to_node empty, cell_to_node_runs set). Read through cell_node().
  std::vector<std::int32_t> cell_to_node;
  CellNodeRuns cell_to_node_runs;
  // Walkable region per node: the 4-connected regions of free cells where a
  // person fits (docs/map-compiler.md), numbered 0 .. component_count - 1.
  std::vector<std::int32_t> node_component;
  std::int32_t component_count = 0;

  // O_k: nodes inside node k's 360° visibility polygon within range (k included), sorted.
  std::vector<std::vector<NodeId>> visible_nodes;
  // Node k's visibility polygon (clipped to nothing; range is applied to O_k only).
  std::vector<std::vector<Point2>> visibility_polygons;
  // FOV set for driving along edge e: index 2e for u->v, 2e+1 for v->u; the
  // subset of O_from inside the fov_deg cone around the edge heading.
  std::vector<std::vector<NodeId>> fov_nodes;

  // The robot's route along each edge (index = edge index); empty for maps
  // built by hand. Distance tables use the edge lengths (GraphEdge::length_m).
  std::vector<EdgeRoute> edge_routes;

  // Shortest-path distances in metres, row-major N x N; +inf when unreachable.
  // Dense tables are stored for small maps only (docs/artifact-format.md,
  // "Distances"); when a table is empty, robot_distance() and friends compute
  // rows on demand (distance_rows.hpp) with the same values.
  std::vector<float> robot_distance_m;
  std::vector<float> human_distance_m;

  // The person's habits on this graph: destination transitions and typical
  // paths (built from the scenario at compile time; person.human = parameters.human).
  PersonModel person;

  // Simplified free-space boundary rings (outer boundaries CCW, holes CW).
  std::vector<std::vector<Point2>> free_space_rings;

  // Derived on load (not stored): adjacency lists per node, and the on-demand
  // distance rows used when the dense tables are absent.
  std::vector<std::vector<Neighbor>> adjacency;
  DistanceRows robot_rows;
  DistanceRows human_rows;

  std::size_t node_count() const { return nodes.size(); }
  // The cell table, whichever form it is in.
  std::size_t cell_node_count() const { return cell_to_node.empty() ? cell_to_node_runs.size() : cell_to_node.size(); }
  std::int32_t cell_node(std::size_t cell) const {
    return cell_to_node.empty() ? cell_to_node_runs.node(cell) : cell_to_node[cell];
  }
  // Cells mapped to a node (cell_node >= 0).
  std::size_t mapped_cell_count() const;
  float robot_distance(NodeId a, NodeId b) const {
    return robot_distance_m.empty() ? robot_rows.distance(a, b)
                                    : robot_distance_m[a.index() * nodes.size() + b.index()];
  }
  float human_distance(NodeId a, NodeId b) const {
    return human_distance_m.empty() ? human_rows.distance(a, b)
                                    : human_distance_m[a.index() * nodes.size() + b.index()];
  }
  // Every node's distance from `source`, for loops over many targets.
  DistanceRow robot_distances_from(NodeId source) const {
    return robot_distance_m.empty() ? robot_rows.from(source)
                                    : DistanceRow(&robot_distance_m[source.index() * nodes.size()], nullptr);
  }
  DistanceRow human_distances_from(NodeId source) const {
    return human_distance_m.empty() ? human_rows.from(source)
                                    : DistanceRow(&human_distance_m[source.index() * nodes.size()], nullptr);
  }
  bool has_dense_distances() const { return !robot_distance_m.empty() && !human_distance_m.empty(); }
  // Node of the cell containing a world point, or an invalid id.
  NodeId node_at(double x_m, double y_m) const;
  const std::vector<NodeId>& fov_set(EdgeId edge, bool from_u) const {
    return fov_nodes[edge.index() * 2 + (from_u ? 0 : 1)];
  }
  // Rebuilds `adjacency` and the on-demand distance rows from `edges`.
  void rebuild_adjacency();

  // A map assembled by hand (tests, tools, other compilers): rebuilds the
  // adjacency and checks every rule of validate() (map_validation.hpp), so it
  // meets the same contract as a loaded artifact. Throws MapInvariantError.
  static CompiledMap from_parts(CompiledMap parts);
};

constexpr float kUnreachable = std::numeric_limits<float>::infinity();

}  // namespace foresight

#pragma once
// compile_map(): a loaded map plus a scenario -> the compiled artifact
// (graph, cell->node, visibility, passability, distance tables).
#include <optional>
#include <string>
#include <vector>

#include "foresight/preprocess/graph_quality.hpp"
#include "foresight/preprocess/map_source.hpp"
#include "foresight/preprocess/scenario.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/progress.hpp"
#include "foresight/runtime/core/resource_limits.hpp"

namespace foresight {

struct CompileOptions {
  int threads = 2;  // for the distance tables; the artifact does not depend on it
  // OctoMap height band from the command line; overrides the scenario's.
  std::optional<double> z_min_m, z_max_m;
  // Graph size checked before the distance tables are allocated
  // (max_graph_nodes, max_distance_table_bytes); throws InputError naming the map.
  ResourceLimits limits;
};

// What happened, for progress output and benchmarks (not stored in the artifact).
struct CompileReport {
  std::size_t traced_vertices = 0;      // pixel-boundary corners before simplification
  std::size_t simplified_vertices = 0;  // after CGAL Polyline_simplification_2
  std::size_t skeleton_segments = 0;    // medial-axis pieces inside free space
  std::size_t skeleton_vertices = 0;    // after spur pruning
  std::size_t coverage_nodes = 0;
  std::size_t robot_region_nodes = 0;  // added to robot regions that had no node
  std::size_t merged_nodes = 0;        // removed within half a spacing of another node
  std::size_t robot_detours = 0;       // edges that leave the shortest path to stay drivable
  std::size_t robot_links = 0;         // edges added or widened to connect robot regions
  std::size_t visibility_fallback_nodes = 0;  // nodes outside every free face after simplification
  double max_cell_to_node_m = 0.0;
  GraphQuality quality;  // also in the manifest ("quality.*")
  std::vector<std::pair<std::string, double>> stage_seconds;
};

CompiledMap compile_map(const LoadedMap& map, const Scenario& scenario, const CompileOptions& options,
                        ProgressSink& progress, CompileReport* report = nullptr);

// Loads a scenario.yaml or a bare map (map.yaml, .bt, .ot) and compiles it.
CompiledMap compile_file(const std::string& path, const CompileOptions& options, ProgressSink& progress,
                         CompileReport* report = nullptr);

}  // namespace foresight

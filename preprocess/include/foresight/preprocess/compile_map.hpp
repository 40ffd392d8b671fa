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

// Whether the artifact stores the N x N distance tables (docs/artifact-format.md, "Distances").
enum class DistanceStorage {
  kAuto,      // dense up to CompileOptions::dense_distance_max_nodes nodes, else on demand
  kDense,     // always store the tables (refused beyond limits.max_distance_table_bytes)
  kOnDemand,  // never: the runtime runs Dijkstra per source row, cached (distance_rows.hpp)
};

// Default threshold: 2048 nodes = 32 MiB of tables, read in about 20 ms; beyond
// it the tables dominate the file and the load time (benchmarks.md, "Building scale").
constexpr std::int64_t kDefaultDenseDistanceMaxNodes = 2048;

struct CompileOptions {
  int threads = 2;  // for the distance tables; the artifact does not depend on it
  DistanceStorage distance_tables = DistanceStorage::kAuto;
  std::int64_t dense_distance_max_nodes = kDefaultDenseDistanceMaxNodes;
  // OctoMap height band from the command line; overrides the scenario's.
  std::optional<double> z_min_m, z_max_m;
  // Graph size checked before the distance tables are allocated
  // (max_graph_nodes; max_distance_table_bytes when the tables are stored);
  // throws InputError naming the map.
  ResourceLimits limits;
};

// What happened, for progress output and benchmarks (not stored in the artifact).
struct CompileReport {
  std::size_t traced_vertices = 0;      // pixel-boundary corners before simplification
  std::size_t simplified_vertices = 0;  // after CGAL Polyline_simplification_2
  std::size_t skeleton_segments = 0;    // medial-axis pieces inside free space
  std::size_t skeleton_vertices = 0;    // after spur pruning
  std::size_t coverage_nodes = 0;
  std::size_t robot_region_nodes = 0;         // added to robot regions that had no node
  std::size_t merged_nodes = 0;               // removed within half a spacing of another node
  std::size_t robot_detours = 0;              // edges that leave the shortest path to stay drivable
  std::size_t robot_links = 0;                // edges added or widened to connect robot regions
  std::size_t visibility_fallback_nodes = 0;  // nodes outside every free face after simplification
  double max_cell_to_node_m = 0.0;
  GraphQuality quality;  // also in the manifest ("quality.*")
  std::vector<std::pair<std::string, double>> stage_seconds;
  // Every file the compile read (scenario, map YAML, image or OctoMap), in
  // reading order: what a build system rebuilds the artifact on
  // (`foresight compile --depfile`, foresight_compile_map()).
  std::vector<std::string> input_files;
};

// Whether a graph of `node_count` nodes gets dense tables under `options`.
bool stores_dense_distances(std::size_t node_count, const CompileOptions& options);

CompiledMap compile_map(const LoadedMap& map, const Scenario& scenario, const CompileOptions& options,
                        ProgressSink& progress, CompileReport* report = nullptr);

// Loads a scenario.yaml or a bare map (map.yaml, .bt, .ot) and compiles it.
CompiledMap compile_file(const std::string& path, const CompileOptions& options, ProgressSink& progress,
                         CompileReport* report = nullptr);

}  // namespace foresight

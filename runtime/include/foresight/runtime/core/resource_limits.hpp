#pragma once
// How large a map foresight accepts before it spends the memory (docs/maps-and-scenarios.md,
// "Size limits"). The dense distance tables are the quadratic part (two N x N
// float tables, 8 N^2 bytes), stored only up to a node threshold; everything
// else grows with the cells and the nodes. A map over a limit is refused with
// one line naming the file, the quantity and the limit (exit 2 in the CLI).
#include <cstdint>

namespace foresight {

struct ResourceLimits {
  std::int64_t max_grid_cells = 50'000'000;  // occupancy cells (image pixels, projected OctoMap cells)
  std::int64_t max_graph_nodes = 25'000;
  std::int64_t max_distance_table_bytes = std::int64_t{4} << 30;  // both tables together
  std::int64_t max_artifact_bytes = std::int64_t{6} << 30;        // a .fsm the loader reads
  // Estimated peak memory (compile_memory_estimate_bytes, load_memory_estimate_bytes),
  // checked before the big allocations.
  std::int64_t max_compile_memory_bytes = std::int64_t{4} << 30;
  std::int64_t max_load_memory_bytes = std::int64_t{2} << 30;
};

// Peak memory of compiling a grid of `cells` cells, per cell, and the
// allocator's and program's base: measured on generated floors of 0.4 to 16
// million cells (docs/benchmarks.md, "Building scale": 54-56 bytes per cell
// from 5.8 million cells on), rounded up.
constexpr std::int64_t kCompileBytesPerCell = 64;
constexpr std::int64_t kCompileBaseBytes = std::int64_t{48} << 20;

// Estimated peak memory of compile_map: the grid stages, plus the dense
// tables when they are stored (dense_table_nodes = N, else 0).
constexpr std::int64_t compile_memory_estimate_bytes(std::int64_t cells, std::int64_t dense_table_nodes) {
  return kCompileBaseBytes + kCompileBytesPerCell * cells + 8 * dense_table_nodes * dense_table_nodes;
}

// Estimated peak memory of load_artifact: the file's bytes twice (read, then
// decoded into vectors of about their size) plus the per-cell tables, which
// the file stores run-length encoded (5 bytes per cell decoded).
constexpr std::int64_t load_memory_estimate_bytes(std::int64_t file_bytes, std::int64_t cells) {
  return 2 * file_bytes + 5 * cells;
}

// Bytes of the two all-pairs distance tables of an n-node graph.
constexpr std::int64_t distance_table_bytes(std::int64_t node_count) {
  return 2 * node_count * node_count * static_cast<std::int64_t>(sizeof(float));
}

}  // namespace foresight

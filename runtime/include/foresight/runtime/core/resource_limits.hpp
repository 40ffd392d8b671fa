#pragma once
// How large a map foresight accepts before it spends the memory (docs/maps-and-scenarios.md,
// "Size limits"). The distance tables are the quadratic part: two N x N float
// tables, 8 N^2 bytes. A map over a limit is refused with one line naming the
// file, the quantity and the limit (exit 2 in the CLI).
#include <cstdint>

namespace foresight {

struct ResourceLimits {
  std::int64_t max_grid_cells = 50'000'000;  // occupancy cells (image pixels, projected OctoMap cells)
  std::int64_t max_graph_nodes = 25'000;
  std::int64_t max_distance_table_bytes = std::int64_t{4} << 30;  // both tables together
  std::int64_t max_artifact_bytes = std::int64_t{6} << 30;        // a .fsm the loader reads
};

// Bytes of the two all-pairs distance tables of an n-node graph.
constexpr std::int64_t distance_table_bytes(std::int64_t node_count) {
  return 2 * node_count * node_count * static_cast<std::int64_t>(sizeof(float));
}

}  // namespace foresight

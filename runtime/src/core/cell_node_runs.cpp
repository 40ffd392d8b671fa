#include "foresight/runtime/core/cell_node_runs.hpp"

#include <stdexcept>

namespace foresight {

CellNodeRuns CellNodeRuns::from_dense(const std::vector<std::int32_t>& nodes) {
  CellNodeRuns runs;
  for (std::size_t i = 0; i < nodes.size();) {
    std::size_t j = i + 1;
    while (j < nodes.size() && nodes[j] == nodes[i]) ++j;
    runs.first_cell_.push_back(i);
    runs.value_.push_back(nodes[i]);
    i = j;
  }
  runs.cell_count_ = nodes.size();
  return runs;
}

void CellNodeRuns::append_run(std::int32_t node, std::uint32_t length) {
  if (length == 0) throw std::invalid_argument("cell node runs: a run of length 0");
  first_cell_.push_back(cell_count_);
  value_.push_back(node);
  cell_count_ += length;
}

}  // namespace foresight

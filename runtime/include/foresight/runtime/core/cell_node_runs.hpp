#pragma once
// The cell -> node table run-length encoded: on a floor of millions of cells
// the dense table is 4 bytes a cell (64 MB at 200 x 200 m and 5 cm), while a
// row of cells changes node only every metre or so. The artifact stores the
// runs (docs/artifact-format.md, C2ND) and a loaded map keeps them as they
// are: a lookup is a binary search over the runs' first cells.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace foresight {

class CellNodeRuns {
 public:
  CellNodeRuns() = default;
  static CellNodeRuns from_dense(const std::vector<std::int32_t>& nodes);
  // Runs in cell order (value, length >= 1); throws std::invalid_argument on a zero length.
  void append_run(std::int32_t node, std::uint32_t length);

  std::size_t size() const { return cell_count_; }
  bool empty() const { return cell_count_ == 0; }
  std::size_t run_count() const { return first_cell_.size(); }
  std::int32_t node(std::size_t cell) const {
    const auto it = std::upper_bound(first_cell_.begin(), first_cell_.end(), cell);
    return value_[static_cast<std::size_t>(it - first_cell_.begin()) - 1];
  }
  // Run r: cells [first_cell(r), first_cell(r) + length(r)) hold node value(r).
  std::size_t first_cell(std::size_t r) const { return first_cell_[r]; }
  std::size_t length(std::size_t r) const {
    return (r + 1 < first_cell_.size() ? first_cell_[r + 1] : cell_count_) - first_cell_[r];
  }
  std::int32_t value(std::size_t r) const { return value_[r]; }

 private:
  std::vector<std::size_t> first_cell_;
  std::vector<std::int32_t> value_;
  std::size_t cell_count_ = 0;
};

}  // namespace foresight

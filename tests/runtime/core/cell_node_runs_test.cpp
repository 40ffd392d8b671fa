// The run-length cell -> node table a loaded map keeps (cell_node_runs.hpp).
#include "foresight/runtime/core/cell_node_runs.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace foresight {
namespace {

TEST(CellNodeRuns, LooksUpEveryCellAsTheDenseTableDoes) {
  const std::vector<std::int32_t> dense = {-1, -1, 0, 0, 0, 3, 3, -1, 2, 2, 2, 2, 5};
  const CellNodeRuns runs = CellNodeRuns::from_dense(dense);
  ASSERT_EQ(runs.size(), dense.size());
  EXPECT_EQ(runs.run_count(), 6u);  // maximal runs
  for (std::size_t c = 0; c < dense.size(); ++c) EXPECT_EQ(runs.node(c), dense[c]) << c;
  std::size_t covered = 0;
  for (std::size_t r = 0; r < runs.run_count(); ++r) {
    EXPECT_EQ(runs.first_cell(r), covered);
    covered += runs.length(r);
  }
  EXPECT_EQ(covered, dense.size());
}

TEST(CellNodeRuns, AppendedRunsMatchFromDenseAndRejectEmptyRuns) {
  CellNodeRuns built;
  built.append_run(-1, 2);
  built.append_run(4, 3);
  const CellNodeRuns expected = CellNodeRuns::from_dense({-1, -1, 4, 4, 4});
  ASSERT_EQ(built.size(), expected.size());
  for (std::size_t c = 0; c < built.size(); ++c) EXPECT_EQ(built.node(c), expected.node(c));
  EXPECT_THROW(built.append_run(1, 0), std::invalid_argument);
  EXPECT_TRUE(CellNodeRuns::from_dense({}).empty());
}

}  // namespace
}  // namespace foresight

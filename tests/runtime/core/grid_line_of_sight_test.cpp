#include "foresight/runtime/core/grid_line_of_sight.hpp"

#include <gtest/gtest.h>

namespace foresight {
namespace {

// 5 x 5 free grid at 1 m with a wall cell at (2, 2).
OccupancyGrid grid_with_pillar() {
  OccupancyGrid g;
  g.width_cells = g.height_cells = 5;
  g.resolution_m = 1.0;
  g.cells.assign(25, CellState::kFree);
  g.cells[g.index(2, 2)] = CellState::kOccupied;
  return g;
}

TEST(GridLineOfSight, BlockedThroughAnOccupiedCell) {
  const auto g = grid_with_pillar();
  EXPECT_FALSE(grid_line_of_sight(g, {0.5, 2.5}, {4.5, 2.5}));
  EXPECT_FALSE(grid_line_of_sight(g, {0.5, 0.5}, {4.5, 4.5}));  // diagonal through the pillar
  EXPECT_TRUE(grid_line_of_sight(g, {0.5, 1.5}, {4.5, 1.5}));
  EXPECT_TRUE(grid_line_of_sight(g, {0.5, 4.5}, {4.5, 3.5}));
}

TEST(GridLineOfSight, CornerCrossingNeedsBothSideCellsFree) {
  auto g = grid_with_pillar();
  // From cell (1,0) to cell (2,1) the ray passes exactly through the corner
  // (2,1); it is blocked once both cells beside that corner are occupied.
  EXPECT_TRUE(grid_line_of_sight(g, {1.5, 0.5}, {2.5, 1.5}));
  g.cells[g.index(1, 1)] = CellState::kOccupied;
  g.cells[g.index(2, 0)] = CellState::kOccupied;
  EXPECT_FALSE(grid_line_of_sight(g, {1.5, 0.5}, {2.5, 1.5}));
}

TEST(GridLineOfSight, UnknownAndOutsideBlock) {
  auto g = grid_with_pillar();
  g.cells[g.index(0, 4)] = CellState::kUnknown;
  EXPECT_FALSE(grid_line_of_sight(g, {0.5, 3.5}, {0.5, 4.5}));
  EXPECT_FALSE(grid_line_of_sight(g, {0.5, 0.5}, {-0.5, 0.5}));
}

}  // namespace
}  // namespace foresight

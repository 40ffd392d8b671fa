// GeodesicPartition (geodesic_partition.cpp) on tiny grids of 1 m cells with
// distances worked out by hand: the geodesically nearest seed wins over the
// Euclidean one across a wall, diagonals never cut a corner, ties go to the
// smaller node id, and the extension to free cells outside the partition
// stays in its own room.
#include "foresight/preprocess/geodesic_partition.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "foresight/runtime/core/occupancy_grid.hpp"
#include "grid_builder.hpp"

namespace foresight::test {
namespace {

const double kSqrt2 = std::sqrt(2.0);

// Label 0 on every free cell, -1 elsewhere.
std::vector<std::int32_t> free_cells(const OccupancyGrid& g) {
  std::vector<std::int32_t> label(g.cell_count(), -1);
  for (std::size_t c = 0; c < label.size(); ++c) label[c] = g.cells[c] == CellState::kFree ? 0 : -1;
  return label;
}

// 11 x 7 cells of 1 m, all free but a wall in column 5, rows 0..4; the two
// halves meet through the gap (5,5), (5,6) at the top:
//   y=6  . . . . . . . . . . .
//   y=5  . . . . . . . . . . .
//   y=4  . . . . . # . . . . .
//   ...            #
//   y=0  A . . . P # B . . . .
GridBuilder wall_with_gap() {
  GridBuilder b(11.0, 7.0, 1.0);
  b.carve(0.0, 0.0, 11.0, 7.0).block(5.0, 0.0, 6.0, 5.0);
  return b;
}

TEST(GeodesicPartition, NearestSeedIsGeodesicNotEuclideanAcrossAWall) {
  const GridBuilder b = wall_with_gap();
  const OccupancyGrid& g = b.map.grid;
  const auto traversable = free_cells(g);
  const std::size_t a = g.index(0, 0), p = g.index(4, 0), bcell = g.index(6, 0);
  // P = (4,0) is 2 m from B = (6,0) in a straight line, through the wall,
  // and 4 m from A = (0,0). Around the wall, P to B is 12 m: up column 4 to
  // (4,5) (5), across the gap to (6,5) (2; no diagonal past the wall's top
  // cell (5,4)), down to B (5).
  GeodesicPartition only_b(g, traversable);
  only_b.add_source(bcell, 1);
  EXPECT_FLOAT_EQ(only_b.distance_m()[p], 12.0f);

  GeodesicPartition both(g, traversable);
  both.add_sources({{a, 0}, {bcell, 1}});
  EXPECT_EQ(both.nearest_node()[p], 0);
  EXPECT_FLOAT_EQ(both.distance_m()[p], 4.0f);
  for (int y = 0; y <= 4; ++y) {  // each side of the wall keeps its own seed
    for (int x = 0; x <= 4; ++x) EXPECT_EQ(both.nearest_node()[g.index(x, y)], 0) << x << "," << y;
    for (int x = 6; x <= 10; ++x) EXPECT_EQ(both.nearest_node()[g.index(x, y)], 1) << x << "," << y;
  }
  // The path from P back to A runs straight along row 0.
  const std::vector<std::size_t> expected{p, g.index(3, 0), g.index(2, 0), g.index(1, 0), a};
  EXPECT_EQ(both.path_to_source(p), expected);
  EXPECT_EQ(both.parent(a), a);
}

TEST(GeodesicPartition, FarthestCellIsAroundTheWall) {
  // From A = (0,0) alone, the farthest cell is (10,0): A to (4,5) is
  // 4 sqrt2 + 1, then (5,5), (6,5) (2), then (10,1) (4 sqrt2) and (10,0)
  // (1): 4 + 8 sqrt2 = 15.314 m.
  const GridBuilder b = wall_with_gap();
  const OccupancyGrid& g = b.map.grid;
  const auto traversable = free_cells(g);
  GeodesicPartition part(g, traversable);
  part.add_source(g.index(0, 0), 0);
  double d = 0.0;
  EXPECT_EQ(part.farthest_cell(&d), g.index(10, 0));
  EXPECT_NEAR(d, 4.0 + 8.0 * kSqrt2, 1e-4);
  // The gap cell (5,5): 4 sqrt2 + 1 to (4,5), + 1.
  EXPECT_NEAR(part.distance_m()[g.index(5, 5)], 4.0 * kSqrt2 + 2.0, 1e-5);

  GeodesicPartition none(g, traversable);
  EXPECT_EQ(none.nearest_node()[g.index(3, 3)], -1);
  none.farthest_cell(&d);
  EXPECT_TRUE(std::isinf(d)) << "no source: every cell is infinitely far";
}

TEST(GeodesicPartition, DiagonalsNeverCutACorner) {
  // 3 x 3 cells, free (0,0) and (1,1) only: they touch at a corner between
  // two occupied cells, so (1,1) is unreachable from (0,0). Freeing (1,0)
  // opens the way round: 2 m (two straight steps; the diagonal still needs
  // (0,1) free).
  GridBuilder b(3.0, 3.0, 1.0);
  auto& g = b.map.grid;
  g.cells[g.index(0, 0)] = CellState::kFree;
  g.cells[g.index(1, 1)] = CellState::kFree;
  {
    const auto traversable = free_cells(g);
    GeodesicPartition part(g, traversable);
    part.add_source(g.index(0, 0), 0);
    EXPECT_EQ(part.nearest_node()[g.index(1, 1)], -1);
    EXPECT_TRUE(std::isinf(part.distance_m()[g.index(1, 1)]));
  }
  g.cells[g.index(1, 0)] = CellState::kFree;
  const auto traversable = free_cells(g);
  GeodesicPartition part(g, traversable);
  part.add_source(g.index(0, 0), 0);
  EXPECT_EQ(part.nearest_node()[g.index(1, 1)], 0);
  EXPECT_FLOAT_EQ(part.distance_m()[g.index(1, 1)], 2.0f);
}

TEST(GeodesicPartition, TiesGoToTheSmallerNodeAndBatchEqualsOneByOne) {
  // A row of 5 cells, node 1 at x = 0 and node 0 at x = 4: x = 2 is 2 m
  // from both and goes to node 0; so nodes are [1, 1, 0, 0, 0].
  GridBuilder row(5.0, 1.0, 1.0);
  row.carve(0.0, 0.0, 5.0, 1.0);
  const OccupancyGrid& r = row.map.grid;
  const auto row_cells = free_cells(r);
  GeodesicPartition batch(r, row_cells);
  batch.add_sources({{r.index(0, 0), 1}, {r.index(4, 0), 0}});
  EXPECT_EQ(batch.nearest_node(), (std::vector<std::int32_t>{1, 1, 0, 0, 0}));
  EXPECT_EQ(batch.distance_m(), (std::vector<float>{0, 1, 2, 1, 0}));

  // On the walled grid, three sources at once give the same partition and
  // distances as adding them one by one in ascending node order.
  const GridBuilder b = wall_with_gap();
  const OccupancyGrid& g = b.map.grid;
  const auto traversable = free_cells(g);
  const std::vector<std::pair<std::size_t, std::int32_t>> sources{
      {g.index(0, 0), 0}, {g.index(6, 0), 1}, {g.index(5, 6), 2}};
  GeodesicPartition all(g, traversable), one_by_one(g, traversable);
  all.add_sources(sources);
  for (const auto& [cell, node] : sources) one_by_one.add_source(cell, node);
  EXPECT_EQ(all.nearest_node(), one_by_one.nearest_node());
  EXPECT_EQ(all.distance_m(), one_by_one.distance_m());
  // (4,6) is 1 m from node 2 at (5,6); (4,0) 4 m from node 0, 5 + sqrt2 from node 2.
  EXPECT_EQ(all.nearest_node()[g.index(4, 6)], 2);
  EXPECT_EQ(all.nearest_node()[g.index(4, 0)], 0);
}

TEST(GeodesicPartition, FreeCellsOutsideThePartitionStayInTheirRoom) {
  // The walled grid with only columns 0..3 and 7..10 in the partition; A =
  // (0,0) is node 0, B = (7,0) node 1. The free cell (4,0) at the foot of
  // the wall is 3 m from B in a straight line but 4 m from A; it takes A,
  // one step out of A's cells, not B, whose cells it reaches only round
  // the wall (up to (7,4), through the gap, down column 4: 11 + sqrt2 m).
  // Likewise (6,0) takes B.
  const GridBuilder b = wall_with_gap();
  const OccupancyGrid& g = b.map.grid;
  std::vector<std::int32_t> traversable = free_cells(g);
  for (int y = 0; y < g.height_cells; ++y) {
    for (int x = 4; x <= 6; ++x) traversable[g.index(x, y)] = -1;
  }
  GeodesicPartition part(g, traversable);
  part.add_sources({{g.index(0, 0), 0}, {g.index(7, 0), 1}});
  EXPECT_EQ(part.nearest_node()[g.index(4, 0)], -1) << "outside the partition itself";
  const auto extended = part.nearest_over_free_cells();
  EXPECT_EQ(extended[g.index(4, 0)], 0);
  EXPECT_EQ(extended[g.index(6, 0)], 1);
  EXPECT_EQ(extended[g.index(5, 0)], -1) << "the wall is not free";
  for (int y = 0; y < g.height_cells; ++y) {  // every free cell reached, partition cells unchanged
    for (int x = 0; x < g.width_cells; ++x) {
      const std::size_t c = g.index(x, y);
      if (!g.is_free(x, y)) continue;
      EXPECT_GE(extended[c], 0) << x << "," << y;
      if (traversable[c] >= 0) {
        EXPECT_EQ(extended[c], part.nearest_node()[c]) << x << "," << y;
      }
    }
  }

  // A free cell cut off from every partition cell by occupied ones gets -1:
  // a row . . # . with the partition on the first two cells.
  GridBuilder row(4.0, 1.0, 1.0);
  row.carve(0.0, 0.0, 4.0, 1.0).block(2.0, 0.0, 3.0, 1.0);
  const OccupancyGrid& r = row.map.grid;
  const std::vector<std::int32_t> left{0, 0, -1, -1};
  GeodesicPartition cut(r, left);
  cut.add_source(r.index(0, 0), 0);
  EXPECT_EQ(cut.nearest_over_free_cells(), (std::vector<std::int32_t>{0, 0, -1, -1}));
}

}  // namespace
}  // namespace foresight::test

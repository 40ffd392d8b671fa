// Map cleanup (specks left out of the skeleton, enclosed unknown holes read
// as free) and walkable regions on small grids with known answers.
#include "foresight/preprocess/map_cleanup.hpp"

#include <gtest/gtest.h>

#include "foresight/preprocess/walkable_regions.hpp"
#include "grid_builder.hpp"

namespace foresight {
namespace {

using test::GridBuilder;

CellState at(const OccupancyGrid& g, double x_m, double y_m) {
  return g.at(g.world_to_cell_x(x_m), g.world_to_cell_y(y_m));
}

TEST(MapCleanup, SmallEnclosedSpecksLeaveTheSkeletonGridOnly) {
  // A 4 x 4 m room at 0.1 m with a 1-cell speck, a 2 x 2 cell speck and a
  // 0.6 x 0.6 m table; the walls touch the border.
  GridBuilder b(5.0, 5.0, 0.1);
  b.carve(0.5, 0.5, 4.5, 4.5).block(1.0, 1.0, 1.1, 1.1).block(2.0, 2.0, 2.2, 2.2).block(3.0, 3.0, 3.6, 3.6);
  const SpeckCleanup c = remove_specks(b.map.grid, 0.05);  // 5 cells
  EXPECT_EQ(c.specks, 2u);
  EXPECT_EQ(c.speck_cells, 1 + 4);
  EXPECT_EQ(at(c.skeleton_grid, 1.05, 1.05), CellState::kFree);
  EXPECT_EQ(at(c.skeleton_grid, 2.15, 2.15), CellState::kFree);
  EXPECT_EQ(at(c.skeleton_grid, 3.3, 3.3), CellState::kOccupied) << "the table is no speck";
  EXPECT_EQ(at(c.skeleton_grid, 0.2, 0.2), CellState::kOccupied) << "walls touch the border";
  EXPECT_EQ(at(b.map.grid, 1.05, 1.05), CellState::kOccupied) << "the input is untouched";
  EXPECT_EQ(remove_specks(b.map.grid, 0.0).specks, 0u) << "0 keeps every speck";
}

TEST(MapCleanup, OnlyUnknownHolesEnclosedByFreeCellsReadAsFree) {
  GridBuilder b(5.0, 5.0, 0.1);
  b.carve(0.5, 0.5, 4.5, 4.5);
  b.set(1.0, 1.0, 1.3, 1.3, CellState::kUnknown);  // a hole in the room: 9 cells
  b.set(2.0, 2.0, 2.2, 2.2, CellState::kUnknown);  // 4 cells next to ...
  b.block(2.2, 2.0, 2.3, 2.2);                     // ... an occupied speck
  b.set(0.5, 3.0, 0.8, 3.3, CellState::kUnknown);  // against the wall
  MapCleanupParameters p;
  p.unknown_speck_area_m2 = 0.2;  // 20 cells
  OccupancyGrid g = b.map.grid;
  const UnknownCleanup u = apply_unknown_policy(g, p);
  EXPECT_EQ(u.specks, 1u);
  EXPECT_EQ(u.cells_made_free, 9);
  EXPECT_EQ(at(g, 1.15, 1.15), CellState::kFree);
  EXPECT_EQ(at(g, 2.05, 2.05), CellState::kUnknown) << "touches an occupied cell";
  EXPECT_EQ(at(g, 0.65, 3.15), CellState::kUnknown) << "part of the wall's edge";

  p.unknown_speck_area_m2 = 0.05;  // smaller than the hole
  OccupancyGrid small = b.map.grid;
  EXPECT_EQ(apply_unknown_policy(small, p).specks, 0u);

  p.unknown_is_free = true;
  OccupancyGrid all = b.map.grid;
  const UnknownCleanup everything = apply_unknown_policy(all, p);
  EXPECT_EQ(everything.cells_made_free, 9 + 4 + 9);
  for (CellState c : all.cells) EXPECT_NE(c, CellState::kUnknown);
}

TEST(WalkableRegions, APersonFitsWhereTheRobotDoesNot) {
  // Two 2 x 2 m rooms at 0.05 m joined by a 0.5 m slit: walkable for a
  // person of 0.2 m (one region), not drivable for a robot of 0.3 m (two
  // robot regions); a higher minimum area drops the region.
  GridBuilder b(6.5, 3.0, 0.05);
  b.carve(0.5, 0.5, 2.5, 2.5).carve(4.0, 0.5, 6.0, 2.5).carve(2.4, 1.25, 4.1, 1.75);
  const WalkableRegions w = label_walkable_regions(b.map.grid, 0.2, 0.3, 1.0);
  EXPECT_EQ(w.count(), 1);
  EXPECT_EQ(w.robot_region_count, 2);
  const auto cell = [&](double x, double y) {
    return b.map.grid.index(b.map.grid.world_to_cell_x(x), b.map.grid.world_to_cell_y(y));
  };
  EXPECT_TRUE(w.walkable(cell(3.25, 1.5)));
  EXPECT_FALSE(w.drivable(cell(3.25, 1.5)));
  EXPECT_TRUE(w.drivable(cell(1.5, 1.5)));
  EXPECT_FALSE(w.walkable(cell(0.52, 1.5))) << "against the wall";
  EXPECT_GT(w.narrow_free_cells, 0);
  const WalkableRegions big = label_walkable_regions(b.map.grid, 0.2, 0.3, 10.0);
  EXPECT_EQ(big.count(), 0) << "smaller than the minimum region area: dropped";
  EXPECT_EQ(big.dropped_regions, 1u);
}

}  // namespace
}  // namespace foresight

// The grid's frame (occupancy_grid.hpp): with yaw 0 the world and grid
// frames are one, bit for bit; a rotated grid answers every world-frame
// question (cell, line of sight, disc, clearance) as the unrotated grid
// answers it for the point turned back.
#include "foresight/runtime/core/occupancy_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "foresight/runtime/core/clearance_field.hpp"
#include "foresight/runtime/core/disc_collision.hpp"
#include "foresight/runtime/core/grid_line_of_sight.hpp"

namespace foresight {
namespace {

// 12 x 8 cells of 0.5 m from (-3, 2), a wall across the middle with a door.
OccupancyGrid walled_grid(double yaw_rad) {
  OccupancyGrid g;
  g.width_cells = 12;
  g.height_cells = 8;
  g.resolution_m = 0.5;
  g.origin_x_m = -3.0;
  g.origin_y_m = 2.0;
  g.origin_yaw_rad = yaw_rad;
  g.cells.assign(96, CellState::kFree);
  for (int y = 0; y < 8; ++y) {
    if (y != 3 && y != 4) g.cells[g.index(6, y)] = CellState::kOccupied;
  }
  return g;
}

Point2 turned(Point2 p, const OccupancyGrid& g) {
  const double c = std::cos(g.origin_yaw_rad), s = std::sin(g.origin_yaw_rad);
  const double dx = p.x_m - g.origin_x_m, dy = p.y_m - g.origin_y_m;
  return {g.origin_x_m + c * dx - s * dy, g.origin_y_m + s * dx + c * dy};
}

TEST(OccupancyGrid, WithoutYawTheFramesAreOneBitForBit) {
  const OccupancyGrid g = walled_grid(0.0);
  EXPECT_FALSE(g.rotated());
  for (const Point2 p : {Point2{-2.9, 2.1}, Point2{0.123456789, 4.999999}, Point2{2.75, 5.25}}) {
    EXPECT_EQ(g.to_grid_frame(p).x_m, p.x_m);
    EXPECT_EQ(g.to_world(p).y_m, p.y_m);
    EXPECT_EQ(g.cell_of(p).x, g.world_to_cell_x(p.x_m));
    EXPECT_EQ(g.cell_of(p).y, g.world_to_cell_y(p.y_m));
  }
  EXPECT_EQ(g.cell_center(3, 5).x_m, g.cell_center_x_m(3));
  EXPECT_EQ(g.cell_center(3, 5).y_m, g.cell_center_y_m(5));
}

TEST(OccupancyGrid, RotatedGridAnswersInTheWorldFrame) {
  const OccupancyGrid flat = walled_grid(0.0);
  const OccupancyGrid rotated = walled_grid(2.2);
  ASSERT_TRUE(rotated.rotated());
  const ClearanceField flat_field(flat), rotated_field(rotated);
  // Points and segments off the cell boundaries (a quarter cell in), turned.
  std::size_t segments = 0;
  for (int i = 0; i < 24; ++i) {
    for (int j = 0; j < 16; ++j) {
      const Point2 p{flat.origin_x_m + 0.25 * i + 0.125, flat.origin_y_m + 0.25 * j + 0.125};
      const Point2 q = turned(p, rotated);
      const CellCoord a = flat.cell_of(p), b = rotated.cell_of(q);
      EXPECT_EQ(a.x, b.x);
      EXPECT_EQ(a.y, b.y);
      const Point2 back = rotated.to_grid_frame(rotated.to_world(p));
      EXPECT_NEAR(back.x_m, p.x_m, 1e-12);
      EXPECT_NEAR(back.y_m, p.y_m, 1e-12);
      EXPECT_EQ(disc_is_free(flat, p, 0.3), disc_is_free(rotated, q, 0.3));
      EXPECT_NEAR(clearance_m(flat, p, 2.0), clearance_m(rotated, q, 2.0), 1e-9);
      EXPECT_NEAR(flat_field.point_clearance_m(p, 2.0), rotated_field.point_clearance_m(q, 2.0), 1e-9);
      const Point2 far{flat.origin_x_m + 5.875 - 0.25 * j, flat.origin_y_m + 0.375 + 0.2 * i};
      EXPECT_EQ(grid_line_of_sight(flat, p, far), grid_line_of_sight(rotated, q, turned(far, rotated)));
      ++segments;
    }
  }
  EXPECT_EQ(segments, 384u);
  // A cell's world centre is its grid-frame centre turned about the origin.
  const Point2 c = rotated.cell_center(11, 7),
               want = turned({flat.cell_center_x_m(11), flat.cell_center_y_m(7)}, rotated);
  EXPECT_NEAR(c.x_m, want.x_m, 1e-12);
  EXPECT_NEAR(c.y_m, want.y_m, 1e-12);
  // Outside: the unrotated grid's far corner is not on the turned grid.
  const CellCoord out = rotated.cell_of({3.0 - 0.1, 6.0 - 0.1});
  EXPECT_FALSE(rotated.in_bounds(out.x, out.y));
}

}  // namespace
}  // namespace foresight

// The chapter-4 grid world: swept-disc collision checks at the map's
// resolution, cell passability for the robot (centre) and the person
// (anywhere in the cell), the nine actions, and shortest-path actions.
#include <gtest/gtest.h>

#include <cmath>

#include "foresight/runtime/known/grid_routes.hpp"
#include "foresight/runtime/known/grid_world.hpp"

#include "runtime/known/known_test_maps.hpp"

namespace foresight::known {
namespace {

// A free room of w x h metres at 3 cm with an optional occupied box.
OccupancyGrid room(double w_m, double h_m, double box_x0 = 0, double box_y0 = 0, double box_x1 = 0, double box_y1 = 0) {
  OccupancyGrid g = test::free_room(w_m, h_m);
  for (int y = 0; y < g.height_cells; ++y) {
    for (int x = 0; x < g.width_cells; ++x) {
      const double cx = g.cell_center_x_m(x), cy = g.cell_center_y_m(y);
      if (cx > box_x0 && cx < box_x1 && cy > box_y0 && cy < box_y1) g.cells[g.index(x, y)] = CellState::kOccupied;
    }
  }
  return g;
}

TEST(KnownCollision, DiscAgainstBoxAndMapBorder) {
  const OccupancyGrid g = room(3.0, 3.0, 1.2, 1.2, 1.8, 1.8);
  EXPECT_TRUE(disc_is_free(g, {0.6, 0.6}, 0.225));
  EXPECT_FALSE(disc_is_free(g, {1.0, 1.5}, 0.225));  // 0.2 m from the box
  EXPECT_TRUE(disc_is_free(g, {0.9, 1.5}, 0.225));   // 0.3 m from the box
  EXPECT_FALSE(disc_is_free(g, {0.1, 1.5}, 0.225));  // the outside of the map is not free
  EXPECT_NEAR(clearance_m(g, {0.9, 1.5}, 2.0), 0.3, 1e-9);
  // A segment through the box collides although both ends are free.
  EXPECT_FALSE(segment_is_free(g, {0.6, 1.5}, {2.4, 1.5}, 0.2, 0.03));
  EXPECT_TRUE(segment_is_free(g, {0.6, 0.6}, {2.4, 0.6}, 0.2, 0.03));
}

TEST(KnownGridWorld, CellsActionsAndBlockedMoves) {
  // 3 x 3 cells of 0.6 m; a box fills the middle cell's centre.
  const OccupancyGrid g = room(1.8, 1.8, 0.75, 0.75, 1.05, 1.05);
  const GridWorld robot = GridWorld::build(g, 0.225, GridWorld::CellRule::kCentre);
  ASSERT_EQ(robot.width_cells(), 3);
  ASSERT_EQ(robot.height_cells(), 3);
  const int centre = robot.index({1, 1});
  EXPECT_FALSE(robot.passable(centre));
  EXPECT_TRUE(robot.passable(robot.index({0, 0})));
  EXPECT_EQ(robot.move(robot.index({0, 0}), kStay), robot.index({0, 0}));
  EXPECT_EQ(robot.move(robot.index({0, 0}), 1), robot.index({1, 0}));  // east
  EXPECT_EQ(robot.move(robot.index({0, 0}), 2), -1);                   // north-east: into the box
  EXPECT_EQ(robot.move(robot.index({0, 0}), 5), -1);                   // west: off the grid
  EXPECT_DOUBLE_EQ(robot.action_length_m(1), 0.6);
  EXPECT_NEAR(robot.action_length_m(2), 0.6 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(robot.cell_at({1.7, 0.1}), robot.index({2, 0}));
  EXPECT_EQ(robot.cell_at({1.9, 0.1}), -1);
  // The person fits beside the small box inside the middle cell.
  const GridWorld person = GridWorld::build(g, 0.2, GridWorld::CellRule::kAnywhere);
  EXPECT_TRUE(person.passable(centre));
  // Nearest robot cell of the blocked centre: the lowest-index cell at 0.6 m.
  EXPECT_EQ(robot.nearest_passable(centre), robot.index({1, 0}));
}

TEST(KnownGridWorld, RejectsBadSizes) {
  const OccupancyGrid g = room(1.8, 1.8);
  EXPECT_THROW(GridWorld::build(g, 0.0, GridWorld::CellRule::kCentre), std::invalid_argument);
  EXPECT_THROW(GridWorld::build(g, 0.2, GridWorld::CellRule::kCentre, {0.0, 0.03}), std::invalid_argument);
  EXPECT_THROW(GridWorld::build(g, 0.2, GridWorld::CellRule::kCentre, {2.0, 0.03}), std::invalid_argument);
}

TEST(KnownGridRoutes, ShortestPathActionReadsTheTable) {
  const OccupancyGrid g = room(1.8, 0.6);
  const GridWorld grid = GridWorld::build(g, 0.225, GridWorld::CellRule::kCentre);
  GridDistances d;
  d.cell_count = 3;
  d.metres = {0.0, 0.6, 1.2, 0.6, 0.0, 0.6, 1.2, 0.6, 0.0};
  EXPECT_EQ(shortest_path_action(grid, d, 0, 2), 1);  // east
  EXPECT_EQ(shortest_path_action(grid, d, 2, 0), 5);  // west
  EXPECT_EQ(shortest_path_action(grid, d, 1, 1), kStay);
}

}  // namespace
}  // namespace foresight::known

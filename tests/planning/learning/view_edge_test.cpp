// Track ends at the edge of the recorded view: walking, at the recorded
// area's boundary and heading out, where the map's free space goes on.
#include "foresight/planning/learning/view_edge.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace foresight {
namespace {

// A free room x in [0, 20], y in [0, 10] at 0.1 m, walled round.
CompiledMap room() {
  CompiledMap map;
  OccupancyGrid& g = map.grid;
  g.width_cells = 202;
  g.height_cells = 102;
  g.resolution_m = 0.1;
  g.origin_x_m = -0.1;
  g.origin_y_m = -0.1;
  g.cells.assign(static_cast<std::size_t>(g.width_cells * g.height_cells), CellState::kFree);
  for (int y = 0; y < g.height_cells; ++y) {
    for (int x = 0; x < g.width_cells; ++x) {
      if (x == 0 || y == 0 || x == g.width_cells - 1 || y == g.height_cells - 1)
        g.cells[g.index(x, y)] = CellState::kOccupied;
    }
  }
  return map;
}

// The camera sees x <= 12 of the room: samples everywhere there.
std::vector<Point2> seen_area() {
  std::vector<Point2> out;
  for (int i = 0; i <= 120; ++i) {
    for (int j = 0; j <= 100; j += 5) out.push_back(Point2{0.1 * i, 0.1 * j});
  }
  return out;
}

// A walk along y = 5 from x0 to x1 at speed v (2.5 Hz); a wait at its end
// when wait_s > 0.
std::vector<WalkSample> walk(double x0, double x1, double v, double wait_s = 0.0) {
  std::vector<WalkSample> out;
  double t = 0.0;
  const double step = (x1 > x0 ? 1.0 : -1.0) * v * 0.4;
  for (double x = x0; (x1 - x) * step > -1e-9; x += step, t += 0.4) out.push_back(WalkSample{t, Point2{x, 5.0}});
  for (double w = 0.0; w < wait_s; w += 0.4, t += 0.4)
    out.push_back(WalkSample{t, Point2{out.back().position.x_m, 5.0}});
  return out;
}

TEST(ViewEdge, TheRecordedAreaTrimsStraySamples) {
  std::vector<Point2> points = seen_area();
  points.push_back(Point2{19.0, 5.0});  // one stray sample far beyond the view
  const RecordedArea area(recorded_extent(points));
  EXPECT_NEAR(area.distance_to_exit_m(Point2{11.0, 5.0}, Point2{1.0, 0.0}), 1.0, 0.05);
  EXPECT_NEAR(area.distance_to_boundary_m(Point2{11.0, 5.0}), 1.0, 0.05);
  EXPECT_EQ(area.distance_to_exit_m(Point2{15.0, 5.0}, Point2{1.0, 0.0}), 0.0);  // outside
  EXPECT_TRUE(recorded_extent({}).empty());
}

TEST(ViewEdge, WalkingOutOfViewWhereTheFloorGoesOnIsCensored) {
  const CompiledMap map = room();
  const RecordedArea area(recorded_extent(seen_area()));
  const ViewEdgeOptions o;
  // Walks east and leaves the view at x = 12; the room goes on to x = 20.
  EXPECT_TRUE(at_view_edge(map, area, walk(4.0, 11.8, 1.0), TrackEnd::kEnd, o));
  // Its start, walking in from the edge, too.
  EXPECT_TRUE(at_view_edge(map, area, walk(11.8, 4.0, 1.0), TrackEnd::kStart, o));
  // Arrives at the view's edge and stops there: evidence.
  EXPECT_FALSE(at_view_edge(map, area, walk(4.0, 11.8, 1.0, 3.0), TrackEnd::kEnd, o));
  // Ends mid-view: not at the edge (a lost track; the core share deals with those).
  EXPECT_FALSE(at_view_edge(map, area, walk(2.0, 7.0, 1.0), TrackEnd::kEnd, o));
  // Walks west into the wall at x = 0, inside the view: the map's free space ends there.
  EXPECT_FALSE(at_view_edge(map, area, walk(6.0, 0.3, 1.0), TrackEnd::kEnd, o));
  // The same walk east, but the floor ends 1 m beyond the view: an exit out of the map.
  CompiledMap short_room = room();
  for (int y = 0; y < short_room.grid.height_cells; ++y) {
    for (int x = 132; x < short_room.grid.width_cells; ++x)
      short_room.grid.cells[short_room.grid.index(x, y)] = CellState::kUnknown;
  }
  EXPECT_FALSE(at_view_edge(short_room, area, walk(4.0, 11.8, 1.0), TrackEnd::kEnd, o));
  // A single sample has no speed: never censored here.
  EXPECT_FALSE(at_view_edge(map, area, {WalkSample{0.0, Point2{11.9, 5.0}}}, TrackEnd::kEnd, o));
  ViewEdgeOptions bad;
  bad.depth_m = -1.0;
  EXPECT_THROW(at_view_edge(map, area, walk(4.0, 11.8, 1.0), TrackEnd::kEnd, bad), std::invalid_argument);
}

// The same room turned by a yaw about its origin corner (nav2's origin yaw),
// with every sample turned alike: the same ends are censored.
TEST(ViewEdge, ARotatedMapCensorsTheSameEnds) {
  const CompiledMap flat = room();
  CompiledMap turned_room = room();
  turned_room.grid.origin_yaw_rad = 0.7;
  const OccupancyGrid& g = turned_room.grid;  // its to_world() turns a flat position
  std::vector<Point2> seen = seen_area();
  for (Point2& p : seen) p = g.to_world(p);
  const RecordedArea flat_area(recorded_extent(seen_area())), turned_area(recorded_extent(seen));
  const ViewEdgeOptions o;
  const auto turn_walk = [&](std::vector<WalkSample> w) {
    for (WalkSample& s : w) s.position = g.to_world(s.position);
    return w;
  };
  int censored = 0;
  for (const auto& [walk_samples, which] :
       {std::pair{walk(4.0, 11.8, 1.0), TrackEnd::kEnd}, std::pair{walk(11.8, 4.0, 1.0), TrackEnd::kStart},
        std::pair{walk(4.0, 11.8, 1.0, 3.0), TrackEnd::kEnd}, std::pair{walk(6.0, 0.3, 1.0), TrackEnd::kEnd}}) {
    const bool want = at_view_edge(flat, flat_area, walk_samples, which, o);
    EXPECT_EQ(at_view_edge(turned_room, turned_area, turn_walk(walk_samples), which, o), want);
    censored += want ? 1 : 0;
  }
  EXPECT_EQ(censored, 2);  // both kinds of answer were compared
}

}  // namespace
}  // namespace foresight

// The free-space polygons and the medial axis on tiny grids with answers
// worked out by hand: trace_free_space_rings (free_space_tracing.cpp),
// simplify_free_space and medial_axis (free_space_cgal.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "foresight/preprocess/free_components.hpp"
#include "foresight/runtime/core/occupancy_grid.hpp"
#include "free_space_geometry.hpp"
#include "grid_builder.hpp"

namespace foresight::test {
namespace {

using detail::Ring;
using detail::SkeletonSegment;

double signed_area(const Ring& ring) {  // shoelace: CCW > 0
  double a = 0.0;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
    a += ring[i].x_m * ring[(i + 1) % n].y_m - ring[(i + 1) % n].x_m * ring[i].y_m;
  }
  return 0.5 * a;
}

std::vector<std::pair<double, double>> sorted_vertices(const Ring& ring) {
  std::vector<std::pair<double, double>> v;
  for (const Point2& p : ring) v.emplace_back(p.x_m, p.y_m);
  std::sort(v.begin(), v.end());
  return v;
}

// A 6 x 6 m grid at 0.5 m: a 5 x 5 m room [0.5, 5.5]^2 (10 x 10 cells) with a
// 1 x 1 m pillar [2.5, 3.5]^2 (2 x 2 cells) in it; 96 free cells, 24 m2.
GridBuilder room_with_pillar() {
  GridBuilder b(6.0, 6.0, 0.5);
  b.carve(0.5, 0.5, 5.5, 5.5).block(2.5, 2.5, 3.5, 3.5);
  return b;
}

TEST(FreeSpaceCgal, RoomWithPillarTracesOuterCcwAndHoleCw) {
  const GridBuilder b = room_with_pillar();
  const FreeComponents components = label_free_components(b.map.grid, 0.0);
  ASSERT_EQ(components.count(), 1);
  const auto rings = detail::trace_free_space_rings(b.map.grid, components);
  ASSERT_EQ(rings.size(), 2u);
  // Collinear pixel edges merged: 4 corners each.
  const Ring& outer = signed_area(rings[0]) > 0 ? rings[0] : rings[1];
  const Ring& hole = signed_area(rings[0]) > 0 ? rings[1] : rings[0];
  EXPECT_NEAR(signed_area(outer), 25.0, 1e-9);  // counter-clockwise, 5 x 5 m
  EXPECT_NEAR(signed_area(hole), -1.0, 1e-9);   // clockwise, 1 x 1 m
  using V = std::vector<std::pair<double, double>>;
  EXPECT_EQ(sorted_vertices(outer), (V{{0.5, 0.5}, {0.5, 5.5}, {5.5, 0.5}, {5.5, 5.5}}));
  EXPECT_EQ(sorted_vertices(hole), (V{{2.5, 2.5}, {2.5, 3.5}, {3.5, 2.5}, {3.5, 3.5}}));
}

TEST(FreeSpaceCgal, SimplificationKeepsTheFourCornersAndOrientations) {
  const GridBuilder b = room_with_pillar();
  const FreeComponents components = label_free_components(b.map.grid, 0.0);
  // Tolerance 0.75 cell, as the compiler uses: no corner lies within it of
  // a chord, so all 8 corners stay, and so does each ring's orientation.
  const auto g = detail::simplify_free_space(detail::trace_free_space_rings(b.map.grid, components), 0.375);
  EXPECT_EQ(g.traced_vertex_count, 8u);
  EXPECT_EQ(g.simplified_vertex_count, 8u);
  ASSERT_EQ(g.rings.size(), 2u);
  double total = 0.0;
  int ccw = 0, cw = 0;
  for (const Ring& r : g.rings) {
    EXPECT_EQ(r.size(), 4u);
    const double a = signed_area(r);
    total += a;
    (a > 0 ? ccw : cw) += 1;
  }
  EXPECT_EQ(ccw, 1);
  EXPECT_EQ(cw, 1);
  EXPECT_NEAR(total, 24.0, 1e-9);  // the 96 free cells of 0.25 m2
}

TEST(FreeSpaceCgal, OnePixelStaircaseCollapsesToAStraightEdge) {
  // At 1 m cells, free cells (x, y) with 1 <= y <= x <= 10: a right triangle
  // whose hypotenuse is a one-pixel staircase. Traced: the corners (1,1),
  // (11,1), (11,11), then (k, k+1) for k = 10..1 and (k, k) for k = 10..2:
  // 3 + 10 + 9 = 22 vertices, area 55 cells. The staircase's outer corners
  // lie 1/sqrt(2) = 0.707 cell from the diagonal, within a 0.75-cell
  // tolerance, so the ring simplifies to the triangle (1,1), (11,1), (11,11).
  GridBuilder b(12.0, 12.0, 1.0);
  auto& grid = b.map.grid;
  for (int y = 1; y <= 10; ++y) {
    for (int x = y; x <= 10; ++x) grid.cells[grid.index(x, y)] = CellState::kFree;
  }
  const FreeComponents components = label_free_components(grid, 0.0);
  auto traced = detail::trace_free_space_rings(grid, components);
  ASSERT_EQ(traced.size(), 1u);
  EXPECT_EQ(traced[0].size(), 22u);
  EXPECT_NEAR(signed_area(traced[0]), 55.0, 1e-9);

  const auto untouched = detail::simplify_free_space(traced, 0.0);  // tolerance 0: rings as traced
  EXPECT_EQ(untouched.simplified_vertex_count, 22u);
  ASSERT_EQ(untouched.rings.size(), 1u);
  EXPECT_EQ(untouched.rings[0].size(), 22u);

  const auto g = detail::simplify_free_space(traced, 0.75);
  EXPECT_EQ(g.traced_vertex_count, 22u);
  EXPECT_EQ(g.simplified_vertex_count, 3u);
  ASSERT_EQ(g.rings.size(), 1u);
  using V = std::vector<std::pair<double, double>>;
  EXPECT_EQ(sorted_vertices(g.rings[0]), (V{{1, 1}, {11, 1}, {11, 11}}));
  EXPECT_NEAR(signed_area(g.rings[0]), 50.0, 1e-9);  // still counter-clockwise

  // Below 1/sqrt(2) cell nothing on the staircase can go.
  const auto tight = detail::simplify_free_space(traced, 0.7);
  EXPECT_EQ(tight.simplified_vertex_count, 22u);
}

TEST(FreeSpaceCgal, MedialAxisOfAThinRectangleIsItsCentreLine) {
  // A 10 x 1 m corridor [0.5, 10.5] x [0.5, 1.5] at 0.1 m. Its medial axis
  // is the centre line y = 1.0 from x = 1.0 to x = 10.0 (half a width in
  // from each end); the four branches to the corners run into the boundary
  // (bisectors of segments meeting at a corner) and are dropped.
  GridBuilder b(11.0, 2.0, 0.1);
  b.carve(0.5, 0.5, 10.5, 1.5);
  const FreeComponents components = label_free_components(b.map.grid, 0.0);
  const auto g = detail::simplify_free_space(detail::trace_free_space_rings(b.map.grid, components), 0.075);
  ASSERT_EQ(g.rings.size(), 1u);
  EXPECT_EQ(g.rings[0].size(), 4u);
  const auto axis = detail::medial_axis(g, b.map.grid, components);
  ASSERT_FALSE(axis.empty());
  double length = 0.0, min_x = 1e9, max_x = -1e9;
  for (const SkeletonSegment& s : axis) {
    EXPECT_NEAR(s.a.y_m, 1.0, 1e-6);
    EXPECT_NEAR(s.b.y_m, 1.0, 1e-6);
    length += distance_m(s.a, s.b);
    min_x = std::min({min_x, s.a.x_m, s.b.x_m});
    max_x = std::max({max_x, s.a.x_m, s.b.x_m});
  }
  EXPECT_NEAR(min_x, 1.0, 1e-6);
  EXPECT_NEAR(max_x, 10.0, 1e-6);
  EXPECT_NEAR(length, 9.0, 1e-6);  // one straight run, no overlaps
}

TEST(FreeSpaceCgal, MedialAxisOfARingCorridorIsOneLoop) {
  // A 10 x 10 m room [1, 11]^2 with a 6 x 6 m block [3, 9]^2: a ring
  // corridor 2 m wide, at 0.1 m. Its medial axis is one closed loop: the
  // centre lines 1 m from both walls along the four sides (y = 2 for x from
  // 3 to 9 on the bottom, 6 m each), joined at each corner by two parabolic arcs
  // equidistant from the block's corner and an outer wall, which meet on
  // the diagonal at 4 - 2 sqrt(2) = 1.172 m from both outer walls. Clearance
  // along it therefore runs from 1.0 to 1.172 m. Each arc, in the corner's
  // frame y = ((x - 2)^2 + 4) / 4 for x in [4 - 2 sqrt(2), 2], is
  // int_0^{2 sqrt(2) - 2} sqrt(1 + u^2 / 4) du = [v sqrt(1 + v^2) + asinh v]
  // at v = sqrt(2) - 1, = 0.85154 m long (sampled once per cell as chords,
  // shorter by ~1e-5); the loop is 4 * 6 + 8 * 0.85154 = 30.812 m.
  GridBuilder b(12.0, 12.0, 0.1);
  b.carve(1.0, 1.0, 11.0, 11.0).block(3.0, 3.0, 9.0, 9.0);
  const FreeComponents components = label_free_components(b.map.grid, 0.0);
  const auto g = detail::simplify_free_space(detail::trace_free_space_rings(b.map.grid, components), 0.075);
  ASSERT_EQ(g.rings.size(), 2u);
  const auto axis = detail::medial_axis(g, b.map.grid, components);
  ASSERT_FALSE(axis.empty());

  auto clearance = [](Point2 p) {  // distance to the nearest wall, outer or block
    const double outer = std::min({p.x_m - 1.0, 11.0 - p.x_m, p.y_m - 1.0, 11.0 - p.y_m});
    const double dx = std::max({3.0 - p.x_m, 0.0, p.x_m - 9.0}), dy = std::max({3.0 - p.y_m, 0.0, p.y_m - 9.0});
    return std::min(outer, std::hypot(dx, dy));
  };
  std::map<std::pair<long long, long long>, int> degree;
  double length = 0.0;
  for (const SkeletonSegment& s : axis) {
    for (const Point2& p : {s.a, s.b}) {
      const double c = clearance(p);
      EXPECT_GE(c, 1.0 - 1e-6) << "(" << p.x_m << ", " << p.y_m << ")";
      EXPECT_LE(c, 4.0 - 2.0 * std::sqrt(2.0) + 1e-6) << "(" << p.x_m << ", " << p.y_m << ")";
      ++degree[{std::llround(p.x_m * 1e6), std::llround(p.y_m * 1e6)}];
    }
    length += distance_m(s.a, s.b);
  }
  for (const auto& [key, d] : degree) {
    EXPECT_EQ(d, 2) << "skeleton vertex (" << key.first * 1e-6 << ", " << key.second * 1e-6 << ")";
  }
  EXPECT_NEAR(length, 30.812, 0.01);
}

}  // namespace
}  // namespace foresight::test

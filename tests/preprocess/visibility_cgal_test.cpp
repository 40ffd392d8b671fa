// compute_visibility (visibility_cgal.cpp) on hand-made rings with answers
// worked out by hand: a convex room sees all of itself, an L-shaped corridor
// hides one arm from the far end of the other, a pillar casts a shadow of
// known area, the range limits the visible set (not the polygon), and points
// outside free space get nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "foresight/runtime/core/point2.hpp"
#include "free_space_geometry.hpp"

namespace foresight::test {
namespace {

using detail::compute_visibility;
using detail::FreeSpaceGeometry;
using detail::Ring;

double polygon_area(const std::vector<Point2>& polygon) {  // shoelace, signed (CCW > 0)
  double a = 0.0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Point2& p = polygon[i];
    const Point2& q = polygon[(i + 1) % n];
    a += p.x_m * q.y_m - q.x_m * p.y_m;
  }
  return 0.5 * a;
}

FreeSpaceGeometry geometry_of(std::vector<Ring> rings) {
  FreeSpaceGeometry g;
  g.rings = std::move(rings);
  return g;
}

constexpr double kFar = 1000.0;  // a range that limits nothing in these scenes

TEST(VisibilityCgal, ConvexRoomSeesAllOfItself) {
  // A 4 x 4 m square room (CCW): from any inside point the visibility
  // polygon is the room itself, area 16, and every query point sees every
  // other one.
  const auto geometry = geometry_of({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}});
  const std::vector<Point2> q{{2, 2}, {1, 3}, {3.5, 0.5}};
  const auto vis = compute_visibility(geometry, q, kFar);
  ASSERT_EQ(vis.size(), 3u);
  for (std::size_t k = 0; k < q.size(); ++k) {
    EXPECT_NEAR(polygon_area(vis[k].polygon), 16.0, 1e-9) << "query " << k;
    for (const Point2& v : vis[k].polygon) {  // every vertex on the room's boundary
      const bool on_boundary = v.x_m == 0.0 || v.x_m == 4.0 || v.y_m == 0.0 || v.y_m == 4.0;
      EXPECT_TRUE(on_boundary) << "query " << k << " vertex (" << v.x_m << ", " << v.y_m << ")";
    }
    EXPECT_EQ(vis[k].visible, (std::vector<std::int32_t>{0, 1, 2})) << "query " << k;
  }
}

TEST(VisibilityCgal, LShapedCorridorHidesTheOtherArm) {
  // L = [0,10]x[0,2] u [0,2]x[0,10], reflex corner at (2,2).
  //   A = (9,1) end of the horizontal arm, B = (1,9) top of the vertical arm,
  //   C = (1,1) the corner square, D = (5,1) in the horizontal arm.
  // A-B runs along x + y = 10, beyond the reflex corner (2 + 2 = 4): hidden.
  // D-B: at x = 4 the segment is at y = 3 (outside both arms): hidden.
  // C sees straight along both arms. So A: {A,C,D}, B: {B,C}, C: all, D: {A,C,D}.
  // A's polygon: the horizontal arm (20 m2) plus the sliver of the vertical
  // arm under the ray from A through (2,2), which meets x = 0 at
  // y = 1 + 9/7 = 16/7: a triangle (0,2), (2,2), (0,16/7) of area 2/7.
  const auto geometry = geometry_of({{{0, 0}, {10, 0}, {10, 2}, {2, 2}, {2, 10}, {0, 10}}});
  const std::vector<Point2> q{{9, 1}, {1, 9}, {1, 1}, {5, 1}};
  const auto vis = compute_visibility(geometry, q, kFar);
  ASSERT_EQ(vis.size(), 4u);
  EXPECT_EQ(vis[0].visible, (std::vector<std::int32_t>{0, 2, 3}));
  EXPECT_EQ(vis[1].visible, (std::vector<std::int32_t>{1, 2}));
  EXPECT_EQ(vis[2].visible, (std::vector<std::int32_t>{0, 1, 2, 3}));
  EXPECT_EQ(vis[3].visible, (std::vector<std::int32_t>{0, 2, 3}));
  EXPECT_NEAR(polygon_area(vis[0].polygon), 20.0 + 2.0 / 7.0, 1e-9);
  // The corner square sees the whole L: 20 + 16 = 36 m2.
  EXPECT_NEAR(polygon_area(vis[2].polygon), 36.0, 1e-9);
}

TEST(VisibilityCgal, PillarCastsAShadowOfKnownArea) {
  // A 10 x 10 m room (outer CCW) with a 2 x 2 m pillar [4,6]^2 (hole, CW).
  // From L = (1,5) the pillar's silhouette corners are (4,6) and (4,4); the
  // rays through them reach x = 10 at y = 8 and y = 2. The region between the
  // rays for x in [4,10] has area int_4^10 2(x-1)/3 dx = 24, of which the
  // pillar is 4: shadow 20, so the polygon has area 100 - 4 - 20 = 76.
  // L does not see R = (9,5) (straight through the pillar); it sees
  // T = (5,9) (y = x + 4 passes above the pillar, at y = 8 for x = 4).
  const auto geometry = geometry_of({{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{4, 4}, {4, 6}, {6, 6}, {6, 4}}});
  const std::vector<Point2> q{{1, 5}, {9, 5}, {5, 9}};
  const auto vis = compute_visibility(geometry, q, kFar);
  ASSERT_EQ(vis.size(), 3u);
  EXPECT_NEAR(polygon_area(vis[0].polygon), 76.0, 1e-9);
  EXPECT_EQ(vis[0].visible, (std::vector<std::int32_t>{0, 2}));
  EXPECT_EQ(vis[1].visible, (std::vector<std::int32_t>{1, 2}));  // mirror image of L
  EXPECT_EQ(vis[2].visible, (std::vector<std::int32_t>{0, 1, 2}));
}

TEST(VisibilityCgal, RangeLimitsTheVisibleSetNotThePolygon) {
  // A straight 20 x 2 m corridor; P0 = (1,1), P1 = (6,1), P2 = (16,1).
  // Range 10: P0-P1 5 m, P1-P2 10 m (the limit counts as in range), P0-P2
  // 15 m (out). The polygon is the whole corridor (40 m2) whatever the range.
  const auto geometry = geometry_of({{{0, 0}, {20, 0}, {20, 2}, {0, 2}}});
  const std::vector<Point2> q{{1, 1}, {6, 1}, {16, 1}};
  const auto vis = compute_visibility(geometry, q, 10.0);
  ASSERT_EQ(vis.size(), 3u);
  EXPECT_EQ(vis[0].visible, (std::vector<std::int32_t>{0, 1}));
  EXPECT_EQ(vis[1].visible, (std::vector<std::int32_t>{0, 1, 2}));
  EXPECT_EQ(vis[2].visible, (std::vector<std::int32_t>{1, 2}));
  for (std::size_t k = 0; k < q.size(); ++k) EXPECT_NEAR(polygon_area(vis[k].polygon), 40.0, 1e-9) << k;
  // A range just short of 10 m drops P1-P2 too.
  const auto shorter = compute_visibility(geometry, q, 9.999);
  EXPECT_EQ(shorter[1].visible, (std::vector<std::int32_t>{0, 1}));
  EXPECT_EQ(shorter[2].visible, (std::vector<std::int32_t>{2}));
}

TEST(VisibilityCgal, PointsOutsideFreeSpaceGetNothing) {
  // The pillar room again: a query inside the pillar, one outside the room
  // and one on the outer wall get no polygon and see nothing (not even
  // themselves), and no free point sees them.
  const auto geometry = geometry_of({{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{4, 4}, {4, 6}, {6, 6}, {6, 4}}});
  const std::vector<Point2> q{{5, 5}, {11, 5}, {0, 5}, {1, 1}};
  const auto vis = compute_visibility(geometry, q, kFar);
  ASSERT_EQ(vis.size(), 4u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_TRUE(vis[k].polygon.empty()) << k;
    EXPECT_TRUE(vis[k].visible.empty()) << k;
  }
  // (1,1) sees its own position and the wall point (0,5): the boundary counts as inside.
  EXPECT_EQ(vis[3].visible, (std::vector<std::int32_t>{2, 3}));
  // No rings at all: nothing is free.
  const auto none = compute_visibility(FreeSpaceGeometry{}, q, kFar);
  ASSERT_EQ(none.size(), 4u);
  for (const auto& v : none) EXPECT_TRUE(v.polygon.empty() && v.visible.empty());
}

}  // namespace
}  // namespace foresight::test

#include "foresight/runtime/follow/tile_coding.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <vector>

namespace foresight {
namespace {

std::vector<int> active(const follow::TileCoding& t, double x, double y, int offset = 0) {
  std::vector<int> out;
  const double p[2] = {x, y};
  t.active(p, offset, out);
  return out;
}

int shared(const std::vector<int>& a, const std::vector<int>& b) {
  const std::set<int> in(a.begin(), a.end());
  int n = 0;
  for (int f : b) n += in.count(f) > 0 ? 1 : 0;
  return n;
}

TEST(TileCoding, OneFeaturePerTilingInItsOwnBlock) {
  const follow::TileCoding t({{0.0, 10.0, 1.0}, {0.0, 1.0, 0.25}}, 4);
  EXPECT_EQ(t.feature_count(), 4 * 11 * 5);
  const std::vector<int> f = active(t, 3.3, 0.6);
  ASSERT_EQ(f.size(), 4u);
  const int per_tiling = t.feature_count() / 4;
  for (int k = 0; k < 4; ++k) {
    EXPECT_GE(f[static_cast<std::size_t>(k)], k * per_tiling);
    EXPECT_LT(f[static_cast<std::size_t>(k)], (k + 1) * per_tiling);
  }
  EXPECT_EQ(active(t, 3.3, 0.6, 100)[0], f[0] + 100);
}

TEST(TileCoding, NearPointsShareMostFeaturesFarOnesNone) {
  const follow::TileCoding t({{0.0, 10.0, 1.0}, {0.0, 1.0, 0.25}}, 8);
  const std::vector<int> a = active(t, 3.3, 0.6);
  EXPECT_EQ(shared(a, active(t, 3.3, 0.6)), 8);
  const int near = shared(a, active(t, 3.45, 0.6));
  EXPECT_GE(near, 6);
  EXPECT_LT(near, 8);
  EXPECT_EQ(shared(a, active(t, 7.0, 0.1)), 0);
  // Outside the range: the edge tiles.
  EXPECT_EQ(active(t, 50.0, 2.0), active(t, 10.0, 1.0));
  EXPECT_EQ(active(t, -5.0, -1.0), active(t, 0.0, 0.0));
}

TEST(TileCoding, RejectsBadDimensions) {
  EXPECT_THROW(follow::TileCoding({{1.0, 1.0, 0.1}}, 2), std::invalid_argument);
  EXPECT_THROW(follow::TileCoding({{0.0, 1.0, 0.0}}, 2), std::invalid_argument);
  EXPECT_THROW(follow::TileCoding({{0.0, 1.0, 0.1}}, 0), std::invalid_argument);
  EXPECT_THROW(follow::TileCoding({}, 2), std::invalid_argument);
}

}  // namespace
}  // namespace foresight

// The pictures' colours (render/palette.hpp): the belief scale.
#include <gtest/gtest.h>

#include <cmath>

#include "foresight/render/palette.hpp"

namespace foresight::render {
namespace {

bool same(Rgb a, Rgb b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

TEST(RenderPalette, BeliefScaleRunsFromLightYellowToDarkRedAndClamps) {
  EXPECT_TRUE(same(scale_color(0.0), hex(0xffffcc)));
  EXPECT_TRUE(same(scale_color(1.0), hex(0x800026)));
  EXPECT_TRUE(same(scale_color(-3.0), scale_color(0.0)));
  EXPECT_TRUE(same(scale_color(7.0), scale_color(1.0)));
  EXPECT_TRUE(same(scale_color(std::nan("")), scale_color(0.0)));
  EXPECT_LT(scale_color(0.75).g, scale_color(0.25).g);  // darker toward the top
}

// The page interpolates between the same stops: scale_color passes through each.
TEST(RenderPalette, ScalePassesThroughItsStops) {
  for (std::size_t i = 0; i < kScaleStopCount; ++i) {
    const Rgb c = scale_color(static_cast<double>(i) / static_cast<double>(kScaleStopCount - 1));
    EXPECT_NEAR(c.r, kScaleStops[i].r, 1e-12) << i;
    EXPECT_NEAR(c.g, kScaleStops[i].g, 1e-12) << i;
    EXPECT_NEAR(c.b, kScaleStops[i].b, 1e-12) << i;
  }
}

}  // namespace
}  // namespace foresight::render

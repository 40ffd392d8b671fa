// Where the map lands in a picture (render/geometry.hpp): the default scale.
#include <gtest/gtest.h>

#include "foresight/render/geometry.hpp"

namespace foresight::render {
namespace {

TEST(RenderScale, DefaultKeepsFourPixelsPerCellAndTheLongerSideNear1600) {
  OccupancyGrid g;
  g.width_cells = 164;
  g.height_cells = 82;
  g.resolution_m = 0.25;  // 41 x 20.5 m, the dissertation's maps
  EXPECT_NEAR(default_scale_px_per_m(g) * 41.0, 1600.0, 1e-6);
  g.width_cells = 1000;  // 50 m at 0.05 m: 1600 px would be 1.6 px per cell
  g.height_cells = 200;
  g.resolution_m = 0.05;
  EXPECT_NEAR(default_scale_px_per_m(g), 4.0 / 0.05, 1e-9);
}

}  // namespace
}  // namespace foresight::render

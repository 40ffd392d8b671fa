// render_map on a rotated map (nav2's origin yaw): the picture shows the
// world frame, north up, so the grid is drawn turned about its origin corner
// and every cell's world centre lands on that cell's colour.
#include "foresight/render/map_render.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include "foresight/render/palette.hpp"
#include "render/render_map_fixture.hpp"
#include "test_paths.hpp"

namespace foresight {
namespace {

// Of the free and occupied cells, the share whose world centre is drawn in
// the cell's grey (unknown cells are hatched; nodes, edges and labels cover
// a few cells). `png` is the rendered picture.
double cells_on_their_colour(const CompiledMap& map, const RenderGeometry& geo, const std::string& png) {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> s(cairo_image_surface_create_from_png(png.c_str()),
                                                                       cairo_surface_destroy);
  EXPECT_EQ(cairo_surface_status(s.get()), CAIRO_STATUS_SUCCESS);
  cairo_surface_flush(s.get());
  const unsigned char* data = cairo_image_surface_get_data(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  const int w = cairo_image_surface_get_width(s.get()), h = cairo_image_surface_get_height(s.get());
  const OccupancyGrid& g = map.grid;
  int cells = 0, matching = 0;
  for (int y = 0; y < g.height_cells; ++y) {
    for (int x = 0; x < g.width_cells; ++x) {
      const CellState state = g.at(x, y);
      if (state == CellState::kUnknown) continue;
      const Point2 c = g.cell_center(x, y);
      const int px = static_cast<int>(geo.x_px(c.x_m)), py = static_cast<int>(geo.y_px(c.y_m));
      ++cells;
      if (px < 0 || py < 0 || px >= w || py >= h) continue;
      std::uint32_t v;
      std::memcpy(&v, data + static_cast<std::ptrdiff_t>(py) * stride + 4 * px, 4);
      const std::uint32_t grey = state == CellState::kFree ? render::kFreeGrey : render::kOccupiedGrey;
      matching += (v & 0xffffffu) == (grey << 16 | grey << 8 | grey) ? 1 : 0;
    }
  }
  return static_cast<double>(matching) / cells;
}

TEST(MapRender, ARotatedGridIsDrawnTurnedInTheWorld) {
  const std::string dir = test::make_temp_dir("map-render");
  RenderOptions options;
  options.scale_px_per_m = 40.0;  // 10 px a cell
  options.labels = false;
  CompiledMap flat = test::render_map_fixture();
  render_map(flat, options, dir + "/flat.png");
  const double flat_share = cells_on_their_colour(flat, render_geometry(flat, options), dir + "/flat.png");
  CompiledMap turned = flat;
  turned.grid.origin_yaw_rad = 0.9;
  const RenderGeometry geo = render_geometry(turned, options);
  // The picture holds the turned rectangle's world box: 5 x 3 m turned by 0.9 rad.
  EXPECT_NEAR(geo.map_width_px, 40.0 * (5.0 * std::cos(0.9) + 3.0 * std::sin(0.9)), 1.0);
  EXPECT_NEAR(geo.map_height_px, 40.0 * (5.0 * std::sin(0.9) + 3.0 * std::cos(0.9)), 1.0);
  render_map(turned, options, dir + "/turned.png");
  const double turned_share = cells_on_their_colour(turned, geo, dir + "/turned.png");
  EXPECT_GT(flat_share, 0.9);
  EXPECT_GT(turned_share, 0.9) << "flat " << flat_share;
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}

}  // namespace
}  // namespace foresight

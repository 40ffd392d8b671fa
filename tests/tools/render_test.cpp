// `foresight render` of a hand-built compiled map: valid PNG/SVG, colours
// where they belong (y up), the --node view, and the CLI's error paths (the
// drawing library's own tests are in tests/render/).
#include <cairo/cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "foresight/render/color.hpp"
#include "foresight/render/map_render.hpp"
#include "foresight/render/palette.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "render/render_map_fixture.hpp"
#include "test_paths.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;

SurfacePtr read_png(const std::string& path) {
  return SurfacePtr(cairo_image_surface_create_from_png(path.c_str()), cairo_surface_destroy);
}

struct Rgb {
  int r, g, b;
};

// The pixel under world point (x_m, y_m).
Rgb pixel_at(cairo_surface_t* s, const RenderGeometry& geo, double x_m, double y_m) {
  cairo_surface_flush(s);
  const int px = static_cast<int>(geo.x_px(x_m));
  const int py = static_cast<int>(geo.y_px(y_m));
  EXPECT_GE(px, 0);
  EXPECT_GE(py, 0);
  EXPECT_LT(px, cairo_image_surface_get_width(s));
  EXPECT_LT(py, cairo_image_surface_get_height(s));
  const unsigned char* row = cairo_image_surface_get_data(s) + py * cairo_image_surface_get_stride(s);
  std::uint32_t v;
  std::memcpy(&v, row + 4 * px, 4);
  return {static_cast<int>((v >> 16) & 0xff), static_cast<int>((v >> 8) & 0xff), static_cast<int>(v & 0xff)};
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::make_temp_dir("render");
    map_ = test::render_map_fixture();
    compiled_ = dir_ + "/tiny.fsm";
    save_artifact(map_, compiled_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  int render(const cli::Args& args) {
    out_.str("");
    err_.str("");
    return cli::run_render(args, out_, err_);
  }
  std::string dir_, compiled_;
  CompiledMap map_;
  std::ostringstream out_, err_;
};

TEST_F(RenderTest, WritesAPngCairoCanReadBackAtTheLayoutSize) {
  const std::string png = dir_ + "/map.png";
  ASSERT_EQ(render({compiled_, "-o", png}), 0) << err_.str();
  const std::string bytes = read_text(png);
  ASSERT_GE(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  SurfacePtr s = read_png(png);
  ASSERT_EQ(cairo_surface_status(s.get()), CAIRO_STATUS_SUCCESS);
  RenderOptions options;
  options.title = "tiny";  // the CLI titles the picture with the input's stem
  const RenderGeometry geo = render_geometry(load_artifact(compiled_), options);
  EXPECT_EQ(cairo_image_surface_get_width(s.get()), geo.width_px);
  EXPECT_EQ(cairo_image_surface_get_height(s.get()), geo.height_px);
  // Default scale: the longer side (5 m) ~1600 px.
  EXPECT_NEAR(geo.scale_px_per_m * 5.0, 1600.0, 1.0);
  EXPECT_GT(geo.height_px, 3.0 * geo.scale_px_per_m);  // map + title + legend
}

TEST_F(RenderTest, WritesAnSvg) {
  const std::string svg = dir_ + "/map.svg";
  ASSERT_EQ(render({compiled_, "-o", svg, "--node", "1"}), 0) << err_.str();
  const std::string text = read_text(svg);
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
}

TEST_F(RenderTest, ColoursLandWhereTheWorldSaysWithYUp) {
  RenderOptions options;
  options.scale_px_per_m = 100.0;
  const std::string png = dir_ + "/pixels.png";
  render_map(map_, options, png);
  SurfacePtr s = read_png(png);
  ASSERT_EQ(cairo_surface_status(s.get()), CAIRO_STATUS_SUCCESS);
  const RenderGeometry geo = render_geometry(map_, options);
  EXPECT_EQ(cairo_image_surface_get_width(s.get()), geo.width_px);

  // Human-only edge 1-2: orange at its midpoint.
  const Rgb human = pixel_at(s.get(), geo, 2.5, 1.5);
  EXPECT_GT(human.r, 200);
  EXPECT_GT(human.g, 90);
  EXPECT_LT(human.g, 190);
  EXPECT_LT(human.b, 80);
  // Robot edge 0-1 is not orange (green-grey: g >= r).
  const Rgb robot = pixel_at(s.get(), geo, 1.5, 1.5);
  EXPECT_GE(robot.g, robot.r);
  // The occupied block at the bottom is dark; its mirror image at the top is white.
  const Rgb block = pixel_at(s.get(), geo, 1.75, 0.5);
  EXPECT_LT(block.r, 90);
  EXPECT_LT(block.g, 90);
  EXPECT_LT(block.b, 90);
  const Rgb mirror = pixel_at(s.get(), geo, 1.75, 2.5);
  EXPECT_GT(mirror.r, 240);
  EXPECT_GT(mirror.g, 240);
  EXPECT_GT(mirror.b, 240);
  // Border cell: dark. Unknown patch: light grey, not white, not dark.
  const Rgb border = pixel_at(s.get(), geo, 0.125, 2.0);
  EXPECT_LT(border.r, 90);
  const Rgb unknown = pixel_at(s.get(), geo, 4.45, 2.4);
  EXPECT_GT(unknown.r, 150);
  EXPECT_LT(unknown.r, 235);
}

TEST_F(RenderTest, FocusNodeShowsItsVisibilityPolygonAndFovCone) {
  RenderOptions options;
  options.scale_px_per_m = 100.0;
  options.focus = NodeId(0);
  const std::string png = dir_ + "/focus.png";
  render_map(map_, options, png);
  SurfacePtr s = read_png(png);
  ASSERT_EQ(cairo_surface_status(s.get()), CAIRO_STATUS_SUCCESS);
  const RenderGeometry geo = render_geometry(map_, options);
  // Inside the visibility polygon, behind K (outside the cone): yellow tint.
  const Rgb yellow = pixel_at(s.get(), geo, 0.6, 2.4);
  EXPECT_GT(yellow.r, 230);
  EXPECT_GT(yellow.g, 215);
  EXPECT_LT(yellow.b, 200);
  // Inside the polygon and the cone (K looks along +x toward node 1): blue over yellow.
  const Rgb cone = pixel_at(s.get(), geo, 1.9, 1.2);
  EXPECT_LT(cone.r, yellow.r - 30);
  EXPECT_GT(cone.b, yellow.b + 8);
  // Inside the cone but outside the polygon (the cone's fill is clipped to it): no tint.
  const Rgb hidden = pixel_at(s.get(), geo, 2.8, 1.9);
  EXPECT_GT(hidden.g, 240);
  EXPECT_GT(hidden.b, 240);
  // Without --node the same spot is plain white.
  options.focus = NodeId();
  render_map(map_, options, png);
  SurfacePtr plain = read_png(png);
  const Rgb white = pixel_at(plain.get(), render_geometry(map_, options), 0.6, 2.4);
  EXPECT_GT(white.b, 240);
}

TEST_F(RenderTest, NodeOutOfRangeIsABadInput) {
  const std::string png = dir_ + "/bad.png";
  EXPECT_EQ(render({compiled_, "-o", png, "--node", "4"}), 2);
  EXPECT_NE(err_.str().find("--node: 4 out of range (0..3)"), std::string::npos) << err_.str();
  const std::string err = err_.str();
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1);
  EXPECT_EQ(render({compiled_, "-o", png, "--node", "-1"}), 2);
  EXPECT_FALSE(fs::exists(png));
  RenderOptions options;
  options.focus = NodeId(4);
  EXPECT_THROW(render_geometry(map_, options), std::invalid_argument);
}

TEST_F(RenderTest, UnwritableOutputFailsAndLeavesNoFile) {
  const std::string png = dir_ + "/no/such/dir/map.png";
  EXPECT_NE(render({compiled_, "-o", png}), 0);
  EXPECT_FALSE(fs::exists(png));
  EXPECT_FALSE(fs::exists(dir_ + "/no"));
  EXPECT_FALSE(err_.str().empty());
}

TEST_F(RenderTest, UsageErrors) {
  EXPECT_EQ(render({compiled_}), 2);  // no -o
  EXPECT_NE(err_.str().find("-o"), std::string::npos);
  EXPECT_EQ(render({compiled_, "-o", dir_ + "/map.jpg"}), 2);
  EXPECT_NE(err_.str().find(".png or .svg"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ + "/map.jpg"));
  EXPECT_EQ(render({compiled_, "-o", dir_ + "/map.png", "--scale", "0"}), 2);
  EXPECT_EQ(render({compiled_, "-o", dir_ + "/map.png", "--scale", "1e6"}), 2);
  EXPECT_EQ(render({dir_ + "/missing.fsm", "-o", dir_ + "/map.png"}), 2);
  EXPECT_FALSE(fs::exists(dir_ + "/map.png"));
  EXPECT_EQ(render({"--help"}), 0);
  EXPECT_NE(out_.str().find("--node"), std::string::npos);
}

TEST_F(RenderTest, LabelsAndScaleChangeThePicture) {
  const std::string a = dir_ + "/a.png", b = dir_ + "/b.png", c = dir_ + "/c.png";
  ASSERT_EQ(render({compiled_, "-o", a, "-q"}), 0) << err_.str();
  EXPECT_TRUE(err_.str().empty());
  ASSERT_EQ(render({compiled_, "-o", b, "--no-labels", "-q"}), 0) << err_.str();
  ASSERT_EQ(render({compiled_, "-o", c, "--scale", "50", "-q"}), 0) << err_.str();
  EXPECT_NE(read_text(a), read_text(b));
  SurfacePtr small = read_png(c);
  ASSERT_EQ(cairo_surface_status(small.get()), CAIRO_STATUS_SUCCESS);
  // 5 m at 50 px/m = 250 px of map, padded to the minimum canvas width for the legend.
  RenderOptions options;
  options.scale_px_per_m = 50.0;
  options.title = "tiny";
  EXPECT_EQ(cairo_image_surface_get_width(small.get()), render_geometry(map_, options).width_px);
}

}  // namespace
}  // namespace foresight

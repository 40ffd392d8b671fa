// The one encoder every picture goes through (render/encoding.hpp): the
// format by extension, the asked size, a PNG Cairo reads back with what was
// drawn, an SVG document.
#include <cairo/cairo.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include "foresight/render/color.hpp"
#include "foresight/render/encoding.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "test_paths.hpp"

namespace foresight::render {
namespace {

TEST(RenderFormat, ByExtension) {
  EXPECT_EQ(image_format_for("a/b.PNG"), ImageFormat::kPng);
  EXPECT_EQ(image_format_for("b.svg"), ImageFormat::kSvg);
  EXPECT_THROW(image_format_for("b.pdf"), std::invalid_argument);
  EXPECT_THROW(image_format_for("png"), std::invalid_argument);
}

TEST(RenderCanvas, EncodesPngAndSvgOfTheAskedSize) {
  const auto draw = [](cairo_t* cr) {
    set_color(cr, hex(0x1e88e5));
    cairo_paint(cr);
  };
  const std::string png = encode_image(30, 20, ImageFormat::kPng, draw);
  ASSERT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const std::string dir = test::make_temp_dir("render-canvas");
  const std::string path = dir + "/c.png";
  write_file_atomically(path, png);
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> s(
      cairo_image_surface_create_from_png(path.c_str()), cairo_surface_destroy);
  ASSERT_EQ(cairo_surface_status(s.get()), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(s.get()), 30);
  EXPECT_EQ(cairo_image_surface_get_height(s.get()), 20);
  cairo_surface_flush(s.get());
  std::uint32_t v;
  std::memcpy(&v, cairo_image_surface_get_data(s.get()), 4);
  EXPECT_EQ(v & 0xffffffu, 0x1e88e5u);
  const std::string svg = encode_image(30, 20, ImageFormat::kSvg, draw);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}

}  // namespace
}  // namespace foresight::render

// Map images in every format GraphicsMagick reads for us (map_image.hpp):
// lossless copies of the fixtures and of every real map in data/maps,
// written here by GraphicsMagick in PNG, BMP, TIFF (and GIF for the small
// fixtures), load to the same grid and compile to the same graph; a JPEG of
// flat blocks loads to the cells of its PGM; broken images of each format
// are one InputError naming the image.
#include <Magick++.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "foresight/preprocess/compile_map.hpp"
#include "foresight/preprocess/map_source.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "test_paths.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

// A copy of map `yaml` whose image is GraphicsMagick's rewrite of the
// original as `extension` (the format follows the extension), in `dir`.
std::string copy_as(const std::string& yaml, const std::string& extension, const std::string& dir) {
  static const bool initialised = [] {
    Magick::InitializeMagick(nullptr);
    return true;
  }();
  (void)initialised;
  const LoadedMap original = load_ros_map(yaml);
  const std::string stem = fs::path(yaml).stem().string();
  const std::string image = dir + "/" + stem + "." + extension;
  Magick::Image picture;
  picture.read(original.image_path);
  picture.write(image);
  std::istringstream lines(test::read_file_bytes(yaml));
  std::string text;
  for (std::string line; std::getline(lines, line);)
    text += (line.rfind("image:", 0) == 0 ? "image: " + image : line) + "\n";
  const std::string copy = dir + "/" + stem + "_" + extension + ".yaml";
  test::write_file_bytes(copy, text);
  return copy;
}

void expect_same_grid(const OccupancyGrid& a, const OccupancyGrid& b) {
  ASSERT_EQ(a.width_cells, b.width_cells);
  ASSERT_EQ(a.height_cells, b.height_cells);
  EXPECT_EQ(a.resolution_m, b.resolution_m);
  EXPECT_EQ(a.origin_x_m, b.origin_x_m);
  EXPECT_EQ(a.origin_y_m, b.origin_y_m);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.cells.size(); ++i) differ += a.cells[i] != b.cells[i] ? 1 : 0;
  EXPECT_EQ(differ, 0u) << "of " << a.cells.size() << " cells";
}

std::vector<std::string> real_map_yamls() {
  std::vector<std::string> yamls;
  for (const auto& dir : fs::directory_iterator(test::real_maps_dir())) {
    if (!dir.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(dir.path())) {
      if (f.path().extension() == ".yaml") yamls.push_back(f.path().string());
    }
  }
  std::sort(yamls.begin(), yamls.end());
  return yamls;
}

TEST(MapImage, LosslessCopiesOfTheFixturesReadAlike) {
  const std::string dir = test::make_temp_dir("formats-fixtures");
  const std::string maps = test::fixtures_dir() + "/maps/";
  for (const char* yaml : {"grey_p5.yaml", "rgba_trinary.yaml", "rgba_scale.yaml", "palette.yaml", "raw.yaml"}) {
    const OccupancyGrid original = load_ros_map(maps + yaml).grid;
    for (const std::string extension : {"png", "tif", "gif", "pgm", "bmp"}) {
      // PGM and BMP keep no alpha and GIF only all-or-nothing transparency:
      // those copies are lossless for the opaque fixtures (and GIF for the palette).
      const bool opaque = std::string(yaml) == "grey_p5.yaml" || std::string(yaml) == "raw.yaml";
      const bool binary_alpha = opaque || std::string(yaml) == "palette.yaml";
      if (!opaque && (extension == "pgm" || extension == "bmp")) continue;
      if (!binary_alpha && extension == "gif") continue;
      SCOPED_TRACE(std::string(yaml) + " as " + extension);
      expect_same_grid(load_ros_map(copy_as(maps + yaml, extension, dir)).grid, original);
    }
  }
}

TEST(MapImage, LosslessCopiesOfEveryRealMapReadAlike) {
  const std::string dir = test::make_temp_dir("formats-real");
  const std::vector<std::string> yamls = real_map_yamls();
  ASSERT_GE(yamls.size(), 9u);
  // One format per map, in turn, so each format meets three maps (and CI
  // time stays small; the compile test below takes one map through all three).
  const char* const extensions[] = {"png", "bmp", "tif"};
  for (std::size_t i = 0; i < yamls.size(); ++i) {
    const char* extension = extensions[i % 3];
    SCOPED_TRACE(yamls[i] + " as " + extension);
    expect_same_grid(load_ros_map(copy_as(yamls[i], extension, dir)).grid, load_ros_map(yamls[i]).grid);
  }
}

TEST(MapImage, LosslessCopiesCompileToTheSameGraph) {
  const std::string dir = test::make_temp_dir("formats-compile");
  const std::string yaml = test::real_maps_dir() + "/aws_small_house/map.yaml";
  NullProgress progress;
  const CompiledMap original = compile_file(yaml, CompileOptions{}, progress);
  ASSERT_GT(original.nodes.size(), 10u);
  for (const char* extension : {"png", "bmp", "tif"}) {
    SCOPED_TRACE(extension);
    const CompiledMap copy = compile_file(copy_as(yaml, extension, dir), CompileOptions{}, progress);
    ASSERT_EQ(copy.nodes.size(), original.nodes.size());
    ASSERT_EQ(copy.edges.size(), original.edges.size());
    for (std::size_t k = 0; k < copy.nodes.size(); ++k) {
      EXPECT_EQ(copy.nodes[k].position.x_m, original.nodes[k].position.x_m);
      EXPECT_EQ(copy.nodes[k].position.y_m, original.nodes[k].position.y_m);
    }
    for (std::size_t e = 0; e < copy.edges.size(); ++e) {
      EXPECT_EQ(copy.edges[e].u, original.edges[e].u);
      EXPECT_EQ(copy.edges[e].v, original.edges[e].v);
      EXPECT_EQ(copy.edges[e].length_m, original.edges[e].length_m);
    }
    EXPECT_EQ(copy.cell_to_node, original.cell_to_node);
    EXPECT_EQ(copy.visible_nodes, original.visible_nodes);
  }
}

// Flat 8 x 8 blocks survive JPEG at quality 100 within a grey level or two,
// far from every threshold: black, mid-grey (unknown) and white cells.
TEST(MapImage, JpegOfFlatBlocksGivesThePgmsCells) {
  Magick::InitializeMagick(nullptr);
  const std::string dir = test::make_temp_dir("formats-jpeg");
  const int blocks_x = 6, blocks_y = 4;
  Magick::Image picture(Magick::Geometry(8 * blocks_x, 8 * blocks_y), Magick::ColorGray(1.0));
  picture.type(Magick::GrayscaleType);
  const double levels[3] = {0.0, 0.5, 1.0};
  for (int by = 0; by < blocks_y; ++by) {
    for (int bx = 0; bx < blocks_x; ++bx) {
      picture.fillColor(Magick::ColorGray(levels[(bx + 2 * by) % 3]));
      picture.draw(Magick::DrawableRectangle(8 * bx, 8 * by, 8 * bx + 7, 8 * by + 7));
    }
  }
  picture.write(dir + "/blocks.pgm");
  picture.quality(100);
  picture.write(dir + "/blocks.jpg");
  const std::string header = "resolution: 0.05\norigin: [0.0, 0.0, 0.0]\n";
  test::write_file_bytes(dir + "/pgm.yaml", "image: blocks.pgm\n" + header);
  test::write_file_bytes(dir + "/jpg.yaml", "image: blocks.jpg\n" + header);
  const OccupancyGrid pgm = load_ros_map(dir + "/pgm.yaml").grid;
  std::size_t unknown = 0;
  for (CellState c : pgm.cells) unknown += c == CellState::kUnknown ? 1 : 0;
  EXPECT_GT(unknown, 0u);
  expect_same_grid(load_ros_map(dir + "/jpg.yaml").grid, pgm);

  // The same JPEG cut in half decodes with a warning: refused, not read grey.
  const std::string bytes = test::read_file_bytes(dir + "/blocks.jpg");
  test::write_file_bytes(dir + "/cut.jpg", bytes.substr(0, bytes.size() / 2));
  test::write_file_bytes(dir + "/cut.yaml", "image: cut.jpg\n" + header);
  try {
    load_ros_map(dir + "/cut.yaml");
    ADD_FAILURE() << "a truncated JPEG loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "image");
    EXPECT_NE(e.problem().find("cut.jpg: invalid JPEG image"), std::string::npos) << e.what();
  }
}

TEST(MapImage, BrokenImagesOfEveryFormatAreOneLineNamingTheImage) {
  const struct {
    const char* yaml;
    const char* image;
    const char* problem;
  } cases[] = {
      {"zero_size_pgm", "zero_size.pgm", "invalid PGM image: Improper image header"},
      {"truncated_bmp", "truncated.bmp", "invalid BMP image"},
      {"zero_size_bmp", "zero_size.bmp", "invalid BMP image: Negative or zero image size"},
      {"depth7_bmp", "depth7.bmp", "invalid BMP image: Unrecognized bits per pixel"},
      {"truncated_tif", "truncated.tif", "invalid TIFF image"},
      {"corrupt_jpeg", "corrupt_header.jpg", "invalid JPEG image"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.yaml);
    const std::string yaml = test::fixtures_dir() + "/maps/broken/" + c.yaml + ".yaml";
    try {
      load_ros_map(yaml);
      ADD_FAILURE() << "loaded";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), yaml);
      EXPECT_EQ(e.field(), "image");
      EXPECT_NE(e.problem().find(std::string(c.image) + ": " + c.problem), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace foresight

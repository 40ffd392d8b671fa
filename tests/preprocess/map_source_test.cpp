// Golden tests for ROS map loading (nav2 map_io semantics) and OctoMap
// projection, plus one test per broken input. Fixtures: tests/fixtures/maps
// (binary images from tests/fixtures/make_fixtures.py, 4 x 3 pixels) and
// nav2_map_server's own test map (data/maps/nav2_fixtures).
#include "foresight/preprocess/map_source.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "foresight/runtime/core/checksum.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "test_paths.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

std::string map_fixture(const std::string& name) { return test::fixtures_dir() + "/maps/" + name; }

// The grid as text, TOP row first (like the image): O occupied, F free, U unknown.
std::vector<std::string> rows_top_first(const OccupancyGrid& g) {
  std::vector<std::string> rows;
  for (int y = g.height_cells - 1; y >= 0; --y) {
    std::string row;
    for (int x = 0; x < g.width_cells; ++x) {
      switch (g.at(x, y)) {
        case CellState::kFree:
          row += 'F';
          break;
        case CellState::kOccupied:
          row += 'O';
          break;
        case CellState::kUnknown:
          row += 'U';
          break;
      }
    }
    rows.push_back(row);
  }
  return rows;
}

using Rows = std::vector<std::string>;

// The grey fixture (GREY in make_fixtures.py) under nav2's defaults.
const Rows kGreyTrinary = {"OFFU", "FUOU", "FFFO"};

// Runs `f`, expects an InputError, checks it is one line, and returns it.
std::optional<InputError> catch_input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
    return std::nullopt;
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return std::nullopt;
}

std::optional<InputError> ros_map_error(const std::string& yaml) {
  return catch_input_error([&] { load_ros_map(yaml); });
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// ------------------------------------------------------------- golden maps

TEST(MapSource, PgmP5TrinaryGolden) {
  const LoadedMap m = load_ros_map(map_fixture("grey_p5.yaml"));
  EXPECT_EQ(m.grid.width_cells, 4);
  EXPECT_EQ(m.grid.height_cells, 3);
  EXPECT_EQ(m.grid.cell_count(), 12u);
  EXPECT_DOUBLE_EQ(m.grid.resolution_m, 0.5);
  EXPECT_EQ(rows_top_first(m.grid), kGreyTrinary);
  EXPECT_EQ(m.source_path, map_fixture("grey_p5.yaml"));
}

TEST(MapSource, PgmP2MatchesP5) {
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("grey_p2.yaml")).grid), kGreyTrinary);
}

TEST(MapSource, OptionalKeysTakeNav2Defaults) {
  // negate 0, occupied_thresh 0.65, free_thresh 0.196, mode trinary: pixel
  // 205 (occ 0.19608) stays unknown and 206 (occ 0.192) is free.
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("grey_defaults.yaml")).grid), kGreyTrinary);
}

TEST(MapSource, PngGreyMatchesPgm) {
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("grey_png.yaml")).grid), kGreyTrinary);
}

TEST(MapSource, InterlacedPngMatchesPgm) {
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("grey_interlaced.yaml")).grid), kGreyTrinary);
}

TEST(MapSource, BmpAndTiffMatchPgm) {
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("grey_bmp.yaml")).grid), kGreyTrinary);
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("grey_tif.yaml")).grid), kGreyTrinary);
}

TEST(MapSource, SixteenBitImagesKeepTheirPrecision) {
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("grey16.yaml")).grid), kGreyTrinary);
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("grey16_png.yaml")).grid), kGreyTrinary);
}

TEST(MapSource, PgmMaxvalBelow255IsScaled) {
  // maxval 15: 0 -> black, 15 -> white, 7 -> shade 0.467 (unknown).
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("grey_maxval15.yaml")).grid), kGreyTrinary);
}

TEST(MapSource, PngRgbaTrinaryAveragesOpacityIn) {
  // nav2 (trinary): shade = mean(R, G, B, opacity). Pure red (255,0,0,255)
  // -> shade 0.5 -> unknown; transparent black -> shade 0 -> occupied;
  // transparent white -> shade 0.75 -> unknown; half-transparent white -> free.
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("rgba_trinary.yaml")).grid), (Rows{"OFUU", "FOUO", "FFFO"}));
}

TEST(MapSource, PngRgbaScaleTransparentIsUnknown) {
  // nav2 (scale): any transparency -> unknown; otherwise shade = mean(R, G, B);
  // red -> occ 0.667 -> occupied; grey 100 (occ 0.608) is a probability -> unknown.
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("rgba_scale.yaml")).grid), (Rows{"OFUO", "FUUO", "FFUO"}));
}

TEST(MapSource, PalettePngWithTransparency) {
  // index 0 black, 1 white, 2 transparent white; scale mode.
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("palette.yaml")).grid), (Rows{"OFFU", "FUOU", "FFFO"}));
}

TEST(MapSource, NegateInvertsTheShade) {
  const Rows expected = {"FOOO", "OUUU", "OOOF"};
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("negate.yaml")).grid), expected);
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("negate_bool.yaml")).grid), expected);
}

TEST(MapSource, ScaleModeIsCaseInsensitiveAndInBetweenIsUnknown) {
  // Grey 128 (occ 0.498) would be a probability in nav2; we keep it unknown.
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("scale_grey.yaml")).grid), kGreyTrinary);
}

TEST(MapSource, RawModeUsesPixelValues) {
  // RAW in make_fixtures.py: 0 free, 100 occupied, anything else unknown.
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("raw.yaml")).grid), (Rows{"FOUU", "OFUU", "FFUO"}));
}

TEST(MapSource, OriginIsLowerLeftCornerAndTopImageRowIsTopGridRow) {
  const LoadedMap m = load_ros_map(map_fixture("grey_p5.yaml"));
  const OccupancyGrid& g = m.grid;
  EXPECT_DOUBLE_EQ(g.origin_x_m, -1.0);
  EXPECT_DOUBLE_EQ(g.origin_y_m, 2.0);
  EXPECT_DOUBLE_EQ(g.cell_center_x_m(0), -1.0 + 0.25);
  EXPECT_DOUBLE_EQ(g.cell_center_y_m(0), 2.0 + 0.25);
  // Top-left pixel (black) is cell (0, height-1); bottom-right (black) is (3, 0).
  EXPECT_EQ(g.at(0, 2), CellState::kOccupied);
  EXPECT_EQ(g.at(3, 0), CellState::kOccupied);
  EXPECT_EQ(g.at(0, 0), CellState::kFree);
  EXPECT_EQ(g.at(3, 2), CellState::kUnknown);
  // World point inside the bottom-right cell.
  EXPECT_EQ(g.world_to_cell_x(-1.0 + 3.6 / 2), 3);
  EXPECT_EQ(g.world_to_cell_y(2.1), 0);
  EXPECT_DOUBLE_EQ(g.width_m(), 2.0);
  EXPECT_DOUBLE_EQ(g.height_m(), 1.5);
}

TEST(MapSource, RelativeImagePathResolvesAgainstYamlFolder) {
  const LoadedMap m = load_ros_map(map_fixture("nested/relative.yaml"));
  EXPECT_EQ(rows_top_first(m.grid), kGreyTrinary);
  EXPECT_EQ(fs::weakly_canonical(m.image_path), fs::weakly_canonical(map_fixture("grey_p5.pgm")));
}

TEST(MapSource, AbsoluteImagePathIsUsedAsIs) {
  const std::string dir = test::make_temp_dir("abs-image");
  const std::string yaml = dir + "/map.yaml";
  test::write_file_bytes(yaml,
                         "image: " + map_fixture("grey_p5.pgm") + "\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\n");
  const LoadedMap m = load_ros_map(yaml);
  EXPECT_EQ(rows_top_first(m.grid), kGreyTrinary);
  EXPECT_EQ(m.image_path, fs::path(map_fixture("grey_p5.pgm")).lexically_normal().string());
}

TEST(MapSource, UnknownKeysAreIgnoredLikeNav2) {
  EXPECT_EQ(rows_top_first(load_ros_map(map_fixture("extra_keys.yaml")).grid), kGreyTrinary);
}

TEST(MapSource, ContentHashCoversYamlTextThenImageBytes) {
  const std::string yaml = map_fixture("grey_p5.yaml");
  const LoadedMap m = load_ros_map(yaml);
  const std::string yaml_text = test::read_file_bytes(yaml);
  const std::string image = test::read_file_bytes(map_fixture("grey_p5.pgm"));
  EXPECT_EQ(m.content_hash, fnv1a64(image, fnv1a64(yaml_text)));

  // A different YAML text (same image) changes the hash.
  const std::string dir = test::make_temp_dir("hash");
  fs::copy_file(map_fixture("grey_p5.pgm"), dir + "/grey_p5.pgm");
  test::write_file_bytes(dir + "/map.yaml", yaml_text + "# a comment\n");
  EXPECT_NE(load_ros_map(dir + "/map.yaml").content_hash, m.content_hash);
}

TEST(MapSource, LoadMapDispatchesOnExtension) {
  EXPECT_EQ(rows_top_first(load_map(map_fixture("grey_p5.yaml"), {}).grid), kGreyTrinary);
  const std::string dir = test::make_temp_dir("dispatch");
  test::write_file_bytes(dir + "/map.pgm", test::read_file_bytes(map_fixture("grey_p5.pgm")));
  auto e = catch_input_error([&] { load_map(dir + "/map.pgm", {}); });
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), dir + "/map.pgm");
  EXPECT_TRUE(contains(e->problem(), "unsupported map file type")) << e->what();
}

// ------------------------------------------------------------- broken maps

TEST(MapSource, MissingYamlFile) {
  const std::string path = map_fixture("broken/does_not_exist.yaml");
  auto e = ros_map_error(path);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), path);
  EXPECT_EQ(e->field(), "");
  EXPECT_TRUE(contains(e->problem(), "not found")) << e->what();
}

TEST(MapSource, MissingImage) {
  const std::string yaml = map_fixture("broken/missing_image.yaml");
  auto e = ros_map_error(yaml);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), yaml);
  EXPECT_EQ(e->field(), "image");
  EXPECT_TRUE(contains(e->problem(), "does_not_exist.pgm")) << e->what();
  EXPECT_TRUE(contains(e->problem(), "not found")) << e->what();
}

TEST(MapSource, TextFileNamedPgmIsNotAnImage) {
  const std::string yaml = map_fixture("broken/not_an_image.yaml");
  auto e = ros_map_error(yaml);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), yaml);
  EXPECT_EQ(e->field(), "image");
  EXPECT_TRUE(contains(e->problem(), "not an image in a supported format")) << e->what();
}

TEST(MapSource, TruncatedPgmP5) {
  const std::string yaml = map_fixture("broken/truncated.yaml");
  auto e = ros_map_error(yaml);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), yaml);
  EXPECT_EQ(e->field(), "image");
  EXPECT_TRUE(contains(e->problem(), "truncated.pgm: invalid PGM image: Unexpected end-of-file")) << e->what();
}

TEST(MapSource, TruncatedPgmP2) {
  const std::string yaml = map_fixture("broken/truncated_p2.yaml");
  auto e = ros_map_error(yaml);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "image");
  EXPECT_TRUE(contains(e->problem(), "invalid PGM image")) << e->what();
}

TEST(MapSource, TruncatedPng) {
  const std::string yaml = map_fixture("broken/truncated_png.yaml");
  auto e = ros_map_error(yaml);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), yaml);
  EXPECT_EQ(e->field(), "image");
  EXPECT_TRUE(contains(e->problem(), "invalid PNG image")) << e->what();
}

TEST(MapSource, PngWithBadCrc) {
  auto e = ros_map_error(map_fixture("broken/corrupt_png.yaml"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "image");
  EXPECT_TRUE(contains(e->problem(), "invalid PNG")) << e->what();
}

TEST(MapSource, ColourPpmIsReadLikeNav2) {
  // nav2 reads a colour PPM (the mean of R, G, B); this one is all black.
  auto e = ros_map_error(map_fixture("broken/colour_ppm.yaml"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "image");
  EXPECT_TRUE(contains(e->problem(), "colour.ppm: no free cells")) << e->what();
}

TEST(MapSource, PgmValueAboveMaxval) {
  auto e = ros_map_error(map_fixture("broken/value_above_maxval.yaml"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "image");
  EXPECT_TRUE(contains(e->problem(), "invalid PGM image: Corrupt image")) << e->what();
}

TEST(MapSource, YamlWithoutResolution) {
  const std::string yaml = map_fixture("broken/no_resolution.yaml");
  auto e = ros_map_error(yaml);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), yaml);
  EXPECT_EQ(e->field(), "resolution");
  EXPECT_TRUE(contains(e->problem(), "required key is missing")) << e->what();
}

TEST(MapSource, ResolutionZero) {
  const std::string yaml = map_fixture("broken/resolution_zero.yaml");
  auto e = ros_map_error(yaml);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), yaml);
  EXPECT_EQ(e->field(), "resolution");
  EXPECT_TRUE(contains(e->problem(), "must be > 0 (got 0)")) << e->what();
}

TEST(MapSource, ResolutionNegativeNamesLineAndColumn) {
  const std::string yaml = map_fixture("broken/resolution_negative.yaml");
  auto e = ros_map_error(yaml);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), yaml);
  EXPECT_EQ(e->field(), "resolution");
  EXPECT_EQ(e->problem(), "must be > 0 (got -0.1) at line 2:13");
  EXPECT_EQ(std::string(e->what()), yaml + ": resolution: must be > 0 (got -0.1) at line 2:13");
}

TEST(MapSource, ResolutionNotANumber) {
  auto e = ros_map_error(map_fixture("broken/resolution_string.yaml"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "resolution");
  EXPECT_TRUE(contains(e->problem(), "must be a number (got 'fine')")) << e->what();
}

TEST(MapSource, ImageOverPixelLimitIsRejectedFromTheHeader) {
  // huge.pgm claims 10000 x 10000 but holds only 64 pixel bytes: the limit
  // must be reported, not truncation, so the header is checked first
  // (GraphicsMagick's pixel limit, set to kMaxMapPixels).
  const std::string yaml = map_fixture("broken/huge.yaml");
  auto e = ros_map_error(yaml);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), yaml);
  EXPECT_EQ(e->field(), "image");
  EXPECT_TRUE(contains(e->problem(), "100000000 > " + std::to_string(kMaxMapPixels))) << e->what();
  EXPECT_TRUE(contains(e->problem(), "limit of " + std::to_string(kMaxMapPixels))) << e->what();
}

TEST(MapSource, PngOverPixelLimitIsRejectedFromTheHeader) {
  // A valid 8000 x 8000 grey PNG (64 M pixels of black in 62 KB): refused
  // from its header, before GraphicsMagick allocates its pixels (the test
  // takes 64 MB only if the limit fails).
  auto chunk = [](const char* kind, const std::string& payload) {
    const std::string body = std::string(kind, 4) + payload;
    std::string out;
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((payload.size() >> shift) & 0xFF));
    out += body;
    const std::uint32_t crc = crc32(body.data(), body.size());
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((crc >> shift) & 0xFF));
    return out;
  };
  const unsigned char dims[13] = {0, 0, 0x1f, 0x40, 0, 0, 0x1f, 0x40, 8, 0, 0, 0, 0};
  z_stream z{};
  ASSERT_EQ(deflateInit(&z, 9), Z_OK);
  const std::vector<unsigned char> row(8001, 0);  // filter byte + 8000 black pixels
  std::string idat;
  std::vector<unsigned char> buffer(1 << 16);
  for (int y = 0; y <= 8000; ++y) {
    z.next_in = const_cast<unsigned char*>(row.data());  // zlib takes a non-const pointer
    z.avail_in = y < 8000 ? static_cast<uInt>(row.size()) : 0;
    do {
      z.next_out = buffer.data();
      z.avail_out = static_cast<uInt>(buffer.size());
      deflate(&z, y < 8000 ? Z_NO_FLUSH : Z_FINISH);
      idat.append(reinterpret_cast<const char*>(buffer.data()), buffer.size() - z.avail_out);
    } while (z.avail_out == 0);
  }
  deflateEnd(&z);
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) +
                          chunk("IHDR", std::string(reinterpret_cast<const char*>(dims), sizeof dims)) +
                          chunk("IDAT", idat) + chunk("IEND", "");
  const std::string dir = test::make_temp_dir("huge-png");
  test::write_file_bytes(dir + "/huge.png", png);
  test::write_file_bytes(dir + "/map.yaml", "image: huge.png\nresolution: 0.05\norigin: [0, 0, 0]\n");
  auto e = ros_map_error(dir + "/map.yaml");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "image");
  EXPECT_TRUE(
      contains(e->problem(), "huge.png: PNG image is larger than the limit of " + std::to_string(kMaxMapPixels)))
      << e->what();
}

TEST(MapSource, MapWithoutFreeSpace) {
  const std::string yaml = map_fixture("no_free.yaml");
  auto e = ros_map_error(yaml);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), yaml);
  EXPECT_EQ(e->field(), "image");
  EXPECT_TRUE(contains(e->problem(), "no free cells")) << e->what();
}

TEST(MapSource, MalformedYamlSyntax) {
  const std::string yaml = map_fixture("broken/malformed.yaml");
  auto e = ros_map_error(yaml);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), yaml);
  EXPECT_EQ(e->field(), "");
  EXPECT_TRUE(contains(e->problem(), "invalid YAML")) << e->what();
  EXPECT_TRUE(contains(e->problem(), " at line ")) << e->what();
}

TEST(MapSource, OriginYawTurnsTheGridAboutItsLowerLeftCorner) {
  // The cells stay as stored (axis-aligned in the grid's own frame); the
  // yaw places them in the world.
  const LoadedMap m = load_ros_map(map_fixture("rotated.yaml"));
  const OccupancyGrid& g = m.grid;
  EXPECT_EQ(rows_top_first(g), kGreyTrinary);
  EXPECT_DOUBLE_EQ(g.origin_yaw_rad, 0.5);
  EXPECT_TRUE(g.rotated());
  // Cell (0, 0)'s centre is (0.25, 0.25) from the corner, turned by 0.5 rad.
  const Point2 c = g.cell_center(0, 0);
  EXPECT_NEAR(c.x_m, -1.0 + 0.25 * std::cos(0.5) - 0.25 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(c.y_m, 2.0 + 0.25 * std::sin(0.5) + 0.25 * std::cos(0.5), 1e-12);
  for (int y = 0; y < g.height_cells; ++y) {
    for (int x = 0; x < g.width_cells; ++x) {
      const CellCoord back = g.cell_of(g.cell_center(x, y));
      EXPECT_EQ(back.x, x);
      EXPECT_EQ(back.y, y);
    }
  }
  // A point right of the unrotated grid's top-right cell lies outside the turned one.
  EXPECT_FALSE(g.in_bounds(g.cell_of({0.9, 3.4}).x, g.cell_of({0.9, 3.4}).y));
}

// nav2_map_server's unit test map in its three formats, with nav2's origin
// (yaw 1 rad) and default thresholds, against the cells nav2's test expects.
TEST(MapSource, Nav2FixturesGiveNav2sExpectedGrid) {
  const std::string dir = test::real_maps_dir() + "/nav2_fixtures";
  std::ifstream expected_file(dir + "/expected_grid.txt");
  ASSERT_TRUE(expected_file) << dir;
  std::vector<std::vector<int>> expected;  // row 0 = the lowest row (y = origin)
  for (std::string line; std::getline(expected_file, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    expected.emplace_back(std::istream_iterator<int>(row), std::istream_iterator<int>());
  }
  ASSERT_EQ(expected.size(), 10u);
  const std::string yaml_text = test::read_file_bytes(dir + "/testmap.yaml");
  const std::string scratch = test::make_temp_dir("nav2-fixtures");
  for (const char* image : {"testmap.pgm", "testmap.png", "testmap.bmp"}) {
    SCOPED_TRACE(image);
    std::string text = yaml_text;
    const std::string key = "image: \"testmap.png\"";
    ASSERT_NE(text.find(key), std::string::npos);
    text.replace(text.find(key), key.size(), "image: " + dir + "/" + image);
    const std::string yaml = scratch + "/" + image + ".yaml";
    test::write_file_bytes(yaml, text);
    const OccupancyGrid g = load_ros_map(yaml).grid;
    ASSERT_EQ(g.width_cells, 10);
    ASSERT_EQ(g.height_cells, 10);
    EXPECT_DOUBLE_EQ(g.resolution_m, 0.1);
    EXPECT_DOUBLE_EQ(g.origin_x_m, 2.0);
    EXPECT_DOUBLE_EQ(g.origin_y_m, 3.0);
    EXPECT_DOUBLE_EQ(g.origin_yaw_rad, 1.0);
    for (int y = 0; y < 10; ++y) {
      ASSERT_EQ(expected[static_cast<std::size_t>(y)].size(), 10u);
      for (int x = 0; x < 10; ++x) {
        const int want = expected[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
        const CellState got = g.at(x, y);
        const int as_nav2 = got == CellState::kFree ? 0 : got == CellState::kOccupied ? 100 : -1;
        EXPECT_EQ(as_nav2, want) << "cell (" << x << ", " << y << ")";
      }
    }
  }
}

TEST(MapSource, OriginNeedsThreeElements) {
  auto e = ros_map_error(map_fixture("broken/origin_two.yaml"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "origin");
  EXPECT_TRUE(contains(e->problem(), "3 numbers")) << e->what();
}

TEST(MapSource, FreeThresholdMustBeBelowOccupied) {
  auto e = ros_map_error(map_fixture("broken/thresholds_swapped.yaml"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "free_thresh");
  EXPECT_TRUE(contains(e->problem(), "must be < occupied_thresh")) << e->what();
}

TEST(MapSource, ThresholdOutsideUnitInterval) {
  auto e = ros_map_error(map_fixture("broken/threshold_range.yaml"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "occupied_thresh");
  EXPECT_TRUE(contains(e->problem(), "must be in [0, 1] (got 1.5)")) << e->what();
}

TEST(MapSource, UnknownMode) {
  auto e = ros_map_error(map_fixture("broken/bad_mode.yaml"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "mode");
  EXPECT_TRUE(contains(e->problem(), "trinary, scale or raw")) << e->what();
}

TEST(MapSource, MissingImageKey) {
  auto e = ros_map_error(map_fixture("broken/no_image.yaml"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "image");
  EXPECT_TRUE(contains(e->problem(), "required key is missing")) << e->what();
}

TEST(MapSource, EmptyAndNonMappingYaml) {
  const std::string dir = test::make_temp_dir("empty-yaml");
  test::write_file_bytes(dir + "/empty.yaml", "");
  test::write_file_bytes(dir + "/list.yaml", "- 1\n- 2\n");
  for (const char* name : {"/empty.yaml", "/list.yaml"}) {
    auto e = ros_map_error(dir + name);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->file(), dir + name);
    EXPECT_TRUE(contains(e->problem(), "expected a mapping")) << e->what();
  }
}

TEST(MapSource, GarbageBytesNeverCrash) {
  // Every prefix of valid images must load or fail with InputError.
  const std::string dir = test::make_temp_dir("prefixes");
  test::write_file_bytes(dir + "/map.yaml", "image: img\nresolution: 0.05\norigin: [0, 0, 0]\n");
  for (const char* source :
       {"grey_p5.pgm", "grey_p2.pgm", "grey.png", "rgba.png", "palette.png", "grey_interlaced.png"}) {
    const std::string bytes = test::read_file_bytes(map_fixture(source));
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      test::write_file_bytes(dir + "/img", bytes.substr(0, n));
      try {
        load_ros_map(dir + "/map.yaml");
      } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "image") << source << " prefix " << n << ": " << e.what();
      }
    }
  }
}

// ------------------------------------------------------------- OctoMap

// A 4 m x 3 m room at 0.1 m: free air over x in [0, 3), z in [0, 2) except
// under/at the table top, a wall of occupied voxels at x in [3.9, 4.0) for
// z in [0, 2), a table top occupied only at z in [1.5, 1.6) over x, y in
// [1, 2); nothing at all (unknown) for x in [3.0, 3.9).
class OctomapProjectionTest : public ::testing::Test {
 protected:
  static constexpr double kRes = 0.1;

  void SetUp() override {
    dir_ = test::make_temp_dir("octomap");
    octomap::OcTree tree(kRes);
    auto centre = [](int i) { return (i + 0.5) * kRes; };
    for (int ix = 0; ix < 40; ++ix) {
      for (int iy = 0; iy < 30; ++iy) {
        for (int iz = 0; iz < 20; ++iz) {
          const octomap::point3d p(static_cast<float>(centre(ix)), static_cast<float>(centre(iy)),
                                   static_cast<float>(centre(iz)));
          const bool table = ix >= 10 && ix < 20 && iy >= 10 && iy < 20 && iz == 15;
          if (ix == 39 || table) {
            tree.updateNode(p, true);
          } else if (ix < 30) {
            tree.updateNode(p, false);
          }
        }
      }
    }
    tree.updateInnerOccupancy();
    ASSERT_TRUE(tree.write(ot_path()));
    ASSERT_TRUE(tree.writeBinary(bt_path()));
    // Pruning merged uniform air into leaves larger than one voxel, so the
    // projection must spread a leaf over several cells.
    int large_leaves = 0;
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
      large_leaves += it.getSize() > 1.5 * kRes ? 1 : 0;
    }
    ASSERT_GT(large_leaves, 0);
  }

  std::string bt_path() const { return dir_ + "/room.bt"; }
  std::string ot_path() const { return dir_ + "/room.ot"; }

  static OctomapProjection band(double z_min, double z_max, double res = 0.0) {
    OctomapProjection p;
    p.z_min_m = z_min;
    p.z_max_m = z_max;
    p.resolution_m = res;
    return p;
  }

  std::string dir_;
};

TEST_F(OctomapProjectionTest, MapSourceOctomapLowBandBtAndOt) {
  for (const std::string& path : {bt_path(), ot_path()}) {
    SCOPED_TRACE(path);
    const LoadedMap m = load_octomap(path, band(0.0, 1.0));
    const OccupancyGrid& g = m.grid;
    ASSERT_EQ(g.width_cells, 40);
    ASSERT_EQ(g.height_cells, 30);
    EXPECT_NEAR(g.resolution_m, kRes, 1e-12);
    EXPECT_NEAR(g.origin_x_m, 0.0, 1e-9);
    EXPECT_NEAR(g.origin_y_m, 0.0, 1e-9);
    EXPECT_EQ(m.source_path, path);
    EXPECT_EQ(m.content_hash, fnv1a64(test::read_file_bytes(path)));
    for (int y = 0; y < 30; ++y) {
      EXPECT_EQ(g.at(39, y), CellState::kOccupied) << "wall at y " << y;
      EXPECT_EQ(g.at(0, y), CellState::kFree);
      EXPECT_EQ(g.at(29, y), CellState::kFree);
      for (int x = 30; x < 39; ++x) EXPECT_EQ(g.at(x, y), CellState::kUnknown) << x << "," << y;
    }
    // Below the table top: free air.
    EXPECT_EQ(g.at(15, 15), CellState::kFree);
    EXPECT_EQ(g.at(10, 10), CellState::kFree);
  }
}

TEST_F(OctomapProjectionTest, MapSourceOctomapTableOnlyInsideTheBand) {
  for (const std::string& path : {bt_path(), ot_path()}) {
    SCOPED_TRACE(path);
    const OccupancyGrid high = load_octomap(path, band(1.2, 2.0)).grid;
    for (int x = 10; x < 20; ++x) {
      for (int y = 10; y < 20; ++y) EXPECT_EQ(high.at(x, y), CellState::kOccupied) << x << "," << y;
    }
    EXPECT_EQ(high.at(9, 15), CellState::kFree);
    EXPECT_EQ(high.at(20, 15), CellState::kFree);
    EXPECT_EQ(high.at(39, 0), CellState::kOccupied);
    EXPECT_EQ(high.at(35, 0), CellState::kUnknown);

    // A band that only touches the table top (z = 1.6) does not include it.
    const OccupancyGrid touching = load_octomap(path, band(1.6, 2.0)).grid;
    EXPECT_EQ(touching.at(15, 15), CellState::kFree);
    // A band that cuts into it does.
    EXPECT_EQ(load_octomap(path, band(1.55, 2.0)).grid.at(15, 15), CellState::kOccupied);
  }
}

TEST_F(OctomapProjectionTest, MapSourceOctomapCoarserGridResolution) {
  const OccupancyGrid g = load_octomap(bt_path(), band(1.2, 2.0, 0.2)).grid;
  ASSERT_EQ(g.width_cells, 20);
  ASSERT_EQ(g.height_cells, 15);
  EXPECT_DOUBLE_EQ(g.resolution_m, 0.2);
  EXPECT_EQ(g.at(19, 7), CellState::kOccupied);  // x in [3.8, 4.0) holds the wall
  EXPECT_EQ(g.at(15, 7), CellState::kUnknown);   // x in [3.0, 3.2): nothing
  EXPECT_EQ(g.at(7, 7), CellState::kOccupied);   // the table
  EXPECT_EQ(g.at(2, 2), CellState::kFree);
}

TEST_F(OctomapProjectionTest, MapSourceOctomapFinerGridResolution) {
  const OccupancyGrid g = load_octomap(ot_path(), band(0.0, 1.0, 0.05)).grid;
  ASSERT_EQ(g.width_cells, 80);
  ASSERT_EQ(g.height_cells, 60);
  for (int y = 0; y < 60; y += 7) {
    EXPECT_EQ(g.at(79, y), CellState::kOccupied);
    EXPECT_EQ(g.at(78, y), CellState::kOccupied);
    EXPECT_EQ(g.at(77, y), CellState::kUnknown);
    EXPECT_EQ(g.at(59, y), CellState::kFree);
    EXPECT_EQ(g.at(60, y), CellState::kUnknown);
  }
}

TEST_F(OctomapProjectionTest, MapSourceOctomapLoadMapDispatches) {
  EXPECT_EQ(load_map(bt_path(), band(0.0, 1.0)).grid.width_cells, 40);
  EXPECT_EQ(load_map(ot_path(), band(0.0, 1.0)).grid.width_cells, 40);
}

TEST_F(OctomapProjectionTest, MapSourceOctomapBandWithoutFreeSpace) {
  auto e = catch_input_error([&] { load_octomap(bt_path(), band(2.5, 3.0)); });
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), bt_path());
  EXPECT_TRUE(contains(e->problem(), "no free cells")) << e->what();
}

TEST_F(OctomapProjectionTest, MapSourceOctomapEmptyBandIsRejected) {
  auto e = catch_input_error([&] { load_octomap(bt_path(), band(1.0, 1.0)); });
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "--z-min");
  EXPECT_TRUE(contains(e->problem(), "must be < --z-max")) << e->what();
}

TEST_F(OctomapProjectionTest, MapSourceOctomapBrokenFilesNeverCrash) {
  // Every prefix of both files, and a text file named .bt/.ot.
  for (const std::string& path : {bt_path(), ot_path()}) {
    const std::string bytes = test::read_file_bytes(path);
    const std::string ext = fs::path(path).extension().string();
    const std::string broken = dir_ + "/broken" + ext;
    test::write_file_bytes(broken, "this is not an octree\n");
    auto e = catch_input_error([&] { load_octomap(broken, band(0.0, 1.0)); });
    ASSERT_TRUE(e);
    EXPECT_EQ(e->file(), broken);
    for (std::size_t n = 0; n + 1 < bytes.size(); n += 1 + n / 7) {
      test::write_file_bytes(broken, bytes.substr(0, n));
      auto err = catch_input_error([&] { load_octomap(broken, band(0.0, 1.0)); });
      ASSERT_TRUE(err) << ext << " prefix " << n;
      EXPECT_EQ(err->file(), broken);
    }
    // Flipped bytes inside the node data: load or InputError, never a crash.
    for (std::size_t i = bytes.size() / 2; i < bytes.size(); i += 97) {
      std::string flipped = bytes;
      flipped[i] = static_cast<char>(flipped[i] ^ 0x5A);
      test::write_file_bytes(broken, flipped);
      try {
        load_octomap(broken, band(0.0, 1.0));
      } catch (const InputError&) {
      }
    }
  }
  auto missing = catch_input_error([&] { load_octomap(dir_ + "/none.bt", band(0.0, 1.0)); });
  ASSERT_TRUE(missing);
  EXPECT_TRUE(contains(missing->problem(), "not found"));
}

}  // namespace
}  // namespace foresight

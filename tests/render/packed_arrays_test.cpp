// The page's and the episode files' compact encodings (render/packed_arrays.hpp):
// base64 (RFC 4648's test vectors), typed arrays in little-endian order, and
// the grid's runs.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "foresight/render/packed_arrays.hpp"

namespace foresight::render {
namespace {

TEST(PackedArrays, Base64MatchesRfc4648AndReadsBack) {
  const std::pair<const char*, const char*> vectors[] = {{"", ""},
                                                         {"f", "Zg=="},
                                                         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},
                                                         {"foob", "Zm9vYg=="},
                                                         {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, coded] : vectors) {
    EXPECT_EQ(base64_encode(plain), coded) << plain;
    ASSERT_TRUE(base64_decode(coded).has_value()) << coded;
    EXPECT_EQ(*base64_decode(coded), plain) << coded;
  }
  const std::string all = [] {
    std::string s;
    for (int c = 0; c < 256; ++c) s.push_back(static_cast<char>(c));
    return s;
  }();
  EXPECT_EQ(*base64_decode(base64_encode(all)), all);
  for (const char* bad : {"Zg=", "Z!==", "Zm9v\n", "===="}) EXPECT_FALSE(base64_decode(bad).has_value()) << bad;
}

TEST(PackedArrays, TypedArraysAreLittleEndian) {
  EXPECT_EQ(*base64_decode(pack_u16({0x0102})), std::string("\x02\x01", 2));
  EXPECT_EQ(*base64_decode(pack_u32({0x01020304})), std::string("\x04\x03\x02\x01", 4));
  EXPECT_EQ(*base64_decode(pack_i32({-2})), std::string("\xfe\xff\xff\xff", 4));
  EXPECT_EQ(*base64_decode(pack_f32({1.0F})), std::string("\x00\x00\x80\x3f", 4));
  EXPECT_EQ(*base64_decode(pack_f64({1.0})), std::string("\x00\x00\x00\x00\x00\x00\xf0\x3f", 8));
  const std::vector<float> v{0.0F, -1.5F, 3.25e-7F, 12345.678F};
  EXPECT_EQ(*unpack_f32(pack_f32(v)), v);
  EXPECT_FALSE(unpack_f32(pack_u8({1, 2, 3})).has_value());  // 3 bytes: not floats
  EXPECT_FALSE(unpack_f32("not base64!").has_value());
}

TEST(PackedArrays, GridRunsExpandToTheCellsAndSplitLongRuns) {
  OccupancyGrid g;
  g.width_cells = 300;
  g.height_cells = 300;  // 90000 cells: one free run longer than 65535
  g.resolution_m = 0.1;
  g.cells.assign(90000, CellState::kFree);
  g.cells[5] = CellState::kOccupied;
  g.cells[6] = CellState::kOccupied;
  g.cells[89999] = CellState::kUnknown;
  const GridRuns runs = grid_runs(g);
  ASSERT_EQ(runs.values.size(), runs.lengths.size());
  std::vector<CellState> back;
  for (std::size_t i = 0; i < runs.values.size(); ++i) {
    EXPECT_GT(runs.lengths[i], 0u);
    back.insert(back.end(), runs.lengths[i], static_cast<CellState>(runs.values[i]));
  }
  EXPECT_EQ(back, g.cells);
  EXPECT_EQ(runs.values.size(), 5u);  // free, occupied, free (split once), unknown
}

}  // namespace
}  // namespace foresight::render

#pragma once
// Compact encodings shared by the viewer page and the episode files: typed
// arrays as base64 of their little-endian bytes (what JavaScript's typed
// arrays read back in one copy), and an occupancy grid as runs of equal cells.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foresight/runtime/core/occupancy_grid.hpp"

namespace foresight::render {

std::string base64_encode(std::string_view bytes);
// nullopt for text that is not base64 (RFC 4648 alphabet, '=' padding).
std::optional<std::string> base64_decode(std::string_view text);

// Little-endian bytes of the values, base64-encoded.
std::string pack_u8(const std::vector<std::uint8_t>& values);
std::string pack_u16(const std::vector<std::uint16_t>& values);
std::string pack_u32(const std::vector<std::uint32_t>& values);
std::string pack_i32(const std::vector<std::int32_t>& values);
std::string pack_f32(const std::vector<float>& values);
std::string pack_f64(const std::vector<double>& values);

// pack_f32's inverse; nullopt for bad base64 or a length that is not a multiple of 4.
std::optional<std::vector<float>> unpack_f32(std::string_view text);

// The grid's cells (row-major, bottom row first) as runs: `values[i]` is a
// CellState (0 free, 1 occupied, 2 unknown) repeated `lengths[i]` times
// (1 .. 65535: a longer run of one state is split).
struct GridRuns {
  std::vector<std::uint8_t> values;
  std::vector<std::uint16_t> lengths;
};
GridRuns grid_runs(const OccupancyGrid& grid);

}  // namespace foresight::render

#include "foresight/render/packed_arrays.hpp"

#include <array>
#include <cstring>

namespace foresight::render {
namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// Bytes of an unsigned value, lowest first, whatever the host's order.
template <class U>
void append_le(std::string& out, U v) {
  for (std::size_t i = 0; i < sizeof(U); ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

template <class T, class U>
std::string pack(const std::vector<T>& values) {
  static_assert(sizeof(T) == sizeof(U));
  std::string bytes;
  bytes.reserve(values.size() * sizeof(T));
  for (const T& v : values) {
    U u;
    std::memcpy(&u, &v, sizeof u);
    append_le(bytes, u);
  }
  return base64_encode(bytes);
}

int sextet(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

}  // namespace

std::string base64_encode(std::string_view bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16 |
                            static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8 |
                            static_cast<unsigned char>(bytes[i + 2]);
    out.push_back(kAlphabet[(v >> 18) & 63]);
    out.push_back(kAlphabet[(v >> 12) & 63]);
    out.push_back(kAlphabet[(v >> 6) & 63]);
    out.push_back(kAlphabet[v & 63]);
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (rest == 2) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    out.push_back(kAlphabet[(v >> 18) & 63]);
    out.push_back(kAlphabet[(v >> 12) & 63]);
    out.push_back(rest == 2 ? kAlphabet[(v >> 6) & 63] : '=');
    out.push_back('=');
  }
  return out;
}

std::optional<std::string> base64_decode(std::string_view text) {
  if (text.size() % 4 != 0) return std::nullopt;
  std::string out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    const bool last = i + 4 == text.size();
    const int pad = last ? (text[i + 3] == '=' ? (text[i + 2] == '=' ? 2 : 1) : 0) : 0;
    std::array<int, 4> s{};
    for (int k = 0; k < 4 - pad; ++k) {
      s[static_cast<std::size_t>(k)] = sextet(text[i + static_cast<std::size_t>(k)]);
      if (s[static_cast<std::size_t>(k)] < 0) return std::nullopt;
    }
    const std::uint32_t v = static_cast<std::uint32_t>(s[0]) << 18 | static_cast<std::uint32_t>(s[1]) << 12 |
                            static_cast<std::uint32_t>(s[2]) << 6 | static_cast<std::uint32_t>(s[3]);
    out.push_back(static_cast<char>((v >> 16) & 0xff));
    if (pad < 2) out.push_back(static_cast<char>((v >> 8) & 0xff));
    if (pad < 1) out.push_back(static_cast<char>(v & 0xff));
  }
  return out;
}

std::string pack_u8(const std::vector<std::uint8_t>& values) {
  return base64_encode(std::string_view(reinterpret_cast<const char*>(values.data()), values.size()));
}
std::string pack_u16(const std::vector<std::uint16_t>& values) { return pack<std::uint16_t, std::uint16_t>(values); }
std::string pack_u32(const std::vector<std::uint32_t>& values) { return pack<std::uint32_t, std::uint32_t>(values); }
std::string pack_i32(const std::vector<std::int32_t>& values) { return pack<std::int32_t, std::uint32_t>(values); }
std::string pack_f32(const std::vector<float>& values) { return pack<float, std::uint32_t>(values); }
std::string pack_f64(const std::vector<double>& values) { return pack<double, std::uint64_t>(values); }

std::optional<std::vector<float>> unpack_f32(std::string_view text) {
  const std::optional<std::string> bytes = base64_decode(text);
  if (!bytes || bytes->size() % 4 != 0) return std::nullopt;
  std::vector<float> out(bytes->size() / 4);
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::uint32_t u = 0;
    for (std::size_t b = 0; b < 4; ++b)
      u |= static_cast<std::uint32_t>(static_cast<unsigned char>((*bytes)[4 * i + b])) << (8 * b);
    std::memcpy(&out[i], &u, sizeof u);
  }
  return out;
}

GridRuns grid_runs(const OccupancyGrid& grid) {
  GridRuns runs;
  for (const CellState c : grid.cells) {
    const auto value = static_cast<std::uint8_t>(c);
    if (!runs.values.empty() && runs.values.back() == value && runs.lengths.back() < UINT16_MAX) {
      ++runs.lengths.back();
    } else {
      runs.values.push_back(value);
      runs.lengths.push_back(1);
    }
  }
  return runs;
}

}  // namespace foresight::render

// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as zlib and PNG use it)
// and 64-bit FNV-1a. The CRC uses slicing-by-8 over tables built at compile
// time, so there is no static initialisation and no global state.
#include "foresight/runtime/core/checksum.hpp"

namespace foresight {
namespace {

constexpr std::uint32_t kCrc32Polynomial = 0xEDB88320u;
constexpr std::uint64_t kFnv1aPrime = 0x100000001b3ULL;

struct Crc32Tables {
  std::uint32_t t[8][256] = {};

  constexpr Crc32Tables() {
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? (kCrc32Polynomial ^ (c >> 1)) : (c >> 1);
      t[0][i] = c;
    }
    for (std::uint32_t i = 0; i < 256; ++i) {
      for (int s = 1; s < 8; ++s) t[s][i] = (t[s - 1][i] >> 8) ^ t[0][t[s - 1][i] & 0xFFu];
    }
  }
};

constexpr Crc32Tables kCrcTables{};

std::uint32_t load_le32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

}  // namespace

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t previous) {
  const auto& t = kCrcTables.t;
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint32_t c = ~previous;
  while (size >= 8) {
    const std::uint32_t lo = load_le32(p) ^ c;
    const std::uint32_t hi = load_le32(p + 4);
    c = t[7][lo & 0xFFu] ^ t[6][(lo >> 8) & 0xFFu] ^ t[5][(lo >> 16) & 0xFFu] ^ t[4][lo >> 24] ^ t[3][hi & 0xFFu] ^
        t[2][(hi >> 8) & 0xFFu] ^ t[1][(hi >> 16) & 0xFFu] ^ t[0][hi >> 24];
    p += 8;
    size -= 8;
  }
  while (size-- > 0) c = (c >> 8) ^ t[0][(c ^ *p++) & 0xFFu];
  return ~c;
}

std::uint64_t fnv1a64(const void* data, std::size_t size, std::uint64_t previous) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint64_t h = previous;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= kFnv1aPrime;
  }
  return h;
}

}  // namespace foresight

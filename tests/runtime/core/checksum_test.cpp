#include "foresight/runtime/core/checksum.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace foresight {
namespace {

// Bit-by-bit reference CRC, independent of the table-driven implementation.
std::uint32_t reference_crc32(const std::vector<unsigned char>& bytes) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (0xEDB88320u ^ (c >> 1)) : (c >> 1);
  }
  return ~c;
}

TEST(Checksum, Crc32KnownVectors) {
  EXPECT_EQ(crc32("", 0), 0x00000000u);
  EXPECT_EQ(crc32("a", 1), 0xE8B7BE43u);
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);
  const std::string fox = "The quick brown fox jumps over the lazy dog";
  EXPECT_EQ(crc32(fox.data(), fox.size()), 0x414FA339u);
}

TEST(Checksum, Crc32ChainsLikeOneCall) {
  const std::string text = "The quick brown fox jumps over the lazy dog";
  for (std::size_t split = 0; split <= text.size(); ++split) {
    const std::uint32_t first = crc32(text.data(), split);
    EXPECT_EQ(crc32(text.data() + split, text.size() - split, first), crc32(text.data(), text.size()))
        << "split at " << split;
  }
}

TEST(Checksum, Crc32MatchesBitwiseReferenceOnAllLengthsAndAlignments) {
  std::vector<unsigned char> bytes(300);
  std::uint32_t state = 12345;
  for (auto& b : bytes) {
    state = state * 1103515245u + 12345u;
    b = static_cast<unsigned char>(state >> 16);
  }
  for (std::size_t offset = 0; offset < 9; ++offset) {
    for (std::size_t len = 0; offset + len <= bytes.size(); len += 7) {
      std::vector<unsigned char> part(bytes.begin() + static_cast<long>(offset),
                                      bytes.begin() + static_cast<long>(offset + len));
      ASSERT_EQ(crc32(bytes.data() + offset, len), reference_crc32(part)) << "offset " << offset << " length " << len;
    }
  }
}

TEST(Checksum, Crc32DetectsSingleBitFlip) {
  std::vector<unsigned char> bytes(1000, 0x5A);
  const std::uint32_t before = crc32(bytes.data(), bytes.size());
  bytes[517] ^= 0x04;
  EXPECT_NE(crc32(bytes.data(), bytes.size()), before);
}

TEST(Checksum, Fnv1a64KnownVectors) {
  EXPECT_EQ(fnv1a64(std::string_view("")), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64(std::string_view("a")), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64(std::string_view("foobar")), 0x85944171f73967e8ULL);
}

TEST(Checksum, Fnv1a64ChainsAndPointerOverloadAgrees) {
  const std::string a = "map.yaml text";
  const std::string b = "image bytes";
  const std::string ab = a + b;
  EXPECT_EQ(fnv1a64(b, fnv1a64(a)), fnv1a64(ab));
  EXPECT_EQ(fnv1a64(ab.data(), ab.size()), fnv1a64(std::string_view(ab)));
  EXPECT_NE(fnv1a64(std::string_view("ab")), fnv1a64(std::string_view("ba")));
}

}  // namespace
}  // namespace foresight

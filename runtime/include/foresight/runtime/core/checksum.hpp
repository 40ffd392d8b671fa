#pragma once
// Checksums for artifacts (CRC-32, IEEE polynomial) and content hashes for
// source files (64-bit FNV-1a). Small enough that the runtime needs no library.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace foresight {

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t previous = 0);

constexpr std::uint64_t kFnv1aOffset = 0xcbf29ce484222325ULL;
std::uint64_t fnv1a64(const void* data, std::size_t size, std::uint64_t previous = kFnv1aOffset);
inline std::uint64_t fnv1a64(std::string_view text, std::uint64_t previous = kFnv1aOffset) {
  return fnv1a64(text.data(), text.size(), previous);
}

}  // namespace foresight

#pragma once
// The one binary container of foresight's files (.fsm compiled maps, .fsq
// Q-tables; docs/artifact-format.md, "Container"): a 32-byte header
//   magic[8] | u32 format version | u32 reserved | u64 payload bytes |
//   u32 CRC-32 (header without this field + payload) | u32 reserved
// then the payload, optionally split into tagged sections (u32 tag, u64
// length, bytes). The reader checks magic, version, length and CRC before
// a caller trusts a single payload byte; the result is a value, so each file
// type raises its own documented error.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>

namespace foresight::detail {

struct ContainerKind {
  char magic[8];
  std::uint32_t version;         // the one written
  std::uint32_t oldest_version;  // the oldest one read (the file type's reader upgrades it)
  const char* bad_magic;         // message after "<source>: "
  const char* version_prefix;    // "<prefix>X, this build reads version Y"
  const char* version_remedy;    // appended after the version message
};

enum class ContainerStatus { kOk, kBadMagic, kWrongVersion, kTruncated, kChecksumMismatch };

struct OpenedContainer {
  ContainerStatus status = ContainerStatus::kOk;
  std::string message;  // "<source>: ..." when status != kOk
  std::uint32_t version = 0;
  const char* payload = nullptr;  // into the bytes given to open_container
  std::size_t payload_size = 0;
};

bool host_is_little_endian();

// Header + payload. The caller checks host_is_little_endian() first.
std::string wrap_container(const ContainerKind& kind, const std::string& payload);
// The CRC-32 field of a container that wrap_container() wrote.
std::uint32_t container_checksum(const std::string& container);

OpenedContainer open_container(const ContainerKind& kind, const std::string& bytes, const std::string& source);

// Section tags are four ASCII characters, stored little-endian.
constexpr std::uint32_t section_tag(const char (&s)[5]) {
  return static_cast<std::uint32_t>(s[0]) | static_cast<std::uint32_t>(s[1]) << 8 |
         static_cast<std::uint32_t>(s[2]) << 16 | static_cast<std::uint32_t>(s[3]) << 24;
}

using SectionView = std::pair<const char*, std::size_t>;

// Sections in tag order (std::map's), each as tag, length, bytes.
std::string join_sections(const std::map<std::uint32_t, std::string>& sections);
// Throws MalformedPayload (byte_stream.hpp) when a header or length runs past the end.
std::map<std::uint32_t, SectionView> split_sections(const char* payload, std::size_t payload_size);

}  // namespace foresight::detail

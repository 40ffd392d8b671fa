#include "core/binary_container.hpp"

#include <cstring>

#include "core/byte_stream.hpp"
#include "foresight/runtime/core/checksum.hpp"

namespace foresight::detail {
namespace {

constexpr std::size_t kHeaderBytes = 32;
constexpr std::size_t kCrcOffset = 24;

template <typename T>
void put_raw(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

// The CRC field itself is excluded, so a flipped byte anywhere else is caught.
std::uint32_t container_crc(const char* header, const char* payload, std::size_t payload_size) {
  std::uint32_t crc = crc32(header, kCrcOffset);
  crc = crc32(header + kCrcOffset + 4, kHeaderBytes - kCrcOffset - 4, crc);
  return crc32(payload, payload_size, crc);
}

}  // namespace

bool host_is_little_endian() {
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

std::string wrap_container(const ContainerKind& kind, const std::string& payload) {
  std::string out(kind.magic, sizeof(kind.magic));
  put_raw<std::uint32_t>(out, kind.version);
  put_raw<std::uint32_t>(out, 0);  // reserved
  put_raw<std::uint64_t>(out, payload.size());
  put_raw<std::uint32_t>(out, 0);  // CRC, filled below
  put_raw<std::uint32_t>(out, 0);  // reserved
  const std::uint32_t crc = container_crc(out.data(), payload.data(), payload.size());
  std::memcpy(&out[kCrcOffset], &crc, 4);
  out += payload;
  return out;
}

std::uint32_t container_checksum(const std::string& container) {
  std::uint32_t crc = 0;
  if (container.size() >= kHeaderBytes) std::memcpy(&crc, container.data() + kCrcOffset, sizeof crc);
  return crc;
}

OpenedContainer open_container(const ContainerKind& kind, const std::string& bytes, const std::string& source) {
  OpenedContainer c;
  auto fail = [&](ContainerStatus status, const std::string& what) {
    c.status = status;
    c.message = source + ": " + what;
    return c;
  };
  if (bytes.size() < sizeof(kind.magic) || std::memcmp(bytes.data(), kind.magic, sizeof(kind.magic)) != 0) {
    return fail(ContainerStatus::kBadMagic, kind.bad_magic);
  }
  if (bytes.size() < kHeaderBytes) return fail(ContainerStatus::kTruncated, "truncated header");
  std::uint64_t payload_size;
  std::uint32_t crc;
  std::memcpy(&c.version, bytes.data() + 8, 4);
  std::memcpy(&payload_size, bytes.data() + 16, 8);
  std::memcpy(&crc, bytes.data() + kCrcOffset, 4);
  if (c.version < kind.oldest_version || c.version > kind.version) {
    const std::string readable =
        kind.oldest_version == kind.version
            ? "version " + std::to_string(kind.version)
            : "versions " + std::to_string(kind.oldest_version) + " to " + std::to_string(kind.version);
    return fail(ContainerStatus::kWrongVersion, kind.version_prefix + std::to_string(c.version) +
                                                    ", this build reads " + readable + kind.version_remedy);
  }
  if (bytes.size() - kHeaderBytes != payload_size) {
    return fail(ContainerStatus::kTruncated, "truncated or padded: header says " + std::to_string(payload_size) +
                                                 " payload bytes, file has " +
                                                 std::to_string(bytes.size() - kHeaderBytes));
  }
  c.payload = bytes.data() + kHeaderBytes;
  c.payload_size = static_cast<std::size_t>(payload_size);
  if (container_crc(bytes.data(), c.payload, c.payload_size) != crc) {
    return fail(ContainerStatus::kChecksumMismatch, "checksum mismatch (file corrupted)");
  }
  return c;
}

std::string join_sections(const std::map<std::uint32_t, std::string>& sections) {
  std::string payload;
  for (const auto& [tag, bytes] : sections) {
    put_raw<std::uint32_t>(payload, tag);
    put_raw<std::uint64_t>(payload, bytes.size());
    payload += bytes;
  }
  return payload;
}

std::map<std::uint32_t, SectionView> split_sections(const char* payload, std::size_t payload_size) {
  std::map<std::uint32_t, SectionView> sections;
  std::size_t pos = 0;
  while (pos < payload_size) {
    if (payload_size - pos < 12) throw MalformedPayload("section header past end");
    std::uint32_t tag;
    std::uint64_t n;
    std::memcpy(&tag, payload + pos, 4);
    std::memcpy(&n, payload + pos + 4, 8);
    pos += 12;
    if (n > payload_size - pos) throw MalformedPayload("section length past end");
    sections[tag] = {payload + pos, static_cast<std::size_t>(n)};
    pos += static_cast<std::size_t>(n);
  }
  return sections;
}

}  // namespace foresight::detail

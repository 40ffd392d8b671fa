// load_artifact(): a compiled map (.fsm). The input is the file, written to
// this process's scratch folder and loaded as it is. A mutated file almost
// never passes the header's payload size and CRC-32, so when the loader
// rejects it for exactly those (kTruncated, kChecksumMismatch) the harness
// writes the payload size and CRC the file would need and loads it again:
// the section decoder sees the mutations too. Seeds:
// tests/fixtures/fuzz/artifact/seed (fuzz/make_seeds.py compiles them).
// Bad input: ArtifactError with any code but kCannotOpen / kCannotWrite.
#include <cstddef>
#include <cstdint>
#include <string>

#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/checksum.hpp"
#include "fuzz_support.hpp"

namespace {

constexpr std::size_t kHeaderBytes = 32;  // docs/artifact-format.md

// Returns the code of the ArtifactError, or -1 if the file loaded.
int load(const std::string& path) {
  using foresight::ArtifactErrorCode;
  try {
    (void)foresight::load_artifact(path);
    return -1;
  } catch (const foresight::ArtifactError& e) {
    foresight::fuzz::rejected(e);
    if (e.code() == ArtifactErrorCode::kCannotOpen || e.code() == ArtifactErrorCode::kCannotWrite) {
      foresight::fuzz::finding(std::string("load_artifact threw an unexpected code: ") + e.what());
    }
    return static_cast<int>(e.code());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using foresight::ArtifactErrorCode;
  static const std::string path = foresight::fuzz::scratch_dir("artifact") + "/map.fsm";
  std::string file(reinterpret_cast<const char*>(data), size);
  foresight::fuzz::write_file(path, file);
  const int code = load(path);
  if (file.size() < kHeaderBytes || (code != static_cast<int>(ArtifactErrorCode::kTruncated) &&
                                     code != static_cast<int>(ArtifactErrorCode::kChecksumMismatch))) {
    return 0;
  }
  // Header: magic, u32 version, u32 reserved, u64 payload size, u32 CRC over
  // bytes 0-23, 28-31 and the payload, u32 reserved.
  foresight::fuzz::put_le(file, 16, file.size() - kHeaderBytes, 8);
  std::uint32_t crc = foresight::crc32(file.data(), 24);
  crc = foresight::crc32(file.data() + 28, 4, crc);
  crc = foresight::crc32(file.data() + kHeaderBytes, file.size() - kHeaderBytes, crc);
  foresight::fuzz::put_le(file, 24, crc, 4);
  foresight::fuzz::write_file(path, file);
  (void)load(path);
  return 0;
}

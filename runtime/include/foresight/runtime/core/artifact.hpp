#pragma once
// Reading and writing the compiled map artifact (docs/artifact-format.md).
// The writer is atomic (temp file + rename); the reader validates magic,
// format version, length and CRC-32 before it trusts a single byte.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/resource_limits.hpp"

namespace foresight {

// 2: PARM carries robot.footprint_inflation_m; ROUT (edge routes) added.
// 3: edges follow free space (EPTH: one polyline per edge); PARM carries the
//    map cleanup parameters.
// 4: RDST/HDST may be empty (distances on demand, large maps); GRID and C2ND
//    are run-length encoded.
// 5: GRID carries the map's origin yaw (rotated maps); positions stay in the
//    world frame. A version-4 file is read as yaw 0.
constexpr std::uint32_t kArtifactFormatVersion = 5;
constexpr std::uint32_t kOldestReadableArtifactVersion = 4;

enum class ArtifactErrorCode {
  kCannotOpen,
  kNotAnArtifact,  // wrong magic
  kWrongVersion,
  kTruncated,
  kChecksumMismatch,
  kMalformed,  // checksum fine but contents inconsistent (a writer bug)
  kCannotWrite,
  kTooLarge,  // over max_artifact_bytes or max_load_memory_bytes (resource_limits.hpp); refused before decoding
};

class ArtifactError : public std::runtime_error {
 public:
  ArtifactError(ArtifactErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ArtifactErrorCode code() const { return code_; }

 private:
  ArtifactErrorCode code_;
};

// Throws ArtifactError(kCannotWrite) and leaves no partial file behind.
void save_artifact(const CompiledMap& map, const std::string& path);
// Throws ArtifactError; the message starts with the path. `limits`:
// max_artifact_bytes and max_load_memory_bytes (the rest is for compiling).
CompiledMap load_artifact(const std::string& path, const ResourceLimits& limits = {});

// The CRC-32 that save_artifact(map, ...) writes into the file's header (the
// artifact's checksum, docs/artifact-format.md): the identity of a compiled
// map that episode files record, so that a viewer can refuse an episode of
// another map. A loaded artifact gives the checksum its file holds.
std::uint32_t artifact_checksum(const CompiledMap& map);

// Atomic write of arbitrary bytes (temp file in the same folder + rename);
// shared by every writer of output files.
void write_file_atomically(const std::string& path, const std::string& bytes);

}  // namespace foresight

#pragma once
// Reads a whole JSON file for the CLI's input files (trajectories, episodes):
// InputError(path, "file", "cannot open") or InputError(path, "json", <parser message>).
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace foresight::cli {

nlohmann::ordered_json read_json_file(const std::string& path);

// Optional fields of one type: `fallback` when `key` is absent, InputError(path,
// field, "must be ...") when it holds another type (nlohmann's value() would
// throw its own type_error instead, which is not a bad-input line).
std::string optional_string(const nlohmann::ordered_json& object, const char* key, const std::string& fallback,
                            const std::string& path, const std::string& field);
bool optional_bool(const nlohmann::ordered_json& object, const char* key, bool fallback, const std::string& path,
                   const std::string& field);
long long optional_integer(const nlohmann::ordered_json& object, const char* key, long long fallback,
                           const std::string& path, const std::string& field);

// A finite number: InputError(path, field, "must be a number") otherwise.
double finite_number(const nlohmann::ordered_json& value, const std::string& path, const std::string& field);
// [x, y] (size 2, heading 0) or [x, y, heading] (size 3) of finite numbers:
// InputError(path, field, "must be [x, y]" or "must be [x, y, heading]") otherwise.
std::array<double, 3> finite_point(const nlohmann::ordered_json& value, std::size_t size, const std::string& path,
                                   const std::string& field);
// The file is an object whose "format" is `format`: InputError(path, "format", "not <what>") otherwise.
void require_format(const nlohmann::ordered_json& file, const char* format, const std::string& path,
                    const std::string& what);

// An artifact checksum (CRC-32, an integer 0 .. 2^32 - 1); nullopt when `key` is absent.
std::optional<std::uint32_t> optional_checksum(const nlohmann::ordered_json& object, const char* key,
                                               const std::string& path);
// The episode's recorded artifact checksum is this map's: InputError(path,
// "artifact_crc32", ...) when it is missing (`writer` says how to write one) or another map's.
void check_recorded_map(const std::string& path, const std::optional<std::uint32_t>& recorded,
                        std::uint32_t map_checksum, const char* writer);
// One weight per node (>= 0, finite) as little-endian float32 in base64 under
// `key`: InputError(path, field.key, ...) for bad text or another length.
std::vector<float> read_node_weights(const nlohmann::ordered_json& object, const char* key, std::size_t node_count,
                                     const std::string& path, const std::string& field);

}  // namespace foresight::cli

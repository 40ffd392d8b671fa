#include "json_file.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "foresight/render/packed_arrays.hpp"
#include "foresight/runtime/core/input_error.hpp"

namespace foresight::cli {

nlohmann::ordered_json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "file", "cannot open");
  try {
    return nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::ordered_json::exception& e) {  // syntax, or a number too large (out_of_range.406)
    throw InputError(path, "json", e.what());
  }
}

std::string optional_string(const nlohmann::ordered_json& o, const char* key, const std::string& fallback,
                            const std::string& path, const std::string& field) {
  if (!o.is_object() || !o.contains(key)) return fallback;
  if (!o.at(key).is_string()) throw InputError(path, field, "must be a string");
  return o.at(key).get<std::string>();
}

bool optional_bool(const nlohmann::ordered_json& o, const char* key, bool fallback, const std::string& path,
                   const std::string& field) {
  if (!o.is_object() || !o.contains(key)) return fallback;
  if (!o.at(key).is_boolean()) throw InputError(path, field, "must be true or false");
  return o.at(key).get<bool>();
}

long long optional_integer(const nlohmann::ordered_json& o, const char* key, long long fallback,
                           const std::string& path, const std::string& field) {
  if (!o.is_object() || !o.contains(key)) return fallback;
  const nlohmann::ordered_json& v = o.at(key);
  if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<unsigned long long>() > 9000000000000000000ULL))
    throw InputError(path, field, "must be an integer");
  return v.get<long long>();
}

double finite_number(const nlohmann::ordered_json& v, const std::string& path, const std::string& field) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) throw InputError(path, field, "must be a number");
  return v.get<double>();
}

std::array<double, 3> finite_point(const nlohmann::ordered_json& v, std::size_t size, const std::string& path,
                                   const std::string& field) {
  if (!v.is_array() || v.size() != size)
    throw InputError(path, field, size == 3 ? "must be [x, y, heading]" : "must be [x, y]");
  std::array<double, 3> out{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < size; ++i) out[i] = finite_number(v[i], path, field);
  return out;
}

void require_format(const nlohmann::ordered_json& j, const char* format, const std::string& path,
                    const std::string& what) {
  if (!j.is_object() || optional_string(j, "format", "", path, "format") != format)
    throw InputError(path, "format", "not " + what);
}

std::optional<std::uint32_t> optional_checksum(const nlohmann::ordered_json& o, const char* key,
                                               const std::string& path) {
  if (!o.is_object() || !o.contains(key)) return std::nullopt;
  const nlohmann::ordered_json& v = o.at(key);
  if (!v.is_number_unsigned() || v.get<unsigned long long>() > 0xffffffffULL)
    throw InputError(path, key, "must be a CRC-32 (an integer 0 .. 4294967295)");
  return static_cast<std::uint32_t>(v.get<unsigned long long>());
}

namespace {
std::string hex32(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}
}  // namespace

void check_recorded_map(const std::string& path, const std::optional<std::uint32_t>& recorded,
                        std::uint32_t map_checksum, const char* writer) {
  if (!recorded)
    throw InputError(
        path, "artifact_crc32",
        std::string("missing: the episode does not say which map it ran on (write it again with ") + writer + ")");
  if (*recorded != map_checksum)
    throw InputError(
        path, "artifact_crc32",
        "recorded on another map (artifact checksum " + hex32(*recorded) + ", this map's " + hex32(map_checksum) + ")");
}

std::vector<float> read_node_weights(const nlohmann::ordered_json& o, const char* key, std::size_t node_count,
                                     const std::string& path, const std::string& field) {
  const std::string where = field + "." + key;
  if (!o.is_object() || !o.contains(key) || !o.at(key).is_string())
    throw InputError(path, where, "missing (little-endian float32 in base64)");
  const std::optional<std::vector<float>> w = render::unpack_f32(o.at(key).get<std::string>());
  if (!w) throw InputError(path, where, "not float32 in base64");
  if (w->size() != node_count)
    throw InputError(
        path, where,
        "has " + std::to_string(w->size()) + " weights; this map has " + std::to_string(node_count) + " nodes");
  for (const float v : *w) {
    if (!std::isfinite(v) || v < 0.0F) throw InputError(path, where, "weights must be finite and >= 0");
  }
  return *w;
}

}  // namespace foresight::cli

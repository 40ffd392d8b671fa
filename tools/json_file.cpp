#include "json_file.hpp"

#include <fstream>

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

}  // namespace foresight::cli

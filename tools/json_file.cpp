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

}  // namespace foresight::cli

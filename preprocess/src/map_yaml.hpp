#pragma once
// Reading user YAML (map.yaml, scenario.yaml) without ever letting a yaml-cpp
// exception escape: every problem becomes an InputError naming the file, the
// dotted key and the problem, with "line L:C" when yaml-cpp knows the place.
// Private to preprocess/src.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "foresight/runtime/core/input_error.hpp"

namespace foresight::map_detail {

// " at line L:C" (1-based) when the node has a mark, "" otherwise.
inline std::string where(const YAML::Mark& mark) {
  if (mark.is_null() || mark.line < 0) return "";
  return " at line " + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}
inline std::string where(const YAML::Node& node) {
  if (!node.IsDefined()) return "";
  return where(node.Mark());
}

// What the user wrote, for "(got ...)" in messages.
inline std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Scalar:
      break;
  }
  std::string text = node.Scalar();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return "'" + text + "'";
}

// Reads a whole file as bytes. Throws InputError(error_file, error_field, ...)
// naming `path` when it is missing, a directory or unreadable.
inline std::string read_file_bytes(const std::string& path, const std::string& error_file,
                                   const std::string& error_field) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string prefix = error_file == path ? std::string() : path + ": ";
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(error_file, error_field, prefix + "file not found");
  if (fs::is_directory(status)) {
    throw InputError(error_file, error_field, prefix + "is a directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(error_file, error_field, prefix + "cannot open file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(error_file, error_field, prefix + "read error");
  return bytes;
}

inline YAML::Node parse_yaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, "", "invalid YAML: " + e.msg + where(e.mark));
  } catch (const std::exception& e) {
    throw InputError(file, "", std::string("invalid YAML: ") + e.what());
  }
}

// Typed reads of one value; `field` is the dotted key for messages.
class YamlReader {
 public:
  // allow_quoted_numbers: accept "0.5" (a quoted string) where a number is
  // expected, as nav2 does for map.yaml; scenarios reject it as a wrong type.
  YamlReader(std::string file, bool allow_quoted_numbers)
      : file_(std::move(file)), allow_quoted_numbers_(allow_quoted_numbers) {}

  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& field, const std::string& problem, const YAML::Node& node) const {
    throw InputError(file_, field, problem + where(node));
  }

  double number(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "must be a number (got " + describe(node) + ")", node);
    if (!allow_quoted_numbers_ && node.Tag() == "!") {
      fail(field, "must be a number, not a quoted string (got " + describe(node) + ")", node);
    }
    double value = 0.0;
    if (!YAML::convert<double>::decode(node, value)) {
      fail(field, "must be a number (got " + describe(node) + ")", node);
    }
    if (!std::isfinite(value)) fail(field, "must be a finite number (got " + describe(node) + ")", node);
    return value;
  }

  std::int64_t integer(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "must be an integer (got " + describe(node) + ")", node);
    if (!allow_quoted_numbers_ && node.Tag() == "!") {
      fail(field, "must be an integer, not a quoted string (got " + describe(node) + ")", node);
    }
    long long value = 0;
    if (!YAML::convert<long long>::decode(node, value)) {
      fail(field, "must be an integer (got " + describe(node) + ")", node);
    }
    return value;
  }

  std::string string(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "must be a string (got " + describe(node) + ")", node);
    return node.Scalar();
  }

 private:
  std::string file_;
  bool allow_quoted_numbers_;
};

// The entries of one YAML mapping, in document order, with duplicate keys and
// (optionally) unknown keys rejected up front.
class YamlMap {
 public:
  // `node` may be null/undefined (an absent or empty section = no entries).
  // `allowed` empty = accept any key (nav2 ignores unknown map.yaml keys).
  YamlMap(const YAML::Node& node, std::string prefix, const YamlReader& reader,
          const std::vector<std::string>& allowed = {})
      : prefix_(std::move(prefix)), reader_(reader) {
    if (!node.IsDefined() || node.IsNull()) return;
    if (!node.IsMap()) {
      reader_.fail(prefix_, "must be a mapping of keys to values (got " + describe(node) + ")", node);
    }
    std::set<std::string> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar()) reader_.fail(prefix_, "keys must be plain names (got " + describe(key) + ")", key);
      const std::string name = key.Scalar();
      if (!seen.insert(name).second) reader_.fail(field(name), "duplicate key", key);
      if (!allowed.empty()) {
        bool known = false;
        for (const auto& a : allowed) known = known || a == name;
        if (!known) reader_.fail(field(name), "unknown key", key);
      }
      entries_.emplace_back(name, it->second);
    }
  }

  std::string field(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  const std::string& prefix() const { return prefix_; }
  const std::vector<std::pair<std::string, YAML::Node>>& entries() const { return entries_; }

  bool has(const std::string& key) const { return find(key) != nullptr; }
  const YAML::Node* find(const std::string& key) const {
    for (const auto& e : entries_) {
      if (e.first == key) return &e.second;
    }
    return nullptr;
  }
  const YAML::Node& require(const std::string& key, const YAML::Node& context) const {
    const YAML::Node* n = find(key);
    if (!n) reader_.fail(field(key), "required key is missing", context);
    return *n;
  }

 private:
  std::string prefix_;
  const YamlReader& reader_;
  std::vector<std::pair<std::string, YAML::Node>> entries_;
};

// Resolves `relative` against the folder of `base_file` (absolute stays).
inline std::string resolve_relative(const std::string& base_file, const std::string& relative) {
  namespace fs = std::filesystem;
  const fs::path p(relative);
  if (p.is_absolute()) return p.lexically_normal().string();
  const fs::path dir = fs::path(base_file).parent_path();
  if (dir.empty()) return p.lexically_normal().string();
  return (dir / p).lexically_normal().string();
}

}  // namespace foresight::map_detail

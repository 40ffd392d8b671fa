#include "bench_part.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <ostream>
#include <set>

#include "cli_common.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/checksum.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "json_file.hpp"

namespace foresight::cli {

namespace po = boost::program_options;
using json = nlohmann::ordered_json;

namespace {

std::string shard_text(const ShardSpec& s) { return std::to_string(s.k) + "/" + std::to_string(s.n); }

// `key` of the part at `path`, equal to the first part's (the lowest K).
void check_same(const LoadedPart& first, const LoadedPart& other, const char* key, const char* what) {
  if (other.part.at(key) != first.part.at(key)) {
    throw InputError(other.path, key,
                     std::string("differs from ") + first.path + " (" + what + "): parts of one run only");
  }
}

int read_int_field(const json& object, const char* key, const std::string& path, const std::string& field) {
  const long long v = read_integer(part_field(object, key, path, field), path, field);
  if (v < 0 || v > 1000000000) throw InputError(path, field, "out of range");
  return static_cast<int>(v);
}

// The header of one part, checked on its own.
LoadedPart load_part(const std::string& path) {
  LoadedPart p;
  p.path = path;
  p.part = read_json_file(path);
  const json& j = p.part;
  if (!j.is_object()) throw InputError(path, "json", "not a part file (an object expected)");
  const json& format = part_field(j, "format", path, "format");
  if (format != kPartFormat)
    throw InputError(path, "format", "not a part file (expected \"" + std::string(kPartFormat) + "\")");
  if (read_integer(part_field(j, "format_version", path, "format_version"), path, "format_version") !=
      kPartFormatVersion) {
    throw InputError(path, "format_version",
                     "unsupported (this program reads " + std::to_string(kPartFormatVersion) + ")");
  }
  for (const char* key : {"command", "program_version", "map"}) {
    if (!part_field(j, key, path, key).is_string()) throw InputError(path, key, "must be a string");
  }
  for (const char* key : {"arguments", "inputs", "document"}) {
    if (!part_field(j, key, path, key).is_object()) throw InputError(path, key, "must be an object");
  }
  if (!part_field(j, "seed", path, "seed").is_number_unsigned())
    throw InputError(path, "seed", "must be an integer >= 0");
  part_field(j, "records", path, "records");
  const json& shard = part_field(j, "shard", path, "shard");
  p.shard.k = read_int_field(shard, "k", path, "shard.k");
  p.shard.n = read_int_field(shard, "n", path, "shard.n");
  if (p.shard.n < 1 || p.shard.k < 1 || p.shard.k > p.shard.n) throw InputError(path, "shard", "needs 1 <= k <= n");
  const int runs = read_int_field(j, "runs", path, "runs");
  const json& range = part_field(j, "run_range", path, "run_range");
  if (!range.is_array() || range.size() != 2) throw InputError(path, "run_range", "must be [begin, end]");
  p.range.begin = static_cast<int>(read_integer(range[0], path, "run_range[0]"));
  p.range.end = static_cast<int>(read_integer(range[1], path, "run_range[1]"));
  const RunRange expected = shard_run_range(p.shard, runs);
  if (p.range.begin != expected.begin || p.range.end != expected.end) {
    throw InputError(path, "run_range",
                     "[" + std::to_string(p.range.begin) + ", " + std::to_string(p.range.end) + ") is not shard " +
                         shard_text(p.shard) + "'s block of " + std::to_string(runs) + " runs");
  }
  return p;
}

}  // namespace

std::string program_version() { return std::string("foresight ") + FORESIGHT_VERSION; }

void add_shard_options(po::options_description& visible) {
  visible.add_options()("shard", po::value<std::string>(),
                        "K/N: run only shard K of N (a contiguous block of the runs, each seeded as unsharded) and "
                        "write a part file for `foresight merge` (docs/cluster.md)")(
      "output,o", po::value<std::string>(), "--shard: write the part to this file (atomically) instead of stdout");
}

std::optional<ShardSpec> shard_option(const po::variables_map& vm, std::initializer_list<const char*> refused) {
  if (!vm.count("shard")) {
    if (vm.count("output")) throw UsageError("-o is for the part file of --shard");
    return std::nullopt;
  }
  ShardSpec spec;
  try {
    spec = parse_shard_spec(vm["shard"].as<std::string>());
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--shard: ") + e.what());
  }
  for (const char* option : refused) {
    if (vm.count(option))
      throw UsageError(std::string("--shard: --") + option + " cannot be sharded; run it unsharded");
  }
  if (!vm.count("output") && !vm.count("json"))
    throw UsageError("--shard writes a part file: give -o PART.json or --json");
  return spec;
}

json canonical_arguments(const po::variables_map& vm, std::initializer_list<const char*> also_ignored) {
  std::set<std::string> ignored = {"input", "threads", "quiet", "output", "json", "shard", "help"};
  ignored.insert(also_ignored.begin(), also_ignored.end());
  json args = json::object();
  std::vector<std::string> names;
  for (const auto& [name, value] : vm) {
    if (ignored.count(name) == 0) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    const po::variable_value& v = vm[name];
    if (v.empty()) {
      args[name] = true;
    } else if (const auto* s = boost::any_cast<std::string>(&v.value())) {
      args[name] = *s;
    } else if (const auto* list = boost::any_cast<std::vector<std::string>>(&v.value())) {
      args[name] = *list;
    } else {
      args[name] = true;  // a switch
    }
  }
  return args;
}

std::string map_checksum(std::uint64_t source_hash) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(source_hash));
  return buf;
}

std::string file_checksum(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "file", "cannot open");
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return map_checksum(fnv1a64(bytes));
}

json file_checksums(const std::vector<std::string>& paths) {
  json j = json::object();
  for (const std::string& p : paths) j[p] = file_checksum(p);
  return j;
}

json exact_number(double v) {
  if (std::isfinite(v)) return v;
  if (std::isnan(v)) return "nan";
  return v > 0 ? "inf" : "-inf";
}

json part_json(const PartHeader& h, const json& document, const json& records) {
  json j;
  j["format"] = kPartFormat;
  j["format_version"] = kPartFormatVersion;
  j["command"] = h.command;
  j["program_version"] = program_version();
  j["arguments"] = h.arguments;
  j["seed"] = h.seed;
  j["map"] = h.map;
  j["inputs"] = h.inputs;
  j["shard"] = {{"k", h.shard.k}, {"n", h.shard.n}};
  j["runs"] = h.runs;
  const RunRange range = shard_run_range(h.shard, h.runs);
  j["run_range"] = {range.begin, range.end};
  j["document"] = document;
  j["records"] = records;
  return j;
}

void write_part(const json& part, const po::variables_map& vm, std::ostream& out) {
  const std::string text = part.dump() + "\n";
  if (vm.count("output")) {
    write_file_atomically(vm["output"].as<std::string>(), text);
  } else {
    out << text;
  }
}

std::vector<LoadedPart> read_parts(const std::vector<std::string>& paths) {
  if (paths.empty()) throw UsageError("no part files given");
  std::vector<LoadedPart> parts;
  parts.reserve(paths.size());
  for (const std::string& path : paths) parts.push_back(load_part(path));
  // K order, and among equal K the path order, so that every check below
  // (and its message) is the same whatever order the parts came in.
  std::sort(parts.begin(), parts.end(), [](const LoadedPart& a, const LoadedPart& b) {
    return a.shard.k != b.shard.k ? a.shard.k < b.shard.k : a.path < b.path;
  });
  const LoadedPart& first = parts.front();
  for (const LoadedPart& p : parts) {
    check_same(first, p, "command", "another bench");
    check_same(first, p, "program_version", "another version of foresight");
    check_same(first, p, "seed", "another seed");
    check_same(first, p, "map", "another map");
    check_same(first, p, "inputs", "other input files");
    check_same(first, p, "runs", "another number of runs");
    if (p.shard.n != first.shard.n) {
      throw InputError(p.path, "shard",
                       "is " + shard_text(p.shard) + " but " + first.path + " is " + shard_text(first.shard) +
                           ": parts of one split only");
    }
    check_same(first, p, "arguments", "other arguments");
    check_same(first, p, "document", "another bench setup");
  }
  for (std::size_t i = 1; i < parts.size(); ++i) {
    if (parts[i].shard.k == parts[i - 1].shard.k) {
      throw InputError(parts[i].path, "shard",
                       shard_text(parts[i].shard) + " given twice (also " + parts[i - 1].path + ")");
    }
  }
  if (static_cast<int>(parts.size()) != first.shard.n) {
    std::string missing;
    std::size_t next = 0;
    int count = 0;
    for (int k = 1; k <= first.shard.n; ++k) {
      if (next < parts.size() && parts[next].shard.k == k) {
        ++next;
        continue;
      }
      if (++count <= 5) missing += (missing.empty() ? "" : ", ") + shard_text(ShardSpec{k, first.shard.n});
    }
    if (count > 5) missing += " and " + std::to_string(count - 5) + " more";
    throw InputError(first.path, "shard",
                     "missing " + missing + " (" + std::to_string(parts.size()) + " of " +
                         std::to_string(first.shard.n) + " parts given)");
  }
  return parts;
}

const json& part_field(const json& object, const char* key, const std::string& path, const std::string& field) {
  if (!object.is_object() || !object.contains(key)) throw InputError(path, field, "missing");
  return object.at(key);
}

const json& part_array(const json& object, const char* key, std::size_t size, const std::string& path,
                       const std::string& field) {
  const json& a = part_field(object, key, path, field);
  if (!a.is_array() || a.size() != size) {
    throw InputError(path, field, "must be an array of " + std::to_string(size) + " values (one per run)");
  }
  return a;
}

const json& record_methods(const LoadedPart& p) {
  const json& methods =
      part_field(part_field(p.part, "records", p.path, "records"), "methods", p.path, "records.methods");
  if (!methods.is_array() || methods.empty()) throw InputError(p.path, "records.methods", "must be a non-empty array");
  return methods;
}

std::string record_method_name(const LoadedPart& p, std::size_t m, const std::string& expected) {
  const std::string field = "records.methods[" + std::to_string(m) + "].method";
  const json& name = part_field(record_methods(p)[m], "method", p.path, field);
  if (!name.is_string()) throw InputError(p.path, field, "must be a string");
  if (!expected.empty() && name != expected) {
    throw InputError(p.path, field, "'" + name.get<std::string>() + "' where the first part has '" + expected + "'");
  }
  return name.get<std::string>();
}

double read_exact_number(const json& v, const std::string& path, const std::string& field) {
  if (v.is_number()) return v.get<double>();
  if (v == "nan") return std::nan("");
  if (v == "inf") return HUGE_VAL;
  if (v == "-inf") return -HUGE_VAL;
  throw InputError(path, field, "must be a number");
}

long long read_integer(const json& v, const std::string& path, const std::string& field) {
  if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<unsigned long long>() > 9000000000000000000ULL)) {
    throw InputError(path, field, "must be an integer");
  }
  return v.get<long long>();
}

bool read_bool(const json& v, const std::string& path, const std::string& field) {
  if (!v.is_boolean()) throw InputError(path, field, "must be true or false");
  return v.get<bool>();
}

}  // namespace foresight::cli

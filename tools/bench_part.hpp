#pragma once
// Part files of sharded benches (docs/cluster.md): `--shard K/N` makes a
// bench run only its block of runs and write a part; `foresight merge`
// checks the parts against each other and hands their records to the
// bench's own summary. This file holds what every bench shares: the --shard
// and -o options, the header (format, command, program version, canonical
// arguments, seed, map checksum, K/N, runs, run range), writing a part, and
// reading and checking a set of parts.
#include <boost/program_options.hpp>
#include <cstdint>
#include <initializer_list>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "foresight/planning/evaluation/shard.hpp"

namespace foresight::cli {

inline constexpr const char* kPartFormat = "foresight-bench-part";
inline constexpr int kPartFormatVersion = 1;

// "foresight <version>", what `foresight --version` prints.
std::string program_version();

// Adds --shard K/N and -o PART.json to a bench's options.
void add_shard_options(boost::program_options::options_description& visible);

// --shard parsed (UsageError "--shard: ..." for a bad spec, or when neither
// -o nor --json says where the part goes); empty without --shard. `refused`:
// options that cannot be sharded, each refused with a UsageError when given.
std::optional<ShardSpec> shard_option(const boost::program_options::variables_map& vm,
                                      std::initializer_list<const char*> refused = {});

// Every option's value after parsing (defaults included), by long name, in
// name order: strings, lists of strings, `true` for switches. Left out: the
// input path (the map checksum stands for it) and the options that do not
// change results (--threads, --quiet, -o, --json, --shard, --help).
// `also_ignored`: more options to leave out.
nlohmann::ordered_json canonical_arguments(const boost::program_options::variables_map& vm,
                                           std::initializer_list<const char*> also_ignored = {});

// The identity of the map: its source_hash as 16 hex digits.
std::string map_checksum(std::uint64_t source_hash);

// The identity of an input file (a policy, trajectories, recorded walks):
// 64-bit FNV-1a of its bytes as 16 hex digits; InputError when unreadable.
std::string file_checksum(const std::string& path);
// {path: file_checksum(path)} for each of `paths`.
nlohmann::ordered_json file_checksums(const std::vector<std::string>& paths);

// A double that reads back bit-exact: finite values as JSON numbers
// (nlohmann writes the shortest text that round-trips), others as the
// strings "nan", "inf", "-inf".
nlohmann::ordered_json exact_number(double v);

struct PartHeader {
  std::string command;  // "find-bench", ...
  nlohmann::ordered_json arguments;
  std::uint64_t seed = 0;
  std::string map;                                                   // map_checksum
  nlohmann::ordered_json inputs = nlohmann::ordered_json::object();  // other input files (file_checksums)
  ShardSpec shard;
  int runs = 0;  // all runs, of every shard
};

// The part: header, the bench's JSON document without its statistics
// (`document`: the keys it prints, statistics as null) and `records`.
nlohmann::ordered_json part_json(const PartHeader& header, const nlohmann::ordered_json& document,
                                 const nlohmann::ordered_json& records);

// -o PATH: written atomically; otherwise on `out`.
void write_part(const nlohmann::ordered_json& part, const boost::program_options::variables_map& vm, std::ostream& out);

struct LoadedPart {
  std::string path;
  nlohmann::ordered_json part;
  ShardSpec shard;
  RunRange range;
};

// Reads the parts and checks them: each a part of this format and version
// (InputError naming the file and field otherwise: a corrupt part), all of
// one command, program version, arguments, seed, map, input files, document,
// N and run
// count, each K of 1..N exactly once (a duplicate or a missing shard named),
// each run range the one of its K/N. Returns them in K order, whatever the
// order of `paths`.
std::vector<LoadedPart> read_parts(const std::vector<std::string>& paths);

// Reading records: InputError(path, field, ...) when absent or of another type.
const nlohmann::ordered_json& part_field(const nlohmann::ordered_json& object, const char* key, const std::string& path,
                                         const std::string& field);
// An array of exactly `size` elements.
const nlohmann::ordered_json& part_array(const nlohmann::ordered_json& object, const char* key, std::size_t size,
                                         const std::string& path, const std::string& field);
// records.methods of a part: a non-empty array.
const nlohmann::ordered_json& record_methods(const LoadedPart& p);
// records.methods[m].method: a string, equal to `expected` when that is not empty.
std::string record_method_name(const LoadedPart& p, std::size_t m, const std::string& expected = "");
double read_exact_number(const nlohmann::ordered_json& v, const std::string& path, const std::string& field);
long long read_integer(const nlohmann::ordered_json& v, const std::string& path, const std::string& field);
bool read_bool(const nlohmann::ordered_json& v, const std::string& path, const std::string& field);

}  // namespace foresight::cli

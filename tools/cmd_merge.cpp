// foresight merge PART.json... -o OUT.json
// foresight merge-policies PART.fsq... -o POLICY.fsq
//
// The parts of a sharded bench (`--shard K/N`, docs/cluster.md) back into
// the bench's own --json document: the parts are checked against each other
// (tools/bench_part.hpp), their records concatenated in run order and handed
// to the bench's summary, so the output equals the unsharded run's.
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "assist_bench_part.hpp"
#include "bench_part.hpp"
#include "cli_common.hpp"
#include "find_bench_part.hpp"
#include "follow_bench_part.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "known_bench_part.hpp"
#include "policy_parts.hpp"

namespace po = boost::program_options;
using json = nlohmann::ordered_json;

namespace foresight::cli {

namespace {

// The bench behind a command name and its merge.
struct PartMerger {
  const char* command;
  json (*merge)(const std::vector<LoadedPart>&);
};

// `visible` plus the part files as positional arguments ("parts").
po::variables_map parse_parts(const Args& args, const po::options_description& visible) {
  po::options_description all;
  all.add(visible).add_options()("parts", po::value<std::vector<std::string>>());
  po::positional_options_description positional;
  positional.add("parts", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
  return vm;
}

constexpr PartMerger kMergers[] = {
    {"find-bench", merge_find_parts},
    {"follow-bench", merge_follow_parts},
    {"assist-bench", merge_assist_parts},
    {"known-bench", merge_known_parts},
};

}  // namespace

int run_merge(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("merge", err, [&] {
    po::options_description visible("foresight merge PART.json... -o OUT.json");
    visible.add_options()("help,h", "show this help")("output,o", po::value<std::string>(),
                                                      "the merged JSON (written atomically)")("quiet,q",
                                                                                              "no summary on stderr");
    const po::variables_map vm = parse_parts(args, visible);
    if (vm.count("help")) {
      out << visible
          << "\nThe parts of one `--shard K/N` bench (find-bench, follow-bench, assist-bench, known-bench), in any "
             "order: every K\n"
             "of 1..N exactly once, all of one command, program version, arguments, seed, map and input\n"
             "files. The output is the unsharded --json document, byte for byte but for timing keys "
             "(docs/cluster.md).\n";
      return kExitOk;
    }
    if (!vm.count("parts")) throw UsageError("missing part files");
    if (!vm.count("output")) throw UsageError("missing -o OUT.json");
    const std::vector<LoadedPart> parts = read_parts(vm["parts"].as<std::vector<std::string>>());
    const std::string command = parts.front().part.at("command").get<std::string>();
    for (const PartMerger& m : kMergers) {
      if (command != m.command) continue;
      const json merged = m.merge(parts);
      const std::string output = vm["output"].as<std::string>();
      write_file_atomically(output, merged.dump(2) + "\n");
      if (!vm.count("quiet")) {
        err << "[merge] " << command << ": " << parts.size() << " parts, " << parts.front().part.at("runs")
            << " runs -> " << output << "\n";
      }
      return kExitOk;
    }
    throw InputError(parts.front().path, "command", "'" + command + "' has no merge");
  });
}

int run_merge_policies(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("merge-policies", err, [&] {
    po::options_description visible("foresight merge-policies PART.fsq... -o POLICY.fsq");
    visible.add_options()("help,h", "show this help")(
        "output,o", po::value<std::string>(), "the merged Q-table file (written atomically)")("quiet,q",
                                                                                              "no summary on stderr");
    const po::variables_map vm = parse_parts(args, visible);
    if (vm.count("help")) {
      out << visible
          << "\nThe parts of `follow-train --start NAME`, one per start destination, in any order: every\n"
             "start exactly once, all of one program version, arguments, seed, map and trajectories. The\n"
             "output is byte for byte the file of one follow-train run over all starts (docs/cluster.md).\n";
      return kExitOk;
    }
    if (!vm.count("parts")) throw UsageError("missing part files");
    if (!vm.count("output")) throw UsageError("missing -o POLICY.fsq");
    const QTableFile merged = merge_policy_parts(vm["parts"].as<std::vector<std::string>>());
    const std::string output = vm["output"].as<std::string>();
    try {
      save_q_tables(merged, output);
    } catch (const QTableFileError& e) {
      err << "foresight merge-policies: " << e.what() << "\n";
      return kExitFailure;
    }
    if (!vm.count("quiet")) {
      err << "[merge-policies] " << vm["parts"].as<std::vector<std::string>>().size() << " parts, "
          << merged.tables.size() << " tables -> " << output << "\n";
    }
    return kExitOk;
  });
}

}  // namespace foresight::cli

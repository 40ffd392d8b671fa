#include <map>
#include <ostream>

#include "cli_common.hpp"
#include "commands.hpp"

namespace foresight::cli {

namespace {

constexpr const char* kUsage =
    "usage: foresight <command> [options]\n"
    "\n"
    "commands:\n"
    "  compile   <scenario.yaml | map.yaml | map.bt | map.ot> -o OUT   compile a map into an artifact\n"
    "  info      OUT [--json]                        summarise a compiled map\n"
    "  export    OUT --format json|graphml -o FILE   export the graph and visibility sets\n"
    "  render    OUT -o FILE.png|FILE.svg [--node K] draw the map, graph and visibility\n"
    "  find-bench     <scenario.yaml | OUT> --runs N --seed S [--json]   paired finding evaluation\n"
    "  find-calibrate <scenario.yaml | OUT> --runs M --seed S [--json]   pick the switch-to-greedy limit\n"
    "  find-plot      BENCH.json... -o FILE.svg      relative search times (Fig. 21/22)\n"
    "\n"
    "`foresight <command> --help` describes each command. Exit codes: 0 ok,\n"
    "1 no solution or runtime failure, 2 bad input or usage.\n";

}  // namespace

int run_main(const Args& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) {
    err << kUsage;
    return kExitBadInput;
  }
  const std::string& command = args[0];
  if (command == "--help" || command == "-h" || command == "help") {
    out << kUsage;
    return kExitOk;
  }
  if (command == "--version") {
    out << "foresight " << FORESIGHT_VERSION << "\n";
    return kExitOk;
  }
  using Runner = int (*)(const Args&, std::ostream&, std::ostream&);
  static const std::map<std::string, Runner> commands = {
      {"compile", run_compile}, {"info", run_info}, {"export", run_export}, {"render", run_render},
      {"find-bench", run_find_bench}, {"find-calibrate", run_find_calibrate}, {"find-plot", run_find_plot}};
  const auto it = commands.find(command);
  if (it == commands.end()) {
    err << "foresight: unknown command '" << command << "'\n" << kUsage;
    return kExitBadInput;
  }
  return it->second(Args(args.begin() + 1, args.end()), out, err);
}

}  // namespace foresight::cli

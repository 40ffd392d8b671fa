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
    "  route     OUT --from X,Y[,YAW] --to NODE|X,Y [--json] [-o FILE.svg]   a route for the footprint (OMPL)\n"
    "  find-bench     <scenario.yaml | OUT> --runs N --seed S [--json]   paired finding evaluation\n"
    "  find-calibrate <scenario.yaml | OUT> --runs M --seed S [--json]   pick the switch-to-greedy limit\n"
    "  find-plot      BENCH.json... -o FILE.svg      relative search times (Fig. 21/22)\n"
    "  follow-trajectories <scenario.yaml> -o FILE.json   seeded person trajectories (train/test)\n"
    "  follow-train   <scenario.yaml> -o POLICY.fsq [--plot FILE.svg]   SARSA(lambda) Q-tables\n"
    "  follow-bench   <scenario.yaml> --policy POLICY.fsq --runs N --seed S [--json]   Tables 2/3\n"
    "  known-bench    <env folder | scenario.yaml> --runs-per-trajectory N --seed S [--json]   Table 1 (ch. 4)\n"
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
      {"known-bench", run_known_bench},
      {"compile", run_compile}, {"info", run_info}, {"export", run_export}, {"render", run_render}, {"route", run_route},
      {"find-bench", run_find_bench}, {"find-calibrate", run_find_calibrate}, {"find-plot", run_find_plot},
      {"follow-trajectories", run_follow_trajectories}, {"follow-train", run_follow_train},
      {"follow-bench", run_follow_bench}};
  const auto it = commands.find(command);
  if (it == commands.end()) {
    err << "foresight: unknown command '" << command << "'\n" << kUsage;
    return kExitBadInput;
  }
  return it->second(Args(args.begin() + 1, args.end()), out, err);
}

}  // namespace foresight::cli

#include <algorithm>
#include <ostream>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"

namespace foresight::cli {

namespace {

using Runner = int (*)(const Args&, std::ostream&, std::ostream&);

struct Command {
  const char* name;
  const char* synopsis;  // arguments, as `foresight <name> --help` details them
  const char* summary;
  Runner run;
};

// The one list of subcommands: dispatch and the usage text both come from it.
constexpr Command kCommands[] = {
    {"compile", "<scenario.yaml | map.yaml | map.bt | map.ot> -o OUT", "compile a map into an artifact", run_compile},
    {"info", "OUT [--json]", "summarise a compiled map", run_info},
    {"export", "OUT --format json|graphml -o FILE", "export the graph and visibility sets", run_export},
    {"render", "OUT -o FILE.png|FILE.svg [--node K]", "draw the map, graph and visibility", run_render},
    {"view", "OUT -o FILE.html [--episode EPISODE.json] [--policy POLICY.fsq]",
     "an interactive map viewer in one HTML file", run_view},
    {"route", "OUT --from X,Y[,YAW] --to NODE|X,Y [--json] [-o FILE.svg]", "a route for the footprint (OMPL)",
     run_route},
    {"find-bench", "<scenario.yaml | OUT> --runs N --seed S [--json]", "paired finding evaluation", run_find_bench},
    {"find-calibrate", "<scenario.yaml | OUT> --runs M --seed S [--json]", "pick the switch-to-greedy limit",
     run_find_calibrate},
    {"find-plot", "BENCH.json... -o FILE.svg", "relative search times (Fig. 21/22)", run_find_plot},
    {"follow-trajectories", "<scenario.yaml> -o FILE.json", "seeded person trajectories (train/test)",
     run_follow_trajectories},
    {"follow-train", "<scenario.yaml> -o POLICY.fsq [--plot FILE.svg]", "SARSA(lambda) Q-tables", run_follow_train},
    {"follow-bench", "<scenario.yaml> --policy POLICY.fsq --runs N --seed S [--json]", "Tables 2/3 (ch. 5)",
     run_follow_bench},
    {"assist-bench", "<scenario.yaml> --policy POLICY.fsq --runs N --seed S [--json]",
     "find, follow, find again (docs/assist.md)", run_assist_bench},
    {"learn-habits", "<scenario.yaml | map.yaml> TRAJECTORIES.csv... -o scenario.yaml [--json]",
     "destinations, transitions and typical paths from recorded walks", run_learn_habits},
    {"simulate-walks", "<scenario.yaml | OUT> -o walks.csv [--people N --visits V --seed S]",
     "walks of the scenario's person model as a trajectory CSV", run_simulate_walks},
    {"known-bench", "<env folder | scenario.yaml> --runs-per-trajectory N --seed S [--json]", "Table 1 (ch. 4)",
     run_known_bench},
    {"merge", "PART.json... -o OUT.json", "the parts of a --shard K/N bench into its JSON (docs/cluster.md)",
     run_merge},
    {"merge-policies", "PART.fsq... -o POLICY.fsq", "the parts of follow-train --start into one Q-table file",
     run_merge_policies},
};

std::string usage() {
  std::size_t width = 0;
  for (const Command& c : kCommands) width = std::max(width, std::string(c.name).size());
  std::string text = "usage: foresight <command> [options]\n\ncommands:\n";
  for (const Command& c : kCommands) {
    const std::string name = c.name;
    text += "  " + name + std::string(width - name.size() + 2, ' ') + c.synopsis + "\n";
    text += std::string(width + 4, ' ') + c.summary + "\n";
  }
  text +=
      "\n`foresight <command> --help` describes each command; `foresight [<command>] --version`\n"
      "prints the version. Exit codes: 0 ok, 1 no solution or runtime failure, 2 bad input or usage.\n";
  return text;
}

}  // namespace

int run_main(const Args& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) {
    err << usage();
    return kExitBadInput;
  }
  const std::string& command = args[0];
  if (command == "--help" || command == "-h" || command == "help") {
    out << usage();
    return kExitOk;
  }
  if (command == "--version") {
    out << "foresight " << FORESIGHT_VERSION << "\n";
    return kExitOk;
  }
  for (const Command& c : kCommands) {
    if (command != c.name) continue;
    // --version anywhere after the command, as help2man and packagers expect of every command.
    if (std::find(args.begin() + 1, args.end(), "--version") != args.end()) {
      out << "foresight " << c.name << " " << FORESIGHT_VERSION << "\n";
      return kExitOk;
    }
    return c.run(Args(args.begin() + 1, args.end()), out, err);
  }
  err << "foresight: unknown command '" << command << "'\n" << usage();
  return kExitBadInput;
}

}  // namespace foresight::cli

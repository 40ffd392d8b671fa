// foresight view COMPILED -o FILE.html [--episode EPISODE.json] [--policy POLICY.fsq] [--json]
#include <boost/program_options.hpp>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

#include "cli_common.hpp"
#include "follow_inputs.hpp"
#include "foresight/render/view_page.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "view_episode_file.hpp"
#include "view_policy_table.hpp"

namespace po = boost::program_options;

namespace foresight::cli {

int run_view(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("view", err, [&] {
    po::options_description visible(
        "foresight view COMPILED -o FILE.html [--episode EPISODE.json] [--policy POLICY.fsq]");
    visible.add_options()("help,h", "show this help")("output,o", po::value<std::string>(),
                                                      "the page to write, one self-contained HTML file (atomically)")(
        "episode,e", po::value<std::string>(),
        "an episode to play back: follow-bench, assist-bench or find-bench --episode-json, recorded on this map")(
        "policy,p", po::value<std::string>(),
        "follow-train's Q-tables of this map: the learned action at a selected node, and where it overrides the rule")(
        "name", po::value<std::string>(), "the map's name on the page (default: the file name without extension)")(
        "json", "machine-readable summary on stdout")("quiet,q", "no progress on stderr");
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible
          << "\nThe page inlines its script, style and data and makes no network request; open it from\n"
             "file:// in Chromium or Firefox. Drag to pan, wheel or pinch to zoom; click a node for its\n"
             "visibility set O_k and FOV sets, a second node for the robot's route between the two.\n"
             "window.foresight: info() -> {nodes, edges, steps, map}; select(k) -> {visible, fov};\n"
             "setStep(i) -> {step, time_s, belief_sum, robot, person}; route(a, b) (docs/viewer.md).\n"
             "JSON: {output, bytes, nodes, edges, steps, policy_tables}.\n";
      return kExitOk;
    }
    if (!vm.count("input")) throw UsageError("missing compiled map");
    if (!vm.count("output")) throw UsageError("missing -o FILE.html");
    const std::string output = vm["output"].as<std::string>();
    const std::string ext = std::filesystem::path(output).extension().string();
    if (ext != ".html" && ext != ".htm") throw UsageError("-o: '" + output + "' must end in .html");
    const bool quiet = vm.count("quiet") > 0;
    const auto progress = [&](const std::string& what) {
      if (!quiet) err << "[view] " << what << "\n";
    };
    const std::string input = vm["input"].as<std::string>();
    const CompiledMap map = load_compiled(input);
    render::ViewPageOptions options;
    options.map_name = vm.count("name") ? vm["name"].as<std::string>() : std::filesystem::path(input).stem().string();
    std::optional<render::ViewEpisode> episode;
    if (vm.count("episode")) {
      progress("reading the episode");
      episode = read_view_episode(map, artifact_checksum(map), vm["episode"].as<std::string>());
      options.episode = &*episode;
    }
    std::optional<render::ViewPolicy> policy;
    if (vm.count("policy")) {
      const std::string path = vm["policy"].as<std::string>();
      progress("deciding with the policy at every robot and predicted node");
      const QTableFile file = load_policy_for(path, map);
      try {
        policy = view_policy_table(map, file, std::filesystem::path(path).filename().string());
      } catch (const std::invalid_argument& e) {
        throw InputError(path, "policy", e.what());
      }
      if (policy->tables.empty()) throw InputError(path, "tables", "no table for any destination of this map");
      options.policy = &*policy;
    }
    progress("building the page");
    std::string page;
    try {
      page = render::view_page_html(map, options);
    } catch (const std::invalid_argument& e) {
      throw InputError(vm.count("episode") ? vm["episode"].as<std::string>() : input, "episode", e.what());
    }
    write_file_atomically(output, page);
    const std::size_t steps = episode ? episode->steps.size() : 0;
    if (vm.count("json")) {
      out << nlohmann::ordered_json{{"output", output},
                                    {"bytes", page.size()},
                                    {"nodes", map.node_count()},
                                    {"edges", map.edges.size()},
                                    {"steps", steps},
                                    {"policy_tables", policy ? policy->tables.size() : 0}}
                 .dump(2)
          << "\n";
    }
    progress("wrote " + output + ": " + std::to_string(page.size()) + " bytes, " + std::to_string(map.node_count()) +
             " nodes, " + std::to_string(steps) + " episode steps");
    return kExitOk;
  });
}

}  // namespace foresight::cli

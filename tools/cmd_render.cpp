// foresight render COMPILED -o FILE.png|FILE.svg [--node K] [--scale PX_PER_M] [--no-labels]
//                  [--belief --seed S [--episode K] --episode-step N [--method full|limited]
//                   [--value likelihood|predicted|current] [--time-limit SECONDS]]
//                  [--team-episode FILE [--episode-step N]]
#include <boost/program_options.hpp>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <ostream>

#include "foresight/runtime/search/episode_replay.hpp"
#include "foresight/runtime/search/person_hmm.hpp"

#include "assist_episode_file.hpp"
#include "bench_cli.hpp"
#include "cli_common.hpp"
#include "follow_episode_overlay.hpp"
#include "foresight/render/assist_episode_picture.hpp"
#include "foresight/render/map_render.hpp"
#include "foresight/render/text.hpp"
#include "route_json.hpp"
#include "team_episode_overlay.hpp"

namespace po = boost::program_options;

namespace foresight::cli {
namespace {

// --belief: the replayed moment as the picture's overlay, in the words of the legend and subtitle.
BeliefOverlay search_replay_overlay(const search::EpisodeReplay& r, const search::EpisodeReplayOptions& o) {
  using render::fixed;
  BeliefOverlay overlay;
  overlay.robot = r.state.robot;
  overlay.robot_heading_rad = r.state.robot_heading_rad;
  overlay.robot_rotating = r.state.rotating;
  overlay.person = r.state.person;
  overlay.goal = r.goal;
  overlay.route = r.route;
  overlay.rotate_at = r.rotate_at;
  overlay.node_values = r.node_values;
  switch (o.value) {
    case search::ReplayedValue::kLikelihood:
      overlay.value_label = std::string("l_k (") + (o.method == search::SelectorKind::kFull ? "Eq. 36" : "Eq. 34") +
                            ") at step " + std::to_string(r.selection_step);
      break;
    case search::ReplayedValue::kPredictedBelief:
      overlay.value_label = "predicted belief Bel(t+" + std::to_string(r.predicted_steps) + ") at the goal's arrival";
      break;
    case search::ReplayedValue::kCurrentBelief:
      overlay.value_label = "belief at step " + std::to_string(r.shown_step);
      break;
  }
  overlay.subtitle =
      std::string(search::to_string(o.method)) + " \u00b7 seed " + std::to_string(o.master_seed) + " episode " +
      std::to_string(o.episode_index) + " \u00b7 step " + std::to_string(r.shown_step) + " (" +
      fixed(r.state.time_s, 1) + " s)" + (r.found ? ", person found" : "") + " \u00b7 selection at step " +
      std::to_string(r.selection_step) + " from node " + std::to_string(r.selection_robot_node.value) +
      (r.goal.valid() ? ": goal " + std::to_string(r.goal.value) + ", l_k = " + fixed(r.goal_score, 4) : "") +
      (r.after_switch ? " (after the switch to greedy: not this selector's plan)" : "");
  return overlay;
}

}  // namespace

int run_render(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("render", err, [&] {
    po::options_description visible("foresight render COMPILED -o FILE.png|FILE.svg [--node K] [--scale PX_PER_M]");
    visible.add_options()("help,h", "show this help")("output,o", po::value<std::string>(),
                                                      "picture to write, PNG or SVG by extension (written atomically)")(
        "node,n", po::value<long long>(), "show node K's visibility polygon, O_k, FOV cone and FOV set")(
        "scale,s", po::value<double>(), "pixels per metre (default: longer side ~1600 px, >= 4 px per cell)")(
        "no-labels", "no node ids or destination names")(
        "route", po::value<std::string>(),
        "draw a route (`foresight route --json` output) with the footprint along it")(
        "belief", "draw a moment of a simulated search (Fig. 20): nodes coloured by l_k, robot, person, goal")(
        "seed", po::value<std::string>(), "--belief: master seed, as `find-bench --seed` (default 1)")(
        "episode", po::value<std::string>(), "--belief: episode index k, as in find-bench (default 0)")(
        "episode-step", po::value<std::string>(), "--belief: the step to show (default 0)")(
        "method", po::value<std::string>(), "--belief: full (default) or limited")(
        "value", po::value<std::string>(),
        "--belief: likelihood (l_k of the last selection, default), predicted (belief at the goal's arrival) "
        "or current (belief now)")("time-limit", po::value<std::string>(),
                                   "--belief: switch to greedy after SECONDS, as in find-bench")(
        "follow-episode", po::value<std::string>(),
        "draw a following episode (follow-bench --episode-json): particles, robot path, observations")(
        "assist-episode", po::value<std::string>(),
        "draw an assist run (assist-bench --episode-json): timeline of modes over the map at a hand-off")(
        "handoff", po::value<std::string>(),
        "--assist-episode: which hand-off (default: the first loss, else the first)")(
        "team-episode", po::value<std::string>(),
        "draw a team search (find-bench --robots K --episode-json): shared belief, each robot's path in its own "
        "colour; --episode-step N picks the step (default: the last)")("quiet,q", "no summary on stderr");
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible
          << "\nGrid: free white, occupied dark grey, unknown hatched grey; blue: free-space outline.\n"
             "Edges: green-grey robot-passable, orange human-only, dotted red too narrow for both,\n"
             "violet dashes robot-impassable because of the footprint's shape. --route: teal footprints.\n"
             "With --node K: yellow visibility polygon, gold rings O_k, blue FOV cone along K's\n"
             "first edge and blue rings for its FOV set; other nodes faded. World +y is up.\n"
             "With --belief: episode k of --seed run with --method up to --episode-step; nodes coloured\n"
             "(light yellow -> dark red) by the observability likelihood l_k the last selection\n"
             "maximised; robot (blue, FOV cone), person (magenta), goal (black rings), route (dashed).\n"
             "With --team-episode: nodes coloured by the shared belief at --episode-step (default the last);\n"
             "each robot's path so far, its marker and a ring at its search location in its own colour.\n";
      return kExitOk;
    }
    if (!vm.count("input")) throw UsageError("missing compiled map");
    if (!vm.count("output")) throw UsageError("missing -o FILE.png|FILE.svg");
    const std::string output = vm["output"].as<std::string>();
    RenderOptions options;
    options.labels = vm.count("no-labels") == 0;
    check_image_path(output, "-o");
    if (vm.count("scale")) {
      options.scale_px_per_m = vm["scale"].as<double>();
      if (!(options.scale_px_per_m > 0.0)) throw UsageError("--scale must be a positive number of px per m");
    }
    const std::string input = vm["input"].as<std::string>();
    const CompiledMap map = load_compiled(input);
    if (vm.count("node")) {
      const long long k = vm["node"].as<long long>();
      if (k < 0 || static_cast<unsigned long long>(k) >= map.nodes.size()) {
        throw UsageError("--node: " + std::to_string(k) + " out of range (0.." +
                         std::to_string(static_cast<long long>(map.nodes.size()) - 1) + ")");
      }
      options.focus = NodeId(static_cast<std::int32_t>(k));
    }
    options.title = std::filesystem::path(input).stem().string();
    const bool belief = vm.count("belief") > 0;
    const bool team = vm.count("team-episode") > 0;
    for (const char* key : {"seed", "episode", "episode-step", "method", "value", "time-limit"}) {
      if (team && std::string(key) == "episode-step") continue;
      if (!belief && vm.count(key)) throw UsageError(std::string("--") + key + " needs --belief");
    }
    if (team) {
      if (belief || vm.count("node") || vm.count("follow-episode") || vm.count("assist-episode"))
        throw UsageError(
            "--team-episode cannot be combined with --belief, --node, --follow-episode or --assist-episode");
      const std::string path = vm["team-episode"].as<std::string>();
      const TeamEpisodeFile episode = read_team_episode(map, path);
      const std::optional<long long> step =
          vm.count("episode-step")
              ? std::optional<long long>(parse_integer("episode-step", vm["episode-step"].as<std::string>(), 0,
                                                       std::numeric_limits<int>::max()))
              : std::nullopt;
      options.belief = team_episode_overlay(map, episode, step);
    }
    if (belief) {
      if (vm.count("node")) throw UsageError("--belief and --node cannot be combined");
      auto integer = [&](const char* key, long long fallback) -> long long {
        if (!vm.count(key)) return fallback;
        const std::string text = vm[key].as<std::string>();
        errno = 0;
        char* end = nullptr;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || *end != '\0' || errno == ERANGE || v < 0) {
          throw UsageError(std::string("--") + key + ": '" + text + "' must be a non-negative integer");
        }
        return v;
      };
      search::EpisodeReplayOptions replay_options;
      replay_options.master_seed = static_cast<std::uint64_t>(integer("seed", 1));
      replay_options.episode_index = static_cast<std::uint64_t>(integer("episode", 0));
      replay_options.step = integer("episode-step", 0);
      const std::string method = vm.count("method") ? vm["method"].as<std::string>() : "full";
      if (method == "full") {
        replay_options.method = search::SelectorKind::kFull;
      } else if (method == "limited") {
        replay_options.method = search::SelectorKind::kLimited;
      } else {
        throw UsageError("--method: '" + method + "' must be full or limited");
      }
      const std::string value = vm.count("value") ? vm["value"].as<std::string>() : "likelihood";
      if (value == "likelihood") {
        replay_options.value = search::ReplayedValue::kLikelihood;
      } else if (value == "predicted") {
        replay_options.value = search::ReplayedValue::kPredictedBelief;
      } else if (value == "current") {
        replay_options.value = search::ReplayedValue::kCurrentBelief;
      } else {
        throw UsageError("--value: '" + value + "' must be likelihood, predicted or current");
      }
      if (vm.count("time-limit")) {
        const std::string text = vm["time-limit"].as<std::string>();
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(v) || !(v > 0.0)) {
          throw UsageError("--time-limit: '" + text + "' must be a positive number of seconds");
        }
        replay_options.episode.switch_to_greedy_after_s = v;
      }
      if (map.destinations.empty()) {
        throw UsageError("--belief: '" + input + "' has no destinations (compile it from a scenario.yaml)");
      }
      search::PersonHmm hmm = [&] {
        try {
          return search::PersonHmm::build(map, map.person);
        } catch (const std::invalid_argument& e) {
          throw UsageError(std::string("--belief: ") + e.what());
        }
      }();
      const search::EpisodeReplay replay = search::replay_search_episode(map, hmm, replay_options);
      options.belief = search_replay_overlay(replay, replay_options);
      if (!vm.count("quiet")) {
        err << "[render] " << method << " seed " << replay_options.master_seed << " episode "
            << replay_options.episode_index << ": step " << replay.shown_step << (replay.found ? " (person found)" : "")
            << ", selection at step " << replay.selection_step << " from node " << replay.selection_robot_node.value
            << " -> goal " << replay.goal.value
            << (replay.selection_matches ? "" : " (differs from the recomputed argmax l_k)") << "\n";
      }
    }
    if (vm.count("follow-episode")) {
      if (belief || vm.count("node")) throw UsageError("--follow-episode cannot be combined with --belief or --node");
      options.belief = follow_episode_overlay(map, vm["follow-episode"].as<std::string>());
    }
    if (vm.count("handoff") && !vm.count("assist-episode")) throw UsageError("--handoff needs --assist-episode");
    if (vm.count("assist-episode")) {
      if (belief || vm.count("node") || vm.count("follow-episode"))
        throw UsageError("--assist-episode cannot be combined with --belief, --node or --follow-episode");
      const AssistEpisodeFile episode = read_assist_episode(map, vm["assist-episode"].as<std::string>());
      const int handoff = vm.count("handoff")
                              ? static_cast<int>(parse_integer("handoff", vm["handoff"].as<std::string>(), 0, 1000000))
                              : -1;
      try {
        render::render_assist_episode(map, episode, handoff, options, output);
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--assist-episode: ") + e.what());
      }
      if (!vm.count("quiet")) err << "[render] wrote " << output << "\n";
      return kExitOk;
    }
    if (vm.count("route")) options.route = read_route_json(vm["route"].as<std::string>());
    RenderGeometry geo;
    try {
      geo = render_geometry(map, options);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    render_map(map, options, output);
    if (!vm.count("quiet")) {
      err << "[render] wrote " << output << ": " << geo.width_px << " x " << geo.height_px << " px at "
          << geo.scale_px_per_m << " px/m\n";
    }
    return kExitOk;
  });
}

}  // namespace foresight::cli

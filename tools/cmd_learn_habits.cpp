// foresight learn-habits <scenario.yaml | map.yaml | map.bt | map.ot> TRAJECTORIES.csv... -o scenario.yaml
//
// Learns destinations, transitions, typical paths and timing from recorded
// walks (docs/habits.md) and writes a scenario that compile, find-bench and
// follow-train take unchanged.
#include <boost/program_options.hpp>
#include <chrono>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

#include "bench_cli.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "foresight/planning/learning/habit_learning.hpp"
#include "foresight/planning/learning/walk_recording.hpp"
#include "foresight/preprocess/compile_map.hpp"
#include "foresight/preprocess/scenario.hpp"
#include "foresight/render/habit_plot.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "habit_scenario_file.hpp"
#include "walk_inputs.hpp"

namespace foresight::cli {
namespace {

namespace po = boost::program_options;
using json = nlohmann::ordered_json;

// One of two named values of an option, or a UsageError listing both.
template <typename E>
E choice(const std::string& option, const std::string& value, E first, const char* first_name, E second,
         const char* second_name) {
  if (value == first_name) return first;
  if (value == second_name) return second;
  throw UsageError("--" + option + ": '" + value + "' must be " + first_name + " or " + second_name);
}

json matrix_json(const std::vector<std::vector<double>>& rows) {
  json m = json::array();
  for (const auto& row : rows) {
    json r = json::array();
    for (double p : row) r.push_back(fixed_number(p, 4));
    m.push_back(r);
  }
  return m;
}

json habits_json(const LearnedHabits& h) {
  json j;
  j["tracks"] = h.tracks;
  j["candidates"] = h.candidates;
  j["censored_track_ends"] = h.censored_track_ends;
  j["edge_censored_track_ends"] = h.edge_censored_track_ends;
  j["walking_track_ends"] = h.walking_track_ends;
  j["core_count"] = h.core_count;
  j["dbscan_clusters"] = h.dbscan_clusters;
  json dests = json::array();
  for (const LearnedDestination& d : h.destinations) {
    dests.push_back({{"name", d.name},
                     {"x", fixed_number(d.position.x_m, 3)},
                     {"y", fixed_number(d.position.y_m, 3)},
                     {"candidates", d.candidates}});
  }
  j["destinations"] = dests;
  j["walks"] = h.walks.size();
  j["unmatched_walks"] = h.unmatched_walks;
  j["walk_counts"] = h.walk_counts;
  j["transition"] = matrix_json(h.transition);
  j["transition_counted"] = matrix_json(h.transition_counted);
  j["transitions_form"] = h.form == TransitionForm::kCounted ? "counted" : "balanced";
  j["prior_check"] = h.prior_check.made ? json{{"blocks", h.prior_check.blocks},
                                               {"scored_walks", h.prior_check.scored_walks},
                                               {"counted_log_likelihood", fixed_number(h.prior_check.counted)},
                                               {"uniform_log_likelihood", fixed_number(h.prior_check.uniform)}}
                                        : json(nullptr);
  j["smoothing_alpha"] = fixed_number(h.smoothing_alpha, 2);
  json paths = json::array();
  for (const LearnedPath& p : h.paths) {
    paths.push_back({{"from", h.destinations[static_cast<std::size_t>(p.from)].name},
                     {"to", h.destinations[static_cast<std::size_t>(p.to)].name},
                     {"walks", p.walks},
                     {"share", fixed_number(p.share, 3)},
                     {"nodes", p.nodes.size()}});
  }
  j["paths"] = paths;
  j["speed_mps"] = h.speed_mps
                       ? json::array({fixed_number(h.speed_mps->first, 2), fixed_number(h.speed_mps->second, 2)})
                       : json(nullptr);
  j["wait_s"] =
      h.wait_s ? json::array({fixed_number(h.wait_s->first, 1), fixed_number(h.wait_s->second, 1)}) : json(nullptr);
  j["waits_seen"] = h.waits_seen;
  const PredictionScore& p = h.prediction;
  json pred = {{"split", "walks by start time, first share trains"},
               {"train_walks", p.train_walks},
               {"test_walks", p.test_walks},
               {"learned_log_likelihood", fixed_number(p.learned, 4)},
               {"uniform_log_likelihood", fixed_number(p.uniform, 4)}};
  if (p.reference_walks > 0) {
    pred["reference_walks"] = p.reference_walks;
    pred["reference_log_likelihood"] = fixed_number(p.reference, 4);
    pred["learned_on_reference_walks"] = fixed_number(p.learned_on_reference_walks, 4);
  }
  j["prediction"] = pred;
  return j;
}

}  // namespace

int run_learn_habits(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("learn-habits", err, [&] {
    po::options_description visible(
        "foresight learn-habits <scenario.yaml | map.yaml | map.bt | map.ot> TRAJECTORIES.csv... -o scenario.yaml "
        "[options]");
    HabitOptions defaults;
    visible.add_options()("help,h", "show this help")("output,o", po::value<std::string>(),
                                                      "the learned scenario YAML to write")(
        "cluster-radius-m", po::value<std::string>()->default_value("1"), "DBSCAN radius of destination candidates")(
        "min-count", po::value<std::string>()->default_value("3"), "DBSCAN: candidates a destination needs")(
        "core-share", po::value<std::string>()->default_value("0.02"),
        "DBSCAN: a core point also needs this share of all candidates within the radius")(
        "clustering", po::value<std::string>()->default_value("mixture"),
        "mixture (DBSCAN's clusters split by a Gaussian mixture chosen by BIC; a destination needs --min-share of "
        "all candidates within --cluster-radius-m) or dbscan (the clusters as they are, each holding --min-share "
        "of the clustered candidates: the method as first written)")(
        "min-separation-m", po::value<std::string>()->default_value("1.75"),
        "mixture: components closer than this are not told apart")(
        "valley-ratio", po::value<std::string>()->default_value("0.6"),
        "mixture: two components are told apart when the candidates between them are at most this share of "
        "those at the sparser of the two")(
        "min-share", po::value<std::string>()->default_value("0.02"),
        "a destination holds at least this share of the candidates (see --clustering)")(
        "stay-radius-m", po::value<std::string>()->default_value("0.5"), "stay points: radius of a dwell")(
        "min-dwell-s", po::value<std::string>()->default_value("2"), "stay points: shortest dwell")(
        "censor-s", po::value<std::string>()->default_value("1"),
        "track starts this close to their file's first sample and ends this close to its last are no "
        "destination candidates: the recording cut those walks, not the person")(
        "no-censor", "count every track start and end as a destination candidate (ablation)")(
        "edge-depth-m", po::value<std::string>()->default_value("3"),
        "a walking track end that leaves the recorded area (the hull of its file's samples) where the map's free "
        "space goes on this far beyond it is no destination candidate: the person walked out of view")(
        "edge-margin-m", po::value<std::string>()->default_value("1.5"),
        "edge of view: a track end this close to the recorded area's boundary, heading out")(
        "walking-mps", po::value<std::string>()->default_value("0.5"),
        "edge of view: a track end is walking when its last (first) second moves at least this fast")(
        "no-edge-censor", "keep track ends at the edge of the recorded area as candidates (ablation)")(
        "map-matching", po::value<std::string>()->default_value("nearest"),
        "walks onto the graph: nearest (each sample's node) or viterbi (HMM map matching)")(
        "smoothing", po::value<std::string>()->default_value("add-one"),
        "transitions: add-one, or leave-one-out (the Dirichlet pseudo-count that best predicts each counted walk "
        "from the others)")(
        "transitions", po::value<std::string>()->default_value("auto"),
        "counted (the smoothed counts as they are), balanced (scaled by Sinkhorn-Knopp so that every "
        "destination is equally likely a priori; what people prefer next stays) or auto (counted when the "
        "counted prior predicts held-out walks, blocked by time, better than a uniform one)")(
        "max-paths", po::value<std::string>()->default_value("3"), "typical paths kept per destination pair")(
        "train-fraction", po::value<std::string>()->default_value("0.7"),
        "held-out prediction: share of the walks (by start time) that trains")(
        "until-s", po::value<std::string>(),
        "learn from the tracks that start before this time only (the rest can be replayed: find-bench "
        "--replay-from-s)")(
        "exclude-s", po::value<std::string>(),
        "FROM,UNTIL: learn from the tracks that start outside this window only (a block of the recording held "
        "out for find-bench --replay-from-s FROM --replay-until-s UNTIL)")(
        "format", po::value<std::string>()->default_value("auto"),
        "layout of the recordings: thor, generic, frames (frame,id,x,y), obsmat (ETH/UCY) or auto (detected "
        "from each file's first lines, and reported)")(
        "fps", po::value<std::string>(), "frames per second of the frames and obsmat layouts (time = frame / fps)")(
        "plot", po::value<std::string>(), "draw destinations, transitions and typical paths, .svg or .png")(
        "json", "machine-readable summary on stdout")("quiet,q", "no progress on stderr");
    po::options_description all;
    all.add(visible).add_options()("input", po::value<std::vector<std::string>>());
    po::positional_options_description positional;
    positional.add("input", -1);
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
    if (vm.count("help")) {
      out << visible
          << "\nTRAJECTORIES: THÖR layout (no header: time_s, track_id, x_m, y_m, ...), a header naming\n"
             "t, person_id, x, y, frame,id,x,y (--fps) or ETH/UCY obsmat (--fps). JSON: output, layouts [{file, "
             "layout, "
             "detected}], tracks, candidates, censored_track_ends, edge_censored_track_ends, walking_track_ends, "
             "core_count, dbscan_clusters, destinations "
             "[{name, x, y, candidates}], walks,\n"
             "unmatched_walks, walk_counts, transition, transition_counted, transitions_form, prior_check, paths "
             "[{from, to, walks, share, nodes}], speed_mps, wait_s,\n"
             "waits_seen, prediction {train_walks, test_walks, learned_log_likelihood, uniform_log_likelihood,\n"
             "reference_walks, reference_log_likelihood, learned_on_reference_walks}, samples_off_free_space (samples "
             "of the\n"
             "files outside the map's free cells). docs/habits.md.\n";
      return kExitOk;
    }
    const std::vector<std::string> inputs =
        vm.count("input") ? vm["input"].as<std::vector<std::string>>() : std::vector<std::string>{};
    if (inputs.empty()) throw UsageError("missing the map or scenario and the trajectory CSV files");
    if (inputs.size() < 2) throw UsageError("missing trajectory CSV files after " + inputs[0]);
    if (!vm.count("output")) throw UsageError("-o scenario.yaml is required");
    const std::string input = inputs[0];
    const std::string output = vm["output"].as<std::string>();
    if (!is_scenario_path(output)) throw UsageError("-o: '" + output + "' must end in .yaml or .yml");
    if (vm.count("plot")) check_image_path(vm["plot"].as<std::string>(), "--plot");
    HabitOptions options;
    options.cluster_radius_m = parse_non_negative("cluster-radius-m", vm["cluster-radius-m"].as<std::string>());
    if (!(options.cluster_radius_m > 0.0)) throw UsageError("--cluster-radius-m must be > 0");
    options.visit_radius_m = options.cluster_radius_m;
    options.min_cluster_count =
        static_cast<int>(parse_integer("min-count", vm["min-count"].as<std::string>(), 1, 1000000));
    options.min_cluster_share = parse_fraction("min-share", vm["min-share"].as<std::string>());
    options.core_share = parse_fraction("core-share", vm["core-share"].as<std::string>());
    options.stay_radius_m = parse_non_negative("stay-radius-m", vm["stay-radius-m"].as<std::string>());
    if (!(options.stay_radius_m > 0.0)) throw UsageError("--stay-radius-m must be > 0");
    options.min_dwell_s = parse_seconds("min-dwell-s", vm["min-dwell-s"].as<std::string>());
    if (!(options.min_dwell_s > 0.0)) throw UsageError("--min-dwell-s must be > 0");
    options.censor_window_s = parse_non_negative("censor-s", vm["censor-s"].as<std::string>());
    if (vm.count("no-censor")) {
      if (!vm["censor-s"].defaulted()) throw UsageError("--no-censor and --censor-s exclude each other");
      options.censor_window_s = -1.0;  // no track end is that close to its file's span
    }
    options.clustering = choice("clustering", vm["clustering"].as<std::string>(), Clustering::kGaussianMixture,
                                "mixture", Clustering::kDbscan, "dbscan");
    options.mixture.min_separation_m = parse_non_negative("min-separation-m", vm["min-separation-m"].as<std::string>());
    options.mixture.valley_ratio = parse_non_negative("valley-ratio", vm["valley-ratio"].as<std::string>());
    options.view_edge.depth_m = parse_non_negative("edge-depth-m", vm["edge-depth-m"].as<std::string>());
    options.view_edge.walking_mps = parse_non_negative("walking-mps", vm["walking-mps"].as<std::string>());
    options.view_edge.margin_m = parse_non_negative("edge-margin-m", vm["edge-margin-m"].as<std::string>());
    if (vm.count("no-edge-censor")) {
      if (!vm["edge-depth-m"].defaulted() || !vm["walking-mps"].defaulted() || !vm["edge-margin-m"].defaulted())
        throw UsageError("--no-edge-censor excludes --edge-depth-m, --edge-margin-m and --walking-mps");
      options.edge_censor = false;
    }
    options.map_matching = choice("map-matching", vm["map-matching"].as<std::string>(), MapMatching::kNearest,
                                  "nearest", MapMatching::kViterbi, "viterbi");
    options.smoothing = choice("smoothing", vm["smoothing"].as<std::string>(), Smoothing::kAddOne, "add-one",
                               Smoothing::kLeaveOneOut, "leave-one-out");
    const std::string form = vm["transitions"].as<std::string>();
    if (form == "auto") {
      options.transitions = TransitionForm::kAuto;
    } else if (form == "counted") {
      options.transitions = TransitionForm::kCounted;
    } else if (form == "balanced") {
      options.transitions = TransitionForm::kBalanced;
    } else {
      throw UsageError("--transitions: '" + form + "' must be auto, counted or balanced");
    }
    options.max_paths_per_pair =
        static_cast<int>(parse_integer("max-paths", vm["max-paths"].as<std::string>(), 1, 100));
    options.train_fraction = parse_fraction("train-fraction", vm["train-fraction"].as<std::string>());
    if (!(options.train_fraction > 0.0 && options.train_fraction < 1.0))
      throw UsageError("--train-fraction must be in (0, 1)");
    const bool quiet = vm.count("quiet") > 0;
    const auto started = std::chrono::steady_clock::now();

    const std::vector<std::string> files(inputs.begin() + 1, inputs.end());
    const WalkReadOptions read_options =
        walk_read_options("format", vm["format"].as<std::string>(), "fps",
                          vm.count("fps") ? std::optional<std::string>(vm["fps"].as<std::string>()) : std::nullopt);
    WalkRecording recording = read_walk_csv(files, read_options);  // bad rows before the compile's progress
    const std::string layouts = walk_layouts_report(recording);
    if (!std::filesystem::exists(input)) throw InputError(input, "", "no such file");
    const bool input_is_scenario = is_scenario_path(input) && is_scenario_file(input);
    StderrProgress progress(err, "compile", quiet);
    const CompiledMap map = compile_file(input, CompileOptions{}, progress);
    const std::size_t samples_off_free = check_walks_in_frame(recording, map);
    if (vm.count("until-s")) {
      recording = tracks_starting_between(recording, -std::numeric_limits<double>::infinity(),
                                          parse_seconds("until-s", vm["until-s"].as<std::string>()));
    }
    std::string held_out;
    if (vm.count("until-s")) held_out = "tracks starting before " + vm["until-s"].as<std::string>() + " s";
    if (vm.count("exclude-s")) {
      const auto [from_s, until_s] = parse_seconds_range("exclude-s", vm["exclude-s"].as<std::string>());
      recording = tracks_starting_outside(recording, from_s, until_s);
      held_out += std::string(held_out.empty() ? "tracks" : ",") + " not starting in [" + fmt(from_s, 1) + " s, " +
                  fmt(until_s, 1) + " s)";
    }
    if (!quiet) err << "[learn-habits] " << recording.rows << " rows, " << recording.tracks.size() << " tracks\n";

    ReferenceHabits reference;
    if (map.destinations.size() >= 2) {
      for (const Destination& d : map.destinations)
        reference.destinations.push_back(map.nodes[d.node.index()].position);
      reference.transition = map.person.transition;
    }
    if (!quiet) err << "[learn-habits] destinations, walks, typical paths ..." << std::flush;
    const LearnedHabits habits =
        learn_habits(map, recording, options, reference.destinations.empty() ? nullptr : &reference);
    if (!quiet) err << " done\n";
    if (habits.destinations.empty()) {
      throw InputError(files[0], "",
                       "no destination found: no place gathers " + std::to_string(options.min_cluster_count) +
                           " track ends or stays within " + fmt(options.cluster_radius_m, 2) +
                           " m (--cluster-radius-m, --min-count)");
    }

    HabitScenarioInputs scenario_inputs{input, input_is_scenario, output, files, held_out, options};
    const std::string yaml = habit_scenario_yaml(scenario_inputs, habits);
    write_file_atomically(output, yaml);
    try {
      (void)load_scenario(output);  // what compile will read must be valid
    } catch (const InputError& e) {
      std::filesystem::remove(output);
      throw std::runtime_error(std::string("the learned scenario did not validate: ") + e.what());
    }
    if (vm.count("plot")) {
      render::render_habit_plot(map, habits,
                                "habits learned from " + std::filesystem::path(files[0]).filename().string(),
                                vm["plot"].as<std::string>());
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (vm.count("json")) {
      json j;
      j["output"] = output;
      j["layouts"] = walk_layouts_json(recording);
      j.update(habits_json(habits));
      j["samples_off_free_space"] = samples_off_free;  // of every file, before --until-s / --exclude-s
      out << j.dump(2) << "\n";
    } else {
      out << layouts << output << ": " << habits.destinations.size() << " destinations, " << habits.walks.size()
          << " walks, " << habits.paths.size() << " typical paths from " << recording.tracks.size() << " tracks ("
          << fmt(seconds, 2) << " s)\n";
      out << "held-out next destination: mean log-likelihood " << fmt(habits.prediction.learned, 3) << " learned, "
          << fmt(habits.prediction.uniform, 3) << " uniform over " << habits.prediction.test_walks << " walks\n";
    }
    return kExitOk;
  });
}

}  // namespace foresight::cli

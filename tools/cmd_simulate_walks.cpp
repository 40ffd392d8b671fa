// foresight simulate-walks <scenario.yaml | compiled.fsm> -o walks.csv [options]
//
// Walks of the scenario's own person model, written as the generic trajectory
// CSV that learn-habits reads and find-bench --replay replays (docs/habits.md).
#include <array>
#include <boost/program_options.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>
#include <string>

#include "bench_cli.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "simulated_walks.hpp"

namespace foresight::cli {
namespace {

// X_MIN,Y_MIN,X_MAX,Y_MAX in metres, min < max.
std::array<double, 4> parse_view(const std::string& text) {
  std::array<double, 4> v{};
  std::size_t start = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 3) == (comma == std::string::npos))
      throw UsageError("--view: '" + text + "' must be X_MIN,Y_MIN,X_MAX,Y_MAX");
    const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    try {
      std::size_t used = 0;
      v[i] = std::stod(part, &used);
      if (used != part.size() || !std::isfinite(v[i])) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw UsageError("--view: '" + part + "' is not a number");
    }
    start = comma + 1;
  }
  if (!(v[0] < v[2] && v[1] < v[3])) throw UsageError("--view: X_MIN < X_MAX and Y_MIN < Y_MAX are needed");
  return v;
}

}  // namespace

int run_simulate_walks(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("simulate-walks", err, [&] {
    namespace po = boost::program_options;
    po::options_description visible("foresight simulate-walks <scenario.yaml | compiled.fsm> -o walks.csv [options]");
    const SimulatedWalkOptions defaults;
    visible.add_options()("help,h", "show this help")("output,o", po::value<std::string>(),
                                                      "the CSV to write (t,person_id,x,y)")(
        "people", po::value<std::string>()->default_value(std::to_string(defaults.people)), "walkers, one track each")(
        "visits", po::value<std::string>()->default_value(std::to_string(defaults.visits)), "legs per walker")(
        "seed", po::value<std::string>()->default_value("1"), "walker k uses Rng(seed).split(k)")(
        "drift-m", po::value<std::string>()->default_value("0.34"),
        "standard deviation per axis of the slow AR(1) offset from the graph's paths")(
        "noise-m", po::value<std::string>()->default_value("0.1"), "white tracker noise per axis")(
        "track-loss-per-s", po::value<std::string>()->default_value("0"),
        "the tracker loses a walker with this hazard per second; it comes back as p<k>.<n> after a gap")(
        "track-gap-s", po::value<std::string>()->default_value("1,5"), "LO,HI: a loss lasts between LO and HI s")(
        "view", po::value<std::string>(),
        "X_MIN,Y_MIN,X_MAX,Y_MAX: a camera sees only this rectangle; a walker who leaves it ends its track and "
        "comes back under a new id")("missed-detections", po::value<std::string>()->default_value("0"),
                                     "each sample is missed with this probability (the track goes on)")(
        "hide-waits",
        "walkers are out of sight while they wait at a destination (people crossing an open space between "
        "exits): each walk is its own track")("json", "summary as JSON on stdout")("quiet,q", "no progress on stderr");
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible
          << "\nEach walker starts waiting at a destination drawn from the model's occupation and walks\n"
             "--visits legs of the scenario's transitions and typical paths, one row per step (dt).\n"
             "JSON: output, people, tracks (walkers plus returns after a loss), rows, duration_s (the longest\n"
             "walker).\n";
      return kExitOk;
    }
    if (!vm.count("output")) throw UsageError("missing -o walks.csv");
    const std::string output = vm["output"].as<std::string>();
    SimulatedWalkOptions options;
    options.people = static_cast<int>(parse_integer("people", vm["people"].as<std::string>(), 1, 1000000));
    options.visits = static_cast<int>(parse_integer("visits", vm["visits"].as<std::string>(), 1, 10000));
    options.seed = parse_seed(vm["seed"].as<std::string>());
    options.drift_m = parse_non_negative("drift-m", vm["drift-m"].as<std::string>());
    options.noise_m = parse_non_negative("noise-m", vm["noise-m"].as<std::string>());
    options.track_loss_per_s = parse_non_negative("track-loss-per-s", vm["track-loss-per-s"].as<std::string>());
    const auto [gap_min_s, gap_max_s] = parse_seconds_range("track-gap-s", vm["track-gap-s"].as<std::string>());
    options.track_gap_min_s = gap_min_s;
    options.track_gap_max_s = gap_max_s;
    if (vm.count("view")) options.view = parse_view(vm["view"].as<std::string>());
    options.missed_detection = parse_fraction("missed-detections", vm["missed-detections"].as<std::string>());
    if (!(options.missed_detection < 1.0)) throw UsageError("--missed-detections must be below 1");
    options.hide_waits = vm.count("hide-waits") > 0;
    const bool quiet = vm.count("quiet") > 0;
    const std::string input = vm["input"].as<std::string>();
    const CompiledMap map = load_map_input(input, err, quiet);
    if (map.destinations.size() < 2) {
      throw InputError(input, "destinations", "a walker needs at least two destinations to walk between");
    }
    const SimulatedWalks walks = simulated_walks_csv(map, options);
    write_file_atomically(output, walks.csv);
    if (vm.count("json")) {
      nlohmann::ordered_json j;
      j["output"] = output;
      j["people"] = options.people;
      j["tracks"] = walks.tracks;
      j["rows"] = walks.rows;
      j["duration_s"] = fixed_number(walks.longest_s, 2);
      out << j.dump(2) << "\n";
    } else {
      out << output << ": " << options.people << " walkers, " << walks.rows << " rows, the longest "
          << fmt(walks.longest_s, 1) << " s\n";
    }
    return kExitOk;
  });
}

}  // namespace foresight::cli

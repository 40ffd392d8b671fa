// foresight known-bench <env folder | scenario.yaml> --runs-per-trajectory N --seed S [--threads T]
//                       [--episodes E] [--orientation literal|symmetric] [--json]
//                       [--episode-image FILE.png|FILE.svg]
//
// Chapter 4 (Table 1): generate the person trajectories, train the
// softened-MDP predictor and one SARSA(λ) Q-table per start location, and
// evaluate the learned policy against direct following (distance) and
// wait-and-observe-first (time) on every test set. The library does the work
// (planning/evaluation/known_benchmark.hpp); this file parses, loads, prints JSON with a
// fixed number of decimals (same seed = same bytes at any --threads) and
// draws one detour episode.
#include <algorithm>
#include <boost/program_options.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <thread>

#include "bench_cli.hpp"
#include "bench_part.hpp"
#include "cli_common.hpp"
#include "foresight/planning/evaluation/known_benchmark.hpp"
#include "foresight/render/known_plot.hpp"
#include "foresight/render/map_render.hpp"
#include "foresight/runtime/core/checksum.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "known_bench_part.hpp"
#include "known_spec.hpp"

namespace po = boost::program_options;
using json = nlohmann::ordered_json;

namespace foresight::cli {

namespace {

int integer_option(const po::variables_map& vm, const std::string& name, long long min, long long max) {
  return static_cast<int>(parse_integer(name, vm[name].as<std::string>(), min, max));
}

// "0:0.4,6000:0.2" with short numbers (format_epsilon_schedule keeps every digit).
std::string schedule_text(const EpsilonSchedule& schedule) {
  std::string out;
  for (const EpsilonBreakpoint& b : schedule) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%d:%g", out.empty() ? "" : ",", b.from_episode, b.epsilon);
    out += buf;
  }
  return out;
}

json report_json(const KnownBenchReport& r, const KnownBenchConfig& c) {
  json j;
  j["environment"] = r.world.spec.name;
  j["seed"] = c.bench.seed;
  j["runs_per_trajectory"] = c.bench.runs_per_trajectory;
  j["fixed_start"] = r.world.spec.fixed_start.empty() ? json(nullptr) : json(r.world.spec.fixed_start);
  int robot_cells = 0;
  for (int i = 0; i < r.world.robot_grid.cell_count(); ++i) robot_cells += r.world.robot_grid.passable(i) ? 1 : 0;
  j["grid"] = {{"cell_m", fixed_number(r.world.robot_grid.cell_m())},
               {"width_cells", r.world.robot_grid.width_cells()},
               {"height_cells", r.world.robot_grid.height_cells()},
               {"robot_cells", robot_cells},
               {"collision_step_m", fixed_number(r.world.spec.grid.collision_step_m)},
               {"relative_states", known::RelativeStateSpace(r.world.robot_grid).state_count()}};
  const known::SoftMdpReward& w = r.predictor.mdp.reward_weights();
  j["predictor"] = {{"step_cost_per_m", fixed_number(w.step_cost_per_m)},
                    {"obstacle_weight", fixed_number(w.obstacle_weight)},
                    {"obstacle_range_m", fixed_number(w.obstacle_range_m)},
                    {"prediction_steps", r.predictor.prediction_steps},
                    {"training_log_likelihood", fixed_number(r.predictor.log_likelihood, 3)}};
  const KnownTestPathSummary paths = summarize_test_paths(r.trajectories.test_basic);
  j["trajectories"] = {{"segment_orientation", to_string(c.trajectories.orientation)},
                       {"segment_m", fixed_number(c.trajectories.segment_m)},
                       {"max_deviation_deg", fixed_number(c.trajectories.max_deviation_deg)},
                       {"training", r.trajectories.training.size()},
                       {"test_basic", r.trajectories.test_basic.size()},
                       {"test_detour", r.trajectories.test_detour.size()},
                       {"mean_test_length_m", fixed_number(paths.mean_length_m)},
                       {"mean_test_max_offset_m", fixed_number(paths.mean_max_offset_m)},
                       {"test_widened_segments_pct", fixed_number(paths.widened_segments_pct)}};
  j["learning"] = {{"episodes", c.learning.sarsa.max_episodes},
                   {"max_steps", c.learning.sarsa.max_steps_per_episode},
                   {"epsilon_schedule", schedule_text(c.learning.sarsa.epsilon_schedule)},
                   {"execution_epsilon", fixed_number(c.bench.execution_epsilon)},
                   {"alpha", fixed_number(c.learning.sarsa.alpha)},
                   {"gamma", fixed_number(c.learning.sarsa.gamma)},
                   {"lambda", fixed_number(c.learning.sarsa.lambda)},
                   {"r_max", fixed_number(c.learning.task.r_max)},
                   {"r_max_needs_shorter_path", c.learning.task.r_max_needs_shorter_path}};
  json tables = json::array();
  for (const KnownTable& t : r.tables) {
    tables.push_back({{"start", r.world.spec.locations[static_cast<std::size_t>(t.start)].name},
                      {"episodes", t.result.curve.size()},
                      {"successful_last_1000_pct", fixed_number(successful_episodes_pct(t, 1000))}});
  }
  j["tables"] = tables;
  j["sets"] = known_sets_json(r.sets);
  return j;
}

void print_table(std::ostream& out, const KnownBenchReport& r, const KnownBenchConfig& c) {
  out << r.world.spec.name << ": " << c.bench.runs_per_trajectory << " runs per test trajectory, seed " << c.bench.seed
      << ", " << c.learning.sarsa.max_episodes << " training episodes per start, "
      << to_string(c.trajectories.orientation) << " segment orientation\n\n";
  out << std::left << std::setw(13) << "set" << std::setw(24) << "variant" << std::right << std::setw(8) << "runs"
      << std::setw(12) << "dist gain" << std::setw(11) << "p dist" << std::setw(12) << "time gain" << std::setw(11)
      << "p time" << std::setw(14) << "local minima"
      << "\n";
  for (const KnownSetResult& s : r.sets) {
    const std::pair<const char*, const KnownVariantSummary*> rows[] = {
        {"Q-table only", &s.learned}, {"+ shortest after arrival", &s.learned_then_shortest}};
    for (const auto& [label, v] : rows) {
      out << std::left << std::setw(13) << s.name << std::setw(24) << label << std::right << std::setw(8)
          << v->evaluated_runs << std::setw(12) << fmt(v->distance_gain_pct, 1) + " %" << std::setw(11)
          << fmt_p(v->p_distance) << std::setw(12) << fmt(v->time_gain_pct, 1) + " %" << std::setw(11)
          << fmt_p(v->p_time) << std::setw(14) << fmt(v->local_minima_pct, 1) + " %"
          << "\n";
    }
  }
}

// The detour run with the largest distance saving over direct following
// (ties: the first), re-simulated step by step for the picture.
void write_episode_image(const KnownBenchReport& r, const KnownBenchConfig& c, const std::string& path,
                         std::ostream& err, bool quiet) {
  const auto it =
      std::find_if(r.sets.begin(), r.sets.end(), [](const KnownSetResult& s) { return s.name == "with_cycles"; });
  if (it == r.sets.end()) throw UsageError("--episode-image: this environment has no detour (with_cycles) test set");
  const std::size_t set_index = static_cast<std::size_t>(it - r.sets.begin());
  const KnownSetResult& set = *it;
  const std::vector<PersonTimeline>& timelines = r.set_timelines[set_index];
  const int first_detour = static_cast<int>(r.trajectories.test_basic.size());
  int best = -1;
  double best_saving = -1e300;
  for (int k = first_detour; k < set.trajectories; ++k) {
    for (int run = 0; run < c.bench.runs_per_trajectory; ++run) {
      const std::size_t job = static_cast<std::size_t>(k * c.bench.runs_per_trajectory + run);
      const KnownRunOutcome& l = set.outcomes[job * kKnownMethodCount + static_cast<int>(KnownMethod::kLearned)];
      const KnownRunOutcome& d = set.outcomes[job * kKnownMethodCount + static_cast<int>(KnownMethod::kDirect)];
      if (!l.completed || !d.completed) continue;
      if (d.distance_m - l.distance_m > best_saving + 1e-12) {
        best_saving = d.distance_m - l.distance_m;
        best = static_cast<int>(job);
      }
    }
  }
  if (best < 0) throw std::runtime_error("--episode-image: no completed detour run to draw");
  const int k = best / c.bench.runs_per_trajectory, run = best % c.bench.runs_per_trajectory;
  const PersonTimeline& person = timelines[static_cast<std::size_t>(k)];
  const KnownTrajectory& traj = r.trajectories.test_detour[static_cast<std::size_t>(k - first_detour)];
  const KnownPolicies policies = KnownPolicies::make(r.world, r.tables);
  KnownBenchOptions bench = c.bench;
  bench.seed = sim::derive_seed(c.bench.seed, 3);
  const int start = set.robot_starts[static_cast<std::size_t>(best)];
  const KnownRunTrace learned = run_known_method(policies, person, KnownMethod::kLearned, start,
                                                 known_policy_rng(bench.seed, set_index, k, run), bench);
  const KnownRunTrace direct = run_known_method(policies, person, KnownMethod::kDirect, start,
                                                known_policy_rng(bench.seed, set_index, k, run), bench);
  KnownEpisodePicture pic;
  pic.map = r.world.spec.map;
  pic.cell_m = r.world.robot_grid.cell_m();
  for (const KnownLocation& l : r.world.spec.locations) pic.locations.emplace_back(l.name, l.position);
  pic.destination = person.destination;
  const std::size_t steps = learned.robot_cells.size();
  for (std::size_t t = 0; t < steps; ++t) pic.person.push_back(person.position[person.clamp(static_cast<int>(t))]);
  for (const int cell : learned.robot_cells) pic.robot.push_back(r.world.robot_grid.centre(cell));
  for (const int cell : direct.robot_cells) pic.direct.push_back(r.world.robot_grid.centre(cell));
  int split = 0;
  while (split + 1 < static_cast<int>(steps) && person.travelled_m[person.clamp(split)] < traj.detour_length_m) ++split;
  pic.split_step = split;
  pic.title_a = "(a) steps 0-" + std::to_string(split) + ": the person loops round the obstacle";
  pic.title_b = "(b) steps 0-" + std::to_string(steps - 1) + ": met at " +
                r.world.spec.locations[static_cast<std::size_t>(person.destination)].name;
  pic.caption = r.world.spec.name + ", with_cycles test trajectory " + std::to_string(k) + ", run " +
                std::to_string(run) + " (seed " + std::to_string(c.bench.seed) + "): learned robot " +
                fmt(learned.outcome.distance_m, 2) + " m in " + std::to_string(learned.outcome.steps) +
                " steps, direct following " + fmt(direct.outcome.distance_m, 2) + " m, person " +
                fmt(person.travelled_m.back(), 2) + " m (the detour run with the largest saving)";
  render_known_episode(pic, path);
  if (!quiet) err << "[known-bench] wrote " << path << "\n";
}

// The identity of the environment for part files: the scenario file's bytes
// and the loaded grid (its size, placement and cells), so that an edited map
// image is another map.
std::string known_map_checksum(const std::string& scenario_path, const KnownEnvironmentSpec& spec) {
  std::uint64_t h = fnv1a64(file_checksum(scenario_path));
  const OccupancyGrid& g = spec.map;
  const double placement[] = {g.resolution_m, g.origin_x_m, g.origin_y_m, g.origin_yaw_rad};
  const int size[] = {g.width_cells, g.height_cells};
  h = fnv1a64(size, sizeof size, h);
  h = fnv1a64(placement, sizeof placement, h);
  h = fnv1a64(g.cells.data(), g.cells.size() * sizeof(CellState), h);
  return map_checksum(h);
}

}  // namespace

int run_known_bench(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("known-bench", err, [&] {
    po::options_description visible(
        "foresight known-bench <env folder | scenario.yaml> --runs-per-trajectory N --seed S [options]");
    visible.add_options()("help,h", "show this help")(
        "runs-per-trajectory,r", po::value<std::string>()->default_value("250"), "paired runs per test trajectory")(
        "seed", po::value<std::string>()->default_value("1"), "master seed (trajectories, learning, runs)")(
        "threads,j", po::value<std::string>(), "worker threads (default: all cores; results do not depend on it)")(
        "episodes", po::value<std::string>()->default_value("12000"), "SARSA(λ) episodes per Q-table (>= 1)")(
        "epsilon-schedule", po::value<std::string>(),
        "ε during learning, e.g. 0:0.4,6000:0.2 (default: 0.4, then 0.2 from half the episodes)")(
        "train-per-class", po::value<std::string>(),
        "training trajectories per motion class (default: 20 with a fixed start, 15 otherwise)")(
        "test-per-class", po::value<std::string>()->default_value("5"), "test trajectories per motion class")(
        "orientation", po::value<std::string>()->default_value("literal"),
        "segment angle to the destination line (4.4.2): literal = [0°, 60°] counter-clockwise, "
        "symmetric = ±60°")("execution-epsilon", po::value<std::string>()->default_value("0.05"),
                            "ε of the learned policies in the test runs (4.4.3: 0.05)")(
        "r-max-any-path",
        "pay R_max at every meeting, not only one by a shorter path than direct following (4.3.3; the reading "
        "before it was measured, docs/following-analysis.md)")(
        "fixed-start", po::value<std::string>(),
        "location every trajectory starts at (default: the location named 'start' if any; '' = all pairs)")(
        "json", "machine-readable output on stdout")("episode-image", po::value<std::string>(),
                                                     "also draw one detour episode (Fig. 8/9), .png or .svg")(
        "save-q-tables", po::value<std::string>(),
        "also write the learned Q-tables (one per start location, docs/q-table-format.md) for a robot")(
        "quiet,q", "no progress on stderr");
    add_shard_options(visible);
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible
          << "\nJSON: environment, seed, runs_per_trajectory, grid, predictor, trajectories (segment_orientation,\n"
             "mean_test_max_offset_m: the basic test paths' largest distance from the straight line,\n"
             "test_widened_segments_pct: their segments drawn from the widened interval), learning, tables,\n"
             "sets [{set, trajectories, runs, distance_gain_pct (vs direct following), time_gain_pct (vs\n"
             "wait-and-observe-first), p_distance, p_time (paired two-tailed t-tests), local_minima_pct,\n"
             "evaluated_runs, mean_*, shortest_path_after_arrival {the same for the variant}}].\n"
             "--shard K/N: every shard generates the trajectories and trains the tables (the same, from the\n"
             "seed), then runs its block of the test runs, numbered over the sets in order; `foresight merge`\n"
             "gives the unsharded --json (docs/cluster.md).\n";
      return kExitOk;
    }
    if (!vm.count("input")) throw UsageError("missing environment folder or scenario.yaml");
    const std::optional<ShardSpec> shard = shard_option(vm, {"episode-image", "save-q-tables"});
    KnownBenchConfig config;
    config.shard = shard;
    config.bench.runs_per_trajectory = integer_option(vm, "runs-per-trajectory", 1, 1000000);
    config.bench.seed = parse_seed(vm["seed"].as<std::string>());
    config.bench.threads = vm.count("threads") ? integer_option(vm, "threads", 1, 1024) : default_threads();
    config.learning.sarsa.max_episodes = integer_option(vm, "episodes", 1, 100000000);
    if (vm.count("epsilon-schedule")) {
      try {
        config.learning.sarsa.epsilon_schedule = parse_epsilon_schedule(vm["epsilon-schedule"].as<std::string>());
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--epsilon-schedule: ") + e.what());
      }
    } else {
      config.learning.sarsa.epsilon_schedule = {{0, 0.4}, {config.learning.sarsa.max_episodes / 2, 0.2}};
      if (config.learning.sarsa.max_episodes < 2) config.learning.sarsa.epsilon_schedule = {{0, 0.4}};
    }
    config.trajectories.test_per_class = integer_option(vm, "test-per-class", 1, 10000);
    config.learning.task.r_max_needs_shorter_path = vm.count("r-max-any-path") == 0;
    {
      const std::string text = vm["orientation"].as<std::string>();
      if (text == "literal") {
        config.trajectories.orientation = SegmentOrientation::kLiteral;
      } else if (text == "symmetric") {
        config.trajectories.orientation = SegmentOrientation::kSymmetric;
      } else {
        throw UsageError("--orientation: '" + text + "' must be literal or symmetric");
      }
    }
    {
      const std::string text = vm["execution-epsilon"].as<std::string>();
      char* end = nullptr;
      const double e = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !(e >= 0.0 && e <= 1.0)) {
        throw UsageError("--execution-epsilon: '" + text + "' must be a number in [0, 1]");
      }
      config.bench.execution_epsilon = e;
    }
    std::string image;
    if (vm.count("episode-image")) {
      image = vm["episode-image"].as<std::string>();
      check_image_path(image, "--episode-image");
    }
    const bool quiet = vm.count("quiet") > 0;
    const std::string input = vm["input"].as<std::string>();
    KnownEnvironmentSpec spec;
    try {
      spec = load_known_spec(input, vm.count("fixed-start")
                                        ? std::optional<std::string>(vm["fixed-start"].as<std::string>())
                                        : std::nullopt);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--fixed-start: ") + e.what());
    }
    const bool fixed = !spec.fixed_start.empty();
    config.trajectories.training_per_class =
        vm.count("train-per-class") ? integer_option(vm, "train-per-class", 1, 10000) : (fixed ? 20 : 15);
    config.trajectories.with_cycles = fixed;  // 4.4.5 adds detours to the fixed-start map only
    if (!image.empty() && !fixed) {
      throw UsageError("--episode-image draws a detour episode; " + spec.name +
                       " has no fixed start and so no with_cycles test set");
    }
    try {
      validate(config.learning.sarsa);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    ProgressBar progress(err, "known-bench " + spec.name, quiet);
    KnownBenchReport report;
    try {
      report = run_known_benchmark(spec, config, progress);
    } catch (const std::invalid_argument& e) {
      throw InputError(known_scenario_path(input), "", e.what());
    }
    if (!image.empty()) write_episode_image(report, config, image, err, quiet);
    if (vm.count("save-q-tables")) {
      const std::string path = vm["save-q-tables"].as<std::string>();
      QTableFile file;
      file.manifest = {{"state_space", "chapter-4 relative states (Eq. 28), known/relative_state.hpp"},
                       {"actions", "9: stay, E, NE, N, NW, W, SW, S, SE (known/grid_world.hpp)"},
                       {"environment", spec.name},
                       {"grid", std::to_string(report.world.robot_grid.width_cells()) + "x" +
                                    std::to_string(report.world.robot_grid.height_cells()) + " cells of " +
                                    fmt(report.world.robot_grid.cell_m(), 2) + " m"},
                       {"alpha", fmt(config.learning.sarsa.alpha, 3)},
                       {"gamma", fmt(config.learning.sarsa.gamma, 3)},
                       {"lambda", fmt(config.learning.sarsa.lambda, 3)},
                       {"epsilon_schedule", schedule_text(config.learning.sarsa.epsilon_schedule)},
                       {"episodes", std::to_string(config.learning.sarsa.max_episodes)},
                       {"seed", std::to_string(config.bench.seed)}};
      for (const KnownTable& t : report.tables) {
        file.tables.push_back({report.world.spec.locations[static_cast<std::size_t>(t.start)].name, t.result.q});
      }
      try {
        save_q_tables(file, path);
      } catch (const QTableFileError& e) {
        std::string problem = e.what();
        if (problem.rfind(path + ": ", 0) == 0) problem = problem.substr(path.size() + 2);  // named once
        throw InputError(path, "", problem);
      }
      if (!quiet) err << "[known-bench] wrote " << path << "\n";
    }
    if (shard) {
      json document = report_json(report, config);
      document["sets"] = nullptr;  // merge fills in the statistics of all shards
      const PartHeader header{"known-bench",     canonical_arguments(vm),
                              config.bench.seed, known_map_checksum(known_scenario_path(input), spec),
                              json::object(),    *shard,
                              report.total_runs};
      write_part(part_json(header, document, known_records_json(report)), vm, out);
      return kExitOk;
    }
    if (vm.count("json")) {
      out << report_json(report, config).dump(2) << "\n";
    } else {
      print_table(out, report, config);
    }
    return kExitOk;
  });
}

}  // namespace foresight::cli

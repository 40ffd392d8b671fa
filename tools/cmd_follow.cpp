// foresight follow-trajectories <scenario.yaml | compiled.fsm> -o FILE.json [--seed S] [--per-route N]
// foresight follow-train        <scenario.yaml | compiled.fsm> -o POLICY.fsq [--trajectories FILE] [--plot FILE.svg]
// foresight follow-bench        <scenario.yaml | compiled.fsm> --policy POLICY.fsq --runs N --seed S [--json]
//
// Foresighted following under occlusions (dissertation chapter 5): the
// seeded trajectory generator, SARSA(λ) training of one Q-table per start
// destination, and the paired evaluation against direct following and the
// two prediction heuristics (Tables 2 and 3). The work is in
// planning/follow_*.hpp; this file parses, loads, prints (JSON numbers with
// fixed precision, so one seed gives the same bytes at any --threads).
#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "bench_cli.hpp"
#include "bench_part.hpp"
#include "cli_common.hpp"
#include "follow_bench_part.hpp"
#include "follow_episode_file.hpp"
#include "follow_inputs.hpp"
#include "follow_trajectory_file.hpp"
#include "foresight/planning/evaluation/follow_benchmark.hpp"
#include "foresight/planning/learning/follow_training.hpp"
#include "foresight/planning/learning/follow_trajectories.hpp"
#include "foresight/preprocess/scenario.hpp"
#include "foresight/render/follow_plot.hpp"
#include "foresight/render/map_render.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "policy_parts.hpp"

namespace po = boost::program_options;
using json = nlohmann::ordered_json;

namespace foresight::cli {

namespace {

// The routes follow-trajectories walks: a scenario's own `paths:`, else
// every typical path of the compiled map.
FollowTrajectoryOptions trajectory_options_for(const std::string& input, std::uint64_t seed) {
  FollowTrajectoryOptions options;
  options.seed = seed;
  if (is_scenario_path(input)) {
    const std::size_t given = load_scenario(input).paths.size();
    for (std::size_t r = 0; r < given; ++r) options.routes.push_back(static_cast<std::int32_t>(r));
  }
  return options;
}

struct FollowTrajectorySet {
  std::vector<follow::PersonTrajectory> trajectories;
  json source;  // where they came from, for the output
};

// --trajectories FILE, else trajectories.json beside the input, else walks
// generated from the scenario's person model (as follow-trajectories does,
// seed --trajectory-seed), said on stderr and in the output.
FollowTrajectorySet load_follow_trajectories(const po::variables_map& vm, const std::string& input,
                                             const CompiledMap& map, std::ostream& err, bool quiet) {
  FollowTrajectorySet set;
  const std::string beside = default_trajectories_path(input);
  if (vm.count("trajectories") || std::filesystem::exists(beside)) {
    const std::string path = vm.count("trajectories") ? vm["trajectories"].as<std::string>() : beside;
    set.trajectories = load_trajectories(path, map);
    set.source = {{"file", path}};
    return set;
  }
  const std::uint64_t seed = parse_seed(vm["trajectory-seed"].as<std::string>());
  FollowTrajectoryOptions options = trajectory_options_for(input, seed);
  try {
    set.trajectories = generate_follow_trajectories(map, options);
  } catch (const std::invalid_argument& e) {
    throw InputError(input, "paths", e.what());
  }
  set.source = {{"generated", true},
                {"seed", seed},
                {"per_route", options.per_route},
                {"train_fraction", fixed_number(options.train_fraction, 2)}};
  if (!quiet) {
    err << "[" << environment_name(input) << "] no trajectory file: generated " << set.trajectories.size()
        << " walks from the scenario's person model (follow-trajectories, seed " << seed << ", " << options.per_route
        << " per route, " << static_cast<int>(std::lround(100 * options.train_fraction)) << " % for training)\n";
  }
  return set;
}

}  // namespace

// ---------------------------------------------------------------- follow-trajectories

int run_follow_trajectories(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("follow-trajectories", err, [&] {
    po::options_description visible(
        "foresight follow-trajectories <scenario.yaml | compiled.fsm> -o FILE.json [options]");
    visible.add_options()("help,h", "show this help")("output,o", po::value<std::string>(),
                                                      "trajectory file to write (JSON)")(
        "seed", po::value<std::string>()->default_value("1"), "seed; trajectory j of route r uses split(r).split(j)")(
        "per-route", po::value<std::string>()->default_value("15"), "trajectories per route")(
        "train-percent", po::value<std::string>()->default_value("60"),
        "share of each route's trajectories for training")("json", "summary as JSON on stdout")(
        "quiet,q", "no progress on stderr");
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible
          << "\nRoutes are the scenario's `paths:` (a compiled map: all typical paths). Each trajectory\n"
             "jitters the route's vertices (person disc kept on free cells), draws a speed in the\n"
             "human speed range with per-step noise and samples the walk every step (docs/following.md).\n";
      return kExitOk;
    }
    if (!vm.count("input")) throw UsageError("missing scenario.yaml or compiled map");
    if (!vm.count("output")) throw UsageError("missing -o FILE.json");
    const std::string input = vm["input"].as<std::string>();
    const bool quiet = vm.count("quiet") > 0;
    const CompiledMap map = load_follow_map(input, err, quiet);
    FollowTrajectoryOptions options = trajectory_options_for(input, parse_seed(vm["seed"].as<std::string>()));
    options.per_route = static_cast<int>(parse_integer("per-route", vm["per-route"].as<std::string>(), 1, 100000));
    options.train_fraction =
        static_cast<double>(parse_integer("train-percent", vm["train-percent"].as<std::string>(), 0, 100)) / 100.0;
    const std::vector<follow::PersonTrajectory> trajectories = generate_follow_trajectories(map, options);
    save_trajectories(vm["output"].as<std::string>(), map, trajectories,
                      {{"command", "foresight follow-trajectories"},
                       {"environment", environment_name(input)},
                       {"seed", std::to_string(options.seed)},
                       {"per_route", std::to_string(options.per_route)},
                       {"train_fraction", std::to_string(options.train_fraction)}});
    std::map<std::int32_t, std::pair<int, int>> per_route;  // train, test
    for (const follow::PersonTrajectory& t : trajectories)
      (t.split == follow::TrajectorySplit::kTrain ? per_route[t.route].first : per_route[t.route].second)++;
    if (vm.count("json")) {
      json j;
      j["trajectories"] = trajectories.size();
      json routes = json::array();
      for (const auto& [r, c] : per_route) routes.push_back({{"route", r + 1}, {"train", c.first}, {"test", c.second}});
      j["routes"] = routes;
      out << j.dump(2) << "\n";
    } else {
      out << trajectories.size() << " trajectories written to " << vm["output"].as<std::string>() << "\n";
      for (const auto& [r, c] : per_route)
        out << "  route " << r + 1 << ": " << c.first << " train, " << c.second << " test\n";
    }
    return kExitOk;
  });
}

// ---------------------------------------------------------------- follow-train

int run_follow_train(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("follow-train", err, [&] {
    po::options_description visible("foresight follow-train <scenario.yaml | compiled.fsm> -o POLICY.fsq [options]");
    visible.add_options()("help,h", "show this help")("output,o", po::value<std::string>(), "Q-table file to write")(
        "trajectories", po::value<std::string>(),
        "trajectory file (default: trajectories.json beside the input, else walks generated from the person model)")(
        "trajectory-seed", po::value<std::string>()->default_value("1"),
        "seed of generated walks (no trajectory file)")(
        "variant", po::value<std::string>()->default_value("default"),
        "dissertation, replacing, unstuck, fallback, trail, prior, sweep, intercept, recover, pace, lean, relative, "
        "pathcost, "
        "detour, guard, price, scale, seen, shaping, pursue, heuristic or default "
        "(docs/following.md); changes joined by '+' for a custom set")(
        "episodes", po::value<std::string>()->default_value("4000"), "learning episodes per Q-table")(
        "seed", po::value<std::string>()->default_value("1"), "learning seed")(
        "start", po::value<std::string>(),
        "train only the tables of this start destination and mark the file as a part for "
        "`foresight merge-policies` (docs/cluster.md)")("particles", po::value<std::string>()->default_value("200"),
                                                        "particle-filter size while learning")(
        "alpha", po::value<std::string>()->default_value("0.1"), "learning rate")(
        "gamma", po::value<std::string>(), "discount (default: the variant's; 0.95, pathcost 1)")(
        "lambda", po::value<std::string>()->default_value("0.9"), "eligibility-trace decay")(
        "epsilon-schedule", po::value<std::string>(), "exploration, e.g. 0:0.35,2000:0.1 (default: the variant's)")(
        "r-max", po::value<std::string>(),
        "R_max: Eq. 31's meeting reward, the path reward's price of not meeting (default: the variant's)")(
        "unseen-weight", po::value<std::string>(),
        "path reward: per step out of view, this times the robot's distance to the prediction (default 0)")(
        "min-visits", po::value<std::string>(),
        "fallback and relative variants: training visits an action needs before it is trusted (default: the "
        "variant's)")("lateness-cost", po::value<std::string>(),
                      "path reward: metres charged per step the person waits at their destination (default 1)")(
        "traces", po::value<std::string>(),
        "accumulating (Eq. 16) or replacing eligibility traces (default: the variant's)")(
        "override-margin", po::value<std::string>(),
        "prior and relative variants: how much more (reward units) a learned action must be worth than the "
        "rule's (default: the variant's)")(
        "intercept-confidence", po::value<std::string>(),
        "intercept variants: predicted-destination weight in [0, 1] above which the robot meets the person "
        "there instead of trailing them (default: the variant's)")(
        "recovery-alpha-fast", po::value<std::string>(),
        "recover variants: the particle filter's fast likelihood mean rate, in (alpha_slow, 1] "
        "(default: the variant's)")("threads,j", po::value<std::string>(),
                                    "worker threads (default: all cores; the tables do not depend on it)")(
        "plot", po::value<std::string>(), "draw the return per episode, .svg or .png")(
        "json", "summary as JSON on stdout")("quiet,q", "no progress on stderr");
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible
          << "\nOne Q-table per start destination of the training trajectories, SARSA(lambda) with\n"
             "epsilon 0.35, at most 100 steps per episode, reward Eq. 31 with R_max = 10000.\n";
      return kExitOk;
    }
    if (!vm.count("input")) throw UsageError("missing scenario.yaml or compiled map");
    if (!vm.count("output")) throw UsageError("missing -o POLICY.fsq");
    std::string plot;
    if (vm.count("plot")) {
      plot = vm["plot"].as<std::string>();
      check_image_path(plot, "--plot");
    }
    FollowTrainingOptions options;
    options.sarsa.max_episodes =
        static_cast<int>(parse_integer("episodes", vm["episodes"].as<std::string>(), 1, 10000000));
    options.sarsa.seed = parse_seed(vm["seed"].as<std::string>());
    options.simulation.filter.particle_count =
        static_cast<std::size_t>(parse_integer("particles", vm["particles"].as<std::string>(), 1, 1000000));
    options.threads = vm.count("threads")
                          ? static_cast<int>(parse_integer("threads", vm["threads"].as<std::string>(), 1, 1024))
                          : default_threads();
    options.sarsa.alpha = parse_fraction("alpha", vm["alpha"].as<std::string>());
    options.sarsa.lambda = parse_fraction("lambda", vm["lambda"].as<std::string>());
    try {
      options.variant = follow::FollowVariant::named(vm["variant"].as<std::string>());
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--variant: ") + e.what());
    }
    if (vm.count("epsilon-schedule")) {
      try {
        options.sarsa.epsilon_schedule = parse_epsilon_schedule(vm["epsilon-schedule"].as<std::string>());
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--epsilon-schedule: ") + e.what());
      }
    }
    if (vm.count("r-max")) {
      options.r_max = parse_non_negative("r-max", vm["r-max"].as<std::string>());
      if (options.r_max <= 0.0) throw UsageError("--r-max: must be > 0");
    }
    if (vm.count("unseen-weight"))
      options.unseen_weight = parse_non_negative("unseen-weight", vm["unseen-weight"].as<std::string>());
    if (vm.count("min-visits"))
      options.variant.min_visits =
          static_cast<int>(parse_integer("min-visits", vm["min-visits"].as<std::string>(), 0, 100000000));
    if (vm.count("lateness-cost"))
      options.lateness_cost_m = parse_non_negative("lateness-cost", vm["lateness-cost"].as<std::string>());
    if (vm.count("gamma")) {  // the variant records the discount it was trained with
      options.sarsa.gamma = parse_fraction("gamma", vm["gamma"].as<std::string>());
      options.variant.gamma = options.sarsa.gamma;
    }
    if (vm.count("traces")) {
      const std::string traces = vm["traces"].as<std::string>();
      if (traces != "replacing" && traces != "accumulating")
        throw UsageError("--traces: '" + traces + "' must be accumulating or replacing");
      options.variant.replacing_traces = traces == "replacing";
      options.variant.name += traces == "replacing" ? "+replacing" : "+accumulating";
    }
    if (vm.count("override-margin")) {
      if (!options.variant.heuristic_prior && !options.variant.relative_state)
        throw UsageError("--override-margin: variant '" + options.variant.name +
                         "' has no rule to override (use prior, sweep, intercept, relative or a set with +prior)");
      options.variant.override_margin = parse_non_negative("override-margin", vm["override-margin"].as<std::string>());
    }
    if (vm.count("intercept-confidence")) {
      if (options.variant.intercept_confidence <= 0.0)
        throw UsageError("--intercept-confidence: variant '" + options.variant.name +
                         "' does not intercept (use intercept or a set with +intercept)");
      options.variant.intercept_confidence =
          parse_fraction("intercept-confidence", vm["intercept-confidence"].as<std::string>());
    }
    if (vm.count("recovery-alpha-fast")) {
      if (options.variant.recovery_alpha_fast <= 0.0)
        throw UsageError("--recovery-alpha-fast: variant '" + options.variant.name +
                         "' has no filter recovery (use recover or a set with +recover)");
      const double fast = parse_fraction("recovery-alpha-fast", vm["recovery-alpha-fast"].as<std::string>());
      if (!follow::valid_recovery_rates(options.variant.recovery_alpha_slow, fast))
        throw UsageError("--recovery-alpha-fast: must be above the slow rate " +
                         std::to_string(options.variant.recovery_alpha_slow));
      options.variant.recovery_alpha_fast = fast;
    }
    const std::string input = vm["input"].as<std::string>();
    const bool quiet = vm.count("quiet") > 0;
    const CompiledMap map = load_follow_map(input, err, quiet);
    const FollowTrajectorySet set = load_follow_trajectories(vm, input, map, err, quiet);
    ProgressBar progress(err, "follow-train " + environment_name(input), quiet);
    const std::vector<std::string> starts = follow_training_starts(map, set.trajectories);
    if (vm.count("start")) {
      options.only_start = vm["start"].as<std::string>();
      if (std::find(starts.begin(), starts.end(), options.only_start) == starts.end())
        throw UsageError("--start: '" + options.only_start + "' is not a start of the training trajectories (" +
                         std::to_string(starts.size()) + " starts)");
    }
    FollowTrainingResult result = train_follow_policies(map, set.trajectories, options, progress);
    result.file.manifest["trajectories"] = set.source.dump();
    result.file.manifest["map"] = input;
    if (vm.count("start"))
      mark_policy_part(result.file, options.only_start, starts, canonical_arguments(vm, {"start", "plot"}));
    save_q_tables(result.file, vm["output"].as<std::string>());
    if (!plot.empty()) {
      std::vector<LearningCurve> curves;
      for (const FollowTableResult& t : result.tables) {
        LearningCurve c;
        c.name = t.start_destination;
        for (const SarsaEpisodeStats& e : t.learning.curve) c.returns.push_back(e.total_reward);
        curves.push_back(std::move(c));
      }
      render_learning_curves(
          curves, "follow-train " + environment_name(input) + ", seed " + std::to_string(options.sarsa.seed), plot);
    }
    json j;
    j["environment"] = environment_name(input);
    j["variant"] = options.variant.name;
    j["episodes"] = options.sarsa.max_episodes;
    j["seed"] = options.sarsa.seed;
    j["trajectories"] = set.source;
    json tables = json::array();
    for (const FollowTableResult& t : result.tables) {
      const LearningCurveSummary c = summarize_learning_curve(t.learning.curve, resolve_follow_training(options).r_max);
      json e;
      e["start"] = t.start_destination;
      e["training_trajectories"] = t.training_trajectories;
      e["direct_failed_pct"] = fixed_number(t.direct_failed_pct, 2);
      e["mean_return_first_10pct"] = fixed_number(c.mean_return_first, 1);
      e["mean_return_last_10pct"] = fixed_number(c.mean_return_last, 1);
      e["success_first_10pct"] = fixed_number(c.success_first_pct, 2);
      e["success_last_10pct"] = fixed_number(c.success_last_pct, 2);
      if (!std::isnan(t.vouch_values_return)) {  // the "vouch" check
        e["vouch_values_return"] = fixed_number(t.vouch_values_return, 2);
        e["vouch_rule_return"] = fixed_number(t.vouch_rule_return, 2);
        e["values_kept"] = t.values_kept;
      }
      tables.push_back(e);
    }
    j["tables"] = tables;
    if (vm.count("json")) {
      out << j.dump(2) << "\n";
    } else {
      out << "wrote " << result.tables.size() << " Q-tables to " << vm["output"].as<std::string>() << "\n";
      out << std::left << std::setw(12) << "start" << std::right << std::setw(8) << "trajs" << std::setw(16)
          << "return first" << std::setw(15) << "return last" << std::setw(15) << "success first" << std::setw(14)
          << "success last"
          << "\n";
      for (const json& e : tables) {
        out << std::left << std::setw(12) << e["start"].get<std::string>() << std::right << std::setw(8)
            << e["training_trajectories"].get<int>() << std::setw(16) << e["mean_return_first_10pct"].dump()
            << std::setw(15) << e["mean_return_last_10pct"].dump() << std::setw(13) << e["success_first_10pct"].dump()
            << " %" << std::setw(12) << e["success_last_10pct"].dump() << " %\n";
      }
      out << "(first/last 10 % of the episodes; success = met at the destination by a path shorter than direct "
             "following)\n";
    }
    return kExitOk;
  });
}

// ---------------------------------------------------------------- follow-bench

int run_follow_bench(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("follow-bench", err, [&] {
    po::options_description visible(
        "foresight follow-bench <scenario.yaml | compiled.fsm> --policy POLICY.fsq --runs N --seed S [options]");
    visible.add_options()("help,h", "show this help")("policy,p", po::value<std::string>(),
                                                      "Q-tables from follow-train (needed for the learned method)")(
        "trajectories", po::value<std::string>(),
        "trajectory file (default: trajectories.json beside the input, else walks generated from the person model)")(
        "trajectory-seed", po::value<std::string>()->default_value("1"),
        "seed of generated walks (no trajectory file)")("runs,r", po::value<std::string>()->default_value("420"),
                                                        "paired runs N; run k uses test trajectory k mod T")(
        "seed", po::value<std::string>()->default_value("1"), "master seed; run k uses episode_seed(S, k)")(
        "methods,m",
        po::value<std::string>()->default_value("learned,direct,three-steps-ahead,final-destination,oracle"),
        "comma-separated methods, in output order")("particles", po::value<std::string>()->default_value("1000"),
                                                    "particle-filter size")(
        "split", po::value<std::string>()->default_value("test"),
        "evaluate on the test (default) or the training trajectories")(
        "threads,j", po::value<std::string>(), "worker threads (default: all cores; results do not depend on it)")(
        "episode-json", po::value<std::string>(),
        "also write one episode (for `foresight render --follow-episode` and `foresight view --episode`)")(
        "episode-run", po::value<std::string>()->default_value("0"), "run index of --episode-json")(
        "episode-method", po::value<std::string>()->default_value("learned"), "method of --episode-json")(
        "particles-step", po::value<std::string>()->default_value("-1"),
        "step whose particles --episode-json keeps (default: the middle of the episode)")(
        "json", "machine-readable output on stdout")("quiet,q", "no progress on stderr");
    add_shard_options(visible);
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible
          << "\nJSON: environment, runs, seed, test_trajectories, trajectories (file or generated), variant,\n"
             "methods {mean_path_m, failed_runs_pct, failed_ci95_pct [low, high], stuck_runs_pct, overrides_pct,\n"
             "visible_pct,\n"
             "longest_unseen_s, longest_unseen_max_s, reacquire_s, mean_distance_m,\n"
             "path_reduction_vs_direct_pct, paired_runs, z, p_z, t, p_t, mean_steps, mean_observations, routes,\n"
             "failed_runs (run indices)}.\n"
             "The path reduction is over the runs both the method and direct following succeeded in; a run is\n"
             "stuck when the robot stood still for more than 20 s with the person unseen and its belief unchanged.\n";
      return kExitOk;
    }
    if (!vm.count("input")) throw UsageError("missing scenario.yaml or compiled map");
    FollowBenchmarkOptions options;
    options.runs = static_cast<int>(parse_integer("runs", vm["runs"].as<std::string>(), 1, 100000000));
    options.seed = parse_seed(vm["seed"].as<std::string>());
    options.threads = vm.count("threads")
                          ? static_cast<int>(parse_integer("threads", vm["threads"].as<std::string>(), 1, 1024))
                          : default_threads();
    options.simulation.filter.particle_count =
        static_cast<std::size_t>(parse_integer("particles", vm["particles"].as<std::string>(), 1, 1000000));
    options.methods.clear();
    {
      std::stringstream ss(vm["methods"].as<std::string>());
      std::string item;
      while (std::getline(ss, item, ',')) {
        try {
          options.methods.push_back(follow::parse_follow_method(item));
        } catch (const std::invalid_argument& e) {
          throw UsageError(std::string("--methods: ") + e.what());
        }
      }
    }
    const std::optional<ShardSpec> shard = shard_option(vm, {"episode-json"});
    if (shard) options.run_range = shard_run_range(*shard, options.runs);
    const bool needs_policy = std::find(options.methods.begin(), options.methods.end(),
                                        follow::FollowMethod::kLearned) != options.methods.end();
    if (needs_policy && !vm.count("policy")) throw UsageError("--policy POLICY.fsq is needed for the learned method");
    const std::string input = vm["input"].as<std::string>();
    const bool quiet = vm.count("quiet") > 0;
    const CompiledMap map = load_follow_map(input, err, quiet);
    const std::string split = vm["split"].as<std::string>();
    if (split != "test" && split != "train") throw UsageError("--split: '" + split + "' must be test or train");
    const FollowTrajectorySet set = load_follow_trajectories(vm, input, map, err, quiet);
    const std::vector<follow::PersonTrajectory> test = follow::select_split(
        set.trajectories, split == "test" ? follow::TrajectorySplit::kTest : follow::TrajectorySplit::kTrain);
    if (test.empty()) throw InputError(input, "trajectories", "no trajectory with split \"" + split + "\"");
    QTableFile policy;
    if (vm.count("policy")) {
      policy = load_policy(vm["policy"].as<std::string>());
      try {
        follow::check_follow_graph_fingerprint(policy.manifest, map);
      } catch (const std::invalid_argument& e) {
        throw InputError(vm["policy"].as<std::string>(), "graph_fingerprint", e.what());
      }
    }
    ProgressBar progress(err, "follow-bench " + environment_name(input), quiet);
    const FollowBenchmarkResult result =
        run_follow_benchmark(map, test, vm.count("policy") ? &policy : nullptr, options, progress);
    const std::vector<FollowMethodSummary> summary = summarize_follow_benchmark(result);

    if (vm.count("episode-json")) {
      const auto run = static_cast<std::size_t>(
          parse_integer("episode-run", vm["episode-run"].as<std::string>(), 0, options.runs - 1));
      follow::FollowMethod method;
      try {
        method = follow::parse_follow_method(vm["episode-method"].as<std::string>());
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--episode-method: ") + e.what());
      }
      const follow::PersonTrajectory& t = test[run % test.size()];
      follow::FollowSimulationOptions sim = options.simulation;
      sim.record = true;
      int particles_step =
          static_cast<int>(parse_integer("particles-step", vm["particles-step"].as<std::string>(), -1, 100000));
      const follow::FollowActionSpace space(map);
      const std::string& start = map.destinations[static_cast<std::size_t>(t.from_destination)].name;
      const QTable* table = method == follow::FollowMethod::kLearned ? policy.find(start) : nullptr;
      if (method == follow::FollowMethod::kLearned && table == nullptr)
        throw UsageError("--episode-method learned needs --policy");
      const auto chosen = follow::make_follow_policy(
          method, space, table, follow::FollowVariant::from_manifest(policy.manifest),
          follow::find_visits_table(policy, start), map.destinations[static_cast<std::size_t>(t.to_destination)].node);
      const std::uint64_t seed = sim::episode_seed(options.seed, run);
      if (particles_step < 0) {  // the middle of the episode, found by a first run
        particles_step = static_cast<int>(follow::run_follow_episode(map, space, t, *chosen, seed, sim).steps / 2);
      }
      sim.record_particles_at_step = particles_step;
      const RecordedFollowEpisode e = record_follow_episode(map, space, t, *chosen, seed, sim);
      write_file_atomically(vm["episode-json"].as<std::string>(),
                            follow_episode_json(map, t, method, run, e, particles_step).dump(1) + "\n");
    }

    json j;
    j["environment"] = environment_name(input);
    j["runs"] = options.runs;
    j["seed"] = options.seed;
    j["split"] = split;
    j["test_trajectories"] = test.size();
    j["particles"] = options.simulation.filter.particle_count;
    j["max_steps"] = options.simulation.max_steps;
    j["step_s"] = fixed_number(step_seconds(map.parameters));
    j["trajectories"] = set.source;
    if (!result.variant.empty()) j["variant"] = result.variant;
    add_follow_summary_json(j, summary);
    if (shard) {
      j["methods"] = nullptr;  // merge fills in the statistics of all shards
      std::vector<std::string> files;
      if (vm.count("policy")) files.push_back(vm["policy"].as<std::string>());
      if (set.source.contains("file")) files.push_back(set.source["file"].get<std::string>());
      const PartHeader header{"follow-bench",        canonical_arguments(vm),
                              options.seed,          map_checksum(map.source_hash),
                              file_checksums(files), *shard,
                              options.runs};
      write_part(part_json(header, j, follow_records_json(result)), vm, out);
      return kExitOk;
    }
    if (vm.count("json")) {
      out << j.dump(2) << "\n";
    } else {
      out << environment_name(input) << ": " << options.runs << " paired runs over " << test.size()
          << " test trajectories, seed " << options.seed << "\n\n";
      out << std::left << std::setw(19) << "method" << std::right << std::setw(12) << "mean path" << std::setw(11)
          << "failed" << std::setw(15) << "vs direct" << std::setw(10) << "p (z)" << std::setw(8) << "pairs"
          << std::setw(9) << "stuck" << std::setw(10) << "visible" << std::setw(11) << "reacquire"
          << "\n";
      for (const FollowMethodSummary& s : summary) {
        out << std::left << std::setw(19) << to_string(s.method) << std::right << std::setw(10) << fmt(s.mean_path_m, 2)
            << " m" << std::setw(9) << fmt(s.failed_runs_pct, 2) << " %" << std::setw(13)
            << (s.path_reduction_vs_direct_pct ? fmt(*s.path_reduction_vs_direct_pct, 2) + " %" : std::string("-"))
            << std::setw(10) << (s.z_test ? fmt_p(s.z_test->p_two_tailed) : std::string("-")) << std::setw(8)
            << s.paired_runs << std::setw(7) << fmt(s.stuck_runs_pct, 1) << " %" << std::setw(8)
            << fmt(s.visible_pct, 1) << " %" << std::setw(9) << fmt(s.reacquire_s, 1) << " s\n";
      }
      out << "(vs direct: path reduction over runs both succeeded in; positive = shorter)\n\nper route, failed % / "
             "mean path m:\n";
      for (const FollowMethodSummary& s : summary) {
        out << "  " << std::left << std::setw(19) << to_string(s.method) << std::right;
        for (const FollowRouteSummary& r : s.routes)
          out << "  r" << r.route + 1 << " " << fmt(r.failed_runs_pct, 0) << "%/" << fmt(r.mean_path_m, 1);
        out << "\n";
      }
    }
    return kExitOk;
  });
}

}  // namespace foresight::cli

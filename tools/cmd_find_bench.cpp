// foresight find-bench     <scenario.yaml | compiled.fsm> --runs N --seed S [--methods ...] [--threads K]
//                          [--time-limit SECONDS] [--json] [--plot FILE.svg|FILE.png]
// foresight find-calibrate <scenario.yaml | compiled.fsm> --runs M --seed S [--candidates 60,120,...] [--json]
// foresight find-plot      BENCH.json... -o FILE.svg|FILE.png [--baseline greedy|one-step|both]
//
// The paired evaluation of the people-finding methods (dissertation 6.5):
// planning/evaluation/find_benchmark.hpp does the work; this file parses, loads,
// prints JSON with a fixed number of decimals (so the same seed gives the
// same bytes at any --threads) and draws Fig. 21/22-style bars.
#include <unistd.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>
#include <thread>

#include "bench_cli.hpp"
#include "cli_common.hpp"
#include "find_bench_part.hpp"
#include "find_bench_team.hpp"
#include "foresight/planning/evaluation/find_benchmark.hpp"
#include "foresight/preprocess/compile_map.hpp"
#include "foresight/render/compute_plot.hpp"
#include "foresight/render/find_plot.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/sim/rng.hpp"
#include "search_episode_file.hpp"
#include "team_episode_file.hpp"
#include "walk_inputs.hpp"

namespace po = boost::program_options;
using json = nlohmann::ordered_json;

namespace foresight::cli {

namespace {

using search::SelectorKind;

// ---------------------------------------------------------------- arguments

std::string fmt_seconds(double v) {
  std::ostringstream ss;
  ss << v;
  return ss.str();
}

std::vector<double> parse_candidates(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(parse_seconds("candidates", item));
  if (out.empty() || (!text.empty() && text.back() == ',')) {
    throw UsageError("--candidates: '" + text + "' must be a comma-separated list of seconds, e.g. 60,120,300");
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (out[i] == out[j]) throw UsageError("--candidates: " + fmt_seconds(out[i]) + " s given twice");
    }
  }
  return out;
}

std::vector<SelectorKind> parse_methods(const std::string& text) {
  try {
    return parse_find_methods(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--methods: ") + e.what());
  }
}

// ---------------------------------------------------------------- input

struct Environment {
  CompiledMap map;
  search::PersonHmm hmm;
  std::string name;
};

Environment load_environment(const std::string& input, const std::string& name, std::ostream& err, bool quiet) {
  CompiledMap map = load_map_input(input, err, quiet);
  if (map.destinations.empty()) {
    throw InputError(input, "destinations", "none: finding needs the person's destinations (a scenario.yaml)");
  }
  try {
    search::PersonHmm hmm = search::PersonHmm::build(map, map.person);
    return Environment{std::move(map), std::move(hmm), name.empty() ? environment_name(input) : name};
  } catch (const std::invalid_argument& e) {
    throw InputError(input, "person model", e.what());
  }
}

// ---------------------------------------------------------------- output

json seed_json(std::uint64_t seed) { return seed; }

json bench_json(const Environment& env, const FindBenchmarkResult& r, const FindBenchmarkSummary& s,
                bool has_time_limit) {
  json j;
  j["environment"] = env.name;
  j["runs"] = r.options.runs;
  j["robots"] = 1;
  j["seed"] = seed_json(r.options.seed);
  j["time_limit_s"] = has_time_limit ? fixed_number(r.options.episode.switch_to_greedy_after_s) : json(nullptr);
  j["max_time_s"] = fixed_number(r.options.episode.max_time_s);
  j["step_s"] = fixed_number(step_seconds(env.map.parameters));
  if (r.options.episode.selector.one_step_target != search::OneStepTarget::kNode) {
    j["one_step_target"] = search::to_string(r.options.episode.selector.one_step_target);  // only when not the default
  }
  for (search::SelectorKind k : r.options.methods) {
    if (k != search::SelectorKind::kPomcp) continue;  // only when POMCP ran
    const search::PomcpOptions& p = r.options.episode.selector.pomcp;
    j["pomcp"] = {{"simulations", p.time_budget_ms > 0.0 ? json(nullptr) : json(p.simulations)},
                  {"time_budget_ms", p.time_budget_ms > 0.0 ? fixed_number(p.time_budget_ms) : json(nullptr)},
                  {"particles", p.particles},
                  {"horizon_steps", p.horizon_steps},
                  {"discount", fixed_number(p.discount)},
                  {"ucb_c", fixed_number(p.ucb_c)}};
  }
  if (r.options.episode.selector.one_step_move != search::OneStepMove::kTimeStep) {
    j["one_step_move"] = search::to_string(r.options.episode.selector.one_step_move);
  }
  add_find_summary_json(j, s);
  return j;
}

search::OneStepTarget parse_one_step_target(const std::string& text) {
  try {
    return search::one_step_target_from_string(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--one-step-target: ") + e.what());
  }
}

search::OneStepMove parse_one_step_move(const std::string& text) {
  try {
    return search::one_step_move_from_string(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--one-step-move: ") + e.what());
  }
}

// The selectors' own options, shared by find-bench and find-calibrate.
void add_selector_options(po::options_description& visible) {
  visible.add_options()("pomcp-simulations", po::value<std::string>()->default_value("1000"),
                        "pomcp: simulations per decision (deterministic)")(
      "pomcp-ms", po::value<std::string>(),
      "pomcp: wall time per decision in ms instead of a simulation count (depends on the machine)")(
      "pomcp-particles", po::value<std::string>()->default_value("1000"), "pomcp: belief particles")(
      "one-step-move", po::value<std::string>()->default_value("time-step"),
      "how far one-step drives before it selects again: time-step (speed x dt, 6.5.1) or edge (to the next node)")(
      "one-step-target", po::value<std::string>()->default_value("node"),
      "where one-step steers: node (the most likely node, 6.3), neighbourhood (the node whose belief plus its "
      "neighbours' is highest) or off-destinations (the most likely node that is not a destination)");
}

search::SelectorOptions selector_options(const po::variables_map& vm) {
  search::SelectorOptions o;
  o.one_step_target = parse_one_step_target(vm["one-step-target"].as<std::string>());
  o.one_step_move = parse_one_step_move(vm["one-step-move"].as<std::string>());
  o.pomcp.simulations =
      static_cast<int>(parse_integer("pomcp-simulations", vm["pomcp-simulations"].as<std::string>(), 1, 100000000));
  o.pomcp.particles =
      static_cast<int>(parse_integer("pomcp-particles", vm["pomcp-particles"].as<std::string>(), 1, 10000000));
  if (vm.count("pomcp-ms")) {
    o.pomcp.time_budget_ms = parse_non_negative("pomcp-ms", vm["pomcp-ms"].as<std::string>());
    if (!(o.pomcp.time_budget_ms > 0.0)) throw UsageError("--pomcp-ms must be > 0");
  }
  return o;
}

// find-plot --compute: per environment, POMCP at every budget and the other
// methods from the file with the most runs. InputError naming the file and
// field when a method lacks mean_decision_us.
std::vector<ComputePanel> compute_panels(const std::vector<json>& docs, const std::vector<std::string>& paths) {
  std::vector<ComputePanel> panels;
  std::vector<long long> best_runs;
  for (std::size_t i = 0; i < docs.size(); ++i) {
    const json& d = docs[i];
    try {
      const std::string env = d.at("environment").get<std::string>();
      auto it = std::find_if(panels.begin(), panels.end(), [&](const ComputePanel& p) { return p.environment == env; });
      if (it == panels.end()) {
        panels.push_back(ComputePanel{env, {}});
        best_runs.push_back(-1);
        it = panels.end() - 1;
      }
      const std::size_t k = static_cast<std::size_t>(it - panels.begin());
      const long long runs = d.at("runs").get<long long>();
      const bool best = runs > best_runs[k];
      if (best) {
        best_runs[k] = runs;
        it->points.erase(std::remove_if(it->points.begin(), it->points.end(),
                                        [](const ComputePoint& q) { return q.simulations == 0; }),
                         it->points.end());
      }
      for (const auto& [name, m] : d.at("methods").items()) {
        if (!m.contains("mean_decision_us")) {
          throw InputError(paths[i], "methods." + name + ".mean_decision_us",
                           "missing (run find-bench with --time-decisions)");
        }
        ComputePoint q{name, 0, m.at("mean_decision_us").get<double>(), m.at("mean_search_s").get<double>()};
        if (name == "pomcp") {
          const json& sims = d.at("pomcp").at("simulations");
          q.simulations = sims.is_number_integer() ? sims.get<long long>() : 0;
          if (q.simulations <= 0) throw InputError(paths[i], "pomcp.simulations", "needs a simulation budget");
          it->points.push_back(q);
        } else if (best) {
          it->points.push_back(q);
        }
      }
    } catch (const json::exception& e) {
      throw InputError(paths[i], "", std::string("not a find-bench --time-decisions document: ") + e.what());
    }
  }
  return panels;
}

// find-bench --against: the evaluation layer's comparison of the two
// scenarios on the same replayed episodes (compare_find_benchmarks), printed.
json against_json(const Environment& other, const FindComparison& comparison) {
  json j;
  j["environment"] = other.name;
  json methods = json::object();
  for (const FindAgainstMethod& m : comparison.methods) {
    const PairedTTest& t = m.test;
    const ClusteredPairedTTest& c = m.by_start_walk;
    methods[search::to_string(m.kind)] = {{"mean_search_s", fixed_number(m.other_mean_search_s)},
                                          {"mean_difference_s", fixed_number(t.mean_difference)},
                                          {"ci95_difference_s", fixed_number(t.ci95_half_width)},
                                          {"t", fixed_number(t.t)},
                                          {"p", p_value(t.p_two_tailed)},
                                          {"by_start_walk",
                                           {{"walks", c.clusters},
                                            {"ci95_difference_s", fixed_number(c.ci95_half_width)},
                                            {"se_difference_s", fixed_number(c.standard_error)},
                                            {"t", fixed_number(c.t)},
                                            {"p", p_value(c.p_two_tailed)},
                                            {"episodes_other_start_walk", m.episodes_other_start_walk}}}};
  }
  j["methods"] = methods;
  return j;
}

void print_bench_table(std::ostream& out, const Environment& env, const FindBenchmarkResult& r,
                       const FindBenchmarkSummary& s, bool has_time_limit) {
  out << env.name << ": " << r.options.runs << " paired runs, seed " << r.options.seed << ", time limit "
      << (has_time_limit ? fmt(r.options.episode.switch_to_greedy_after_s, 1) + " s" : std::string("none")) << "\n\n";
  out << std::left << std::setw(10) << "method" << std::right << std::setw(10) << "mean s" << std::setw(10)
      << "median s" << std::setw(10) << "ci95 s" << std::setw(12) << "vs greedy" << std::setw(13) << "vs one-step"
      << std::setw(11) << "switched" << std::setw(9) << "found"
      << "\n";
  for (const FindMethodSummary& m : s.methods) {
    out << std::left << std::setw(10) << search::to_string(m.kind) << std::right << std::setw(10)
        << fmt(m.search_s.mean, 1) << std::setw(10) << fmt(m.search_s.median, 1) << std::setw(10)
        << fmt(m.search_s.ci95_half_width, 1) << std::setw(12)
        << (m.relative_to_greedy ? fmt(m.relative_to_greedy->percent, 1) + " %" : std::string("-")) << std::setw(13)
        << (m.relative_to_one_step ? fmt(m.relative_to_one_step->percent, 1) + " %" : std::string("-")) << std::setw(11)
        << fmt(m.switched_to_greedy_pct, 2) + " %" << std::setw(9) << fmt(m.found_pct, 1) + " %"
        << "\n";
  }
  if (!s.pairs.empty()) out << "\npaired two-tailed t-tests (search time a - b):\n";
  for (const FindPairTest& p : s.pairs) {
    out << "  " << std::left << std::setw(9) << search::to_string(p.a) << " vs " << std::setw(9)
        << search::to_string(p.b) << std::right << " mean difference " << std::setw(8) << fmt(p.test.mean_difference, 1)
        << " s  p = " << fmt_p(p.test.p_two_tailed) << "\n";
  }
}

// ---------------------------------------------------------------- plots

// Panels "relative to greedy" (Fig. 21) and "relative to one-step" (Fig. 22)
// from one or several find-bench JSON documents.
std::vector<FindPlotPanel> panels_from_json(const std::vector<json>& docs, const std::string& baselines) {
  struct Base {
    const char* method;
    const char* key;
    const char* title;
  };
  const Base all[] = {{"greedy", "relative_to_greedy", "relative to greedy (cf. Fig. 21)"},
                      {"one-step", "relative_to_one_step", "relative to one-step (cf. Fig. 22)"}};
  std::vector<FindPlotPanel> panels;
  for (const Base& b : all) {
    if (baselines != "both" && baselines != b.method) continue;
    FindPlotPanel panel;
    panel.title = b.title;
    panel.baseline = b.method;
    for (const json& d : docs) {
      FindPlotGroup g;
      g.environment = d.value("environment", std::string("?"));
      for (const auto& [name, m] : d.at("methods").items()) {
        const json& pct = m.at(std::string(b.key) + "_pct");
        if (pct.is_null()) continue;
        FindPlotBar bar;
        bar.method = name;
        bar.percent = pct.get<double>();
        const json& ci = m.at(std::string(b.key) + "_ci95_pct");
        bar.ci95_percent = ci.is_null() ? 0.0 : ci.get<double>();
        g.bars.push_back(bar);
      }
      if (!g.bars.empty()) panel.groups.push_back(g);
    }
    if (!panel.groups.empty()) panels.push_back(panel);
  }
  return panels;
}

std::string plot_caption(const std::vector<json>& docs) {
  std::string c = "Mean search time per method, paired runs (";
  for (std::size_t i = 0; i < docs.size(); ++i) {
    if (i) c += "; ";
    c += docs[i].value("environment", std::string("?")) + ": " + std::to_string(docs[i].value("runs", 0)) +
         " runs, seed " + std::to_string(docs[i].value("seed", std::uint64_t{0}));
    const json& tl = docs[i].at("time_limit_s");
    if (!tl.is_null()) c += ", limit " + fmt(tl.get<double>(), 0) + " s";
  }
  c += "); whiskers: 95 % CI of the paired difference to the baseline.";
  return c;
}

}  // namespace

// ---------------------------------------------------------------- find-bench

int run_find_bench(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("find-bench", err, [&] {
    po::options_description visible("foresight find-bench <scenario.yaml | compiled.fsm> --runs N --seed S [options]");
    visible.add_options()("help,h", "show this help")("runs,r", po::value<std::string>()->default_value("100"),
                                                      "paired episodes N (every method runs each)")(
        "seed", po::value<std::string>()->default_value("1"), "master seed; episode k uses episode_seed(S, k)")(
        "methods,m", po::value<std::string>()->default_value("greedy,one-step,limited,full"),
        "comma-separated methods, in output order")("threads,j", po::value<std::string>(),
                                                    "worker threads (default: all cores; results do not depend on it)")(
        "time-limit", po::value<std::string>(),
        "seconds after which every method switches to greedy (Table 4; from `foresight find-calibrate`); "
        "default: never")("max-time", po::value<std::string>()->default_value("3600"),
                          "seconds after which an episode ends as not found (counted with this time)")(
        "json", "machine-readable output on stdout")(
        "plot", po::value<std::string>(), "also draw relative search times (Fig. 21/22 style), .svg or .png")(
        "name", po::value<std::string>(), "environment name in the output (default: from the input path)")(
        "time-decisions",
        "add each method's mean_decision_us (wall time per selection; depends on the machine "
        "and the load, so the JSON is no longer the same on every run)")(
        "replay", po::value<std::vector<std::string>>()->composing(),
        "CSV of recorded walks (learn-habits' layouts; repeat for more files): the person replays them, "
        "walk and moment picked by the episode seed, instead of walking the scenario's model")(
        "replay-format", po::value<std::string>()->default_value("auto"),
        "--replay: the recordings' layout (as learn-habits --format)")(
        "replay-fps", po::value<std::string>(), "--replay: frames per second of the frames and obsmat layouts")(
        "replay-from-s", po::value<std::string>(),
        "--replay: only the tracks that start at or after this time (a recording split by time)")(
        "replay-until-s", po::value<std::string>(),
        "--replay: only the tracks that start before this time (with --replay-from-s: one block of the recording)")(
        "replay-wait-s", po::value<std::string>()->default_value("10,60"), "--replay: wait between walks, MIN,MAX")(
        "replay-visits", po::value<std::string>()->default_value("4"), "--replay: walks per episode")(
        "against", po::value<std::string>(),
        "with --replay: also run this scenario on the same replayed episodes and test it paired, per method")(
        "robot-start", po::value<std::string>()->default_value("auto"),
        "node (a graph node, uniformly), position (a free cell, uniformly, then its node: the same place on "
        "another scenario's graph) or auto (position with --against, node otherwise)")(
        "episode-json", po::value<std::string>(),
        "also write one episode with its belief at every step (for `foresight view --episode`; with --robots "
        "K >= 2 a team episode for `foresight render --team-episode`)")(
        "episode-run", po::value<std::string>()->default_value("0"), "episode index k of --episode-json")(
        "episode-method", po::value<std::string>()->default_value("full"),
        "method of --episode-json (with --robots K >= 2: coordinated (default), shared or independent)")(
        "robots", po::value<std::string>()->default_value("1"),
        "robots searching together; K >= 2 runs the team methods coordinated, shared and independent with "
        "K robots (each with the one --methods selector, default limited) and that selector with one robot, "
        "on the same episodes (docs/team-search.md)")("quiet,q", "no progress on stderr");
    add_selector_options(visible);
    add_shard_options(visible);
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible
          << "\nEvery method meets the same person trajectory, obstacles and sensor noise in episode k.\n"
             "Search times of episodes in which the person is not found count as --max-time.\n"
             "JSON: environment, runs, seed, time_limit_s, methods {mean_search_s, median_search_s,\n"
             "ci95_s, relative_to_greedy_pct, relative_to_one_step_pct (+ _ci95_pct), switched_to_greedy_pct,\n"
             "found_pct, mean_robot_path_m}, paired_t_tests [{a, b, p, t, mean_difference_s, ci95_difference_s}];\n"
             "with --replay: replay {files, walks, wait_s, visits, from_s, until_s, robot_start}; with --against:\n"
             "against {environment, methods {mean_search_s, mean_difference_s, ci95_difference_s, t, p,\n"
             "by_start_walk {walks, ci95_difference_s, se_difference_s, t, p, episodes_other_start_walk}}}\n"
             "(by_start_walk: the test clustered by the recorded walk each episode started on; docs/habits.md).\n"
             "With --robots K >= 2: robots, selector, methods {coordinated, shared, independent, <selector> (one\n"
             "robot)} each {robots, mean_search_s, median_search_s, ci95_s, speedup_vs_one_robot,\n"
             "switched_to_greedy_pct, found_pct, found_at_start_pct, mean_robot_path_m}, paired_t_tests as above\n"
             "(docs/team-search.md).\n";
      return kExitOk;
    }
    if (!vm.count("input")) throw UsageError("missing scenario.yaml or compiled map");
    const int robots = static_cast<int>(parse_integer("robots", vm["robots"].as<std::string>(), 1, 64));
    FindBenchmarkOptions options;
    options.runs = static_cast<int>(parse_integer("runs", vm["runs"].as<std::string>(), 1, 100000000));
    options.seed = parse_seed(vm["seed"].as<std::string>());
    options.methods = parse_methods(vm["methods"].as<std::string>());
    options.threads = vm.count("threads")
                          ? static_cast<int>(parse_integer("threads", vm["threads"].as<std::string>(), 1, 1024))
                          : default_threads();
    const bool has_time_limit = vm.count("time-limit") > 0;
    if (has_time_limit) {
      options.episode.switch_to_greedy_after_s = parse_seconds("time-limit", vm["time-limit"].as<std::string>());
    }
    options.episode.max_time_s = parse_seconds("max-time", vm["max-time"].as<std::string>());
    options.episode.selector = selector_options(vm);
    const std::optional<ShardSpec> shard = shard_option(vm, {"against", "plot", "episode-json"});
    if (shard) options.run_range = shard_run_range(*shard, options.runs);
    const std::string robot_start = vm["robot-start"].as<std::string>();
    if (robot_start == "position" || (robot_start == "auto" && vm.count("against"))) {
      options.episode.robot_start = search::RobotStart::kPosition;
    } else if (robot_start != "node" && robot_start != "auto") {
      throw UsageError("--robot-start: '" + robot_start + "' must be node, position or auto");
    }
    if (robots >= 2) {
      if (!vm["methods"].defaulted() && options.methods.size() != 1) {
        throw UsageError("--robots " + std::to_string(robots) +
                         ": the team methods use one selector; give --methods with one name (default limited)");
      }
      for (const char* single : {"plot", "against", "time-decisions", "shard"}) {
        if (vm.count(single))
          throw UsageError(std::string("--") + single + " is for one robot, not with --robots >= 2");
      }
    }
    std::string plot;
    if (vm.count("plot")) {
      plot = vm["plot"].as<std::string>();
      check_image_path(plot, "--plot");
      const auto has = [&](SelectorKind k) {
        return std::find(options.methods.begin(), options.methods.end(), k) != options.methods.end();
      };
      if (!has(SelectorKind::kGreedy) && !has(SelectorKind::kOneStep)) {
        throw UsageError("--plot draws times relative to greedy or one-step; --methods has neither");
      }
    }
    SelectorKind episode_method = SelectorKind::kFull;
    std::int64_t episode_run = 0;
    search::TeamMethod team_episode_method = search::TeamMethod::kCoordinated;
    if (vm.count("episode-json") && robots >= 2) {
      if (!vm["episode-method"].defaulted()) {
        try {
          team_episode_method = search::team_method_from_string(vm["episode-method"].as<std::string>());
        } catch (const std::invalid_argument& e) {
          throw UsageError(std::string("--episode-method: ") + e.what());
        }
      }
      episode_run = parse_integer("episode-run", vm["episode-run"].as<std::string>(), 0, options.runs - 1);
    } else if (vm.count("episode-json")) {
      try {
        const std::vector<SelectorKind> one = parse_find_methods(vm["episode-method"].as<std::string>());
        if (one.size() != 1) throw std::invalid_argument("name one method");
        episode_method = one.front();
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--episode-method: ") + e.what());
      }
      episode_run = parse_integer("episode-run", vm["episode-run"].as<std::string>(), 0, options.runs - 1);
    }
    const bool quiet = vm.count("quiet") > 0;
    const std::string input = vm["input"].as<std::string>();
    const Environment env =
        load_environment(input, vm.count("name") ? vm["name"].as<std::string>() : std::string(), err, quiet);
    std::vector<std::string> replay_files;
    WalkRecording replay;
    const double replay_from_s =
        vm.count("replay-from-s") ? parse_non_negative("replay-from-s", vm["replay-from-s"].as<std::string>()) : 0.0;
    const double replay_until_s = vm.count("replay-until-s")
                                      ? parse_seconds("replay-until-s", vm["replay-until-s"].as<std::string>())
                                      : std::numeric_limits<double>::infinity();
    if (replay_from_s >= replay_until_s) throw UsageError("--replay-from-s must be below --replay-until-s");
    if (vm.count("against") && !vm.count("replay")) {
      throw UsageError("--against compares scenarios on one recorded person: it needs --replay");
    }
    if (vm.count("replay")) {
      replay_files = vm["replay"].as<std::vector<std::string>>();
      replay = read_walk_csv(
          replay_files,
          walk_read_options(
              "replay-format", vm["replay-format"].as<std::string>(), "replay-fps",
              vm.count("replay-fps") ? std::optional<std::string>(vm["replay-fps"].as<std::string>()) : std::nullopt));
      check_walks_in_frame(replay, env.map);
      if (vm.count("replay-from-s") || vm.count("replay-until-s")) {
        replay = tracks_starting_between(replay, replay_from_s, replay_until_s);
      }
      sim::RecordedWalks walks = replayable_walks(replay);
      const auto [wait_min, wait_max] = parse_seconds_range("replay-wait-s", vm["replay-wait-s"].as<std::string>());
      walks.wait_min_s = wait_min;
      walks.wait_max_s = wait_max;
      walks.visits =
          static_cast<int>(parse_integer("replay-visits", vm["replay-visits"].as<std::string>(), 1, 1000000));
      options.episode.replay = std::make_shared<const sim::RecordedWalks>(std::move(walks));
    }
    if (robots >= 2) {
      TeamBenchmarkOptions team;
      team.robots = robots;
      team.selector = vm["methods"].defaulted() ? SelectorKind::kLimited : options.methods.front();
      team.runs = options.runs;
      team.seed = options.seed;
      team.threads = options.threads;
      team.episode = options.episode;
      ProgressBar progress(err, "find-bench " + env.name + " x" + std::to_string(robots), quiet);
      const TeamBenchmarkResult result = run_team_benchmark(env.map, env.hmm, team, progress);
      const TeamBenchmarkSummary summary = summarize(result);
      if (vm.count("episode-json")) {
        const TeamEpisodeFile episode =
            team_episode_file(env.map, env.hmm, env.name, team, team_episode_method, episode_run);
        write_file_atomically(vm["episode-json"].as<std::string>(), team_episode_json(env.map, episode).dump(1) + "\n");
      }
      if (vm.count("json")) {
        out << team_bench_json(env.name, step_seconds(env.map.parameters), result, summary, has_time_limit).dump(2)
            << "\n";
      } else {
        print_team_table(out, env.name, result, summary, has_time_limit);
      }
      return kExitOk;
    }
    ProgressBar progress(err, "find-bench " + env.name, quiet);
    const FindBenchmarkResult result = run_find_benchmark(env.map, env.hmm, options, progress);
    if (vm.count("episode-json")) {
      // The benchmark's episode k again (the same seed and options), with its trace.
      SearchEpisodeFile episode;
      const search::EpisodeResult r = search::run_search_episode(
          env.map, env.hmm, episode_method, sim::episode_seed(options.seed, static_cast<std::uint64_t>(episode_run)),
          options.episode, &episode.steps);
      episode.environment = env.name;
      episode.method = search::to_string(episode_method);
      episode.run = episode_run;
      episode.seed = options.seed;
      episode.found = r.found;
      episode.search_time_s = r.search_time_s;
      write_file_atomically(vm["episode-json"].as<std::string>(), search_episode_json(env.map, episode).dump(1) + "\n");
    }
    const FindBenchmarkSummary summary = summarize(result);
    json j = bench_json(env, result, summary, has_time_limit);
    if (vm.count("time-decisions")) add_find_decision_times(j, summary);
    if (options.episode.replay) {
      j["replay"] = {
          {"files", replay_files},
          {"layouts", walk_layouts_json(replay)},
          {"walks", options.episode.replay->walks.size()},
          {"wait_s",
           {fixed_number(options.episode.replay->wait_min_s), fixed_number(options.episode.replay->wait_max_s)}},
          {"visits", options.episode.replay->visits},
          {"from_s", vm.count("replay-from-s") ? fixed_number(replay_from_s) : json(nullptr)},
          {"until_s", vm.count("replay-until-s") ? fixed_number(replay_until_s) : json(nullptr)},
          {"robot_start", options.episode.robot_start == search::RobotStart::kPosition ? "position" : "node"}};
    }
    if (vm.count("against")) {
      const std::string other_input = vm["against"].as<std::string>();
      const Environment other = load_environment(other_input, std::string(), err, quiet);
      check_walks_in_frame(replay, other.map);  // the same frame
      ProgressBar other_progress(err, "find-bench " + other.name, quiet);
      const FindBenchmarkResult other_result = run_find_benchmark(other.map, other.hmm, options, other_progress);
      j["against"] = against_json(other, compare_find_benchmarks(result, other_result));
    }
    if (shard) {
      j["methods"] = nullptr;  // merge fills in the statistics of all shards
      j["paired_t_tests"] = nullptr;
      const PartHeader header{"find-bench",
                              canonical_arguments(vm),
                              options.seed,
                              map_checksum(env.map.source_hash),
                              file_checksums(replay_files),
                              *shard,
                              options.runs};
      write_part(part_json(header, j, find_records_json(result, vm.count("time-decisions") > 0)), vm, out);
      return kExitOk;
    }
    if (vm.count("json")) {
      out << j.dump(2) << "\n";
    } else {
      print_bench_table(out, env, result, summary, has_time_limit);
    }
    if (!plot.empty()) {
      const std::vector<json> docs{j};
      render_find_plot(panels_from_json(docs, "both"), plot_caption(docs), plot);
      if (!quiet) err << "[find-bench] wrote " << plot << "\n";
    }
    return kExitOk;
  });
}

// ---------------------------------------------------------------- find-calibrate

int run_find_calibrate(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("find-calibrate", err, [&] {
    po::options_description visible(
        "foresight find-calibrate <scenario.yaml | compiled.fsm> --runs M --seed S [options]");
    visible.add_options()("help,h", "show this help")("runs,r", po::value<std::string>()->default_value("200"),
                                                      "episodes M per method and candidate")(
        "seed", po::value<std::string>()->default_value("2"), "master seed (use a different one than for find-bench)")(
        "candidates", po::value<std::string>()->default_value("30,60,90,120,180,240,300,420,600"),
        "candidate time limits in seconds, comma-separated")(
        "methods,m", po::value<std::string>()->default_value("one-step,limited,full"),
        "methods run per candidate (the objective averages limited and full)")(
        "threads,j", po::value<std::string>(), "worker threads (default: all cores; results do not depend on it)")(
        "max-time", po::value<std::string>()->default_value("3600"),
        "seconds after which an episode ends as not found")("json", "machine-readable output on stdout")(
        "name", po::value<std::string>(), "environment name in the output (default: from the input path)")(
        "quiet,q", "no progress on stderr");
    add_selector_options(visible);
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible
          << "\nFor every candidate limit L the same M episodes (seeds episode_seed(S, k)) run for every\n"
             "method with a switch to greedy after L seconds. The chosen limit minimises the mean search\n"
             "time of the HMM-based methods (the average of the limited and full means; all listed\n"
             "methods if neither is listed); ties go to the smaller limit.\n";
      return kExitOk;
    }
    if (!vm.count("input")) throw UsageError("missing scenario.yaml or compiled map");
    CalibrationOptions options;
    options.runs = static_cast<int>(parse_integer("runs", vm["runs"].as<std::string>(), 1, 100000000));
    options.seed = parse_seed(vm["seed"].as<std::string>());
    options.candidates_s = parse_candidates(vm["candidates"].as<std::string>());
    options.methods = parse_methods(vm["methods"].as<std::string>());
    options.threads = vm.count("threads")
                          ? static_cast<int>(parse_integer("threads", vm["threads"].as<std::string>(), 1, 1024))
                          : default_threads();
    options.episode.max_time_s = parse_seconds("max-time", vm["max-time"].as<std::string>());
    options.episode.selector = selector_options(vm);
    const bool quiet = vm.count("quiet") > 0;
    const std::string input = vm["input"].as<std::string>();
    const Environment env =
        load_environment(input, vm.count("name") ? vm["name"].as<std::string>() : std::string(), err, quiet);
    ProgressBar progress(err, "find-calibrate " + env.name, quiet);
    const CalibrationResult r = calibrate_time_limit(env.map, env.hmm, options, progress);
    if (vm.count("json")) {
      json j;
      j["environment"] = env.name;
      j["runs"] = options.runs;
      j["seed"] = seed_json(options.seed);
      j["max_time_s"] = fixed_number(options.episode.max_time_s);
      json objective = json::array();
      for (const SelectorKind k : r.objective_methods) objective.push_back(search::to_string(k));
      j["objective_methods"] = objective;
      j["chosen_time_limit_s"] = fixed_number(r.chosen_limit_s);
      json table = json::array();
      for (const CalibrationRow& row : r.rows) {
        json t;
        t["time_limit_s"] = fixed_number(row.limit_s);
        t["objective_s"] = fixed_number(row.objective_s);
        json methods = json::object();
        for (const CalibrationMethodRow& m : row.methods) {
          methods[search::to_string(m.kind)] = {{"mean_search_s", fixed_number(m.mean_search_s)},
                                                {"switched_to_greedy_pct", fixed_number(m.switched_to_greedy_pct)}};
        }
        t["methods"] = methods;
        table.push_back(t);
      }
      j["table"] = table;
      out << j.dump(2) << "\n";
    } else {
      out << env.name << ": time-limit calibration, " << options.runs << " runs per method and limit, seed "
          << options.seed << "\n\n"
          << std::right << std::setw(9) << "limit s" << std::setw(13) << "objective s";
      for (const SelectorKind k : options.methods) {
        out << std::setw(16) << (std::string(search::to_string(k)) + " s") << std::setw(10) << "switched";
      }
      out << "\n";
      for (const CalibrationRow& row : r.rows) {
        out << std::setw(9) << fmt(row.limit_s, 0) << std::setw(13) << fmt(row.objective_s, 1);
        for (const CalibrationMethodRow& m : row.methods) {
          out << std::setw(16) << fmt(m.mean_search_s, 1) << std::setw(10) << fmt(m.switched_to_greedy_pct, 1) + " %";
        }
        out << (row.limit_s == r.chosen_limit_s ? "  <- chosen" : "") << "\n";
      }
      out << "\nchosen time limit: " << fmt(r.chosen_limit_s, 0) << " s\n";
    }
    return kExitOk;
  });
}

// ---------------------------------------------------------------- find-plot

int run_find_plot(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("find-plot", err, [&] {
    po::options_description visible("foresight find-plot BENCH.json... -o FILE.svg|FILE.png [--baseline ...]");
    visible.add_options()("help,h", "show this help")("output,o", po::value<std::string>(),
                                                      "picture to write, .svg or .png")(
        "baseline,b", po::value<std::string>()->default_value("both"),
        "greedy (Fig. 21), one-step (Fig. 22) or both (two panels)")("caption", po::value<std::string>(),
                                                                     "text under the chart (default: runs and seeds)")(
        "compute",
        "search time against wall time per decision instead (needs find-bench --time-decisions); "
        "pomcp's budgets become a curve")("quiet,q", "no summary on stderr");
    po::options_description all;
    all.add(visible).add_options()("inputs", po::value<std::vector<std::string>>());
    po::positional_options_description positional;
    positional.add("inputs", -1);
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
    if (vm.count("help")) {
      out << visible << "\nOne group of bars per `foresight find-bench --json` file (one environment each).\n";
      return kExitOk;
    }
    if (!vm.count("inputs")) throw UsageError("missing find-bench JSON files");
    if (!vm.count("output")) throw UsageError("missing -o FILE.svg|FILE.png");
    const std::string output = vm["output"].as<std::string>();
    check_image_path(output, "-o");
    const std::string baseline = vm["baseline"].as<std::string>();
    if (baseline != "greedy" && baseline != "one-step" && baseline != "both") {
      throw UsageError("--baseline: '" + baseline + "' must be greedy, one-step or both");
    }
    std::vector<json> docs;
    for (const std::string& path : vm["inputs"].as<std::vector<std::string>>()) {
      std::ifstream in(path);
      if (!in) throw InputError(path, "", "cannot open");
      try {
        json d = json::parse(in);
        if (!d.contains("methods") || !d["methods"].is_object() || !d.contains("time_limit_s")) {
          throw InputError(path, "methods", "not a `foresight find-bench --json` document");
        }
        docs.push_back(std::move(d));
      } catch (const json::exception& e) {
        throw InputError(path, "", std::string("not valid find-bench JSON: ") + e.what());
      }
    }
    if (vm.count("compute")) {
      const std::vector<ComputePanel> compute = compute_panels(docs, vm["inputs"].as<std::vector<std::string>>());
      try {
        render_compute_plot(compute, vm.count("caption") ? vm["caption"].as<std::string>() : plot_caption(docs),
                            output);
      } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
      } catch (const json::exception& e) {
        throw InputError(vm["inputs"].as<std::vector<std::string>>().front(), "environment",
                         std::string("environment, runs, seed or time_limit_s of the wrong type: ") + e.what());
      }
      if (!vm.count("quiet")) err << "[find-plot] wrote " << output << "\n";
      return kExitOk;
    }
    std::vector<FindPlotPanel> panels;
    try {
      panels = panels_from_json(docs, baseline);
    } catch (const json::exception& e) {
      throw InputError(vm["inputs"].as<std::vector<std::string>>().front(), "methods",
                       std::string("missing relative times: ") + e.what());
    }
    if (panels.empty()) throw UsageError("no environment has the baseline '" + baseline + "' among its methods");
    std::string caption;
    try {
      caption = vm.count("caption") ? vm["caption"].as<std::string>() : plot_caption(docs);
    } catch (const json::exception& e) {
      throw InputError(vm["inputs"].as<std::vector<std::string>>().front(), "environment",
                       std::string("environment, runs, seed or time_limit_s of the wrong type: ") + e.what());
    }
    try {
      render_find_plot(panels, caption, output);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    if (!vm.count("quiet")) err << "[find-plot] wrote " << output << "\n";
    return kExitOk;
  });
}

}  // namespace foresight::cli

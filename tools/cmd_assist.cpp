// foresight assist-bench <scenario.yaml | compiled.fsm> --policy POLICY.fsq --runs N --seed S [options]
//
// Find, follow, find again (docs/assist.md): paired long runs of the
// hand-off session against the two baselines without a hand-off.
#include <boost/program_options.hpp>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "assist_bench_part.hpp"
#include "assist_episode_file.hpp"
#include "bench_cli.hpp"
#include "bench_part.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "follow_inputs.hpp"
#include "foresight/planning/evaluation/assist_benchmark.hpp"
#include "foresight/render/assist_plot.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/input_error.hpp"

namespace foresight::cli {
namespace {

namespace po = boost::program_options;
using json = nlohmann::ordered_json;

std::vector<assist::AssistMethod> parse_assist_methods(const std::string& text) {
  std::vector<assist::AssistMethod> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    assist::AssistMethod m;
    if (!assist::parse_assist_method(item, m))
      throw UsageError("--methods: unknown method '" + item + "' (handoff, restart or rotate)");
    for (assist::AssistMethod seen : out)
      if (seen == m) throw UsageError("--methods: '" + item + "' given twice");
    out.push_back(m);
  }
  if (out.empty()) throw UsageError("--methods: no method");
  return out;
}

}  // namespace

int run_assist_bench(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("assist-bench", err, [&] {
    po::options_description visible(
        "foresight assist-bench <scenario.yaml | compiled.fsm> --policy POLICY.fsq --runs N --seed S [options]");
    visible.add_options()("help,h", "show this help")("policy,p", po::value<std::string>(),
                                                      "Q-tables from follow-train for this map")(
        "runs,r", po::value<std::string>()->default_value("100"), "paired runs N; run k uses episode_seed(S, k)")(
        "seed", po::value<std::string>()->default_value("1"), "master seed")(
        "methods,m", po::value<std::string>()->default_value("handoff,restart,rotate"),
        "comma-separated methods, in output order")("selector", po::value<std::string>()->default_value("full"),
                                                    "search selector: full, limited, greedy, one-step")(
        "duration-s", po::value<std::string>()->default_value("1200"), "simulated seconds per run")(
        "lost-after-s", po::value<std::string>()->default_value("6"), "following: lost after this long unseen")(
        "rotate-s", po::value<std::string>()->default_value("10"), "rotate method: turning time after a loss")(
        "particles", po::value<std::string>()->default_value("1000"), "particle-filter size")(
        "prior-mix", po::value<std::string>()->default_value("0.05"),
        "follow -> re-find: share of the occupation likelihood mixed into the filter's belief (Eq. H2)")(
        "refind-alternative", po::value<std::string>()->default_value("occupation"),
        "follow -> re-find: what the filter's belief is mixed with: occupation (a fixed share of the prior) or "
        "tracked (the HMM from the last sighting, weighted by evidence) or tracked-fixed (the same, fixed share)")(
        "refind-states", po::value<std::string>()->default_value("legs"),
        "follow -> re-find: what the filter hands over: nodes (its weight per graph node, searched with the node "
        "HMM, Eq. H2) or legs (its weight per leg and wait, searched with the HMM's finer chain, Eq. H2-legs)")(
        "fine-filter-share", po::value<std::string>()->default_value("0.7"),
        "follow -> re-find with legs: share of the hand-over taken from the exact forward filter on the HMM's "
        "fine chain, run through following, instead of the particles (Eq. H2-legs)")(
        "speed-classes", po::value<std::string>()->default_value("5"),
        "follow -> re-find with legs: walking speeds K of the HMM's fine chain (each leg walked at one of K speeds "
        "spread over the person's speed range; 1: the mean speed)")(
        "handoff-radius-m", po::value<std::string>()->default_value("3"),
        "search -> follow: fine states within this distance of the detection (Eq. H1)")(
        "switch-to-greedy-s", po::value<std::string>(), "search hands over to greedy after this long (default: never)")(
        "rotation-gain-c", po::value<std::string>()->default_value("1000"),
        "full selector: Eq. 39's c, turn at an intersection on the way when the 360-degree view holds more than "
        "c times the cone's belief (the dissertation: 2)")(
        "view-report", po::value<std::string>()->default_value("line-of-sight"),
        "nodes the simulated robot reports as seen: line-of-sight (the compiled view checked from the robot's "
        "position) or compiled (unchecked)")("threads,j", po::value<std::string>(),
                                             "worker threads (default: all cores; results do not depend on it)")(
        "plot", po::value<std::string>(), "draw re-find times and time with the person per method, .svg or .png")(
        "episode-json", po::value<std::string>(),
        "also write one recorded run (for `foresight render --assist-episode`)")(
        "episode-run", po::value<std::string>()->default_value("0"), "run index of --episode-json")(
        "episode-method", po::value<std::string>()->default_value("handoff"), "method of --episode-json")(
        "json", "machine-readable output on stdout")("quiet,q", "no progress on stderr");
    add_shard_options(visible);
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible
          << "\nJSON: environment, runs, seed, duration_s, step_s, selector, lost_after_s, methods {found_pct,\n"
             "with_person_pct, first_found_s, refind_s {mean, median, ci95, count}, censored_refinds, losses,\n"
             "losses_per_hour, arrivals, met_at_destination_pct}, pairs [{a, b, refind_ratio, with_person_pct,\n"
             "first_found_s, refind_s, met_at_destination_pct: paired t-tests {pairs, mean_difference, t, p}}].\n"
             "Methods: handoff (beliefs handed over both ways), restart (no hand-off: follow from a uniform guess\n"
             "of the legs, search again from the prior), rotate (restart, but first turn in place up to --rotate-s,\n"
             "then drive to where the person was last seen). docs/assist.md has the equations.\n";
      return kExitOk;
    }
    if (!vm.count("input")) throw UsageError("missing scenario.yaml or compiled map");
    if (!vm.count("policy")) throw UsageError("--policy POLICY.fsq is required (foresight follow-train)");
    AssistBenchmarkOptions options;
    options.runs = static_cast<int>(parse_integer("runs", vm["runs"].as<std::string>(), 1, 100000000));
    options.seed = parse_seed(vm["seed"].as<std::string>());
    options.threads = vm.count("threads")
                          ? static_cast<int>(parse_integer("threads", vm["threads"].as<std::string>(), 1, 1024))
                          : default_threads();
    options.methods = parse_assist_methods(vm["methods"].as<std::string>());
    try {
      options.session.search.selector = search::selector_from_string(vm["selector"].as<std::string>());
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--selector: ") + e.what());
    }
    options.episode.duration_s = parse_seconds("duration-s", vm["duration-s"].as<std::string>());
    if (!(options.episode.duration_s > 0.0)) throw UsageError("--duration-s must be > 0");
    options.session.lost_after_s = parse_seconds("lost-after-s", vm["lost-after-s"].as<std::string>());
    if (!(options.session.lost_after_s > 0.0)) throw UsageError("--lost-after-s must be > 0");
    options.session.rotate_s = parse_seconds("rotate-s", vm["rotate-s"].as<std::string>());
    options.session.follow.filter.particle_count =
        static_cast<std::size_t>(parse_integer("particles", vm["particles"].as<std::string>(), 1, 1000000));
    options.session.handoff.prior_mix = parse_fraction("prior-mix", vm["prior-mix"].as<std::string>());
    {
      const std::string alt = vm["refind-alternative"].as<std::string>();
      if (alt == "tracked") {
        options.session.handoff.alternative = assist::RefindAlternative::kTracked;
      } else if (alt == "tracked-fixed") {
        options.session.handoff.alternative = assist::RefindAlternative::kTrackedFixed;
      } else if (alt == "occupation") {
        options.session.handoff.alternative = assist::RefindAlternative::kOccupation;
      } else {
        throw UsageError("--refind-alternative: '" + alt + "' must be occupation, tracked or tracked-fixed");
      }
    }
    {
      const std::string states = vm["refind-states"].as<std::string>();
      if (states == "legs") {
        options.session.handoff.states = assist::RefindStates::kLegs;
      } else if (states == "nodes") {
        options.session.handoff.states = assist::RefindStates::kNodes;
      } else {
        throw UsageError("--refind-states: '" + states + "' must be nodes or legs");
      }
    }
    options.session.handoff.fine_filter_share =
        parse_fraction("fine-filter-share", vm["fine-filter-share"].as<std::string>());
    options.session.handoff.speed_classes =
        static_cast<int>(parse_integer("speed-classes", vm["speed-classes"].as<std::string>(), 1, 64));
    options.session.handoff.radius_m = parse_non_negative("handoff-radius-m", vm["handoff-radius-m"].as<std::string>());
    if (!(options.session.handoff.radius_m > 0.0)) throw UsageError("--handoff-radius-m must be > 0");
    options.session.search.selector_options.rotation_gain_c =
        parse_non_negative("rotation-gain-c", vm["rotation-gain-c"].as<std::string>());
    {
      const std::string report = vm["view-report"].as<std::string>();
      if (report != "line-of-sight" && report != "compiled")
        throw UsageError("--view-report must be line-of-sight or compiled, not '" + report + "'");
      options.episode.report_line_of_sight = report == "line-of-sight";
    }
    if (vm.count("switch-to-greedy-s"))
      options.session.search.switch_to_greedy_after_s =
          parse_seconds("switch-to-greedy-s", vm["switch-to-greedy-s"].as<std::string>());

    const std::optional<ShardSpec> shard = shard_option(vm, {"plot", "episode-json"});
    if (shard) options.run_range = shard_run_range(*shard, options.runs);
    if (vm.count("plot")) check_image_path(vm["plot"].as<std::string>(), "--plot");
    assist::AssistMethod episode_method = assist::AssistMethod::kHandoff;
    std::size_t episode_run = 0;
    if (vm.count("episode-json")) {
      if (!assist::parse_assist_method(vm["episode-method"].as<std::string>(), episode_method))
        throw UsageError("--episode-method: unknown method '" + vm["episode-method"].as<std::string>() + "'");
      episode_run = static_cast<std::size_t>(
          parse_integer("episode-run", vm["episode-run"].as<std::string>(), 0, options.runs - 1));
    }
    const std::string input = vm["input"].as<std::string>();
    const bool quiet = vm.count("quiet") > 0;
    const CompiledMap map = load_follow_map(input, err, quiet);
    const std::string policy_path = vm["policy"].as<std::string>();
    const QTableFile policy = load_policy_for(policy_path, map);
    ProgressBar progress(err, "assist-bench " + environment_name(input), quiet);
    const AssistBenchmarkResult result = [&] {
      try {
        return run_assist_benchmark(map, policy, options, progress);
      } catch (const std::invalid_argument& e) {
        throw InputError(policy_path, "policy", e.what());
      }
    }();
    const std::vector<AssistMethodSummary> methods = summarize_assist_methods(result);
    const std::vector<AssistPairSummary> pairs = summarize_assist_pairs(result);
    if (vm.count("plot")) {
      render::render_assist_plot(methods,
                                 environment_name(input) + ": " + std::to_string(options.runs) + " paired runs of " +
                                     fmt(options.episode.duration_s / 60.0, 0) + " min",
                                 vm["plot"].as<std::string>());
    }
    if (vm.count("episode-json")) {
      const assist::AssistEpisodeResult e = record_assist_run(map, policy, options, episode_method, episode_run);
      write_file_atomically(
          vm["episode-json"].as<std::string>(),
          assist_episode_json(map, environment_name(input), episode_method, episode_run, options.seed, result.step_s, e)
                  .dump(1) +
              "\n");
    }

    json j;
    j["environment"] = environment_name(input);
    j["runs"] = options.runs;
    j["seed"] = options.seed;
    j["duration_s"] = fixed_number(options.episode.duration_s, 2);
    j["step_s"] = fixed_number(result.step_s);
    j["selector"] = search::to_string(options.session.search.selector);
    j["lost_after_s"] = fixed_number(options.session.lost_after_s, 2);
    j["rotate_s"] = fixed_number(options.session.rotate_s, 2);
    j["particles"] = options.session.follow.filter.particle_count;
    j["prior_mix"] = fixed_number(options.session.handoff.prior_mix, 4);
    j["handoff_radius_m"] = fixed_number(options.session.handoff.radius_m, 3);
    j["refind_alternative"] = options.session.handoff.alternative == assist::RefindAlternative::kTracked ? "tracked"
                              : options.session.handoff.alternative == assist::RefindAlternative::kTrackedFixed
                                  ? "tracked-fixed"
                                  : "occupation";
    j["refind_states"] = options.session.handoff.states == assist::RefindStates::kLegs ? "legs" : "nodes";
    j["fine_filter_share"] = fixed_number(options.session.handoff.fine_filter_share, 4);
    j["speed_classes"] = options.session.handoff.speed_classes;
    j["rotation_gain_c"] = fixed_number(options.session.search.selector_options.rotation_gain_c, 3);
    j["view_report"] = options.episode.report_line_of_sight ? "line-of-sight" : "compiled";
    add_assist_summary_json(j, methods, pairs);
    if (shard) {
      j["methods"] = nullptr;  // merge fills in the statistics of all shards
      j["pairs"] = nullptr;
      const PartHeader header{"assist-bench",
                              canonical_arguments(vm),
                              options.seed,
                              map_checksum(map.source_hash),
                              file_checksums({policy_path}),
                              *shard,
                              options.runs};
      write_part(part_json(header, j, assist_records_json(result)), vm, out);
      return kExitOk;
    }
    if (vm.count("json")) {
      out << j.dump(2) << "\n";
    } else {
      out << "assist-bench " << environment_name(input) << ": " << options.runs << " runs of "
          << fmt(options.episode.duration_s / 60.0, 1) << " min, selector "
          << search::to_string(options.session.search.selector) << ", lost after "
          << fmt(options.session.lost_after_s, 1) << " s\n";
      out << std::left << std::setw(10) << "method" << std::right << std::setw(12) << "with person" << std::setw(13)
          << "first found" << std::setw(12) << "refind" << std::setw(10) << "median" << std::setw(12) << "losses/h"
          << std::setw(14) << "met at dest"
          << "\n";
      for (const AssistMethodSummary& s : methods) {
        out << std::left << std::setw(10) << assist::to_string(s.method) << std::right << std::setw(10)
            << fmt(s.with_person_pct.mean, 1) << " %" << std::setw(11) << fmt(s.first_found_s.mean, 1) << " s"
            << std::setw(10) << fmt(s.refind_s.mean, 1) << " s" << std::setw(8) << fmt(s.refind_s.median, 1) << " s"
            << std::setw(12) << fmt(s.losses_per_hour, 1) << std::setw(12) << fmt(s.met_at_destination_pct, 1)
            << " %\n";
      }
      for (const AssistPairSummary& s : pairs) {
        out << assist::to_string(s.a) << " vs " << assist::to_string(s.b) << ": refind ratio " << fmt(s.refind_ratio, 3)
            << " (p " << fmt_p(s.refind_s.p_two_tailed) << ", " << s.refind_s.count << " runs), with person p "
            << fmt_p(s.with_person_pct.p_two_tailed) << "\n";
      }
    }
    return kExitOk;
  });
}

}  // namespace foresight::cli

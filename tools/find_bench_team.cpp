#include "find_bench_team.hpp"

#include <iomanip>

#include "bench_cli.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight::cli {

using json = nlohmann::ordered_json;

json team_bench_json(const std::string& environment, double step_s, const TeamBenchmarkResult& r,
                     const TeamBenchmarkSummary& s, bool has_time_limit) {
  json j;
  j["environment"] = environment;
  j["runs"] = r.options.runs;
  j["robots"] = r.options.robots;
  j["seed"] = r.options.seed;
  j["time_limit_s"] = has_time_limit ? fixed_number(r.options.episode.switch_to_greedy_after_s) : json(nullptr);
  j["max_time_s"] = fixed_number(r.options.episode.max_time_s);
  j["step_s"] = fixed_number(step_s);
  j["selector"] = search::to_string(r.options.selector);
  json methods = json::object();
  for (const TeamMethodSummary& m : s.methods) {
    json e;
    e["robots"] = m.robots;
    e["mean_search_s"] = fixed_number(m.search_s.mean);
    e["median_search_s"] = fixed_number(m.search_s.median);
    e["ci95_s"] = fixed_number(m.search_s.ci95_half_width);
    e["speedup_vs_one_robot"] = m.speedup_vs_one_robot ? fixed_number(*m.speedup_vs_one_robot) : json(nullptr);
    e["switched_to_greedy_pct"] = fixed_number(m.switched_to_greedy_pct);
    e["found_pct"] = fixed_number(m.found_pct);
    e["found_at_start_pct"] = fixed_number(m.found_at_start_pct);
    e["mean_robot_path_m"] = fixed_number(m.mean_robot_path_m);
    methods[m.name] = e;
  }
  j["methods"] = methods;
  json tests = json::array();
  for (const TeamPairTest& p : s.pairs) tests.push_back(paired_t_test_json(p.a, p.b, p.test));
  j["paired_t_tests"] = tests;
  return j;
}

void print_team_table(std::ostream& out, const std::string& environment, const TeamBenchmarkResult& r,
                      const TeamBenchmarkSummary& s, bool has_time_limit) {
  out << environment << ": " << r.options.runs << " paired runs, " << r.options.robots << " robots ("
      << search::to_string(r.options.selector) << "), seed " << r.options.seed << ", time limit "
      << (has_time_limit ? fmt(r.options.episode.switch_to_greedy_after_s, 1) + " s" : std::string("none")) << "\n\n";
  out << std::left << std::setw(14) << "method" << std::right << std::setw(8) << "robots" << std::setw(10) << "mean s"
      << std::setw(10) << "median s" << std::setw(10) << "ci95 s" << std::setw(14) << "vs one robot" << std::setw(9)
      << "found"
      << "\n";
  for (const TeamMethodSummary& m : s.methods) {
    out << std::left << std::setw(14) << m.name << std::right << std::setw(8) << m.robots << std::setw(10)
        << fmt(m.search_s.mean, 1) << std::setw(10) << fmt(m.search_s.median, 1) << std::setw(10)
        << fmt(m.search_s.ci95_half_width, 1) << std::setw(14)
        << (m.speedup_vs_one_robot ? fmt(*m.speedup_vs_one_robot, 2) + " x" : std::string("-")) << std::setw(9)
        << fmt(m.found_pct, 1) + " %"
        << "\n";
  }
  if (!s.pairs.empty()) out << "\npaired two-tailed t-tests (search time a - b):\n";
  for (const TeamPairTest& p : s.pairs) {
    out << "  " << std::left << std::setw(12) << p.a << " vs " << std::setw(12) << p.b << std::right
        << " mean difference " << std::setw(8) << fmt(p.test.mean_difference, 1)
        << " s  p = " << fmt_p(p.test.p_two_tailed) << "\n";
  }
}

TeamEpisodeFile team_episode_file(const CompiledMap& map, const search::PersonHmm& hmm, const std::string& environment,
                                  const TeamBenchmarkOptions& options, search::TeamMethod method, std::int64_t run) {
  TeamEpisodeFile f;
  const search::TeamEpisodeResult r = search::run_team_episode(
      map, hmm, method, options.selector, options.robots,
      sim::episode_seed(options.seed, static_cast<std::uint64_t>(run)), options.episode, &f.steps);
  f.environment = environment;
  f.method = search::to_string(method);
  f.selector = search::to_string(options.selector);
  f.robots = options.robots;
  f.run = run;
  f.seed = options.seed;
  f.found = r.found;
  f.found_by = r.found_by;
  f.search_time_s = r.search_time_s;
  f.robot_path_m = r.robot_path_m;
  return f;
}

}  // namespace foresight::cli

#include "foresight/planning/evaluation/team_benchmark.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "foresight/runtime/core/parallel_for_indexed.hpp"
#include "foresight/runtime/search/team_episode.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight {

namespace {

double percent_true(const std::vector<char>& flags) {
  if (flags.empty()) return 0.0;
  const auto n = std::count(flags.begin(), flags.end(), char{1});
  return 100.0 * static_cast<double>(n) / static_cast<double>(flags.size());
}

}  // namespace

TeamBenchmarkResult run_team_benchmark(const CompiledMap& map, const search::PersonHmm& hmm,
                                       const TeamBenchmarkOptions& options, ProgressSink& progress) {
  if (options.robots < 2) throw std::invalid_argument("robots must be at least 2 for a team benchmark");
  if (options.runs < 1) throw std::invalid_argument("runs must be at least 1");
  if (options.threads < 1) throw std::invalid_argument("threads must be at least 1");
  if (options.methods.empty()) throw std::invalid_argument("no team methods to run");
  for (std::size_t i = 0; i < options.methods.size(); ++i) {
    if (std::find(options.methods.begin(), options.methods.begin() + static_cast<std::ptrdiff_t>(i),
                  options.methods[i]) != options.methods.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw std::invalid_argument(std::string("team method '") + search::to_string(options.methods[i]) +
                                  "' given twice");
    }
  }
  TeamBenchmarkResult result;
  result.options = options;
  const auto runs = static_cast<std::size_t>(options.runs);
  auto add = [&](std::string name, int robots) {
    TeamMethodEpisodes m;
    m.name = std::move(name);
    m.robots = robots;
    m.search_s.resize(runs);
    m.found.resize(runs);
    m.switched_to_greedy.resize(runs);
    m.robot_path_m.resize(runs);
    result.methods.push_back(std::move(m));
  };
  for (const search::TeamMethod m : options.methods) add(search::to_string(m), options.robots);
  if (options.one_robot_baseline) add(search::to_string(options.selector), 1);

  const std::size_t m = result.methods.size();
  SharedProgress shared(progress, "episodes", runs * m);
  shared.start();
  parallel_for_indexed(
      options.threads, runs * m,
      [&](std::size_t item) {
        const std::size_t k = item / m;
        const std::size_t method = item % m;
        const std::uint64_t seed = sim::episode_seed(options.seed, k);
        TeamMethodEpisodes& out = result.methods[method];
        if (method < options.methods.size()) {
          const search::TeamEpisodeResult e = search::run_team_episode(
              map, hmm, options.methods[method], options.selector, options.robots, seed, options.episode);
          out.search_s[k] = e.search_time_s;
          out.found[k] = e.found ? 1 : 0;
          out.switched_to_greedy[k] = e.switched_to_greedy ? 1 : 0;
          double path_m = 0.0;
          for (const double p : e.robot_path_m) path_m += p;
          out.robot_path_m[k] = path_m;
        } else {
          const search::EpisodeResult e = search::run_search_episode(map, hmm, options.selector, seed, options.episode);
          out.search_s[k] = e.search_time_s;
          out.found[k] = e.found ? 1 : 0;
          out.switched_to_greedy[k] = e.switched_to_greedy ? 1 : 0;
          out.robot_path_m[k] = e.robot_path_m;
        }
      },
      &shared);
  return result;
}

TeamBenchmarkSummary summarize(const TeamBenchmarkResult& result) {
  TeamBenchmarkSummary s;
  const TeamMethodEpisodes* baseline = nullptr;
  for (const TeamMethodEpisodes& m : result.methods) {
    if (m.robots == 1) baseline = &m;
  }
  for (const TeamMethodEpisodes& m : result.methods) {
    TeamMethodSummary ms;
    ms.name = m.name;
    ms.robots = m.robots;
    ms.search_s = foresight::summarize(m.search_s);
    ms.found_pct = percent_true(m.found);
    ms.switched_to_greedy_pct = percent_true(m.switched_to_greedy);
    ms.mean_robot_path_m = mean(m.robot_path_m);
    const auto at_start = std::count(m.search_s.begin(), m.search_s.end(), 0.0);
    ms.found_at_start_pct =
        m.search_s.empty() ? 0.0 : 100.0 * static_cast<double>(at_start) / static_cast<double>(m.search_s.size());
    if (baseline && ms.search_s.mean > 0.0) ms.speedup_vs_one_robot = mean(baseline->search_s) / ms.search_s.mean;
    s.methods.push_back(ms);
  }
  for (std::size_t i = 0; i < result.methods.size(); ++i) {
    for (std::size_t j = i + 1; j < result.methods.size(); ++j) {
      s.pairs.push_back(TeamPairTest{result.methods[i].name, result.methods[j].name,
                                     paired_t_test(result.methods[i].search_s, result.methods[j].search_s)});
    }
  }
  return s;
}

}  // namespace foresight

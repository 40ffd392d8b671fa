#pragma once
// Paired evaluation of the team search methods (docs/team-search.md): N
// episodes, each run once per team method with K robots and once with one
// robot (the robots' selector alone, run_search_episode), all with the
// episode seed sim::episode_seed(seed, k): the same person walk, obstacles
// and sensor noise, robot 0 starting where the one robot starts. Stored by
// (method, episode), summarised in episode order: bit-identical at any
// thread count (as find_benchmark.hpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "foresight/planning/evaluation/paired_statistics.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/progress.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/search/search_episode.hpp"
#include "foresight/runtime/search/team_session.hpp"

namespace foresight {

struct TeamBenchmarkOptions {
  int robots = 2;  // K >= 2
  search::SelectorKind selector = search::SelectorKind::kLimited;
  std::vector<search::TeamMethod> methods = search::all_team_methods();
  bool one_robot_baseline = true;  // also `selector` with one robot on the same episodes
  int runs = 100;
  std::uint64_t seed = 1;
  int threads = 1;
  search::EpisodeOptions episode;
};

// One method's episodes, index k = episode k.
struct TeamMethodEpisodes {
  std::string name;  // "coordinated", "shared", "independent"; the baseline: the selector's name
  int robots = 1;
  std::vector<double> search_s;  // censored at max_time_s when not found
  std::vector<char> found;
  std::vector<char> switched_to_greedy;
  std::vector<double> robot_path_m;  // summed over the robots
};

struct TeamBenchmarkResult {
  TeamBenchmarkOptions options;
  std::vector<TeamMethodEpisodes> methods;  // options.methods order, then the baseline
};

// Throws std::invalid_argument for robots < 2, runs < 1, threads < 1, no or
// repeated methods. Progress: stage "episodes".
TeamBenchmarkResult run_team_benchmark(const CompiledMap& map, const search::PersonHmm& hmm,
                                       const TeamBenchmarkOptions& options, ProgressSink& progress);

struct TeamMethodSummary {
  std::string name;
  int robots = 1;
  SampleSummary search_s;
  double found_pct = 0.0;
  double switched_to_greedy_pct = 0.0;
  double mean_robot_path_m = 0.0;  // all robots together, per episode
  // Episodes found at once (search time 0): the person starts outside robot
  // 0's first view only, so another robot may see them from its start.
  double found_at_start_pct = 0.0;
  // mean one-robot search time / this method's (when the baseline ran).
  std::optional<double> speedup_vs_one_robot;
};

struct TeamPairTest {
  std::string a, b;
  PairedTTest test;  // on search_s(a) - search_s(b), episode by episode
};

struct TeamBenchmarkSummary {
  std::vector<TeamMethodSummary> methods;  // in result order
  std::vector<TeamPairTest> pairs;         // every pair (i < j)
};

TeamBenchmarkSummary summarize(const TeamBenchmarkResult& result);

}  // namespace foresight

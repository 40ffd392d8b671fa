#pragma once
// Paired evaluation of the people-finding selectors (dissertation 6.5,
// docs/design.md "Evaluation protocol"): N episodes, each run once per method with
// the same episode seed sim::episode_seed(seed, k), so every method meets the
// same person trajectory, obstacles and sensor noise. Episodes are spread
// over worker threads but stored by (method, episode index), and every
// statistic is computed from them in episode order: the results are
// bit-identical at any thread count.
//
// Also the time-limit calibration of Table 4 (calibrate_time_limit): each
// method switches to greedy after a per-environment limit; this picks it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "foresight/planning/evaluation/paired_statistics.hpp"
#include "foresight/planning/evaluation/shard.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/progress.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/search/search_episode.hpp"
#include "foresight/runtime/search/search_selector.hpp"

namespace foresight {

// The four methods in the dissertation's order: greedy, one-step, limited, full.
std::vector<search::SelectorKind> all_find_methods();
// "greedy,one-step,limited,full" -> kinds, in the given order. Throws
// std::invalid_argument for an empty list, an unknown name or a repeated one.
std::vector<search::SelectorKind> parse_find_methods(const std::string& comma_separated);

struct FindBenchmarkOptions {
  std::vector<search::SelectorKind> methods = all_find_methods();
  int runs = 100;                     // N episodes, >= 1
  std::uint64_t seed = 1;             // episode k uses sim::episode_seed(seed, k)
  int threads = 1;                    // >= 1; the results do not depend on it
  search::EpisodeOptions episode;     // time limit (switch to greedy), max time, selector options
  std::optional<RunRange> run_range;  // a shard: only these episode indices (default: all runs)
};

struct MethodEpisodes {
  search::SelectorKind kind = search::SelectorKind::kGreedy;
  std::vector<search::EpisodeResult> episodes;  // index k = episode k (run_range.begin + k in a shard)
};

struct FindBenchmarkResult {
  FindBenchmarkOptions options;
  std::vector<MethodEpisodes> methods;  // in options.methods order
};

// Runs options.runs x options.methods.size() episodes with
// search::run_search_episode. Progress: stage "episodes", fraction of
// episodes done (reported from the worker threads, one call at a time).
// Throws std::invalid_argument for runs < 1, threads < 1, no methods, a
// repeated method or a run range outside the runs; rethrows the first
// exception of an episode.
FindBenchmarkResult run_find_benchmark(const CompiledMap& map, const search::PersonHmm& hmm,
                                       const FindBenchmarkOptions& options, ProgressSink& progress);

// Search times of one method in episode order (search_time_s; an episode in
// which the person was not found counts with its max_time_s, i.e. censored).
std::vector<double> search_times(const MethodEpisodes& method);

struct FindMethodSummary {
  search::SelectorKind kind = search::SelectorKind::kGreedy;
  SampleSummary search_s;                            // mean, median, 95 % CI over all episodes
  double mean_robot_path_m = 0.0;                    // metres driven per episode
  double mean_decision_us = 0.0;                     // wall time per selection over all episodes (machine dependent)
  double found_pct = 0.0;                            // episodes in which the person was found
  double switched_to_greedy_pct = 0.0;               // episodes that reached the time limit (Table 4)
  std::optional<RelativeMean> relative_to_greedy;    // when greedy was run
  std::optional<RelativeMean> relative_to_one_step;  // when one-step was run
};

struct FindPairTest {
  search::SelectorKind a = search::SelectorKind::kGreedy;
  search::SelectorKind b = search::SelectorKind::kGreedy;
  PairedTTest test;  // on search_time(a) - search_time(b), episode by episode
};

struct FindBenchmarkSummary {
  std::vector<FindMethodSummary> methods;  // in options.methods order
  std::vector<FindPairTest> pairs;         // every pair (i < j) in methods order
};

FindBenchmarkSummary summarize(const FindBenchmarkResult& result);

// ---------------------------------------------------------------- two scenarios, the same episodes
//
// find-bench --replay --against: the same methods on another scenario's map
// and model, on the same replayed episodes (run_find_benchmark with the same
// options on both). Per method: the other scenario's mean search time, the
// paired t-test of this scenario's times minus the other's, episode by
// episode, and the same test clustered by the recorded walk each episode
// started on (this scenario's episode; the other's may start on another walk
// when the first draw was in its robot's first view), since episodes
// replaying one walk are not independent (docs/habits.md, "Statistics").
struct FindAgainstMethod {
  search::SelectorKind kind = search::SelectorKind::kGreedy;
  double other_mean_search_s = 0.0;    // mean search time on the other scenario
  PairedTTest test;                    // mine - theirs, episode by episode
  ClusteredPairedTTest by_start_walk;  // the same, clustered by replay_start_walk of mine
  int episodes_other_start_walk = 0;   // episodes whose person started on another walk in theirs
};

struct FindComparison {
  std::vector<FindAgainstMethod> methods;  // in mine.methods order
};

// Throws std::invalid_argument when the two results differ in their methods
// (kinds and order) or in the number of episodes of a method.
FindComparison compare_find_benchmarks(const FindBenchmarkResult& mine, const FindBenchmarkResult& theirs);

// ---------------------------------------------------------------- calibration
//
// For every candidate limit L (in the given order) the same M episodes
// (seeds sim::episode_seed(seed, k), k < M) are run for every method with
// switch_to_greedy_after_s = L. The objective of L is the mean search time
// over the episodes of the HMM-based methods (limited and full, whichever
// are among `methods`; all methods if neither is), i.e. the average of
// their per-method means, all methods having M episodes. The chosen limit is
// the candidate with the smallest objective; ties go to the smaller limit.
// Deterministic: no dependence on thread count or candidate order.
// Use a seed different from the evaluation's so that the limit is not fitted
// to the very episodes it is then evaluated on.
struct CalibrationOptions {
  std::vector<double> candidates_s = {30, 60, 90, 120, 180, 240, 300, 420, 600};
  std::vector<search::SelectorKind> methods = {search::SelectorKind::kOneStep, search::SelectorKind::kLimited,
                                               search::SelectorKind::kFull};
  int runs = 200;  // M episodes per method and candidate, >= 1
  std::uint64_t seed = 2;
  int threads = 1;
  search::EpisodeOptions episode;  // switch_to_greedy_after_s is overwritten per candidate
};

struct CalibrationMethodRow {
  search::SelectorKind kind = search::SelectorKind::kGreedy;
  double mean_search_s = 0.0;
  double switched_to_greedy_pct = 0.0;
};

struct CalibrationRow {
  double limit_s = 0.0;
  double objective_s = 0.0;                   // mean search time of the HMM methods
  std::vector<CalibrationMethodRow> methods;  // in options.methods order
};

struct CalibrationResult {
  double chosen_limit_s = 0.0;
  std::vector<search::SelectorKind> objective_methods;  // the methods averaged in objective_s
  std::vector<CalibrationRow> rows;                     // candidates in the given order
};

// Throws std::invalid_argument for no candidates, a non-positive or
// non-finite candidate, or the errors run_find_benchmark throws. Progress:
// stage "calibration", fraction of all episodes done.
CalibrationResult calibrate_time_limit(const CompiledMap& map, const search::PersonHmm& hmm,
                                       const CalibrationOptions& options, ProgressSink& progress);

}  // namespace foresight

#pragma once
// Paired evaluation of the following policies (dissertation 5.5.2, Tables 2
// and 3): run k uses test trajectory k mod T and seed episode_seed(seed, k)
// for every method, so all methods meet the same person walk, the same
// sensor noise and the same particle-filter streams. Runs are spread over
// threads and stored by index: the results are bit-identical at any thread
// count.
//
// Measures, per method:
// * failed_runs_pct: runs in which the robot did not meet the person at the
//   final destination within max_steps, with a Wilson 95 % interval;
// * mean_path_m: metres driven, over the method's successful runs;
// * path_reduction_vs_direct_pct = 100 (1 - mean(a) / mean(direct)) over the
//   runs both the method and direct following succeeded in (a paired
//   sample; positive = shorter than direct following), with the two-tailed
//   paired z-test (the dissertation's test) and paired t-test on those pairs;
// * overrides_pct: the share of decisions in which the learned values
//   changed the choice of the policy's rule (FollowPolicy::choose; 0 for
//   the rules themselves);
// * what users of following benchmarks expect: the share of steps with the
//   person in view, the longest time unseen, the mean time from losing the
//   person to seeing them again, the mean robot-person distance, and the
//   share of runs in which the robot stood still for more than 20 s with the
//   person unseen and its belief unchanged (stuck runs).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "foresight/planning/evaluation/paired_statistics.hpp"
#include "foresight/planning/evaluation/shard.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/progress.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/follow/follow_policy.hpp"
#include "foresight/runtime/follow/follow_simulation.hpp"
#include "foresight/runtime/follow/person_trajectory.hpp"

namespace foresight {

struct FollowBenchmarkOptions {
  std::vector<follow::FollowMethod> methods = follow::all_follow_methods();
  int runs = 420;  // >= 1; run k uses test trajectory k mod T
  std::uint64_t seed = 1;
  int threads = 1;                             // >= 1; the results do not depend on it
  follow::FollowSimulationOptions simulation;  // 1000 particles, i = 3, 100 steps
  std::optional<RunRange> run_range;           // a shard: only these runs (default: all)
};

struct FollowRun {
  std::int32_t trajectory = 0;  // index into the test trajectories
  std::int32_t route = -1;      // that trajectory's route
  bool met = false;
  double robot_path_m = 0.0;
  std::int64_t steps = 0;
  int observations = 0;
  follow::FollowRunMetrics metrics;
};

// A run is stuck when the robot stood still for more than this with the
// person unseen and its belief unchanged.
constexpr double kFollowStuckSeconds = 20.0;

struct FollowMethodRuns {
  follow::FollowMethod method = follow::FollowMethod::kDirect;
  std::vector<FollowRun> runs;  // index k = run k (run_range.begin + k in a shard)
};

struct FollowBenchmarkResult {
  FollowBenchmarkOptions options;
  double step_s = 0.0;                    // the map's step
  std::string variant;                    // the learned policy's variant (when run)
  std::vector<FollowMethodRuns> methods;  // in options.methods order
};

// `tables` is required when kLearned is among the methods: a table named by
// each test trajectory's start destination (std::invalid_argument otherwise,
// as for no test trajectory, runs < 1, threads < 1, repeated methods).
// Progress: stage "episodes".
FollowBenchmarkResult run_follow_benchmark(const CompiledMap& map, const std::vector<follow::PersonTrajectory>& test,
                                           const QTableFile* tables, const FollowBenchmarkOptions& options,
                                           ProgressSink& progress);

struct FollowRouteSummary {
  std::int32_t route = -1;
  int runs = 0;
  double failed_runs_pct = 0.0;
  double mean_path_m = 0.0;  // successful runs (NaN if none)
  // Against direct following on this route's runs both succeeded in (absent
  // for direct itself, when it was not run, or without such runs).
  std::optional<double> path_reduction_vs_direct_pct;
  std::size_t paired_runs = 0;
};

struct FollowMethodSummary {
  follow::FollowMethod method = follow::FollowMethod::kDirect;
  int runs = 0;
  double failed_runs_pct = 0.0;
  double failed_ci95_low_pct = 0.0;  // Wilson score interval of the failure rate
  double failed_ci95_high_pct = 0.0;
  std::vector<std::size_t> failed_runs;  // indices of the runs that did not meet the person
  double visible_pct = 0.0;              // of all steps of all runs, the person in view
  double longest_unseen_s = 0.0;         // per run, averaged
  double longest_unseen_max_s = 0.0;     // over all runs
  double reacquire_s = 0.0;              // mean time from losing the person to seeing them again (NaN if never)
  double mean_distance_m = 0.0;          // robot-person distance over all steps
  double stuck_runs_pct = 0.0;           // runs with a stuck stretch (kFollowStuckSeconds)
  double overrides_pct = 0.0;            // decisions in which learned values changed the rule's choice
  double mean_path_m = 0.0;              // over the method's successful runs (NaN if none)
  double mean_steps = 0.0;               // time to meet, successful runs, in steps
  double mean_observations = 0.0;        // observation actions per run
  // Against direct following (absent for direct itself or when it was not run):
  std::optional<double> path_reduction_vs_direct_pct;
  std::size_t paired_runs = 0;        // runs both succeeded in
  std::optional<PairedZTest> z_test;  // on path(method) - path(direct)
  std::optional<PairedTTest> t_test;
  std::vector<FollowRouteSummary> routes;  // by route, ascending
};

std::vector<FollowMethodSummary> summarize_follow_benchmark(const FollowBenchmarkResult& result);

}  // namespace foresight

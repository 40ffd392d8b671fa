#pragma once
// The chapter-4 evaluation (dissertation 4.4.4, 4.4.5, Table 1): paired
// runs of the learned policy against direct following (distance) and
// wait-and-observe-first (completion time) on a test set of person
// trajectories.
//
// Run r of test trajectory k: the robot starts on a cell within 0.6 m of the
// person's start, drawn from Rng(seed).split(set).split(k).split(r).split(0),
// the same for every method; the learned policies draw their ε = 0.05
// exploration from ...split(1) (both learned variants the same stream). A
// run is complete at the first step at which the person has arrived and the
// robot is closer than 1.2 m to the destination; it is aborted 25 steps
// after the person's arrival (4.4.3). Methods:
//   learned                 Q-table only, as in Table 1;
//   learned + shortest path the same, but once the person has arrived the
//                           robot drives the shortest path to the destination
//                           (the variant 4.4.5 suggests);
//   direct following        one step along the shortest path to the person's
//                           current cell every step;
//   wait-and-observe-first  stays until the person has arrived, then drives
//                           the shortest path to the destination.
// Runs in which a learned variant is aborted are its "local minima"; they are
// left out of that variant's comparison, as in 4.4.5 (and so are runs in
// which a baseline is aborted, which the summary counts).
//
// Gains are 100 (1 - mean(learned) / mean(baseline)) over the evaluated
// runs; p-values from two-tailed paired t-tests (paired_statistics.hpp).
// Every run has its own stream and its own result slot, so the result does
// not depend on the thread count.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "foresight/planning/evaluation/shard.hpp"
#include "foresight/planning/learning/known_learning.hpp"
#include "foresight/planning/learning/known_prediction.hpp"
#include "foresight/runtime/core/progress.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/known/following_policy.hpp"

namespace foresight {

enum class KnownMethod { kLearned, kLearnedThenShortest, kDirect, kWaitObserve };
constexpr int kKnownMethodCount = 4;
const char* to_string(KnownMethod m);

struct KnownRunOutcome {
  bool completed = false;
  int steps = 0;            // completion time in steps (or steps until the abort)
  double distance_m = 0.0;  // robot path length
};

struct KnownBenchOptions {
  int runs_per_trajectory = 250;
  std::uint64_t seed = 1;
  int threads = 1;
  double execution_epsilon = 0.05;  // 4.4.3
  int patience_steps = 25;          // abort this many steps after the person's arrival
  KnownTaskOptions task;
};

// One trajectory's robot cells, step by step (for pictures).
struct KnownRunTrace {
  KnownRunOutcome outcome;
  std::vector<int> robot_cells;  // robot_cells[t] at step t, from 0
};

// The Q-tables by start location (tables[i].start); the policy for a run is
// the table of the trajectory's start.
struct KnownPolicies {
  const KnownWorld* world = nullptr;
  // By location index; empty where no table was learned. The tables and the
  // world must outlive this.
  std::vector<std::optional<known::FollowingPolicy>> by_location;

  static KnownPolicies make(const KnownWorld& world, const std::vector<KnownTable>& tables);
};

// One run of one method; `robot_start` and `rng` as described above.
KnownRunTrace run_known_method(const KnownPolicies& policies, const PersonTimeline& person, KnownMethod method,
                               int robot_start, sim::Rng policy_rng, const KnownBenchOptions& options);

struct KnownVariantSummary {
  int evaluated_runs = 0;
  double local_minima_pct = 0.0;
  double mean_distance_m = 0.0, mean_direct_distance_m = 0.0, distance_gain_pct = 0.0, p_distance = 1.0;
  double mean_time_steps = 0.0, mean_wait_time_steps = 0.0, time_gain_pct = 0.0, p_time = 1.0;
  // The bound of any method on the same runs: the robot's shortest path
  // from its start to the nearest cell within the success radius of the
  // person's destination (a robot that knew the destination from step 0).
  double mean_oracle_distance_m = 0.0, oracle_distance_gain_pct = 0.0;
};

struct KnownSetResult {
  std::string name;
  int trajectories = 0;
  int runs = 0;
  int baseline_aborted_runs = 0;              // direct or wait-and-observe aborted (left out of both comparisons)
  KnownVariantSummary learned;                // Table 1
  KnownVariantSummary learned_then_shortest;  // the suggested variant
  // outcomes[(k * runs_per_trajectory + r) * kKnownMethodCount + method]
  std::vector<KnownRunOutcome> outcomes;
  std::vector<int> robot_starts;          // per run
  std::vector<double> oracle_distance_m;  // per run, see KnownVariantSummary
};

// Runs every method on every run of every trajectory of the set. `set_id`
// separates the streams of different sets (0 basic, 1 with cycles).
// `range`: only these runs of the set (a shard, docs/cluster.md); the others
// keep default outcomes and the summaries are left unset (summarize_known_set
// over the merged runs gives them). Empty: every run, summarised.
KnownSetResult run_known_set(const KnownPolicies& policies, const std::vector<PersonTimeline>& trajectories,
                             const std::string& name, std::uint64_t set_id, const KnownBenchOptions& options,
                             ProgressSink& progress, const std::optional<RunRange>& range = std::nullopt);

// baseline_aborted_runs, learned and learned_then_shortest from the set's
// outcomes, oracle distances and run count (what run_known_set does after
// its runs; `foresight merge` calls it on the runs of every shard).
void summarize_known_set(KnownSetResult& set);

// ---- the whole Table-1 pipeline of one environment -------------------------

struct KnownBenchConfig {
  KnownBenchOptions bench;  // seed and threads for everything below
  // Shard K of N of the test runs, numbered over the sets in order (basic's
  // runs, then with_cycles'): each shard still generates the trajectories and
  // trains every table (the same, from the seed), then runs only its block.
  std::optional<ShardSpec> shard;
  KnownTrajectoryOptions trajectories;
  KnownPredictorOptions predictor;
  KnownLearningOptions learning;
};

struct KnownBenchReport {
  KnownWorld world;
  KnownTrajectorySets trajectories;
  KnownPredictor predictor;
  std::vector<KnownTable> tables;  // one per start location
  // Test sets: "basic", and "with_cycles" (basic + detours) when detours were generated.
  std::vector<std::vector<PersonTimeline>> set_timelines;
  std::vector<KnownSetResult> sets;
  int total_runs = 0;  // of every set
  RunRange run_range;  // the runs evaluated: all, or the shard's block
};

// The test runs of each set (trajectories × runs per trajectory), in set order.
std::vector<int> known_set_runs(const KnownBenchReport& report, const KnownBenchOptions& options);

// Generates the trajectories (seed derive_seed(seed, 1)), trains the
// predictor and one Q-table per start location (derive_seed(seed, 2)), and
// evaluates every test set (derive_seed(seed, 3)). Progress stages "train",
// "basic", "with_cycles". Throws std::invalid_argument for a bad environment
// or options.
KnownBenchReport run_known_benchmark(const KnownEnvironmentSpec& spec, const KnownBenchConfig& config,
                                     ProgressSink& progress);

// ---- what known-bench reports beside the test sets --------------------------

// The test trajectories' shape: their mean length, the mean of each one's
// largest distance from the straight segment start -> destination (how far a
// path strays sideways, to compare with the 0.6 m grid), and the share of
// their segments drawn from the widened interval (in percent; 0 without
// segments). Means are 0 for no trajectories.
struct KnownTestPathSummary {
  double mean_length_m = 0.0;
  double mean_max_offset_m = 0.0;
  double widened_segments_pct = 0.0;
};
KnownTestPathSummary summarize_test_paths(const std::vector<KnownTrajectory>& paths);

// The share of a Q-table's learning episodes that reached a terminal state,
// among the last min(last, n) of its n episodes, in percent (NaN for n = 0).
double successful_episodes_pct(const KnownTable& table, std::size_t last = 1000);

// The policy stream of run r of trajectory k in set `set_id`.
sim::Rng known_policy_rng(std::uint64_t seed, std::uint64_t set_id, int trajectory, int run);

}  // namespace foresight

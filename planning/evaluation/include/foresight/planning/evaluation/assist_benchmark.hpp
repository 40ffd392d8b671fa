#pragma once
// Paired evaluation of find -> follow -> find again (docs/assist.md): run k
// uses seed episode_seed(seed, k) for every method, so all methods meet the
// same person, obstacles and sensor noise; runs are spread over threads and
// stored by index, so the results are bit-identical at any thread count.
//
// Per method (docs/assist.md, "Measures"):
// * with_person_pct: steps with the person detected, per run, averaged;
// * first_found_s: time to the first detection (the run's length when never);
// * refind_s: per loss, the time from the loss to the next detection (a loss
//   open at the end counts until the end); mean and median over all losses,
//   and per run the mean for the paired test;
// * losses_per_hour: losses over the simulated hours;
// * met_at_destination_pct: the person's arrivals at a destination where the
//   robot stood within 2 m with a free line of sight within 30 s.
// Each pair of methods gets paired t-tests on the per-run values (refind_s
// over the runs in which both lost the person at least once).
#include <cstdint>
#include <optional>
#include <vector>

#include "foresight/planning/evaluation/paired_statistics.hpp"
#include "foresight/planning/evaluation/shard.hpp"
#include "foresight/runtime/assist/assist_simulation.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/progress.hpp"
#include "foresight/runtime/core/q_table.hpp"

namespace foresight {

// handoff, restart, rotate: assist-bench's default methods. (Out of line: GCC
// 12 warns of a maybe-uninitialized memmove when the list is inlined.)
std::vector<assist::AssistMethod> all_assist_methods();

struct AssistBenchmarkOptions {
  std::vector<assist::AssistMethod> methods = all_assist_methods();
  int runs = 100;  // >= 1
  std::uint64_t seed = 1;
  int threads = 1;                       // >= 1; the results do not depend on it
  assist::AssistSessionOptions session;  // the method is set per method
  assist::AssistEpisodeOptions episode;  // 20 minutes, 2 m, 30 s
  std::optional<RunRange> run_range;     // a shard: only these runs (default: all)
};

struct AssistRun {
  bool found = false;
  double first_found_s = 0.0;
  double with_person_pct = 0.0;
  int losses = 0;
  std::vector<double> refind_s;
  int censored_refinds = 0;
  int arrivals = 0;
  int met_arrivals = 0;
  double duration_s = 0.0;
};

struct AssistMethodRuns {
  assist::AssistMethod method = assist::AssistMethod::kHandoff;
  std::vector<AssistRun> runs;  // index k = run k (run_range.begin + k in a shard)
};

struct AssistBenchmarkResult {
  AssistBenchmarkOptions options;
  double step_s = 0.0;
  std::vector<AssistMethodRuns> methods;  // in options.methods order
};

// `map` as the robot has it (keep_visiting() is applied inside). Throws
// std::invalid_argument for runs < 1, threads < 1, no or repeated methods,
// and tables that do not fit the map. Progress: stage "runs".
AssistBenchmarkResult run_assist_benchmark(const CompiledMap& map, const QTableFile& tables,
                                           const AssistBenchmarkOptions& options, ProgressSink& progress);

// Run `run` of `method` once more with every step recorded: the same run
// run_assist_benchmark measured (same map copy, seed and options).
assist::AssistEpisodeResult record_assist_run(const CompiledMap& map, const QTableFile& tables,
                                              const AssistBenchmarkOptions& options, assist::AssistMethod method,
                                              std::size_t run);

struct AssistMethodSummary {
  assist::AssistMethod method = assist::AssistMethod::kHandoff;
  int runs = 0;
  double found_pct = 0.0;
  SampleSummary with_person_pct;  // per run
  SampleSummary first_found_s;    // per run
  std::size_t losses = 0;
  double losses_per_hour = 0.0;
  SampleSummary refind_s;  // per loss
  std::size_t censored_refinds = 0;
  std::size_t arrivals = 0;
  double met_at_destination_pct = 0.0;  // of all arrivals (NaN without any)
};

struct AssistPairSummary {
  assist::AssistMethod a = assist::AssistMethod::kHandoff;
  assist::AssistMethod b = assist::AssistMethod::kRestart;
  PairedTTest with_person_pct;  // a - b per run
  PairedTTest first_found_s;
  PairedTTest refind_s;                // per-run means, runs where both lost the person
  PairedTTest met_at_destination_pct;  // per run, runs where both saw an arrival
  double refind_ratio = 0.0;           // mean refind_s(a) / mean refind_s(b) on those runs (NaN if none)
};

std::vector<AssistMethodSummary> summarize_assist_methods(const AssistBenchmarkResult& result);
// Every pair (i < j) of options.methods.
std::vector<AssistPairSummary> summarize_assist_pairs(const AssistBenchmarkResult& result);

}  // namespace foresight

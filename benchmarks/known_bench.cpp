// Chapter-4 benchmarks (Google Benchmark): the speed targets for
// following with known poses.
//
//   BM_KnownTraining/known_a  12000 SARSA(λ) episodes of the known_a Q-table
//       (train_known_tables, one thread; trajectories and predictor prepared
//       outside the timed loop). Target: < 10 s on one core.
//   BM_KnownTable1  the full Table-1 run as `foresight known-bench` does it
//       on known_a and known_b: trajectories, predictor, one Q-table per
//       start location (12000 episodes each), 250 runs per test trajectory
//       for all four methods, 2 threads. Target: < 60 s on 2 cores.
//
// Targets are the `target_s` counter, reported, never asserted
// (scripts/run-benchmarks.sh writes docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include "bench_context.hpp"

#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "foresight/planning/evaluation/known_benchmark.hpp"
#include "foresight/runtime/core/progress.hpp"
#include "known_spec.hpp"

namespace foresight {
namespace {

const std::string kSourceDir = FORESIGHT_SOURCE_DIR;
constexpr double kTrainingTarget_s = 10.0;
constexpr double kTable1Target_s = 60.0;
constexpr int kEpisodes = 12000;
constexpr int kRunsPerTrajectory = 250;
constexpr int kTable1Threads = 2;
constexpr std::uint64_t kSeed = 1;

KnownBenchConfig table1_config(const KnownEnvironmentSpec& spec, int threads) {
  KnownBenchConfig c;
  c.bench.runs_per_trajectory = kRunsPerTrajectory;
  c.bench.seed = kSeed;
  c.bench.threads = threads;
  c.learning.sarsa.max_episodes = kEpisodes;
  c.learning.sarsa.epsilon_schedule = {{0, 0.4}, {kEpisodes / 2, 0.2}};
  const bool fixed = !spec.fixed_start.empty();
  c.trajectories.training_per_class = fixed ? 20 : 15;
  c.trajectories.with_cycles = fixed;
  return c;
}

void BM_KnownTraining(benchmark::State& state) {
  try {
    const KnownEnvironmentSpec spec = load_known_spec(kSourceDir + "/data/known_a", std::nullopt);
    const KnownBenchConfig c = table1_config(spec, 1);
    const KnownWorld world = build_known_world(spec);
    const KnownTrajectorySets sets = generate_known_trajectories(world, c.trajectories, sim::derive_seed(kSeed, 1));
    const KnownPredictor predictor = train_known_predictor(world, sets.training, c.predictor);
    NullProgress silent;
    int steps = 0;
    for (auto _ : state) {
      const std::vector<KnownTable> tables =
          train_known_tables(world, predictor, sets.training, c.learning, sim::derive_seed(kSeed, 2), 1, silent);
      steps = 0;
      for (const SarsaEpisodeStats& e : tables.front().result.curve) steps += e.steps;
      benchmark::DoNotOptimize(tables.data());
    }
    state.counters["episodes"] = kEpisodes;
    state.counters["steps"] = steps;
    state.counters["target_s"] = kTrainingTarget_s;
    state.SetLabel("12000 SARSA(lambda) episodes on known_a's relative states, one thread");
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
  }
}

void BM_KnownTable1(benchmark::State& state) {
  try {
    std::vector<KnownEnvironmentSpec> specs;
    for (const char* env : {"known_a", "known_b"})
      specs.push_back(load_known_spec(kSourceDir + "/data/" + env, std::nullopt));
    NullProgress silent;
    int runs = 0;
    for (auto _ : state) {
      runs = 0;
      for (const KnownEnvironmentSpec& spec : specs) {
        const KnownBenchReport r = run_known_benchmark(spec, table1_config(spec, kTable1Threads), silent);
        for (const KnownSetResult& s : r.sets) runs += s.runs;
        benchmark::DoNotOptimize(r.sets.data());
      }
    }
    state.counters["runs"] = runs;
    state.counters["threads"] = kTable1Threads;
    state.counters["target_s"] = kTable1Target_s;
    state.SetLabel("the whole Table 1 run (both maps, 250 runs per test trajectory, training included), 2 threads");
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
  }
}

}  // namespace
}  // namespace foresight

BENCHMARK(foresight::BM_KnownTraining)->Name("BM_KnownTraining/known_a")->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(foresight::BM_KnownTable1)->Name("BM_KnownTable1")->Unit(benchmark::kSecond)->UseRealTime();

int main(int argc, char** argv) { return foresight::bench::benchmark_main(argc, argv); }

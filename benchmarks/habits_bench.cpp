// Speed of learning habits (docs/habits.md; issue target, reported in
// docs/benchmarks.md by scripts/run-benchmarks.sh, never asserted):
// `foresight learn-habits` on the shipped THÖR recording (data/thor_lab:
// compile the map, read 2180 rows, learn, write the scenario): < 5 s.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <filesystem>
#include <sstream>
#include <string>

#include "bench_context.hpp"
#include "commands.hpp"

namespace foresight {
namespace {

const std::string kLab = std::string(FORESIGHT_SOURCE_DIR) + "/data/thor_lab";

void BM_LearnHabitsThor(benchmark::State& state) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("foresight-habits-bench-" + std::to_string(::getpid()) + ".yaml");
  for (auto _ : state) {
    std::ostringstream sink, err;
    const int code =
        cli::run_learn_habits({kLab + "/scenario.yaml", kLab + "/recording.csv", "-o", out.string(), "-q"}, sink, err);
    if (code != 0) {
      state.SkipWithError(err.str().c_str());
      break;
    }
  }
  std::filesystem::remove(out);
  state.counters["target_s"] = 5.0;
  state.SetLabel(
      "foresight learn-habits data/thor_lab/scenario.yaml data/thor_lab/recording.csv: compile, read "
      "2180 rows, learn, write the scenario");
}

BENCHMARK(BM_LearnHabitsThor)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace foresight

int main(int argc, char** argv) { return foresight::bench::benchmark_main(argc, argv); }

// Speed of learning habits (docs/habits.md; issue targets, reported in
// docs/benchmarks.md by scripts/run-benchmarks.sh, never asserted):
// * `foresight learn-habits` on the shipped THÖR recording (data/thor_lab:
//   compile the map, read 2180 rows, learn, write the scenario): < 5 s.
// * the same on a recording the size of 10 hours watched from above, about
//   1,300 tracks: simulated walks of the THÖR lab's hand-written scenario,
//   sampled at 2.5 Hz (`foresight simulate-walks`, made once before timing),
//   1,300 walkers waiting and walking one leg each (about 1.4e5 samples), or
//   five legs each (about 8e5 samples): < 10 s.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "bench_context.hpp"
#include "commands.hpp"

namespace foresight {
namespace {

const std::string kLab = std::string(FORESIGHT_SOURCE_DIR) + "/data/thor_lab";

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("foresight-habits-bench-" + std::to_string(::getpid()) + "-" + name);
}

// learn-habits SCENARIO CSV -o OUT -q, timed; SkipWithError on failure.
void time_learning(benchmark::State& state, const std::string& scenario, const std::string& csv) {
  const std::filesystem::path out = scratch("learned.yaml");
  for (auto _ : state) {
    std::ostringstream sink, err;
    const int code = cli::run_learn_habits({scenario, csv, "-o", out.string(), "-q"}, sink, err);
    if (code != 0) {
      state.SkipWithError(err.str().c_str());
      break;
    }
  }
  std::filesystem::remove(out);
}

void BM_LearnHabitsThor(benchmark::State& state) {
  time_learning(state, kLab + "/scenario.yaml", kLab + "/recording.csv");
  state.counters["target_s"] = 5.0;
  state.SetLabel(
      "foresight learn-habits data/thor_lab/scenario.yaml data/thor_lab/recording.csv: compile, read "
      "2180 rows, learn, write the scenario");
}

// The THÖR lab's scenario sampled at 2.5 Hz (robot speed 3.75 m/s: dt = 1.5 m / 3.75 m/s = 0.4 s).
std::string lab_at_two_and_a_half_hertz() {
  const std::filesystem::path p = scratch("lab.yaml");
  std::ifstream in(kLab + "/scenario.yaml");
  std::ostringstream text;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("map:", 0) == 0) line = "map: " + kLab + "/map.yaml";
    if (line.rfind("robot:", 0) == 0) line = "robot:  {radius_m: 0.3, speed_mps: 3.75}";
    text << line << "\n";
  }
  std::ofstream(p) << text.str();
  return p.string();
}

void BM_LearnHabitsTenHours(benchmark::State& state) {
  const int legs = static_cast<int>(state.range(0));
  const std::string scenario = lab_at_two_and_a_half_hertz();
  const std::filesystem::path csv = scratch("walks-" + std::to_string(legs) + ".csv");
  std::ostringstream summary, err;
  if (cli::run_simulate_walks({scenario, "-o", csv.string(), "--people", "1300", "--visits", std::to_string(legs),
                               "--seed", "3", "--json", "-q"},
                              summary, err) != 0) {
    state.SkipWithError(err.str().c_str());
    return;
  }
  time_learning(state, scenario, csv.string());
  std::size_t rows = 0;
  std::ifstream lines(csv);
  for (std::string line; std::getline(lines, line);) ++rows;
  std::filesystem::remove(csv);
  std::filesystem::remove(scenario);
  state.counters["target_s"] = 10.0;
  state.counters["samples"] = static_cast<double>(rows - 1);
  state.SetLabel("foresight learn-habits on 1300 simulated tracks of the THÖR lab at 2.5 Hz, " + std::to_string(legs) +
                 (legs == 1 ? " leg" : " legs") + " each, " + std::to_string(rows - 1) +
                 " samples: compile, read, learn, write the scenario");
}

BENCHMARK(BM_LearnHabitsThor)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LearnHabitsTenHours)->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace foresight

int main(int argc, char** argv) { return foresight::bench::benchmark_main(argc, argv); }

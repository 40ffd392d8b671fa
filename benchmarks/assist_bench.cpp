// Speed of find, follow, find again (docs/assist.md; issue targets, reported
// in docs/benchmarks.md by scripts/run-benchmarks.sh, never asserted):
// * one AssistSession::step on find1 in a simulated run (search with the full
//   selector, following with 1000 particles, re-finding): < 1 ms;
// * a step that hands the belief over (search -> follow or follow -> re-find): < 1 ms;
// * 1000 runs of 20 minutes x 3 methods on find1 on 2 threads: < 2 min.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <string>

#include "bench_context.hpp"
#include "foresight/planning/evaluation/assist_benchmark.hpp"
#include "foresight/planning/learning/follow_training.hpp"
#include "foresight/planning/learning/follow_trajectories.hpp"
#include "foresight/preprocess/compile_map.hpp"
#include "foresight/runtime/assist/assist_session.hpp"
#include "foresight/runtime/assist/assist_simulation.hpp"
#include "foresight/runtime/search/search_episode.hpp"
#include "foresight/runtime/sim/world.hpp"

namespace foresight {
namespace {

const std::string kScenario = std::string(FORESIGHT_SOURCE_DIR) + "/data/find1/scenario.yaml";

struct AssistData {
  CompiledMap map;
  std::shared_ptr<const QTableFile> tables;
};

// find1 compiled, and Q-tables from a short training (500 episodes per
// table, 200 particles: the decisions' cost does not depend on how well
// the tables were learned; how often the person is lost does, a little).
const AssistData& data() {
  static const AssistData d = [] {
    NullProgress quiet;
    AssistData out;
    out.map = assist::keep_visiting(compile_file(kScenario, CompileOptions{}, quiet));
    FollowTrajectoryOptions walks;
    const auto trajectories = generate_follow_trajectories(out.map, walks);
    FollowTrainingOptions training;
    training.sarsa.max_episodes = 500;
    training.threads = 2;
    out.tables = std::make_shared<const QTableFile>(train_follow_policies(out.map, trajectories, training, quiet).file);
    return out;
  }();
  return d;
}

// A simulated run driven step by step; `on_step` sees each step's time and
// whether it changed the mode.
class Run {
 public:
  explicit Run(std::uint64_t seed)
      : d_(data()),
        hmm_(search::PersonHmm::build(d_.map, d_.map.person, assist::HandoffOptions{}.speed_classes)),
        session_(assist::AssistSession::create(d_.map, d_.tables, hmm_, assist::AssistSessionOptions{})),
        world_(d_.map, d_.map.person, seed, search::episode_world_options(d_.map, hmm_, seed)),
        pose_(search::episode_robot_start(d_.map, seed)) {}

  // One step; returns its decision time in seconds and whether the mode changed.
  double step(bool* changed) {
    const sim::ViewMode view = rotating_ ? sim::ViewMode::kFullRotation : sim::ViewMode::kCone;
    Observation o;
    o.pose = pose_;
    o.elapsed_s = world_.time_s();
    o.rotated_last_step = rotating_;
    if (world_.sees_person(pose_, view)) o.person = world_.person().position();
    o.observed_nodes = world_.nodes_in_view(pose_, view);
    const std::size_t before = session_.mode_changes().size();
    const auto t0 = std::chrono::steady_clock::now();
    const Decision d = session_.step(o);
    const auto t1 = std::chrono::steady_clock::now();
    *changed = session_.mode_changes().size() != before;
    rotating_ = d.kind == DecisionKind::kObserve;
    if (d.kind == DecisionKind::kMove)
      pose_ = search::drive_toward(pose_, d, d_.map.parameters.robot.speed_mps * session_.step_seconds());
    world_.step();
    return std::chrono::duration<double>(t1 - t0).count();
  }
  double time_s() const { return world_.time_s(); }

 private:
  const AssistData& d_;
  search::PersonHmm hmm_;
  assist::AssistSession session_;
  sim::World world_;
  RobotPose pose_;
  bool rotating_ = false;
};

void BM_AssistStepFind1(benchmark::State& state) {
  std::uint64_t seed = 1;
  auto run = std::make_unique<Run>(seed);
  for (auto _ : state) {
    if (run->time_s() >= 1200.0) {
      state.PauseTiming();
      run = std::make_unique<Run>(++seed);
      state.ResumeTiming();
    }
    bool changed = false;
    benchmark::DoNotOptimize(run->step(&changed));
  }
  state.counters["target_s"] = 1e-3;
  state.SetLabel(
      "AssistSession::step on find1, handoff method, full selector, 1000 particles: one step of "
      "simulated 20-minute runs (sensing and the world's step included)");
}

void BM_AssistHandoffStepFind1(benchmark::State& state) {
  std::uint64_t seed = 1;
  auto run = std::make_unique<Run>(seed);
  for (auto _ : state) {
    double seconds = 0.0;
    for (bool changed = false; !changed;) {
      if (run->time_s() >= 1200.0) run = std::make_unique<Run>(++seed);
      seconds = run->step(&changed);
    }
    state.SetIterationTime(seconds);
  }
  state.counters["target_s"] = 1e-3;
  state.SetLabel(
      "AssistSession::step on find1 in the steps that hand the belief over (search -> follow: "
      "leg hypotheses and a new filter; follow -> re-find: the filter's belief and a new search)");
}

void BM_AssistBench1000RunsFind1(benchmark::State& state) {
  const AssistData& d = data();
  AssistBenchmarkOptions options;
  options.runs = 1000;
  options.threads = 2;
  NullProgress quiet;
  for (auto _ : state) {
    const AssistBenchmarkResult r = run_assist_benchmark(d.map, *d.tables, options, quiet);
    benchmark::DoNotOptimize(r.methods.size());
  }
  state.counters["target_s"] = 120.0;
  state.counters["runs"] = options.runs;
  state.SetLabel(
      "run_assist_benchmark on find1: 1000 paired runs of 20 simulated minutes x 3 methods "
      "(handoff, restart, rotate), full selector, 1000 particles, 2 threads");
}

BENCHMARK(BM_AssistStepFind1)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_AssistHandoffStepFind1)->Unit(benchmark::kMicrosecond)->UseManualTime();
BENCHMARK(BM_AssistBench1000RunsFind1)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1)->Repetitions(1);

}  // namespace
}  // namespace foresight

int main(int argc, char** argv) { return foresight::bench::benchmark_main(argc, argv); }

// Speed of chapter-5 following (issue 32, item 7; reported in docs/benchmarks.md
// by scripts/run-benchmarks.sh, never asserted):
// * training one Q-table (the office start of data/follow, 4000 episodes) on one core: <= 2 s;
// * one robot decision with FollowSession (particle-filter predict + update +
//   3-step prediction with 1000 particles, the policy's step): <= 100 us.
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

#include "bench_context.hpp"
#include "follow_trajectory_file.hpp"
#include "foresight/planning/learning/follow_training.hpp"
#include "foresight/preprocess/compile_map.hpp"
#include "foresight/runtime/follow/follow_session.hpp"

namespace foresight {
namespace {

const std::string kScenario = std::string(FORESIGHT_SOURCE_DIR) + "/data/follow/scenario.yaml";
const std::string kTrajectories = std::string(FORESIGHT_SOURCE_DIR) + "/data/follow/trajectories.json";

struct FollowData {
  CompiledMap map;
  std::vector<follow::PersonTrajectory> trajectories;
};

const FollowData& data() {
  static const FollowData d = [] {
    NullProgress quiet;
    FollowData out;
    out.map = compile_file(kScenario, CompileOptions{}, quiet);
    out.trajectories = cli::load_trajectories(kTrajectories, out.map);
    return out;
  }();
  return d;
}

std::int32_t destination(const CompiledMap& map, const std::string& name) {
  for (std::size_t d = 0; d < map.destinations.size(); ++d)
    if (map.destinations[d].name == name) return static_cast<std::int32_t>(d);
  throw std::invalid_argument("no destination " + name);
}

void BM_FollowTrainOneTable(benchmark::State& state) {
  const FollowData& d = data();
  const std::int32_t office = destination(d.map, "office");
  std::vector<follow::PersonTrajectory> office_only;
  for (const follow::PersonTrajectory& t : d.trajectories)
    if (t.from_destination == office) office_only.push_back(t);
  FollowTrainingOptions options;  // 4000 episodes, 200 particles
  options.variant = follow::FollowVariant::named("default");
  options.threads = 1;
  NullProgress quiet;
  for (auto _ : state) {
    const FollowTrainingResult r = train_follow_policies(d.map, office_only, options, quiet);
    benchmark::DoNotOptimize(r.file.tables.size());
  }
  state.counters["target_s"] = 2.0;
  state.counters["episodes"] = options.sarsa.max_episodes;
  state.SetLabel("train one Q-table (office start, data/follow, default variant '" + options.variant.name +
                 "', 4000 episodes, 200 particles, one thread)");
}

void BM_FollowDecision(benchmark::State& state) {
  const FollowData& d = data();
  const follow::FollowActionSpace space(d.map);
  // The default variant's layout and rule: the guard, the visit counts, the
  // relative state's features and values.
  const follow::FollowVariant variant = follow::FollowVariant::named("default");
  const std::vector<int> rows = follow::follow_table_rows(space, variant);
  QTableFile tables;
  tables.manifest = variant.to_manifest();
  tables.manifest["graph_fingerprint"] = follow::follow_graph_fingerprint(d.map);
  tables.tables.push_back({"office", QTable(rows, 0.0)});
  tables.tables.push_back({follow::visits_table_name("office"), QTable(rows, 10.0)});
  follow::FollowSessionOptions options;  // 1000 particles, i = 3
  follow::FollowSession session = follow::FollowSession::create(d.map, tables, options);
  const follow::PersonTrajectory* walk = nullptr;
  for (const follow::PersonTrajectory& t : d.trajectories)
    if (t.from_destination == destination(d.map, "office") && t.route == 1) walk = &t;  // office -> printer
  if (walk == nullptr) {
    state.SkipWithError("no office -> printer trajectory");
    return;
  }
  std::int64_t step = 0;
  session.start("office");
  for (auto _ : state) {
    if (step > walk->arrival_step()) {
      session.start("office");
      step = 0;
    }
    const Point2 person = walk->position_at(step);
    // The robot trails one sample behind; every third step the person is not seen.
    const Point2 robot = walk->position_at(std::max<std::int64_t>(0, step - 1));
    const std::optional<Point2> seen = step % 3 == 2 ? std::nullopt : std::optional<Point2>(person);
    Observation o;
    o.pose = {robot.x_m, robot.y_m, 0.0};
    o.elapsed_s = static_cast<double>(step) * session.step_seconds();
    o.person = seen;
    benchmark::DoNotOptimize(session.step(o).target_node);
    ++step;
  }
  state.counters["target_s"] = 100e-6;
  state.counters["particles"] = static_cast<double>(options.filter.particle_count);
  state.SetLabel(
      "FollowSession::update on data/follow: filter predict + update + 3-step prediction, 1000 particles, "
      "default variant's rule");
}

BENCHMARK(BM_FollowTrainOneTable)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_FollowDecision)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace foresight

int main(int argc, char** argv) { return foresight::bench::benchmark_main(argc, argv); }

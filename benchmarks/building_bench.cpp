// Building scale (docs/benchmarks.md, "Building scale"): the runtime's costs
// on large generated floors, compiled beforehand by
// scripts/bench-building-scale.sh, which sets FORESIGHT_BUILDING_DIR to the
// folder holding them (<name>.fsm). Without it this program registers
// nothing, so scripts/run-benchmarks.sh skips it.
//
//   BM_BuildingLoad/<floor>                   load_artifact of the compiled floor
//   BM_BuildingDecision/<limited|full>/<floor> one select() of a selector kept across decisions
//                                             (as a SearchSession keeps it), from kStartNodes
//                                             robot nodes spread over the floor in turn
//   BM_BuildingHmmStep/<floor>                predict() then observe_negative() with a FOV set
//   BM_BuildingFollowStep/<floor>             FollowSession::step of the default variant with
//                                             tables of one value (the step's cost does not depend
//                                             on the values), the person walking the floor's first
//                                             typical path; skipped where the tables would not fit
//                                             kMaxQTableBytes (their size is a counter either way;
//                                             the relative state's do not grow with the floor)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench_context.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/follow/follow_policy.hpp"
#include "foresight/runtime/follow/follow_session.hpp"
#include "foresight/runtime/follow/follow_states.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/search/search_selector.hpp"

namespace foresight {
namespace {

using search::SelectorKind;

constexpr int kStartNodes = 6;
constexpr int kBeliefSteps = 4;  // as finding_bench: the belief after a first look and 4 steps
// The policy and its visit counts for one start destination, dense (core/q_table.hpp).
constexpr double kMaxQTableBytes = 1024.0 * 1024.0 * 1024.0;

struct Floor {
  std::string name;
  std::string path;
  std::unique_ptr<CompiledMap> map;
  std::unique_ptr<search::PersonHmm> hmm;
  std::vector<NodeId> start_nodes;
  std::vector<search::Belief> beliefs;
  std::string error;
};

// Loaded once, on first use (the load benchmark loads its own copies).
Floor& prepare(Floor& f) {
  if (f.map || !f.error.empty()) return f;
  try {
    f.map = std::make_unique<CompiledMap>(load_artifact(f.path));
    f.hmm = std::make_unique<search::PersonHmm>(search::PersonHmm::build(*f.map, f.map->person));
    const std::size_t n = f.map->node_count();
    for (int i = 0; i < kStartNodes; ++i) {
      f.start_nodes.push_back(NodeId(static_cast<std::int32_t>(i * (n - 1) / (kStartNodes - 1))));
    }
    for (NodeId robot : f.start_nodes) {
      search::Belief b = f.hmm
                             ->observe_negative(f.hmm->initial_belief(), f.map->visible_nodes[robot.index()],
                                                f.map->nodes[robot.index()].position)
                             .belief;
      for (int s = 0; s < kBeliefSteps; ++s) b = f.hmm->predict(b);
      f.beliefs.push_back(std::move(b));
    }
  } catch (const std::exception& e) {
    f.error = e.what();
  }
  return f;
}

void floor_counters(benchmark::State& state, const CompiledMap& map) {
  state.counters["nodes"] = static_cast<double>(map.node_count());
  state.counters["edges"] = static_cast<double>(map.edges.size());
  state.counters["cells"] = static_cast<double>(map.grid.cells.size());
  state.counters["dense_tables"] = map.has_dense_distances() ? 1.0 : 0.0;
}

void BM_BuildingLoad(benchmark::State& state, Floor* f) {
  std::size_t nodes = 0;
  try {
    for (auto _ : state) {
      const CompiledMap map = load_artifact(f->path);
      nodes = map.node_count();
      benchmark::DoNotOptimize(map.nodes.data());
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["file_bytes"] = static_cast<double>(std::filesystem::file_size(f->path));
}

void BM_BuildingDecision(benchmark::State& state, Floor* f, SelectorKind kind) {
  prepare(*f);
  if (!f->map) {
    state.SkipWithError(f->error.c_str());
    return;
  }
  // One selector for all decisions, as a SearchSession keeps its own (it reuses its buffers).
  const std::unique_ptr<search::SearchSelector> selector = search::make_selector(kind);
  std::size_t i = 0;
  for (auto _ : state) {
    const search::SearchPlan plan =
        selector->select(search::SearchContext{*f->map, *f->hmm, f->beliefs[i], f->start_nodes[i], 0.0});
    benchmark::DoNotOptimize(plan.route.data());
    i = (i + 1) % f->start_nodes.size();
  }
  floor_counters(state, *f->map);
}

void BM_BuildingHmmStep(benchmark::State& state, Floor* f) {
  prepare(*f);
  if (!f->map) {
    state.SkipWithError(f->error.c_str());
    return;
  }
  const CompiledMap& map = *f->map;
  std::vector<EdgeId> edges;
  for (std::size_t e = 0; e < map.edges.size() && edges.size() < 8;
       e += std::max<std::size_t>(1, map.edges.size() / 8)) {
    if (map.edges[e].robot_passable) edges.push_back(EdgeId(static_cast<std::int32_t>(e)));
  }
  if (edges.empty()) {
    state.SkipWithError("no robot-passable edge");
    return;
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const EdgeId e = edges[i];
    const search::Belief predicted = f->hmm->predict(f->beliefs.front());
    const search::NegativeObservationUpdate u =
        f->hmm->observe_negative(predicted, map.fov_set(e, true), map.nodes[map.edges[e.index()].u.index()].position);
    benchmark::DoNotOptimize(u.belief.data());
    i = (i + 1) % edges.size();
  }
  floor_counters(state, map);
}

// Bytes of one Q-table of `variant`: 8 per row offset and 8 per (row,
// action) value; rows are the relative state's features (a count that does
// not grow with the map) or, for the tabular states (follow_states.hpp),
// robot node x predicted node, twice with the view.
double q_table_bytes(const follow::FollowActionSpace& space, const follow::FollowVariant& variant) {
  if (variant.relative_state) {
    const double features = follow::FollowFeatures().count();
    return 8.0 * features + 8.0 * features * follow::kRelativeActionCount;
  }
  const double n = static_cast<double>(space.node_count());
  double actions = 0.0;
  for (int k = 0; k < space.node_count(); ++k) {
    actions += static_cast<double>(space.action_count(NodeId(k)));
  }
  const double views = variant.seen_in_state ? 2.0 : 1.0;
  return views * (8.0 * n * n + 8.0 * n * actions);
}

void BM_BuildingFollowStep(benchmark::State& state, Floor* f) {
  prepare(*f);
  if (!f->map) {
    state.SkipWithError(f->error.c_str());
    return;
  }
  const CompiledMap& map = *f->map;
  const follow::FollowVariant variant = follow::FollowVariant::named("default");
  const follow::FollowActionSpace space(map);
  const double bytes = 2.0 * q_table_bytes(space, variant);  // the policy and its visit counts
  state.counters["q_table_bytes"] = bytes;
  floor_counters(state, map);
  if (bytes > kMaxQTableBytes) {
    state.SkipWithError(
        ("dense Q-tables would need " + std::to_string(static_cast<long long>(bytes / 1e6)) + " MB").c_str());
    return;
  }
  if (map.person.paths.empty()) {
    state.SkipWithError("no typical path");
    return;
  }
  const TypicalPath& walk = map.person.paths.front();
  const std::string start = map.destinations[static_cast<std::size_t>(walk.from)].name;
  const std::vector<int> rows = follow::follow_table_rows(space, variant);
  QTableFile tables;
  tables.manifest = variant.to_manifest();
  tables.manifest["graph_fingerprint"] = follow::follow_graph_fingerprint(map);
  tables.tables.push_back({start, QTable(rows, 0.0)});
  tables.tables.push_back({follow::visits_table_name(start), QTable(rows, 10.0)});
  follow::FollowSession session = follow::FollowSession::create(map, std::move(tables));
  // The person passes one path node per step (about their speed); the robot
  // trails one node behind; every third step the person is not seen.
  const std::int64_t last = static_cast<std::int64_t>(walk.nodes.size()) - 1;
  std::int64_t step = 0;
  session.start(start);
  for (auto _ : state) {
    if (step > last) {
      session.start(start);
      step = 0;
    }
    const Point2 person = map.nodes[walk.nodes[static_cast<std::size_t>(step)].index()].position;
    const Point2 robot =
        map.nodes[walk.nodes[static_cast<std::size_t>(std::max<std::int64_t>(0, step - 1))].index()].position;
    Observation o;
    o.pose = {robot.x_m, robot.y_m, 0.0};
    o.elapsed_s = static_cast<double>(step) * session.step_seconds();
    if (step % 3 != 2) o.person = person;
    benchmark::DoNotOptimize(session.step(o).target_node);
    ++step;
  }
}

void register_benchmarks(std::vector<std::unique_ptr<Floor>>& floors) {
  const char* dir = std::getenv("FORESIGHT_BUILDING_DIR");
  if (dir == nullptr || *dir == '\0') {
    std::cerr << "building_bench: FORESIGHT_BUILDING_DIR not set; nothing to run (scripts/bench-building-scale.sh "
                 "compiles the floors and sets it)\n";
    return;
  }
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".fsm") paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  for (const std::string& path : paths) {
    auto f = std::make_unique<Floor>();
    f->name = std::filesystem::path(path).stem().string();
    f->path = path;
    Floor* floor = f.get();
    floors.push_back(std::move(f));
    benchmark::RegisterBenchmark(("BM_BuildingLoad/" + floor->name).c_str(),
                                 [floor](benchmark::State& st) { BM_BuildingLoad(st, floor); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    for (SelectorKind kind : {SelectorKind::kLimited, SelectorKind::kFull}) {
      benchmark::RegisterBenchmark(
          ("BM_BuildingDecision/" + std::string(search::to_string(kind)) + "/" + floor->name).c_str(),
          [floor, kind](benchmark::State& st) { BM_BuildingDecision(st, floor, kind); })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
    benchmark::RegisterBenchmark(("BM_BuildingHmmStep/" + floor->name).c_str(),
                                 [floor](benchmark::State& st) { BM_BuildingHmmStep(st, floor); })
        ->Unit(benchmark::kMicrosecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("BM_BuildingFollowStep/" + floor->name).c_str(),
                                 [floor](benchmark::State& st) { BM_BuildingFollowStep(st, floor); })
        ->Unit(benchmark::kMicrosecond)
        ->UseRealTime();
  }
}

}  // namespace
}  // namespace foresight

int main(int argc, char** argv) {
  std::vector<std::unique_ptr<foresight::Floor>> floors;  // outlive the run
  return foresight::bench::benchmark_main(argc, argv, [&floors] {
    benchmark::AddCustomContext("foresight_building_start_nodes", std::to_string(foresight::kStartNodes));
    foresight::register_benchmarks(floors);
  });
}

// The cost of a team decision (docs/team-search.md, "Speed"), in the
// session a robot's code calls:
//   BM_TeamDecision/<method>-<selector>/K<k>/find1  the first TeamSession::step
//       of a team of K robots on find1: every robot selects, in team order,
//       the coordinated ones on the belief discounted by the plans chosen
//       before (discount_planned_looks).
//   BM_SearchDecision/full/find1  the first SearchSession::step with the
//       `full` selector: one robot's decision, the reference.
// The robots stand at nodes spread over the largest robot component, the
// same for every benchmark (robot 0 also for the one-robot reference), and
// look (cone) before they select. Session creation is outside the timing.
// scripts/bench-team.sh runs this and writes the "Team decisions" section
// of docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench_context.hpp"
#include "bench_maps.hpp"
#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/search/search_session.hpp"
#include "foresight/runtime/search/team_session.hpp"

namespace foresight {
namespace {

const search::PersonHmm& find1_hmm() {
  static const search::PersonHmm hmm = search::PersonHmm::build(bench::find1_map(), bench::find1_map().person);
  return hmm;
}

// Observations of `robots` robots at nodes spread over the largest component.
std::vector<Observation> spread_robots(const CompiledMap& map, int robots) {
  const std::vector<NodeId> component = largest_robot_component(map);
  std::vector<Observation> out;
  for (int r = 0; r < robots; ++r) {
    const NodeId n = component[component.size() * static_cast<std::size_t>(r) / 3];
    Observation o;
    o.pose = {map.nodes[n.index()].position.x_m, map.nodes[n.index()].position.y_m, 0.0};
    out.push_back(o);
  }
  return out;
}

void BM_TeamDecision(benchmark::State& state, search::TeamMethod method, search::SelectorKind selector) {
  const CompiledMap& map = bench::find1_map();
  const int robots = static_cast<int>(state.range(0));
  search::TeamSessionOptions options;
  options.method = method;
  options.selector = selector;
  options.robots = robots;
  const std::vector<Observation> observations = spread_robots(map, robots);
  for (auto _ : state) {
    state.PauseTiming();
    search::TeamSession session = search::TeamSession::create(map, find1_hmm(), options);
    state.ResumeTiming();
    benchmark::DoNotOptimize(session.step(observations));
  }
  state.SetLabel(std::string("first TeamSession::step on find1: ") + std::to_string(robots) + " robots select, " +
                 search::to_string(method) + ", " + search::to_string(selector));
  state.counters["robots"] = robots;
  state.counters["nodes"] = static_cast<double>(map.node_count());
}

void BM_SearchDecision(benchmark::State& state) {
  const CompiledMap& map = bench::find1_map();
  search::SearchSessionOptions options;
  options.selector = search::SelectorKind::kFull;
  const Observation observation = spread_robots(map, 1).front();
  for (auto _ : state) {
    state.PauseTiming();
    search::SearchSession session = search::SearchSession::create(map, find1_hmm(), options);
    state.ResumeTiming();
    benchmark::DoNotOptimize(session.step(observation));
  }
  state.SetLabel("first SearchSession::step on find1: one robot selects, full");
  state.counters["robots"] = 1;
  state.counters["nodes"] = static_cast<double>(map.node_count());
}

}  // namespace
}  // namespace foresight

using foresight::BM_TeamDecision;
using foresight::search::SelectorKind;
using foresight::search::TeamMethod;
BENCHMARK(foresight::BM_SearchDecision)->Name("BM_SearchDecision/full/find1")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TeamDecision, coordinated_limited, TeamMethod::kCoordinated, SelectorKind::kLimited)
    ->Name("BM_TeamDecision/coordinated-limited/find1")
    ->Arg(3)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TeamDecision, shared_limited, TeamMethod::kShared, SelectorKind::kLimited)
    ->Name("BM_TeamDecision/shared-limited/find1")
    ->Arg(3)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TeamDecision, coordinated_full, TeamMethod::kCoordinated, SelectorKind::kFull)
    ->Name("BM_TeamDecision/coordinated-full/find1")
    ->Arg(1)
    ->Arg(3)
    ->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) { return foresight::bench::benchmark_main(argc, argv); }

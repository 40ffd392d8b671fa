// The robot-side session step as the Python module's users see it, in C++:
//   BM_SearchSessionStep/limited/find1  SearchSession::step on find1 (limited
//       selector) for a robot that stands at node 0 and looks: the belief is
//       predicted and updated every step, the plan kept. benchmarks/python_step.py
//       runs the same loop through `import foresight`; the difference is the
//       binding's overhead (docs/benchmarks.md, "Python").
#include <benchmark/benchmark.h>

#include <string>

#include "bench_context.hpp"
#include "bench_maps.hpp"
#include "foresight/runtime/search/search_session.hpp"

namespace foresight {
namespace {

void BM_SearchSessionStep(benchmark::State& state) {
  const CompiledMap& map = bench::find1_map();
  search::SearchSessionOptions options;
  options.selector = search::SelectorKind::kLimited;
  search::SearchSession session = search::SearchSession::create(map, options);
  Observation o;
  o.pose = {map.nodes[0].position.x_m, map.nodes[0].position.y_m, 0.0};
  const double dt_s = session.step_seconds();
  std::int64_t k = 0;
  for (auto _ : state) {
    o.elapsed_s = static_cast<double>(k++) * dt_s;
    benchmark::DoNotOptimize(session.step(o));
  }
  state.SetLabel("SearchSession::step on find1, limited selector, the robot standing at node 0 (C++)");
  state.counters["nodes"] = static_cast<double>(map.node_count());
}

}  // namespace
}  // namespace foresight

BENCHMARK(foresight::BM_SearchSessionStep)->Name("BM_SearchSessionStep/limited/find1")->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) { return foresight::bench::benchmark_main(argc, argv); }

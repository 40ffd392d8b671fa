// Robot footprint routes on find1 (docs/routes.md):
//  * passability + route of every edge for a polygon footprint (route_edges,
//    OMPL RRTConnect per edge), on 1 and 2 threads — goal: < 10 s on 2 cores;
//  * one `foresight route` query (RoutePlanner::plan) — goal: < 100 ms median.
// The map is compiled once per benchmark outside the timed loop.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "bench_context.hpp"
#include "foresight/planning/routes/route_edges.hpp"
#include "foresight/planning/routes/route_query.hpp"
#include "foresight/preprocess/compile_map.hpp"
#include "foresight/runtime/core/clearance_field.hpp"

namespace foresight {
namespace {

std::string cart_scenario_path() { return std::string(FORESIGHT_SOURCE_DIR) + "/docs/images/route_find1_cart.yaml"; }

// find1 compiled for the documented 1.6 x 0.5 m cart, with the cart
// lengthened to `half_length_m` (the graph does not depend on the footprint).
CompiledMap compiled_cart(double half_length_m) {
  Scenario scenario = load_scenario(cart_scenario_path());
  auto& f = scenario.parameters.robot.footprint;
  for (auto& p : f) p[0] = p[0] > 0 ? half_length_m : -half_length_m;
  NullProgress quiet;
  return compile_map(load_map(scenario.map_path, OctomapProjection{}), scenario, CompileOptions{}, quiet);
}

// compiled_cart(), or false after SkipWithError.
bool compile_or_skip(benchmark::State& state, double half_length_m, CompiledMap& map) {
  try {
    map = compiled_cart(half_length_m);
    return true;
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return false;
  }
}

void BM_EdgeRoutesFind1(benchmark::State& state, double half_length_m) {
  CompiledMap map;
  if (!compile_or_skip(state, half_length_m, map)) return;
  const ClearanceField field(map.grid);
  EdgeRoutingOptions options;
  options.threads = static_cast<int>(state.range(0));
  EdgeRoutingReport report;
  NullProgress quiet;
  for (auto _ : state) {
    std::vector<GraphEdge> edges = map.edges;
    auto routes = route_edges(field, map.nodes, edges, map.parameters.robot, options, quiet, &report);
    benchmark::DoNotOptimize(routes);
  }
  state.counters["edges"] = static_cast<double>(map.edges.size());
  state.counters["straight"] = static_cast<double>(report.straight);
  state.counters["planned"] = static_cast<double>(report.planned);
  state.counters["impassable"] = static_cast<double>(report.impassable);
  state.counters["shape_blocked"] = static_cast<double>(report.footprint_blocked);
  state.counters["time_capped"] = static_cast<double>(report.time_capped);
  state.counters["threads"] = static_cast<double>(options.threads);
  state.counters["cart_length_m"] = 2.0 * half_length_m;
  if (options.threads == 2) state.counters["target_s"] = 10.0;  // the target: every find1 edge, 2 cores
  state.SetLabel("passability + route of every find1 edge, " + std::to_string(2.0 * half_length_m).substr(0, 3) +
                 " x 0.5 m cart (data: docs/images/route_find1_cart.yaml), " + std::to_string(options.threads) +
                 " thread(s)");
}

// office (4.5, 2.5) -> board (35.5, 18.0): across find1, 29 graph nodes.
void BM_RouteQueryFind1(benchmark::State& state) {
  CompiledMap map;
  if (!compile_or_skip(state, 0.8, map)) return;
  const RoutePlanner planner(map);
  RouteQuery query;
  query.start = {4.5, 2.5};
  query.start_yaw_rad = 0.0;
  query.goal = {35.5, 18.0};
  RouteQueryResult result;
  for (auto _ : state) {
    result = planner.plan(query);
    benchmark::DoNotOptimize(result);
  }
  if (result.status != RouteQueryStatus::kFound) state.SkipWithError(result.message.c_str());
  state.counters["waypoints"] = static_cast<double>(result.waypoints.size());
  state.counters["length_m"] = result.length_m;
  state.counters["guide_length_m"] = result.guide_length_m;
  state.counters["iterations"] = result.iterations;
  state.counters["target_s"] = 0.1;
  state.SetLabel("one foresight route query on find1 (office -> board), 1.6 x 0.5 m cart");
}

// Every ordered pair of find1's six destinations, one query per iteration
// (seed = pair index): the typical query, not just the longest.
void BM_RouteQueryFind1DestinationPairs(benchmark::State& state) {
  CompiledMap map;
  if (!compile_or_skip(state, 0.8, map)) return;
  const RoutePlanner planner(map);
  std::vector<RouteQuery> queries;
  for (const auto& a : map.destinations) {
    for (const auto& b : map.destinations) {
      if (a.node == b.node) continue;
      RouteQuery q;
      q.start = map.nodes[a.node.index()].position;
      q.goal_node = b.node;
      q.seed = queries.size() + 1;
      queries.push_back(q);
    }
  }
  std::size_t i = 0, found = 0, runs = 0;
  for (auto _ : state) {
    const RouteQueryResult r = planner.plan(queries[i++ % queries.size()]);
    found += r.status == RouteQueryStatus::kFound;
    ++runs;
    benchmark::DoNotOptimize(r);
  }
  state.counters["queries"] = static_cast<double>(queries.size());
  state.counters["found_fraction"] = runs ? static_cast<double>(found) / static_cast<double>(runs) : 0.0;
  state.SetLabel("one route query per iteration over all ordered destination pairs of find1");
}

void register_benchmarks() {
  for (const double half : {0.8, 0.9}) {
    char name[64];
    std::snprintf(name, sizeof name, "BM_EdgeRoutesFind1/cart_%.1fm", 2.0 * half);
    benchmark::RegisterBenchmark(name, BM_EdgeRoutesFind1, half)
        ->Arg(1)
        ->Arg(2)
        ->ArgName("threads")
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::RegisterBenchmark("BM_RouteQueryFind1", BM_RouteQueryFind1)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("BM_RouteQueryFind1DestinationPairs", BM_RouteQueryFind1DestinationPairs)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

}  // namespace
}  // namespace foresight

int main(int argc, char** argv) {
  return foresight::bench::benchmark_main(argc, argv, [] { foresight::register_benchmarks(); });
}

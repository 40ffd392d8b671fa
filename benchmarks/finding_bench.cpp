// People-finding benchmarks (Google Benchmark).
//
// Measures the "Speed" targets for finding (a `full` selector
// decision on find1 < 200 µs, one HMM predict + negative update on find1
// < 20 µs, 5000 paired episodes x 4 methods on find1 with 2 threads < 60 s)
// and how a decision's cost grows with node count (find1, find2, find3, find1
// at smaller node spacings and the shared real map with the most nodes).
// Targets are emitted as the `target_s` counter and only reported, never
// asserted: scripts/run-benchmarks.sh turns the JSON output into the
// "Finding" section of docs/benchmarks.md.
//
// Benchmarks:
//   BM_FindDecision/<method>/<env>  one make_selector(kind)->select(context),
//       the selector handed the map's SelectorTables built once before the
//       loop (as find-bench and a SearchSession's kept selector have them
//       after the first decision); iterations cycle through a fixed list of robot start nodes (the
//       reported time is the mean over them; slowest_start_s and
//       fastest_start_s are the per-start-node means).
//   BM_FindHmmStep/find1  predict() then observe_negative() with the FOV set
//       of a robot-passable edge (iterations cycle through a fixed edge list).
//   BM_FindEpisodes/find1  run_find_benchmark: 5000 episodes x 4 methods,
//       2 threads, the calibrated switch-to-greedy limit of
//       docs/results/finding/find1-calibration.json when present.
//
// Counters (per iteration unless noted): nodes, edges, destinations,
// node_spacing_m, start_nodes, and the benchmark-specific ones named above.
#include <benchmark/benchmark.h>

#include "bench_context.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "foresight/planning/evaluation/find_benchmark.hpp"
#include "foresight/preprocess/compile_map.hpp"
#include "foresight/preprocess/map_source.hpp"
#include "foresight/preprocess/scenario.hpp"
#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/core/progress.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/search/pomcp_planner.hpp"
#include "foresight/runtime/search/search_selector.hpp"

namespace fs = std::filesystem;

namespace foresight {
namespace {

using search::SelectorKind;

// Targets from the issue, in seconds.
constexpr double kFullDecisionTarget_s = 200e-6;
constexpr double kHmmStepTarget_s = 20e-6;
constexpr double kEpisodesTarget_s = 60.0;

// The episode benchmark's workload, as the issue states it.
constexpr int kEpisodes = 5000;
constexpr int kEpisodeThreads = 2;
constexpr std::uint64_t kEpisodeSeed = 1;

// Robot start nodes per decision benchmark and edges for the HMM step.
constexpr int kStartNodes = 6;
constexpr int kHmmEdges = 8;
// The realistic belief: the robot's first 360° look at its start node (a
// negative observation), then this many predicted steps.
constexpr int kBeliefSteps = 4;
// Destinations given to the shared map's person model (farthest-point sampled).
constexpr int kSharedMapDestinations = 5;
// find1 recompiled at these node spacings for the growth table.
constexpr double kFind1Spacings_m[] = {1.0, 0.75};

const std::string kSourceDir = FORESIGHT_SOURCE_DIR;
const std::string kSharedMapsDir = FORESIGHT_SHARED_MAPS_DIR;

std::string scenario_path(const std::string& env) { return kSourceDir + "/data/" + env + "/scenario.yaml"; }

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// ---------------------------------------------------------------------------
// Environments: a compiled map with its HMM, built on first use and kept for
// the whole run (Google Benchmark calls a benchmark function several times).

struct Environment {
  std::string name;
  std::string label;  // shown in the report (source file, how it was made)
  CompiledMap map;
  std::optional<search::PersonHmm> hmm;
  std::vector<NodeId> start_nodes;  // robot start nodes of the decision benchmarks
};

// Nodes of the largest component over robot-passable edges, ascending.

// kStartNodes nodes evenly spread over the (ascending) largest robot component.
std::vector<NodeId> fixed_start_nodes(const CompiledMap& map) {
  const std::vector<NodeId> component = largest_robot_component(map);
  std::vector<NodeId> out;
  if (component.size() < 2) return out;
  for (int i = 0; i < kStartNodes; ++i) {
    const std::size_t k = static_cast<std::size_t>(i) * (component.size() - 1) / (kStartNodes - 1);
    if (out.empty() || out.back() != component[k]) out.push_back(component[k]);
  }
  return out;
}

// Farthest-point sampling over `pool` by robot distance, starting from the
// pool node farthest from pool[0]. Deterministic.
std::vector<NodeId> farthest_points(const CompiledMap& map, const std::vector<NodeId>& pool, int count) {
  std::vector<NodeId> out;
  if (pool.empty()) return out;
  std::vector<double> nearest(pool.size(), std::numeric_limits<double>::infinity());
  std::size_t next = 0;
  double far = -1.0;
  for (std::size_t i = 0; i < pool.size(); ++i) {
    const double d = map.robot_distance(pool[0], pool[i]);
    if (d > far) far = d, next = i;
  }
  while (static_cast<int>(out.size()) < count) {
    const NodeId chosen = pool[next];
    out.push_back(chosen);
    double best = -1.0;
    for (std::size_t i = 0; i < pool.size(); ++i) {
      nearest[i] = std::min(nearest[i], static_cast<double>(map.robot_distance(chosen, pool[i])));
      if (nearest[i] > best) best = nearest[i], next = i;
    }
    if (best <= 0.0) break;  // fewer distinct nodes than requested
  }
  return out;
}

void finish_environment(Environment& env) {
  if (env.map.adjacency.size() != env.map.node_count()) env.map.rebuild_adjacency();
  env.hmm.emplace(search::PersonHmm::build(env.map, env.map.person));
  env.start_nodes = fixed_start_nodes(env.map);
  if (env.start_nodes.empty()) throw std::runtime_error(env.name + ": no robot-reachable start node");
}

Environment compile_scenario(const std::string& env_name, std::optional<double> spacing_m) {
  NullProgress progress;
  Scenario scenario = load_scenario(scenario_path(env_name));
  const LoadedMap loaded = load_map(scenario.map_path, OctomapProjection{});
  Environment env;
  env.name = env_name;
  env.label = "data/" + env_name + "/scenario.yaml";
  if (spacing_m) {
    scenario.parameters.graph.node_spacing_m = *spacing_m;
    env.name += "_spacing" + format_number(*spacing_m);
    env.label += ", node_spacing_m " + format_number(*spacing_m);
  }
  env.map = compile_map(loaded, scenario, CompileOptions{}, progress);
  finish_environment(env);
  return env;
}

// All *.yaml maps under the shared maps folder, sorted.
std::vector<fs::path> shared_map_paths() {
  std::vector<fs::path> yamls;
  std::error_code ec;
  if (!fs::is_directory(kSharedMapsDir, ec)) return yamls;
  for (fs::recursive_directory_iterator it(kSharedMapsDir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file() && it->path().extension() == ".yaml") yamls.push_back(it->path());
  }
  std::sort(yamls.begin(), yamls.end());
  return yamls;
}

// The shared map with the most graph nodes (every map is compiled bare to
// count them), given kSharedMapDestinations destinations at free nodes that
// the robot and the person can both reach, then compiled again.
Environment compile_largest_shared_map() {
  NullProgress progress;
  fs::path best_path;
  CompiledMap best;
  for (const fs::path& p : shared_map_paths()) {
    try {
      CompiledMap m = compile_file(p.string(), CompileOptions{}, progress);
      if (m.node_count() > best.node_count()) best = std::move(m), best_path = p;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "finding_bench: skipping %s: %s\n", p.string().c_str(), e.what());
    }
  }
  if (best_path.empty()) throw std::runtime_error("no compilable *.yaml map under " + kSharedMapsDir);
  if (best.adjacency.size() != best.node_count()) best.rebuild_adjacency();

  const Scenario defaults = default_scenario(best_path.string());
  const double clearance_m = std::max(defaults.parameters.robot.radius_m, defaults.parameters.human.radius_m);
  const std::vector<NodeId> component = largest_robot_component(best);
  std::vector<NodeId> pool;
  for (NodeId n : component) {
    if (best.nodes[n.index()].clearance_m < clearance_m) continue;
    if (!std::isfinite(best.human_distance(component.front(), n))) continue;
    pool.push_back(n);
  }
  Scenario scenario = defaults;
  for (NodeId n : farthest_points(best, pool, kSharedMapDestinations)) {
    scenario.destinations.push_back(
        ScenarioDestination{"d" + std::to_string(scenario.destinations.size()), best.nodes[n.index()].position});
  }
  OctomapProjection projection;
  projection.z_min_m = scenario.octomap_z_min_m;
  projection.z_max_m = scenario.octomap_z_max_m;
  Environment env;
  env.name = fs::path(best_path).parent_path().filename().string();
  env.label = fs::relative(best_path, kSharedMapsDir).string() + ", " + std::to_string(scenario.destinations.size()) +
              " farthest-point destinations";
  env.map = compile_map(load_map(best_path.string(), projection), scenario, CompileOptions{}, progress);
  finish_environment(env);
  return env;
}

// Builds each environment once; a failure is remembered and reported by
// every benchmark that needs it.
class Environments {
 public:
  using Factory = std::function<Environment()>;
  // Returns the environment or nullptr with `error` set.
  const Environment* get(const std::string& key, const Factory& make, std::string& error) {
    Slot& slot = slots_[key];
    if (!slot.done) {
      slot.done = true;
      try {
        slot.env = std::make_unique<Environment>(make());
      } catch (const std::exception& e) {
        slot.error = e.what();
      }
    }
    error = slot.error;
    return slot.env.get();
  }

 private:
  struct Slot {
    bool done = false;
    std::unique_ptr<Environment> env;
    std::string error;
  };
  std::map<std::string, Slot> slots_;
};

void environment_counters(benchmark::State& state, const Environment& env) {
  state.SetLabel(env.label);
  state.counters["nodes"] = static_cast<double>(env.map.node_count());
  state.counters["edges"] = static_cast<double>(env.map.edges.size());
  state.counters["destinations"] = static_cast<double>(env.map.destinations.size());
  state.counters["node_spacing_m"] = env.map.parameters.graph.node_spacing_m;
}

// The belief a decision sees: the occupation likelihood after the robot's
// first 360° look from `robot` found nobody, predicted kBeliefSteps steps.
search::Belief realistic_belief(const Environment& env, NodeId robot) {
  const search::PersonHmm& hmm = *env.hmm;
  search::Belief b = hmm.observe_negative(hmm.initial_belief(), env.map.visible_nodes[robot.index()],
                                          env.map.nodes[robot.index()].position)
                         .belief;
  for (int s = 0; s < kBeliefSteps; ++s) b = hmm.predict(b);
  return b;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// ---------------------------------------------------------------------------
// 1 and 4. One selector decision.

void BM_FindDecision(benchmark::State& state, const Environment* env, const std::string& error, SelectorKind kind) {
  if (env == nullptr) {
    state.SkipWithError(error.c_str());
    return;
  }
  const std::size_t k = env->start_nodes.size();
  std::vector<search::Belief> beliefs;
  for (NodeId n : env->start_nodes) beliefs.push_back(realistic_belief(*env, n));
  const double time_s = kBeliefSteps * step_seconds(env->map.parameters);
  std::vector<double> sum_s(k, 0.0);
  std::vector<std::int64_t> count(k, 0);
  std::size_t i = 0;
  try {
    search::SelectorOptions options;
    if (kind == SelectorKind::kLimited || kind == SelectorKind::kFull) {
      options.tables = std::make_shared<const search::SelectorTables>(env->map, *env->hmm);
    }
    for (auto _ : state) {
      const auto t0 = std::chrono::steady_clock::now();
      const search::SearchPlan plan =
          search::make_selector(kind, options)
              ->select(search::SearchContext{env->map, *env->hmm, beliefs[i], env->start_nodes[i], time_s});
      benchmark::DoNotOptimize(plan.route.data());
      sum_s[i] += seconds_since(t0);
      ++count[i];
      i = (i + 1) % k;
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  double slowest = 0.0, fastest = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < k; ++j) {
    if (count[j] == 0) continue;
    slowest = std::max(slowest, sum_s[j] / static_cast<double>(count[j]));
    fastest = std::min(fastest, sum_s[j] / static_cast<double>(count[j]));
  }
  environment_counters(state, *env);
  state.counters["start_nodes"] = static_cast<double>(k);
  state.counters["slowest_start_s"] = slowest;
  state.counters["fastest_start_s"] = std::isfinite(fastest) ? fastest : 0.0;
  state.counters["iters"] = static_cast<double>(state.iterations());
  if (kind == SelectorKind::kFull && env->name == "find1") state.counters["target_s"] = kFullDecisionTarget_s;
}

// ---------------------------------------------------------------------------
// POMCP: one decision (a planner reset from the belief, not timed, then
// decide()) at a given simulation budget; reports simulations per second.

void BM_PomcpDecision(benchmark::State& state, const Environment* env, const std::string& error, int simulations) {
  if (env == nullptr) {
    state.SkipWithError(error.c_str());
    return;
  }
  const std::size_t k = env->start_nodes.size();
  std::vector<search::Belief> beliefs;
  for (NodeId n : env->start_nodes) beliefs.push_back(realistic_belief(*env, n));
  search::PomcpOptions options;
  options.simulations = simulations;
  double decide_s = 0.0;
  std::int64_t sims = 0;
  std::size_t i = 0;
  try {
    for (auto _ : state) {
      state.PauseTiming();
      options.seed = static_cast<std::uint64_t>(i + 1);
      search::PomcpPlanner planner(env->map, env->map.person, options);
      planner.reset(beliefs[i % k]);
      state.ResumeTiming();
      const auto t0 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(planner.decide(env->start_nodes[i % k]));
      decide_s += seconds_since(t0);
      sims += planner.last_simulations();
      ++i;
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  environment_counters(state, *env);
  state.counters["simulations"] = simulations;
  state.counters["sims_per_s"] = decide_s > 0.0 ? static_cast<double>(sims) / decide_s : 0.0;
  state.counters["iters"] = static_cast<double>(state.iterations());
  state.SetLabel("PomcpPlanner::decide on find1 from the start nodes' beliefs, " + std::to_string(simulations) +
                 " simulations, 1000 particles, horizon 40 steps");
}

// ---------------------------------------------------------------------------
// 2. HMM predict + negative observation update.

void BM_FindHmmStep(benchmark::State& state, const Environment* env, const std::string& error) {
  if (env == nullptr) {
    state.SkipWithError(error.c_str());
    return;
  }
  const CompiledMap& map = env->map;
  std::vector<EdgeId> robot_edges;
  for (std::size_t e = 0; e < map.edges.size(); ++e) {
    if (map.edges[e].robot_passable && !map.fov_set(EdgeId(static_cast<std::int32_t>(e)), true).empty()) {
      robot_edges.push_back(EdgeId(static_cast<std::int32_t>(e)));
    }
  }
  if (robot_edges.empty()) {
    state.SkipWithError("no robot-passable edge with a non-empty FOV set");
    return;
  }
  std::vector<EdgeId> edges;
  for (int i = 0; i < kHmmEdges; ++i) {
    edges.push_back(robot_edges[static_cast<std::size_t>(i) * (robot_edges.size() - 1) / (kHmmEdges - 1)]);
  }
  double fov_sum = 0.0;
  for (EdgeId e : edges) fov_sum += static_cast<double>(map.fov_set(e, true).size());
  const search::Belief belief = realistic_belief(*env, env->start_nodes.front());
  std::size_t i = 0;
  for (auto _ : state) {
    const EdgeId e = edges[i];
    const search::Belief predicted = env->hmm->predict(belief);
    const search::NegativeObservationUpdate u =
        env->hmm->observe_negative(predicted, map.fov_set(e, true), map.nodes[map.edges[e.index()].u.index()].position);
    benchmark::DoNotOptimize(u.belief.data());
    i = (i + 1) % edges.size();
  }
  environment_counters(state, *env);
  state.counters["transition_nnz"] = static_cast<double>(env->hmm->transition().nonZeros());
  state.counters["fov_nodes"] = fov_sum / static_cast<double>(edges.size());
  state.counters["fov_edges"] = static_cast<double>(edges.size());
  state.counters["iters"] = static_cast<double>(state.iterations());
  state.counters["target_s"] = kHmmStepTarget_s;
}

// ---------------------------------------------------------------------------
// 3. The paired evaluation on one environment.

// chosen_time_limit_s from a find-calibrate JSON file; nullopt when absent.
std::optional<double> calibrated_limit_s(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("\"chosen_time_limit_s\"\\s*:\\s*([0-9.eE+-]+)"))) return std::nullopt;
  return std::stod(m[1].str());
}

void BM_FindEpisodes(benchmark::State& state, const Environment* env, const std::string& error) {
  if (env == nullptr) {
    state.SkipWithError(error.c_str());
    return;
  }
  FindBenchmarkOptions options;
  options.runs = kEpisodes;
  options.threads = kEpisodeThreads;
  options.seed = kEpisodeSeed;
  const std::optional<double> limit_s =
      calibrated_limit_s(kSourceDir + "/docs/results/finding/" + env->name + "-calibration.json");
  if (limit_s) options.episode.switch_to_greedy_after_s = *limit_s;
  NullProgress progress;
  double found = 0.0, total = 0.0;
  try {
    for (auto _ : state) {
      const FindBenchmarkResult result = run_find_benchmark(env->map, *env->hmm, options, progress);
      found = total = 0.0;
      for (const MethodEpisodes& m : result.methods) {
        for (const search::EpisodeResult& e : m.episodes) {
          found += e.found ? 1.0 : 0.0;
          total += 1.0;
        }
      }
      benchmark::DoNotOptimize(result.methods.data());
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  environment_counters(state, *env);
  state.counters["episodes"] = kEpisodes;
  state.counters["methods"] = static_cast<double>(options.methods.size());
  state.counters["threads"] = kEpisodeThreads;
  state.counters["time_limit_s"] = limit_s ? *limit_s : 0.0;
  state.counters["found_pct"] = total > 0.0 ? 100.0 * found / total : 0.0;
  state.counters["iters"] = static_cast<double>(state.iterations());
  state.counters["target_s"] = kEpisodesTarget_s;
}

// ---------------------------------------------------------------------------

void register_benchmarks(Environments& envs) {
  // Each benchmark resolves its environment when it first runs, so a filter
  // that skips it also skips compiling its map.
  struct Source {
    std::string key;
    Environments::Factory make;
  };
  std::vector<Source> sources = {
      {"find1", [] { return compile_scenario("find1", std::nullopt); }},
      {"find2", [] { return compile_scenario("find2", std::nullopt); }},
      {"find3", [] { return compile_scenario("find3", std::nullopt); }},
  };
  for (double s : kFind1Spacings_m) {
    sources.push_back({"find1_spacing" + format_number(s), [s] { return compile_scenario("find1", s); }});
  }
  sources.push_back({"shared", compile_largest_shared_map});

  auto with_env = [&envs](const Source& src, auto body) {
    return [&envs, src, body](benchmark::State& state) {
      std::string error;
      const Environment* env = envs.get(src.key, src.make, error);
      body(state, env, error);
    };
  };

  const Source& find1 = sources.front();
  for (SelectorKind kind : all_find_methods()) {
    benchmark::RegisterBenchmark(("BM_FindDecision/" + std::string(search::to_string(kind)) + "/find1").c_str(),
                                 with_env(find1, [kind](benchmark::State& st, const Environment* e,
                                                        const std::string& err) { BM_FindDecision(st, e, err, kind); }))
        ->Unit(benchmark::kMicrosecond)
        ->UseRealTime();
  }
  for (int simulations : {100, 1000, 10000}) {
    benchmark::RegisterBenchmark(
        ("BM_PomcpDecisionFind1/" + std::to_string(simulations)).c_str(),
        with_env(find1, [simulations](benchmark::State& st, const Environment* e,
                                      const std::string& err) { BM_PomcpDecision(st, e, err, simulations); }))
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::RegisterBenchmark("BM_FindHmmStep/find1", with_env(find1, BM_FindHmmStep))
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("BM_FindEpisodes/find1", with_env(find1, BM_FindEpisodes))
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->Iterations(1);

  // Growth with node count: full and limited on the other environments (find1
  // is measured above).
  for (std::size_t s = 1; s < sources.size(); ++s) {
    for (SelectorKind kind : {SelectorKind::kFull, SelectorKind::kLimited}) {
      benchmark::RegisterBenchmark(
          ("BM_FindDecision/" + std::string(search::to_string(kind)) + "/" + sources[s].key).c_str(),
          with_env(sources[s], [kind](benchmark::State& st, const Environment* e,
                                      const std::string& err) { BM_FindDecision(st, e, err, kind); }))
          ->Unit(benchmark::kMicrosecond)
          ->UseRealTime();
    }
  }
}

}  // namespace
}  // namespace foresight

int main(int argc, char** argv) {
  foresight::Environments envs;  // outlives the run: the benchmarks read it
  return foresight::bench::benchmark_main(argc, argv, [&envs] {
    benchmark::AddCustomContext("foresight_shared_maps_dir", foresight::kSharedMapsDir);
    benchmark::AddCustomContext("foresight_find_start_nodes", std::to_string(foresight::kStartNodes));
    benchmark::AddCustomContext("foresight_find_belief_steps", std::to_string(foresight::kBeliefSteps));
    foresight::register_benchmarks(envs);
  });
}

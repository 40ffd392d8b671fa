#include "foresight/planning/evaluation/follow_benchmark.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <tuple>

#include "foresight/runtime/core/parallel_for_indexed.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight {

FollowBenchmarkResult run_follow_benchmark(const CompiledMap& map, const std::vector<follow::PersonTrajectory>& test,
                                           const QTableFile* tables, const FollowBenchmarkOptions& options,
                                           ProgressSink& progress) {
  if (test.empty()) throw std::invalid_argument("follow benchmark: no test trajectory");
  if (options.runs < 1) throw std::invalid_argument("follow benchmark: runs must be >= 1");
  if (options.threads < 1) throw std::invalid_argument("follow benchmark: threads must be >= 1");
  if (options.methods.empty()) throw std::invalid_argument("follow benchmark: no method");
  for (std::size_t i = 0; i < options.methods.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (options.methods[i] == options.methods[j])
        throw std::invalid_argument(std::string("follow benchmark: method '") + to_string(options.methods[i]) +
                                    "' given twice");
  for (const follow::PersonTrajectory& t : test) follow::validate_trajectory(t, map);

  const follow::FollowActionSpace space(map);
  const follow::FollowVariant variant =
      tables == nullptr ? follow::FollowVariant{} : follow::FollowVariant::from_manifest(tables->manifest);
  // Policies per (method, trajectory start): only the learned one differs by start.
  std::vector<std::vector<std::unique_ptr<follow::FollowPolicy>>> policies(options.methods.size());
  for (std::size_t m = 0; m < options.methods.size(); ++m) {
    for (const follow::PersonTrajectory& t : test) {
      const QTable* table = nullptr;
      const QTable* visits = nullptr;
      if (options.methods[m] == follow::FollowMethod::kLearned) {
        const std::string& start = map.destinations[static_cast<std::size_t>(t.from_destination)].name;
        table = tables == nullptr ? nullptr : tables->find(start);
        if (table == nullptr)
          throw std::invalid_argument("follow benchmark: the policy has no Q-table for start destination '" + start +
                                      "' (trajectory '" + t.name + "')");
        visits = follow::find_visits_table(*tables, start);
      }
      // The oracle knows this trajectory's final destination.
      const NodeId destination = map.destinations[static_cast<std::size_t>(t.to_destination)].node;
      policies[m].push_back(follow::make_follow_policy(options.methods[m], space, table, variant, visits, destination));
    }
  }

  FollowBenchmarkResult result;
  result.options = options;
  result.step_s = step_seconds(map.parameters);
  for (follow::FollowMethod m : options.methods)
    if (m == follow::FollowMethod::kLearned) result.variant = variant.name;
  const RunRange range = checked_run_range(options.run_range, options.runs);
  for (follow::FollowMethod m : options.methods)
    result.methods.push_back({m, std::vector<FollowRun>(static_cast<std::size_t>(range.size()))});
  const std::size_t method_count = options.methods.size();
  follow::FollowSimulationOptions simulation = options.simulation;
  if (!simulation.filter_model) simulation.filter_model = follow::ParticleFilterModel::build(map);  // one for every run
  SharedProgress shared(progress, "episodes", static_cast<std::size_t>(range.size()) * method_count);
  shared.start();
  parallel_for_indexed(
      options.threads, static_cast<std::size_t>(range.size()) * method_count,
      [&](std::size_t item) {
        const std::size_t k = static_cast<std::size_t>(range.begin) + item / method_count;  // the run's index
        const std::size_t m = item % method_count;
        const std::size_t t = k % test.size();
        const follow::FollowEpisodeResult e = follow::run_follow_episode(
            map, space, test[t], *policies[m][t], sim::episode_seed(options.seed, k), simulation);
        FollowRun& run = result.methods[m].runs[item / method_count];
        run.trajectory = static_cast<std::int32_t>(t);
        run.route = test[t].route;
        run.met = e.met;
        run.robot_path_m = e.robot_path_m;
        run.steps = e.steps;
        run.observations = e.observations;
        run.metrics = e.metrics;
      },
      &shared);
  return result;
}

std::vector<FollowMethodSummary> summarize_follow_benchmark(const FollowBenchmarkResult& result) {
  const FollowMethodRuns* direct = nullptr;
  for (const FollowMethodRuns& m : result.methods)
    if (m.method == follow::FollowMethod::kDirect) direct = &m;
  std::vector<FollowMethodSummary> out;
  for (const FollowMethodRuns& m : result.methods) {
    FollowMethodSummary s;
    s.method = m.method;
    s.runs = static_cast<int>(m.runs.size());
    std::vector<double> paths, steps;
    double observations = 0.0;
    int failed = 0;
    for (std::size_t k = 0; k < m.runs.size(); ++k) {
      const FollowRun& r = m.runs[k];
      observations += r.observations;
      if (!r.met) {
        ++failed;
        s.failed_runs.push_back(k);
        continue;
      }
      paths.push_back(r.robot_path_m);
      steps.push_back(static_cast<double>(r.steps));
    }
    s.failed_runs_pct = s.runs == 0 ? 0.0 : 100.0 * failed / s.runs;
    std::tie(s.failed_ci95_low_pct, s.failed_ci95_high_pct) = wilson_interval_pct(failed, s.runs);
    const double dt = result.step_s;
    double visible = 0.0, sensed = 0.0, distance = 0.0, longest = 0.0, reacquire = 0.0, reacquisitions = 0.0;
    double decisions = 0.0, overridden = 0.0;
    int stuck = 0;
    for (const FollowRun& r : m.runs) {
      const follow::FollowRunMetrics& q = r.metrics;
      visible += q.visible_steps;
      sensed += q.sensed_steps;
      distance += q.distance_sum_m;
      longest += q.longest_unseen_steps * dt;
      s.longest_unseen_max_s = std::max(s.longest_unseen_max_s, q.longest_unseen_steps * dt);
      reacquire += q.reacquire_steps * dt;
      reacquisitions += q.reacquisitions;
      stuck += q.longest_still_unseen_steps * dt > kFollowStuckSeconds ? 1 : 0;
      decisions += q.decisions;
      overridden += q.overridden_decisions;
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.visible_pct = sensed > 0.0 ? 100.0 * visible / sensed : nan;
    s.mean_distance_m = sensed > 0.0 ? distance / sensed : nan;
    s.longest_unseen_s = s.runs > 0 ? longest / s.runs : nan;
    s.reacquire_s = reacquisitions > 0.0 ? reacquire / reacquisitions : nan;
    s.stuck_runs_pct = s.runs > 0 ? 100.0 * stuck / s.runs : 0.0;
    s.overrides_pct = decisions > 0.0 ? 100.0 * overridden / decisions : 0.0;
    s.mean_path_m = paths.empty() ? std::numeric_limits<double>::quiet_NaN() : mean(paths);
    s.mean_steps = steps.empty() ? std::numeric_limits<double>::quiet_NaN() : mean(steps);
    s.mean_observations = s.runs == 0 ? 0.0 : observations / s.runs;
    const bool paired = direct != nullptr && m.method != follow::FollowMethod::kDirect;
    if (paired) {
      std::vector<double> a, b;
      for (std::size_t k = 0; k < m.runs.size(); ++k) {
        if (!m.runs[k].met || !direct->runs[k].met) continue;
        a.push_back(m.runs[k].robot_path_m);
        b.push_back(direct->runs[k].robot_path_m);
      }
      s.paired_runs = a.size();
      if (!a.empty()) {
        s.path_reduction_vs_direct_pct = 100.0 * (1.0 - mean(a) / mean(b));
        s.z_test = paired_z_test(a, b);
        s.t_test = paired_t_test(a, b);
      }
    }
    std::map<std::int32_t, std::vector<std::size_t>> by_route;
    for (std::size_t k = 0; k < m.runs.size(); ++k) by_route[m.runs[k].route].push_back(k);
    for (const auto& [route, runs] : by_route) {
      FollowRouteSummary rs;
      rs.route = route;
      rs.runs = static_cast<int>(runs.size());
      std::vector<double> met_paths, a, b;
      for (const std::size_t k : runs) {
        const FollowRun& r = m.runs[k];
        if (r.met) met_paths.push_back(r.robot_path_m);
        if (paired && r.met && direct->runs[k].met) {
          a.push_back(r.robot_path_m);
          b.push_back(direct->runs[k].robot_path_m);
        }
      }
      rs.paired_runs = a.size();
      if (!a.empty()) rs.path_reduction_vs_direct_pct = 100.0 * (1.0 - mean(a) / mean(b));
      rs.failed_runs_pct =
          100.0 * static_cast<double>(runs.size() - met_paths.size()) / static_cast<double>(runs.size());
      rs.mean_path_m = met_paths.empty() ? std::numeric_limits<double>::quiet_NaN() : mean(met_paths);
      s.routes.push_back(rs);
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace foresight

#include "foresight/planning/evaluation/known_benchmark.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "foresight/planning/evaluation/paired_statistics.hpp"
#include "foresight/runtime/core/math.hpp"
#include "foresight/runtime/core/parallel_for_indexed.hpp"
#include "foresight/runtime/known/following_policy.hpp"
#include "foresight/runtime/known/grid_routes.hpp"

namespace foresight {

const char* to_string(KnownMethod m) {
  switch (m) {
    case KnownMethod::kLearned:
      return "learned";
    case KnownMethod::kLearnedThenShortest:
      return "learned_then_shortest";
    case KnownMethod::kDirect:
      return "direct_following";
    case KnownMethod::kWaitObserve:
      return "wait_and_observe";
  }
  return "?";
}

KnownPolicies KnownPolicies::make(const KnownWorld& world, const std::vector<KnownTable>& tables) {
  KnownPolicies p;
  p.world = &world;
  p.by_location.resize(world.spec.locations.size());
  for (const KnownTable& t : tables)
    p.by_location[static_cast<std::size_t>(t.start)].emplace(world.robot_grid, t.result.q);
  return p;
}

sim::Rng known_policy_rng(std::uint64_t seed, std::uint64_t set_id, int trajectory, int run) {
  return sim::Rng(seed)
      .split(set_id)
      .split(static_cast<std::uint64_t>(trajectory))
      .split(static_cast<std::uint64_t>(run))
      .split(1);
}

KnownRunTrace run_known_method(const KnownPolicies& policies, const PersonTimeline& person, KnownMethod method,
                               int robot_start, sim::Rng policy_rng, const KnownBenchOptions& options) {
  const KnownWorld& world = *policies.world;
  const known::GridWorld& grid = world.robot_grid;
  const std::optional<known::FollowingPolicy>& policy = policies.by_location[static_cast<std::size_t>(person.start)];
  const bool learned = method == KnownMethod::kLearned || method == KnownMethod::kLearnedThenShortest;
  if (learned && !policy) throw std::invalid_argument("known bench: no Q-table for this start location");
  const int destination_target = world.robot_proxy(person.cell[static_cast<std::size_t>(person.arrival_step)]);
  KnownRunTrace trace;
  int robot = robot_start;
  trace.robot_cells.push_back(robot);
  const int limit = person.arrival_step + options.patience_steps;
  for (int t = 0; t < limit; ++t) {
    const std::size_t k = person.clamp(t);
    const bool arrived = t >= person.arrival_step;
    int action = known::kStay;
    switch (method) {
      case KnownMethod::kDirect:
        action = known::shortest_path_action(grid, world.robot_distances, robot, world.robot_proxy(person.cell[k]));
        break;
      case KnownMethod::kWaitObserve:
        action = arrived ? known::shortest_path_action(grid, world.robot_distances, robot, destination_target)
                         : known::kStay;
        break;
      case KnownMethod::kLearnedThenShortest:
        if (arrived) {
          action = known::shortest_path_action(grid, world.robot_distances, robot, destination_target);
          break;
        }
        [[fallthrough]];
      case KnownMethod::kLearned:
        action = policy->choose(robot, person.cell[k], person.predicted_cell[k], options.execution_epsilon, policy_rng);
        break;
    }
    const int next = grid.move(robot, action);
    if (next >= 0) {
      trace.outcome.distance_m += grid.action_length_m(action);
      robot = next;
    }
    trace.robot_cells.push_back(robot);
    trace.outcome.steps = t + 1;
    if (known_episode_done(world, person, t + 1, robot, options.task)) {
      trace.outcome.completed = true;
      break;
    }
  }
  return trace;
}

namespace {

double oracle_distance_m(const KnownWorld& world, const PersonTimeline& person, int start,
                         const KnownTaskOptions& task) {
  double best = std::numeric_limits<double>::infinity();
  for (int c = 0; c < world.robot_grid.cell_count(); ++c) {
    if (!world.robot_grid.passable(c) || !known_episode_done(world, person, person.arrival_step, c, task)) continue;
    best = std::min(best, world.robot_distances.at(start, c));
  }
  return best;
}

KnownVariantSummary summarize_variant(const KnownSetResult& r, KnownMethod method, int total_runs) {
  std::vector<double> d, d_direct, t, t_wait, oracle;
  int aborted = 0;
  for (int i = 0; i < total_runs; ++i) {
    const KnownRunOutcome* o = &r.outcomes[static_cast<std::size_t>(i) * kKnownMethodCount];
    const KnownRunOutcome& m = o[static_cast<int>(method)];
    if (!m.completed) {
      ++aborted;
      continue;
    }
    const KnownRunOutcome& direct = o[static_cast<int>(KnownMethod::kDirect)];
    const KnownRunOutcome& wait = o[static_cast<int>(KnownMethod::kWaitObserve)];
    if (!direct.completed || !wait.completed) continue;
    d.push_back(m.distance_m);
    d_direct.push_back(direct.distance_m);
    t.push_back(m.steps);
    t_wait.push_back(wait.steps);
    oracle.push_back(r.oracle_distance_m[static_cast<std::size_t>(i)]);
  }
  KnownVariantSummary s;
  s.evaluated_runs = static_cast<int>(d.size());
  s.local_minima_pct = total_runs > 0 ? 100.0 * aborted / total_runs : 0.0;
  if (d.empty()) {
    s.mean_distance_m = s.mean_direct_distance_m = s.distance_gain_pct = s.p_distance = std::nan("");
    s.mean_time_steps = s.mean_wait_time_steps = s.time_gain_pct = s.p_time = std::nan("");
    s.mean_oracle_distance_m = s.oracle_distance_gain_pct = std::nan("");
    return s;
  }
  s.mean_distance_m = mean(d);
  s.mean_direct_distance_m = mean(d_direct);
  s.distance_gain_pct = 100.0 - relative_percent(s.mean_distance_m, s.mean_direct_distance_m);
  s.p_distance = paired_t_test(d, d_direct).p_two_tailed;
  s.mean_time_steps = mean(t);
  s.mean_wait_time_steps = mean(t_wait);
  s.time_gain_pct = 100.0 - relative_percent(s.mean_time_steps, s.mean_wait_time_steps);
  s.p_time = paired_t_test(t, t_wait).p_two_tailed;
  s.mean_oracle_distance_m = mean(oracle);
  s.oracle_distance_gain_pct = 100.0 - relative_percent(s.mean_oracle_distance_m, s.mean_direct_distance_m);
  return s;
}

}  // namespace

KnownSetResult run_known_set(const KnownPolicies& policies, const std::vector<PersonTimeline>& trajectories,
                             const std::string& name, std::uint64_t set_id, const KnownBenchOptions& options,
                             ProgressSink& progress, const std::optional<RunRange>& range) {
  if (options.runs_per_trajectory < 1) throw std::invalid_argument("known bench: runs per trajectory must be >= 1");
  if (options.threads < 1) throw std::invalid_argument("known bench: threads must be >= 1");
  KnownSetResult r;
  r.name = name;
  r.trajectories = static_cast<int>(trajectories.size());
  r.runs = r.trajectories * options.runs_per_trajectory;
  const RunRange block = checked_run_range(range, r.runs);
  r.outcomes.assign(static_cast<std::size_t>(r.runs) * kKnownMethodCount, {});
  r.robot_starts.assign(static_cast<std::size_t>(r.runs), 0);
  r.oracle_distance_m.assign(static_cast<std::size_t>(r.runs), 0.0);
  SharedProgress shared(progress, name, static_cast<std::size_t>(block.size()));
  shared.start();
  parallel_for_indexed(
      options.threads, static_cast<std::size_t>(block.size()),
      [&](std::size_t offset) {
        const std::size_t item = static_cast<std::size_t>(block.begin) + offset;
        const int job = static_cast<int>(item);
        const int k = job / options.runs_per_trajectory, run = job % options.runs_per_trajectory;
        const PersonTimeline& person = trajectories[static_cast<std::size_t>(k)];
        sim::Rng start_rng = sim::Rng(options.seed)
                                 .split(set_id)
                                 .split(static_cast<std::uint64_t>(k))
                                 .split(static_cast<std::uint64_t>(run))
                                 .split(0);
        const int start =
            sample_robot_start(*policies.world, person.position.front(), options.task.robot_start_radius_m, start_rng);
        r.robot_starts[item] = start;
        r.oracle_distance_m[item] = oracle_distance_m(*policies.world, person, start, options.task);
        for (int m = 0; m < kKnownMethodCount; ++m) {
          r.outcomes[item * static_cast<std::size_t>(kKnownMethodCount) + static_cast<std::size_t>(m)] =
              run_known_method(policies, person, static_cast<KnownMethod>(m), start,
                               known_policy_rng(options.seed, set_id, k, run), options)
                  .outcome;
        }
      },
      &shared);
  if (block.size() == r.runs) summarize_known_set(r);
  return r;
}

void summarize_known_set(KnownSetResult& r) {
  if (r.outcomes.size() != static_cast<std::size_t>(r.runs) * kKnownMethodCount ||
      r.oracle_distance_m.size() != static_cast<std::size_t>(r.runs)) {
    throw std::invalid_argument("known bench: set '" + r.name + "' has " + std::to_string(r.oracle_distance_m.size()) +
                                " runs recorded, not " + std::to_string(r.runs));
  }
  r.baseline_aborted_runs = 0;
  for (int i = 0; i < r.runs; ++i) {
    const KnownRunOutcome* o = &r.outcomes[static_cast<std::size_t>(i) * kKnownMethodCount];
    if (!o[static_cast<int>(KnownMethod::kDirect)].completed ||
        !o[static_cast<int>(KnownMethod::kWaitObserve)].completed) {
      ++r.baseline_aborted_runs;
    }
  }
  r.learned = summarize_variant(r, KnownMethod::kLearned, r.runs);
  r.learned_then_shortest = summarize_variant(r, KnownMethod::kLearnedThenShortest, r.runs);
}

std::vector<int> known_set_runs(const KnownBenchReport& report, const KnownBenchOptions& options) {
  std::vector<int> runs;
  for (const std::vector<PersonTimeline>& set : report.set_timelines) {
    runs.push_back(static_cast<int>(set.size()) * options.runs_per_trajectory);
  }
  return runs;
}

KnownBenchReport run_known_benchmark(const KnownEnvironmentSpec& spec, const KnownBenchConfig& config,
                                     ProgressSink& progress) {
  const std::uint64_t seed = config.bench.seed;
  KnownBenchReport report{build_known_world(spec), {}, {}, {}, {}, {}, 0, {}};
  report.trajectories = generate_known_trajectories(report.world, config.trajectories, sim::derive_seed(seed, 1));
  report.predictor = train_known_predictor(report.world, report.trajectories.training, config.predictor);
  report.tables = train_known_tables(report.world, report.predictor, report.trajectories.training, config.learning,
                                     sim::derive_seed(seed, 2), config.bench.threads, progress);
  const KnownPolicies policies = KnownPolicies::make(report.world, report.tables);
  const int extra = config.bench.patience_steps + 1;
  std::vector<PersonTimeline> basic;
  for (const KnownTrajectory& t : report.trajectories.test_basic) {
    basic.push_back(make_person_timeline(report.world, report.predictor, t, extra));
  }
  report.set_timelines.push_back(basic);
  if (!report.trajectories.test_detour.empty()) {
    std::vector<PersonTimeline> cycles = basic;
    for (const KnownTrajectory& t : report.trajectories.test_detour) {
      cycles.push_back(make_person_timeline(report.world, report.predictor, t, extra));
    }
    report.set_timelines.push_back(cycles);
  }
  KnownBenchOptions bench = config.bench;
  bench.seed = sim::derive_seed(seed, 3);
  const std::vector<int> set_runs = known_set_runs(report, bench);
  for (const int n : set_runs) report.total_runs += n;
  report.run_range = config.shard ? shard_run_range(*config.shard, report.total_runs) : RunRange{0, report.total_runs};
  const char* names[] = {"basic", "with_cycles"};
  int first = 0;  // the set's first run in the numbering over all sets
  for (std::size_t i = 0; i < report.set_timelines.size(); ++i) {
    std::optional<RunRange> range;
    if (config.shard) {
      // The shard's block, clipped to this set and in its own numbering.
      const int begin = std::clamp(report.run_range.begin - first, 0, set_runs[i]);
      const int end = std::clamp(report.run_range.end - first, 0, set_runs[i]);
      range = RunRange{begin, end};
    }
    report.sets.push_back(run_known_set(policies, report.set_timelines[i], names[i], i, bench, progress, range));
    first += set_runs[i];
  }
  return report;
}

namespace {

// The largest distance of a trajectory's points from the segment start -> destination.
double max_offset_m(const KnownTrajectory& t) {
  const Point2 a = t.points.front(), b = t.points.back();
  double worst = 0.0;
  for (const Point2& p : t.points) worst = std::max(worst, point_segment_distance_m(p, a, b));
  return worst;
}

}  // namespace

KnownTestPathSummary summarize_test_paths(const std::vector<KnownTrajectory>& paths) {
  KnownTestPathSummary s;
  const double n = static_cast<double>(paths.size());
  std::size_t segments = 0, widened = 0;
  for (const KnownTrajectory& t : paths) {
    // Each term divided by n before the sum, as known-bench always summed them.
    s.mean_length_m += t.length_m() / n;
    s.mean_max_offset_m += max_offset_m(t) / n;
    segments += t.points.size() - 1;
    widened += static_cast<std::size_t>(t.widened_segments);
  }
  s.widened_segments_pct =
      100.0 * static_cast<double>(widened) / static_cast<double>(std::max<std::size_t>(1, segments));
  return s;
}

double successful_episodes_pct(const KnownTable& table, std::size_t last) {
  const std::vector<SarsaEpisodeStats>& curve = table.result.curve;
  const std::size_t tail = std::min(last, curve.size());
  int ok = 0;
  for (std::size_t i = curve.size() - tail; i < curve.size(); ++i) ok += curve[i].terminal ? 1 : 0;
  return 100.0 * ok / static_cast<double>(tail);
}

}  // namespace foresight

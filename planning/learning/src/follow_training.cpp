#include "foresight/planning/learning/follow_training.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "foresight/runtime/follow/follow_policy.hpp"

namespace foresight {

namespace {

// Eq. 31 variants (5.5.1).
constexpr double kEq31Epsilon = 0.35;
constexpr double kEq31RMax = 10000.0;
// The relative state: little exploration, less for the last quarter.
constexpr double kRelativeEpsilon = 0.1;
constexpr double kRelativeLateEpsilon = 0.02;
// The path reward: a run that does not meet the person costs as much as
// 200 m of driving (several of data/follow's routes; a price of 10 000
// drowns the metres in the noise of rare failures).
constexpr double kPathFailureCostM = 200.0;

// Checks an environment's inputs and sets its simulation up for learning:
// no records, waits become observations, the variant's filter, the map's
// shared filter tables.
void prepare_learning(const CompiledMap& map, std::size_t trajectories, std::size_t direct_paths,
                      FollowTrainingOptions& options) {
  if (trajectories == 0) throw std::invalid_argument("follow learning: no training trajectory");
  if (direct_paths != trajectories)
    throw std::invalid_argument("follow learning: one direct-following path per trajectory expected");
  options.simulation.record = false;
  options.simulation.record_particles_at_step = -1;
  options.simulation.convert_waits_to_observations = true;
  options.simulation.filter = options.variant.filter_options(options.simulation.filter);
  if (!options.simulation.filter_model) options.simulation.filter_model = follow::ParticleFilterModel::build(map);
}

// The path reward's return of one finished episode: minus the metres
// driven, the lateness charge per step the person waited at their
// destination, and the failure price when unmet (follow_reward's terms summed).
double episode_return(const follow::FollowEpisodeResult& r, const follow::PersonTrajectory& trajectory,
                      const FollowTrainingOptions& options) {
  const std::int64_t waited = std::max<std::int64_t>(0, r.steps - trajectory.arrival_step());
  return -r.robot_path_m - options.lateness_cost_m * static_cast<double>(waited) - (r.met ? 0.0 : options.r_max);
}

// "vouch": the return of `policy` on every walk of `walks`,
// kVouchEpisodesPerWalk episodes each, seeded from `seed` alone (the values
// and the rule see the same episodes, so their returns pair up).
std::vector<double> vouch_returns(const CompiledMap& map, const follow::FollowActionSpace& space,
                                  const std::vector<const follow::PersonTrajectory*>& walks,
                                  const follow::FollowPolicy& policy, std::uint64_t seed,
                                  const FollowTrainingOptions& options) {
  // The robot's filter, not training's smaller one: the check is of the
  // policy the robot will run.
  follow::FollowSimulationOptions simulation = options.simulation;
  simulation.filter.particle_count = follow::ParticleFilterOptions().particle_count;
  std::vector<double> out;
  for (std::size_t i = 0; i < walks.size(); ++i) {
    for (int e = 0; e < kVouchEpisodesPerWalk; ++e) {
      const std::uint64_t episode_seed =
          sim::derive_seed(seed, 5000011u + i * static_cast<std::uint64_t>(kVouchEpisodesPerWalk) + e);
      out.push_back(episode_return(follow::run_follow_episode(map, space, *walks[i], policy, episode_seed, simulation),
                                   *walks[i], options));
    }
  }
  return out;
}

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

// The one-sided 5 % point of the standard normal: the rule must be better
// than the values by more than chance before the values are dropped.
constexpr double kVouchZ = 1.6448536269514722;

// Whether the rule's returns beat the values' (paired, one-sided z test at 5 %).
bool rule_beats_values(const std::vector<double>& values, const std::vector<double>& rule) {
  const std::size_t n = values.size();
  if (n < 2) return false;
  double mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) mean += rule[i] - values[i];
  mean /= static_cast<double>(n);
  double var = 0.0;
  for (std::size_t i = 0; i < n; ++i) var += (rule[i] - values[i] - mean) * (rule[i] - values[i] - mean);
  var /= static_cast<double>(n - 1);
  if (!(var > 0.0)) return mean > 0.0;
  return mean / std::sqrt(var / static_cast<double>(n)) > kVouchZ;
}

}  // namespace

FollowTrainingOptions resolve_follow_training(const FollowTrainingOptions& given) {
  FollowTrainingOptions o = given;
  const bool path = o.variant.reward == follow::FollowReward::kPath;
  if (o.r_max == 0.0) o.r_max = path ? kPathFailureCostM : kEq31RMax;
  if (o.sarsa.epsilon_schedule.empty()) {
    if (o.variant.relative_state) {
      const int late = std::max(1, o.sarsa.max_episodes - o.sarsa.max_episodes / 4);
      o.sarsa.epsilon_schedule = {{0, kRelativeEpsilon}};
      if (late < o.sarsa.max_episodes) o.sarsa.epsilon_schedule.push_back({late, kRelativeLateEpsilon});
    } else {
      o.sarsa.epsilon_schedule = {{0, kEq31Epsilon}};
    }
  }
  if (o.variant.gamma > 0.0) o.sarsa.gamma = o.variant.gamma;
  if (o.variant.replacing_traces) o.sarsa.traces = TraceKind::kReplacing;
  return o;
}

FollowTrainingOptions::FollowTrainingOptions() {
  sarsa.epsilon_schedule.clear();
  sarsa.max_episodes = 4000;
  sarsa.max_steps_per_episode = 100;
  simulation.filter.particle_count = 200;
  simulation.max_steps = 100;
}

void validate(const FollowTrainingOptions& options) {
  validate(options.sarsa);
  if (options.variant.still_guard_steps < 0 || options.variant.min_visits < 0 || options.variant.search_steps < 0)
    throw std::invalid_argument("variant: still_guard_steps, min_visits and search_steps must be >= 0");
  if (!(options.variant.override_margin >= 0.0) || !std::isfinite(options.variant.override_margin))
    throw std::invalid_argument("variant: override_margin must be a finite number >= 0");
  if (!(options.variant.intercept_confidence >= 0.0 && options.variant.intercept_confidence <= 1.0))
    throw std::invalid_argument("variant: intercept_confidence must be in [0, 1]");
  if (!(options.r_max > 0.0) || !std::isfinite(options.r_max)) throw std::invalid_argument("r_max must be > 0");
  if (!(options.lateness_cost_m >= 0.0) || !std::isfinite(options.lateness_cost_m))
    throw std::invalid_argument("lateness_cost_m must be >= 0");
  if (options.threads < 1) throw std::invalid_argument("threads must be >= 1");
  if (options.simulation.max_steps < 1) throw std::invalid_argument("max_steps must be >= 1");
  if (options.simulation.filter.particle_count < 1) throw std::invalid_argument("particle count must be >= 1");
}

FollowLearningEnvironment::FollowLearningEnvironment(const CompiledMap& map, const follow::FollowActionSpace& space,
                                                     std::vector<const follow::PersonTrajectory*> trajectories,
                                                     std::vector<double> direct_path_m,
                                                     const FollowTrainingOptions& options)
    : map_(&map),
      space_(&space),
      states_(space, options.variant.seen_in_state),
      trajectories_(std::move(trajectories)),
      direct_path_m_(std::move(direct_path_m)),
      options_(options) {
  prepare_learning(*map_, trajectories_.size(), direct_path_m_.size(), options_);
}

namespace {

// The reward of one executed action (Eq. 31, or the path), and whether the
// episode ended; counts the meetings that earned R_max.
SarsaStep follow_reward(const CompiledMap& map, const follow::FollowActionSpace& space,
                        const follow::FollowSimulation& simulation, const follow::FollowAction& executed,
                        double direct_path_m, const FollowTrainingOptions& options, int& successes) {
  const follow::FollowContext& c = simulation.context();
  const double action_cost =
      executed.kind == follow::FollowActionKind::kMove ? map.edges[executed.edge.index()].length_m : 0.0;
  SarsaStep out;
  out.terminal = simulation.done();
  if (options.variant.reward == follow::FollowReward::kPath) {
    const bool waiting_for_robot = !simulation.met() && c.step > simulation.trajectory().arrival_step();
    const double unseen_m = options.unseen_weight > 0.0 && !c.person_visible && c.prediction.node.valid()
                                ? options.unseen_weight * space.robot_distance_to_m(c.robot_node, c.prediction.node)
                                : 0.0;
    out.reward = -action_cost - (waiting_for_robot ? options.lateness_cost_m : 0.0) - unseen_m -
                 (out.terminal && !simulation.met() ? options.r_max : 0.0);
    return out;
  }
  if (simulation.met() && simulation.robot_path_m() < direct_path_m) {
    out.reward = options.r_max;
    out.terminal = true;
    ++successes;
    return out;
  }
  const double to_destination = space.robot_distance_to_m(c.robot_node, simulation.destination_node());
  const double to_prediction =
      c.person_visible || !c.prediction.node.valid() ? 0.0 : space.robot_distance_to_m(c.robot_node, c.prediction.node);
  out.reward = -to_destination - to_prediction - action_cost;
  return out;
}

}  // namespace

int FollowLearningEnvironment::current_state() const { return states_.of(simulation_->context()); }

double FollowLearningEnvironment::potential(int state) const {
  const double d = space_->robot_distance_to_m(states_.robot_of(state), states_.predicted_of(state));
  return std::isfinite(d) ? -d : 0.0;
}

int FollowLearningEnvironment::exploited_action(int state, const QTable& q) const {
  if (!options_.variant.heuristic_prior) return q.greedy_action(state);
  if (rule_table_ != &q) {
    follow::FollowVariant rule = options_.variant;
    rule.min_visits = 0;  // the counts are still being collected
    rule_.emplace(*space_, q, rule);
    rule_table_ = &q;
  }
  const follow::FollowContext& c = simulation_->context();
  return space_->index_of(c.robot_node, rule_->decide_with(c, q, nullptr));
}

int FollowLearningEnvironment::reset(sim::Rng& rng) {
  current_ = static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(trajectories_.size()) - 1));
  simulation_.emplace(*map_, *space_, *trajectories_[current_], rng.next_u64(), options_.simulation);
  return current_state();
}

SarsaStep FollowLearningEnvironment::step(int state, int action, sim::Rng& /*rng*/) {
  const NodeId robot = states_.robot_of(state);
  const follow::FollowAction executed = simulation_->execute(space_->action(robot, action));
  SarsaStep out = follow_reward(*map_, *space_, *simulation_, executed, direct_path_m_[current_], options_, successes_);
  out.next_state = current_state();
  if (options_.variant.potential_shaping) {
    const double next = out.terminal ? 0.0 : potential(out.next_state);
    out.reward += options_.sarsa.gamma * next - potential(state);
  }
  return out;
}

FollowRelativeLearningEnvironment::FollowRelativeLearningEnvironment(
    const CompiledMap& map, const follow::FollowActionSpace& space,
    std::vector<const follow::PersonTrajectory*> trajectories, std::vector<double> direct_path_m,
    const FollowTrainingOptions& options)
    : map_(&map),
      space_(&space),
      features_(options.variant.feature_scale()),
      trajectories_(std::move(trajectories)),
      direct_path_m_(std::move(direct_path_m)),
      options_(options) {
  prepare_learning(map, trajectories_.size(), direct_path_m_.size(), options_);
}

void FollowRelativeLearningEnvironment::features_of_context(std::vector<int>& out) const {
  features_.active(follow::relative_follow_state(*space_, simulation_->context()), out);
}

void FollowRelativeLearningEnvironment::reset(sim::Rng& rng, std::vector<int>& features) {
  current_ = static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(trajectories_.size()) - 1));
  simulation_.emplace(*map_, *space_, *trajectories_[current_], rng.next_u64(), options_.simulation);
  features_of_context(features);
}

SarsaStep FollowRelativeLearningEnvironment::step(int action, sim::Rng& /*rng*/, std::vector<int>& features) {
  const follow::FollowAction requested = follow::relative_action_step(*space_, simulation_->context(), options_.variant,
                                                                      static_cast<follow::RelativeAction>(action));
  const follow::FollowAction executed = simulation_->execute(requested);
  const SarsaStep out =
      follow_reward(*map_, *space_, *simulation_, executed, direct_path_m_[current_], options_, successes_);
  if (!out.terminal) features_of_context(features);
  return out;
}

int FollowRelativeLearningEnvironment::exploited_action(const std::vector<int>& features, const QTable& weights) const {
  const follow::FollowVariant& v = options_.variant;
  if (v.still_guard_steps > 0 && simulation_->context().still_steps >= v.still_guard_steps)
    return static_cast<int>(follow::RelativeAction::kRule);
  if (!rule_) {
    follow::FollowVariant rule = v;
    rule.min_visits = 0;  // the counts are still being collected
    rule_.emplace(*space_, weights, rule);
  }
  return static_cast<int>(rule_->relative_choice(features, weights));
}

FollowTrainingResult train_follow_policies(const CompiledMap& map,
                                           const std::vector<follow::PersonTrajectory>& trajectories,
                                           const FollowTrainingOptions& given, ProgressSink& progress) {
  FollowTrainingOptions options = resolve_follow_training(given);
  validate(options);
  const follow::FollowActionSpace space(map);
  std::map<std::int32_t, std::vector<const follow::PersonTrajectory*>> by_start;
  for (const follow::PersonTrajectory& t : trajectories) {
    if (t.split != follow::TrajectorySplit::kTrain) continue;
    follow::validate_trajectory(t, map);
    by_start[t.from_destination].push_back(&t);
  }
  if (by_start.empty()) throw std::invalid_argument("follow training: no training trajectory");
  // The scale of the floor: the mean walk of all its training trajectories
  // (every start, so a --start job prices and tiles as the whole run does).
  double walk_sum_m = 0.0;
  int walks = 0;
  for (const follow::PersonTrajectory& t : trajectories) {
    if (t.split != follow::TrajectorySplit::kTrain) continue;
    walk_sum_m += t.length_m();
    ++walks;
  }
  const double mean_walk_m = walk_sum_m / walks;
  if (options.variant.walk_scaled_features) options.variant.walk_m = mean_walk_m;
  if (given.r_max == 0.0 && options.variant.failure_walks > 0.0 &&
      options.variant.reward == follow::FollowReward::kPath)
    options.r_max = options.variant.failure_walks * mean_walk_m;
  if (!options.only_start.empty()) {
    for (auto it = by_start.begin(); it != by_start.end();) {
      it = map.destinations[static_cast<std::size_t>(it->first)].name == options.only_start ? std::next(it)
                                                                                            : by_start.erase(it);
    }
    if (by_start.empty()) {
      std::string starts;
      for (const std::string& name : follow_training_starts(map, trajectories))
        starts += (starts.empty() ? "" : ", ") + name;
      throw std::invalid_argument("follow training: start '" + options.only_start +
                                  "' has no training trajectory (starts: " + starts + ")");
    }
  }

  options.simulation.filter_model = follow::ParticleFilterModel::build(map);  // one for every episode
  // Direct following's path on each training trajectory: the success bar of Eq. 31.
  const follow::DirectFollowingPolicy direct(space);
  std::map<std::int32_t, std::vector<double>> direct_path_m;
  std::map<std::int32_t, double> direct_failed_pct;
  for (const auto& [start, list] : by_start) {
    int failed = 0;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const follow::FollowEpisodeResult r = follow::run_follow_episode(
          map, space, *list[i], direct, sim::derive_seed(options.sarsa.seed, 1000003u + i), options.simulation);
      direct_path_m[start].push_back(r.met ? r.robot_path_m : std::numeric_limits<double>::infinity());
      failed += r.met ? 0 : 1;
    }
    direct_failed_pct[start] = 100.0 * failed / static_cast<double>(list.size());
  }

  std::vector<SarsaProblem> problems;
  for (const auto& [start, list] : by_start) {
    SarsaProblem p;
    p.name = map.destinations[static_cast<std::size_t>(start)].name;
    p.options = options.sarsa;
    p.options.seed = sim::derive_seed(options.sarsa.seed, static_cast<std::uint64_t>(start));
    // Every decision takes at least one step: the simulation's limit ends the episode.
    for (const follow::PersonTrajectory* t : list)
      p.options.max_steps_per_episode = static_cast<int>(
          std::max<std::int64_t>(p.options.max_steps_per_episode, follow::follow_step_limit(*t, options.simulation)));
    const auto* trajectories_of_start = &list;
    const auto* direct_of_start = &direct_path_m.at(start);
    if (options.variant.relative_state) {
      p.make_linear_environment = [&map, &space, trajectories_of_start, direct_of_start, &options]() {
        return std::make_unique<FollowRelativeLearningEnvironment>(map, space, *trajectories_of_start, *direct_of_start,
                                                                   options);
      };
    } else {
      p.make_environment = [&map, &space, trajectories_of_start, direct_of_start, &options]() {
        return std::make_unique<FollowLearningEnvironment>(map, space, *trajectories_of_start, *direct_of_start,
                                                           options);
      };
    }
    problems.push_back(std::move(p));
  }
  std::vector<SarsaResult> learned = train_many(problems, options.threads, progress);

  FollowTrainingResult result;
  std::size_t k = 0;
  int trajectory_count = 0;
  for (const auto& [start, list] : by_start) {
    FollowTableResult t;
    t.start_destination = problems[k].name;
    t.training_trajectories = static_cast<int>(list.size());
    t.direct_failed_pct = direct_failed_pct[start];
    t.learning = std::move(learned[k]);
    if (options.variant.vouch_values && options.variant.relative_state && options.variant.min_visits > 0) {
      // Drop the values where the rule alone returns more on this start's
      // own training walks (beyond chance): no action then counts as tried,
      // so the robot takes the rule's step from that start (relative_choice).
      follow::FollowVariant rule_variant = options.variant;
      rule_variant.heuristic_only = true;
      const follow::LearnedFollowPolicy values(space, t.learning.q, options.variant, &t.learning.visits);
      const follow::LearnedFollowPolicy rule(space, rule_variant);
      const std::uint64_t seed = sim::derive_seed(problems[k].options.seed, 7000003u);
      const std::vector<double> with_values = vouch_returns(map, space, list, values, seed, options);
      const std::vector<double> with_rule = vouch_returns(map, space, list, rule, seed, options);
      t.vouch_values_return = mean_of(with_values);
      t.vouch_rule_return = mean_of(with_rule);
      t.values_kept = !rule_beats_values(with_values, with_rule);
      if (!t.values_kept)
        std::fill(t.learning.visits.mutable_values().begin(), t.learning.visits.mutable_values().end(), 0.0);
      char verdict[160];
      std::snprintf(verdict, sizeof verdict, "%s: values %.17g, rule %.17g", t.values_kept ? "values" : "rule",
                    t.vouch_values_return, t.vouch_rule_return);
      result.file.manifest["vouch." + t.start_destination] = verdict;
    }
    result.file.tables.push_back({t.start_destination, t.learning.q});
    if (options.variant.min_visits > 0)
      result.file.tables.push_back({follow::visits_table_name(t.start_destination), t.learning.visits});
    result.tables.push_back(std::move(t));
    trajectory_count += static_cast<int>(list.size());
    ++k;
  }
  auto& m = result.file.manifest;
  m["state_space"] =
      options.variant.relative_state
          ? std::string(follow::FollowFeatures::description())
          : "follow-graph-v1: s = robot_node * N + predicted_node" +
                std::string(options.variant.seen_in_state ? " (+ N * N while the person is in view)" : "") +
                ", N = " + std::to_string(map.node_count());
  for (const auto& [key, value] : options.variant.to_manifest()) m[key] = value;
  m["actions"] = options.variant.relative_state
                     ? "0 rule, 1 ahead, 2 hold (follow_relative_actions.hpp)"
                     : "0 wait, 1 observe, 2 + j move to the j-th robot-passable neighbour (ascending node id)";
  m["graph_fingerprint"] = follow::follow_graph_fingerprint(map);
  m["alpha"] = std::to_string(options.sarsa.alpha);
  m["gamma"] = std::to_string(options.sarsa.gamma);
  m["lambda"] = std::to_string(options.sarsa.lambda);
  m["traces"] = options.sarsa.traces == TraceKind::kReplacing ? "replacing" : "accumulating";
  m["epsilon_schedule"] = format_epsilon_schedule(options.sarsa.epsilon_schedule);
  m["episodes"] = std::to_string(options.sarsa.max_episodes);
  m["max_steps"] = std::to_string(options.sarsa.max_steps_per_episode);
  m["r_max"] = std::to_string(options.r_max);
  m["seed"] = std::to_string(options.sarsa.seed);
  m["particles"] = std::to_string(options.simulation.filter.particle_count);
  m["prediction_steps"] = std::to_string(options.simulation.filter.prediction_steps);
  m["training_trajectories"] = std::to_string(trajectory_count);
  return result;
}

std::vector<std::string> follow_training_starts(const CompiledMap& map,
                                                const std::vector<follow::PersonTrajectory>& trajectories) {
  std::set<std::int32_t> starts;
  for (const follow::PersonTrajectory& t : trajectories) {
    if (t.split == follow::TrajectorySplit::kTrain) starts.insert(t.from_destination);
  }
  std::vector<std::string> names;
  for (const std::int32_t s : starts) {
    if (s < 0 || static_cast<std::size_t>(s) >= map.destinations.size()) continue;  // validate_trajectory refuses it
    names.push_back(map.destinations[static_cast<std::size_t>(s)].name);
  }
  return names;
}

LearningCurveSummary summarize_learning_curve(const std::vector<SarsaEpisodeStats>& curve, double r_max) {
  const std::size_t n = curve.size(), tenth = std::max<std::size_t>(1, n / 10);
  auto mean_return = [&](std::size_t from, std::size_t to) {
    double sum = 0.0;
    for (std::size_t k = from; k < to; ++k) sum += curve[k].total_reward;
    return to > from ? sum / static_cast<double>(to - from) : std::nan("");
  };
  auto success_pct = [&](std::size_t from, std::size_t to) {
    std::size_t hits = 0;
    for (std::size_t k = from; k < to; ++k) {
      const SarsaEpisodeStats& e = curve[k];
      hits += (e.outcome >= 0 ? e.outcome == 1 : e.terminal && e.total_reward > 0.5 * r_max) ? 1 : 0;
    }
    return to > from ? 100.0 * static_cast<double>(hits) / static_cast<double>(to - from) : std::nan("");
  };
  LearningCurveSummary s;
  const std::size_t first_end = std::min(tenth, n), last_begin = n >= tenth ? n - tenth : 0;
  s.mean_return_first = mean_return(0, first_end);
  s.mean_return_last = mean_return(last_begin, n);
  s.success_first_pct = success_pct(0, first_end);
  s.success_last_pct = success_pct(last_begin, n);
  return s;
}

}  // namespace foresight

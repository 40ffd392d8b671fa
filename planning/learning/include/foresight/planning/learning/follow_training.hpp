#pragma once
// SARSA(λ) learning of the chapter-5 following policy (dissertation 5.4,
// Algorithm 1, Eq. 30, 31) on the shared learner (sarsa_lambda.hpp).
//
// One Q-table per start destination, trained on the training trajectories
// that start there; the tables are independent problems trained in parallel
// (train_many), so the result does not depend on the thread count.
//
// Episode: a training trajectory drawn uniformly, simulated by
// FollowSimulation (the same world the benchmark uses) with the episode's
// seed. State s = (robot node, predicted node i = 3 steps ahead); actions
// wait / observe / move to a robot-passable neighbour (follow_actions.hpp).
// Reward after each action (Eq. 31):
//   r = R_max                                       when the robot meets the person at the
//                                                   final destination by a shorter path
//                                                   than direct following on that trajectory;
//   r = -A*(x_r, x_D) - v A*(x_r, x_pred) - C       otherwise,
// A* = the robot's shortest-path length on the graph (the compiled table;
// an unreachable predicted node counts through its robot proxy), v = 0 while
// the person is in view and 1 otherwise, C = the edge length for a move and 0
// for waiting and observing. Meeting the person (with or without R_max) and
// running out of time end the episode. Direct following's path on each
// training trajectory is simulated once (its own seed) before learning; when
// direct following fails on a trajectory any meeting counts as shorter.
// With the variant's potential-based shaping the learner sees
// r + γΦ(s') − Φ(s), Φ(s) = −A*(robot node, predicted node of s), Φ = 0 at
// the end (Ng et al. 1999: the optimal policy is kept).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "foresight/planning/learning/sarsa_lambda.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/progress.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/follow/follow_actions.hpp"
#include "foresight/runtime/follow/follow_policy.hpp"
#include "foresight/runtime/follow/follow_simulation.hpp"
#include "foresight/runtime/follow/follow_states.hpp"
#include "foresight/runtime/follow/follow_variant.hpp"
#include "foresight/runtime/follow/person_trajectory.hpp"

namespace foresight {

struct FollowTrainingOptions {
  FollowTrainingOptions();
  SarsaOptions sarsa;                          // ε 0.35, 4000 episodes of at most 100 steps (5.5.1)
  double r_max = 10000.0;                      // R_max of Eq. 31
  follow::FollowSimulationOptions simulation;  // particle_count defaults to 200 for learning speed
  int threads = 1;                             // >= 1; the tables do not depend on it
  // The dissertation's method as written, or a measured change of it
  // (follow_variant.hpp). Its replacing_traces overrides sarsa.traces.
  follow::FollowVariant variant;
  // Non-empty: train only the tables of this start destination (follow-train
  // --start, one job per start on a cluster). Each start's tables depend on
  // its own trajectories and seeds only, so they equal that start's tables
  // of a run over all starts.
  std::string only_start;
};
// Throws std::invalid_argument naming the first bad field.
void validate(const FollowTrainingOptions& options);

// The MDP of one start destination as a SarsaEnvironment.
class FollowLearningEnvironment final : public SarsaEnvironment {
 public:
  // `trajectories` all start at the same destination; `direct_path_m[i]` is
  // direct following's path on trajectories[i] (+inf when it failed). The
  // map, space and trajectories must outlive the environment.
  FollowLearningEnvironment(const CompiledMap& map, const follow::FollowActionSpace& space,
                            std::vector<const follow::PersonTrajectory*> trajectories,
                            std::vector<double> direct_path_m, const FollowTrainingOptions& options);

  int state_count() const override { return states_.count(); }
  int action_count(int state) const override { return states_.action_count(state); }
  int reset(sim::Rng& rng) override;
  SarsaStep step(int state, int action, sim::Rng& rng) override;
  // With a heuristic prior (variant.heuristic_prior): the run-time rule
  // (LearnedFollowPolicy::decide_with) on the live table; else the greedy action.
  int exploited_action(int state, const QTable& q) const override;

  // The simulation of the current episode (after reset()).
  const follow::FollowSimulation& simulation() const { return *simulation_; }
  // Episodes so far that ended with R_max.
  int successes() const { return successes_; }

 private:
  int current_state() const;
  double potential(int state) const;

  const CompiledMap* map_;
  const follow::FollowActionSpace* space_;
  follow::FollowStates states_;
  std::vector<const follow::PersonTrajectory*> trajectories_;
  std::vector<double> direct_path_m_;
  FollowTrainingOptions options_;
  std::size_t current_ = 0;
  std::optional<follow::FollowSimulation> simulation_;
  int successes_ = 0;
  // The prior's rule, bound to the learner's table on first use.
  mutable std::optional<follow::LearnedFollowPolicy> rule_;
  mutable const QTable* rule_table_ = nullptr;
};

struct FollowTableResult {
  std::string start_destination;  // the table's name
  int training_trajectories = 0;
  SarsaResult learning;            // Q-table, visit counts and learning curve
  double direct_failed_pct = 0.0;  // of its training trajectories
};

struct FollowTrainingResult {
  // Tables named by start destination (and their visit counts, named by
  // visits_table_name(), when the variant falls back), plus the manifest
  // with the variant's "variant.*" keys.
  QTableFile file;
  std::vector<FollowTableResult> tables;  // in destination order
};

// How learning went, from one table's learning curve: the mean return and
// the share of successful episodes (ended in the goal with a return above
// R_max / 2: met at the destination by a path shorter than direct following)
// over the first and the last tenth of the episodes (at least one episode
// each). NaN for an empty curve.
struct LearningCurveSummary {
  double mean_return_first = 0.0, mean_return_last = 0.0;
  double success_first_pct = 0.0, success_last_pct = 0.0;
};
LearningCurveSummary summarize_learning_curve(const std::vector<SarsaEpisodeStats>& curve, double r_max);

// The start destinations that get tables, in table order (destination
// order): those of the training trajectories (split kTrain).
std::vector<std::string> follow_training_starts(const CompiledMap& map,
                                                const std::vector<follow::PersonTrajectory>& trajectories);

// Trains one table per start destination of `training` (trajectories with
// split kTrain; others are ignored), or of options.only_start alone.
// Progress: stage "sarsa". Throws std::invalid_argument for no training
// trajectory, an only_start without any, or a bad option.
FollowTrainingResult train_follow_policies(const CompiledMap& map,
                                           const std::vector<follow::PersonTrajectory>& trajectories,
                                           const FollowTrainingOptions& options, ProgressSink& progress);

}  // namespace foresight

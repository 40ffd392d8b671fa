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
//
// The relative state (variant "relative", follow_relative_state.hpp) is
// learned by linear SARSA(λ) (linear_sarsa_lambda.hpp) over its tile-coded
// features, with the relative actions (follow_relative_actions.hpp); the
// action exploited with probability 1 − ε is the run-time choice (the rule
// unless another action is worth more than the margin above it). With the
// path reward (variant "pathcost") the reward after each action is −C, and
// −C − R_max when the episode ends unmet; γ = 1.
//
// Episodes last until the simulation's step limit (follow_simulation.hpp);
// the learner's step cap is raised to it where the walks are long.
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "foresight/planning/learning/linear_sarsa_lambda.hpp"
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
  SarsaOptions sarsa;  // ε 0.35, 4000 episodes of at most 100 steps (5.5.1)
  // R_max of Eq. 31 (the path reward: the price of not meeting); 0: the
  // variant's (resolve_follow_training).
  double r_max = 0.0;
  // The path reward: metres charged per step the person waits at their
  // destination for the robot (a wait costs no metres, but a late robot
  // keeps the person waiting; without it holding back is free until the
  // time runs out).
  double lateness_cost_m = 1.0;
  // The path reward: Eq. 31's second term, scaled: while the person is out
  // of view, this times A*(x_r, x_pred) per step (losing the person is what
  // makes a run fail; 0: off).
  double unseen_weight = 0.0;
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

// The options with the variant's learning defaults where they are left open:
// Eq. 31 variants ε 0.35 throughout (5.5.1) and R_max 10 000; the relative
// state ε 0.1, then 0.02 for the last quarter of the episodes (its values
// are those of the policy that explores, so little exploration late), and
// with the path reward a failure priced at 200 m. Chosen on data/follow's
// training trajectories (docs/following.md, "Variants"). The variant's γ
// replaces sarsa.gamma when set.
FollowTrainingOptions resolve_follow_training(const FollowTrainingOptions& options);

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

// The relative state's MDP of one start destination, for linear SARSA(λ).
class FollowRelativeLearningEnvironment final : public LinearSarsaEnvironment {
 public:
  // As FollowLearningEnvironment.
  FollowRelativeLearningEnvironment(const CompiledMap& map, const follow::FollowActionSpace& space,
                                    std::vector<const follow::PersonTrajectory*> trajectories,
                                    std::vector<double> direct_path_m, const FollowTrainingOptions& options);

  int feature_count() const override { return features_.count(); }
  int action_count() const override { return follow::kRelativeActionCount; }
  void reset(sim::Rng& rng, std::vector<int>& features) override;
  SarsaStep step(int action, sim::Rng& rng, std::vector<int>& features) override;
  // The run-time choice (LearnedFollowPolicy::relative_choice) on the live
  // weights; the rule while the variant's guard holds.
  int exploited_action(const std::vector<int>& features, const QTable& weights) const override;

  // Met the person in time.
  int episode_outcome() const override { return simulation_ && simulation_->met() ? 1 : 0; }

  const follow::FollowSimulation& simulation() const { return *simulation_; }
  int successes() const { return successes_; }

 private:
  void features_of_context(std::vector<int>& out) const;

  const CompiledMap* map_;
  const follow::FollowActionSpace* space_;
  follow::FollowFeatures features_;
  std::vector<const follow::PersonTrajectory*> trajectories_;
  std::vector<double> direct_path_m_;
  FollowTrainingOptions options_;
  std::size_t current_ = 0;
  std::optional<follow::FollowSimulation> simulation_;
  int successes_ = 0;
  mutable std::optional<follow::LearnedFollowPolicy> rule_;
};

struct FollowTableResult {
  std::string start_destination;  // the table's name
  int training_trajectories = 0;
  SarsaResult learning;            // Q-table, visit counts and learning curve
  double direct_failed_pct = 0.0;  // of its training trajectories
  // The variant's "vouch" check (follow_variant.hpp): the mean return of the
  // learned values and of the rule alone on this start's training walks
  // (kVouchEpisodesPerWalk seeded episodes each, the path reward, the
  // robot's 1000 particles), and whether the values were kept (dropped where
  // the rule returns more, paired one-sided z test at 5 %); without the
  // check, NaN and true.
  double vouch_values_return = std::nan("");
  double vouch_rule_return = std::nan("");
  bool values_kept = true;
};

// The "vouch" check's episodes per training walk, for the values and for the rule.
inline constexpr int kVouchEpisodesPerWalk = 4;

struct FollowTrainingResult {
  // Tables named by start destination (and their visit counts, named by
  // visits_table_name(), when the variant falls back), plus the manifest
  // with the variant's "variant.*" keys.
  QTableFile file;
  std::vector<FollowTableResult> tables;  // in destination order
};

// How learning went, from one table's learning curve: the mean return and
// the share of successful episodes (the environment's verdict where it gives
// one: met in time, the path reward; else ended in the goal with a return
// above R_max / 2: met at the destination by a path shorter than direct
// following) over the first and the last tenth of the episodes (at least
// one episode each). NaN for an empty curve.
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

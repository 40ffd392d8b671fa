#pragma once
// Learning the chapter-4 navigation policy (dissertation 4.3, 4.4.3): a
// SarsaEnvironment over the relative states of Eq. 28 for the generic
// SARSA(λ) learner (sarsa_lambda.hpp), one Q-table per start location.
//
// An episode replays a training trajectory from that start (drawn
// uniformly); the robot starts on a grid cell whose centre lies within 0.6 m
// of the person's start. Per step the robot executes one of the nine actions
// (a move the grid world forbids leaves it where it is), the person advances
// one step along its trajectory, and the reward is Eq. 29:
//   r_t = R_max                                        if the episode ends (t = T)
//   r_t = -A*(x^r_t, x^h_{t+i}) + (dist^h_t - dist^r_t)  otherwise
// (metres; A* on the robot grid to the predicted cell, or to the robot cell
// nearest to it where the robot does not fit; dist = distance travelled
// since the start). The episode ends (T) when the person has arrived and
// the robot is closer than 1.2 m to the person's destination; it is aborted
// after 100 steps. R_max is paid at T only when the robot got there "via a
// shorter path compared to the direct following strategy" (4.3.3): direct
// following is simulated from the same robot start on the same trajectory
// at reset (when it does not get there, any meeting counts). With
// `r_max_needs_shorter_path` off, R_max is paid at every T (the reading
// before this was measured; docs/following-analysis.md).
#include <cstdint>
#include <vector>

#include "foresight/planning/learning/known_prediction.hpp"
#include "foresight/planning/learning/known_world.hpp"
#include "foresight/planning/learning/sarsa_lambda.hpp"
#include "foresight/runtime/known/relative_state.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight {

struct KnownTaskOptions {
  double r_max = 10000.0;         // R_max (4.4.3)
  double success_radius_m = 1.2;  // robot to the person's destination (4.4.3)
  double robot_start_radius_m = 0.6;
  // 4.3.3: the terminal reward needs a shorter path than direct following's.
  bool r_max_needs_shorter_path = true;
};

struct KnownLearningOptions {
  KnownTaskOptions task;
  SarsaOptions sarsa = default_sarsa();
  static SarsaOptions default_sarsa() {
    SarsaOptions o;
    o.max_episodes = 12000;                        // "a minimum of 12,000 learning episodes"
    o.max_steps_per_episode = 100;                 // 4.4.3
    o.epsilon_schedule = {{0, 0.4}, {6000, 0.2}};  // 0.4, then 0.2 "after a certain number of iterations"
    // The dissertation gives no α, γ, λ for chapter 4. γ = 0.8 was chosen
    // over the learner's default 0.95 on known_a with seeds 1, 11, 12, 13
    // (docs/following-known-poses.md): with R_max = 10000 a high γ makes
    // arriving one step earlier worth far more than metres saved.
    o.gamma = 0.8;
    return o;
  }
};

// The robot's start: a uniformly drawn robot-passable cell whose centre lies
// within `radius_m` of `person_start` (the nearest robot cell if none does).
int sample_robot_start(const KnownWorld& world, Point2 person_start, double radius_m, sim::Rng& rng);

// True when the episode is over: the person has arrived (t >= arrival) and the
// robot's cell centre is closer than success_radius_m to the destination.
bool known_episode_done(const KnownWorld& world, const PersonTimeline& person, int t, int robot_cell,
                        const KnownTaskOptions& task);

// Eq. 29's non-terminal reward after a step to time t.
double known_step_reward(const KnownWorld& world, const PersonTimeline& person, int t, int robot_cell,
                         double robot_travelled_m);

// Direct following's distance (every step one shortest-path move toward the
// person's cell) from `robot_cell` until the episode is done, or +inf when it
// is not done within `limit_steps`.
double known_direct_distance_m(const KnownWorld& world, const PersonTimeline& person, int robot_cell,
                               const KnownTaskOptions& task, int limit_steps);

class KnownFollowingEnvironment final : public SarsaEnvironment {
 public:
  // `timelines` are this start's training trajectories (at least one), each
  // prepared for arrival + max steps.
  KnownFollowingEnvironment(const KnownWorld& world, std::vector<PersonTimeline> timelines, KnownTaskOptions task,
                            int limit_steps = 100);

  int state_count() const override { return states_.state_count(); }
  int action_count(int) const override { return known::kActionCount; }
  int reset(sim::Rng& rng) override;
  SarsaStep step(int state, int action, sim::Rng& rng) override;

 private:
  int state() const;
  const KnownWorld* world_;
  std::vector<PersonTimeline> timelines_;
  KnownTaskOptions task_;
  known::RelativeStateSpace states_;
  const PersonTimeline* person_ = nullptr;
  int t_ = 0;
  int robot_ = 0;
  double robot_travelled_m_ = 0.0;
  double direct_m_ = 0.0;  // direct following's distance on this episode (+inf when it fails)
  int limit_steps_ = 100;  // the episode's step limit (the learner's)
};

struct KnownTable {
  int start = 0;  // location index
  SarsaResult result;
};

// One table per start location (world.starts), trained in parallel with
// train_many; table k's seed is derive_seed(seed, start location index).
std::vector<KnownTable> train_known_tables(const KnownWorld& world, const KnownPredictor& predictor,
                                           const std::vector<KnownTrajectory>& training,
                                           const KnownLearningOptions& options, std::uint64_t seed, int threads,
                                           ProgressSink& progress);

}  // namespace foresight

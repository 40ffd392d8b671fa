#pragma once
// The person side of a chapter-4 episode, prepared offline: the softened-MDP
// predictor trained from the training trajectories (reward weights by
// maximum likelihood, destination priors by counting, 4.2), and per
// trajectory the person's position, cell and predicted cell (i = 3 steps
// ahead, Eq. 27) at every time step. The person's motion does not depend on
// the robot, so this is computed once per trajectory and shared by every
// learning episode and test run that replays it.
//
// Time: one step lasts cell / robot speed (0.6 s); the person advances
// speed_mps times that along its polyline per step and stays at the
// destination after arriving (arrival_step = first step at the destination).
#include <vector>

#include "foresight/planning/learning/known_trajectories.hpp"
#include "foresight/planning/learning/known_world.hpp"
#include "foresight/runtime/known/soft_mdp.hpp"

namespace foresight {

struct KnownPredictor {
  known::SoftMdp mdp;  // one goal per location (goal index = location index)
  // priors[start][destination] = share of training trajectories from `start`
  // that end at `destination` (4.2 footnote: learned by counting).
  std::vector<std::vector<double>> priors;
  int prediction_steps = 3;     // i (4.4.3)
  double log_likelihood = 0.0;  // of the training transitions under the chosen weights
};

struct KnownPredictorOptions {
  int prediction_steps = 3;
  // Candidate reward weights; the pair with the highest likelihood of the
  // training trajectories' cell transitions under the soft policies wins
  // (maximum-entropy IRL's objective, searched on this grid).
  std::vector<double> step_costs_per_m = {4.0, 6.0, 8.0, 12.0};
  std::vector<double> obstacle_weights = {0.0, 0.1, 0.3, 1.0};
  double obstacle_range_m = 0.8;
};

// The person's cell (person grid, nearest passable cell) at steps 0..arrival.
std::vector<int> person_cells(const KnownWorld& world, const KnownTrajectory& t);

KnownPredictor train_known_predictor(const KnownWorld& world, const std::vector<KnownTrajectory>& training,
                                     const KnownPredictorOptions& options);

struct PersonTimeline {
  int start = 0, destination = 0;  // location indices
  Point2 destination_position;
  int arrival_step = 0;
  std::vector<Point2> position;     // per step 0..size-1 (the last entry holds after that)
  std::vector<int> cell;            // person's cell
  std::vector<int> predicted_cell;  // x^h_{t+i}
  std::vector<double> travelled_m;  // dist^h_t
  std::size_t clamp(int t) const {
    return static_cast<std::size_t>(std::min<int>(t, static_cast<int>(cell.size()) - 1));
  }
};

// Steps 0..arrival + extra_steps.
PersonTimeline make_person_timeline(const KnownWorld& world, const KnownPredictor& predictor,
                                    const KnownTrajectory& trajectory, int extra_steps);

}  // namespace foresight

#pragma once
// Destination and position prediction with a softened MDP (dissertation 4.2,
// after Ziebart et al. 2009, Eq. 19-27) on the person's chapter-4 grid.
//
// States are the person-passable cells, actions the nine grid actions
// (T(s, a) deterministic). The reward of an action is a cost per metre
// walked plus a penalty inversely proportional to the clearance of the cell
// it leads to, zero beyond a range (4.2: "inversely proportional to the
// distance from obstacles within a certain range"):
//   R(s, a) = -θ_len · L(a) - θ_obs · max(0, 1/d(T(s, a)) - 1/range)
// where L(stay) = cell size (standing costs a step of time like walking one
// cell), L(straight) = cell size, L(diagonal) = √2 · cell size, and d is the
// clearance of the target cell's centre (at least 5 cm, so the penalty stays finite).
//
// Soft value iteration per destination C (Eq. 20, 21, with softmax Eq. 19):
//   Q_C(s, a) = R(s, a) + V_C(T(s, a)),   V_C(s) = log Σ_a exp Q_C(s, a),   V_C(C) = 0
// iterated from V_C = -∞ (except C) until no value changes by more than the
// tolerance. It converges when the rewards are negative enough that the
// soft sum over paths is finite (roughly Σ_a e^{R(s,a)} < 1); otherwise
// build() throws.
//
// Posterior (Eq. 22-24):  P(C | ζ_{A→B}) ∝ exp(R(ζ_{A→B}) + V_C(B) - V_C(A)) P(C).
// Future (Eq. 25-27): the person's soft policy toward C,
//   π_C(a | s) = exp(Q_C(s, a) - V_C(s))   (C absorbing),
// propagated i steps from B and mixed with the posterior; the predicted
// position is the most probable cell of that mixture.
#include <vector>

#include "foresight/runtime/known/grid_world.hpp"

namespace foresight::known {

struct SoftMdpReward {
  double step_cost_per_m = 6.0;   // θ_len, per metre
  double obstacle_weight = 0.2;   // θ_obs, per 1/m
  double obstacle_range_m = 0.8;  // no penalty at larger clearance
};

struct SoftValueIterationOptions {
  int max_iterations = 10000;
  double tolerance = 1e-10;
};

class SoftMdp {
 public:
  // One value function per goal cell (each must be passable in `person_grid`).
  // Throws std::invalid_argument for a bad goal, bad weights, or a value
  // iteration that does not converge.
  static SoftMdp build(const GridWorld& person_grid, const std::vector<int>& goal_cells, const SoftMdpReward& reward,
                       const SoftValueIterationOptions& options = {});

  const GridWorld& grid() const { return grid_; }
  const SoftMdpReward& reward_weights() const { return weights_; }
  int goal_count() const { return static_cast<int>(goals_.size()); }
  int goal_cell(int goal) const { return goals_[static_cast<std::size_t>(goal)]; }
  int iterations(int goal) const { return iterations_[static_cast<std::size_t>(goal)]; }

  // R(s, a) for an allowed action (Eq. 29's person-side counterpart).
  double reward(int cell, int action) const;
  // R of the step from cell `from` to cell `to` (a grid action when the two are
  // neighbours; otherwise the same formula with the straight-line length).
  double transition_reward(int from, int to) const;
  // Eq. 24 over consecutive cells of `cells`.
  double trajectory_reward(const std::vector<int>& cells) const;
  // V(s → C) (Eq. 21); -inf where C cannot be reached or s is not passable.
  double value(int goal, int cell) const {
    return values_[static_cast<std::size_t>(goal) * static_cast<std::size_t>(grid_.cell_count()) +
                   static_cast<std::size_t>(cell)];
  }
  // Q_C(s, a) (Eq. 20); -inf for a disallowed action.
  double q(int goal, int cell, int action) const;
  // π_C(a | s); the goal cell stays with probability 1.
  double policy(int goal, int cell, int action) const;

  // Eq. 23 for the observed cells ζ_{A→B} (prefix.front() = A, back() = B),
  // with the prior P(dest C) per goal; returns one probability per goal (all
  // zero if no goal with a positive prior is reachable). Throws
  // std::invalid_argument for an empty prefix or a prior of the wrong size.
  std::vector<double> destination_posterior(const std::vector<int>& prefix, const std::vector<double>& priors) const;
  // Eq. 27 summed over the trajectories of `steps` steps from `current`: the
  // probability of each cell being the person's cell then.
  std::vector<double> future_cell_distribution(int current, const std::vector<double>& posterior, int steps) const;
  // The most probable cell of future_cell_distribution (ties to the lower index).
  int predict_cell(int current, const std::vector<double>& posterior, int steps) const;

 private:
  GridWorld grid_;
  SoftMdpReward weights_;
  std::vector<int> goals_;
  std::vector<double> penalty_;  // per cell: obstacle term of the reward of entering it
  std::vector<double> values_;   // goals x cells
  std::vector<int> iterations_;
};

}  // namespace foresight::known

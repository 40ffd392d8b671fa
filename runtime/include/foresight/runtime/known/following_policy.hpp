#pragma once
// The robot side of chapter 4: pick the next grid action from a learned
// Q-table over relative states (Eq. 28), ε-greedily (ε = 0.05 at execution,
// 4.4.3). Unlike the learner, which lets a blocked move leave the robot where
// it is, the robot knows its own map: only actions the grid world allows
// from the robot's cell compete (the highest Q among them, lower index on
// ties; with probability ε one of the other allowed actions, uniformly).
#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/known/grid_world.hpp"
#include "foresight/runtime/known/relative_state.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight::known {

class FollowingPolicy {
 public:
  // Throws std::invalid_argument when the table's layout does not match
  // (state count of the relative state space, nine actions per state).
  FollowingPolicy(const GridWorld& robot_grid, const QTable& q);

  // The action for the robot in `robot_cell` (passable) with the person in
  // `person_cell` and predicted in `predicted_cell`. Draws one word from
  // `rng`, plus one when exploring.
  int choose(int robot_cell, int person_cell, int predicted_cell, double epsilon, sim::Rng& rng) const;
  // The greedy allowed action (no randomness).
  int greedy(int robot_cell, int person_cell, int predicted_cell) const;

  const RelativeStateSpace& states() const { return states_; }

 private:
  const GridWorld* grid_;
  const QTable* q_;
  RelativeStateSpace states_;
};

}  // namespace foresight::known

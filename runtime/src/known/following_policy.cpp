#include "foresight/runtime/known/following_policy.hpp"

#include <stdexcept>
#include <string>

namespace foresight::known {

FollowingPolicy::FollowingPolicy(const GridWorld& robot_grid, const QTable& q)
    : grid_(&robot_grid), q_(&q), states_(robot_grid) {
  if (q.state_count() != states_.state_count()) {
    throw std::invalid_argument("following policy: Q-table has " + std::to_string(q.state_count()) +
                                " states, the grid's relative state space " + std::to_string(states_.state_count()));
  }
  for (int s = 0; s < q.state_count(); ++s) {
    if (q.action_count(s) != kActionCount)
      throw std::invalid_argument("following policy: Q-table needs 9 actions per state");
  }
}

int FollowingPolicy::greedy(int robot_cell, int person_cell, int predicted_cell) const {
  const int s = states_.encode_cells(*grid_, robot_cell, person_cell, predicted_cell);
  int best = kStay;
  double best_q = 0.0;
  bool any = false;
  for (int a = 0; a < kActionCount; ++a) {
    if (grid_->move(robot_cell, a) < 0) continue;
    const double v = q_->value(s, a);
    if (!any || v > best_q) {
      best = a;
      best_q = v;
      any = true;
    }
  }
  return best;
}

int FollowingPolicy::choose(int robot_cell, int person_cell, int predicted_cell, double epsilon, sim::Rng& rng) const {
  const int g = greedy(robot_cell, person_cell, predicted_cell);
  if (!rng.bernoulli(epsilon)) return g;
  int others[kActionCount];
  int count = 0;
  for (int a = 0; a < kActionCount; ++a) {
    if (a != g && grid_->move(robot_cell, a) >= 0) others[count++] = a;
  }
  if (count == 0) return g;
  return others[rng.uniform_int(0, count - 1)];
}

}  // namespace foresight::known

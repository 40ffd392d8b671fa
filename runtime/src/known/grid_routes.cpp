#include "foresight/runtime/known/grid_routes.hpp"

#include <cmath>
#include <limits>

namespace foresight::known {

int shortest_path_action(const GridWorld& grid, const GridDistances& distances, int from, int to) {
  if (from == to || !std::isfinite(distances.at(from, to))) return kStay;
  int best = kStay;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int a = 1; a < kActionCount; ++a) {
    const int next = grid.move(from, a);
    if (next < 0) continue;
    const double cost = grid.action_length_m(a) + distances.at(next, to);
    if (cost < best_cost - 1e-9) {
      best_cost = cost;
      best = a;
    }
  }
  return best;
}

}  // namespace foresight::known

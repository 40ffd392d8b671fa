#include "foresight/preprocess/geodesic_partition.hpp"

#include <cmath>
#include <limits>
#include <queue>

namespace foresight {

GeodesicPartition::GeodesicPartition(const OccupancyGrid& grid, const FreeComponents& components)
    : grid_(&grid),
      components_(&components),
      nearest_(grid.cell_count(), -1),
      distance_m_(grid.cell_count(), std::numeric_limits<float>::infinity()) {}

void GeodesicPartition::add_source(std::size_t cell, std::int32_t node) {
  const OccupancyGrid& g = *grid_;
  using Item = std::pair<float, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  distance_m_[cell] = 0.0f;
  nearest_[cell] = node;
  queue.push({0.0f, cell});
  const float straight = static_cast<float>(g.resolution_m);
  const float diagonal = static_cast<float>(g.resolution_m * std::sqrt(2.0));
  while (!queue.empty()) {
    const auto [d, c] = queue.top();
    queue.pop();
    if (d > distance_m_[c] || nearest_[c] != node) continue;
    const int x = static_cast<int>(c % g.width_cells);
    const int y = static_cast<int>(c / g.width_cells);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = x + dx, ny = y + dy;
        if (!g.in_bounds(nx, ny)) continue;
        const std::size_t m = g.index(nx, ny);
        if (!components_->kept(m)) continue;
        if (dx != 0 && dy != 0 && (!g.is_free(x + dx, y) || !g.is_free(x, y + dy))) continue;
        const float nd = d + (dx != 0 && dy != 0 ? diagonal : straight);
        // Ties keep the earlier node, so the partition does not depend on float noise.
        if (nd < distance_m_[m]) {
          distance_m_[m] = nd;
          nearest_[m] = node;
          queue.push({nd, m});
        }
      }
    }
  }
}

std::size_t GeodesicPartition::farthest_cell(double* distance_m) const {
  std::size_t best = 0;
  double best_d = -1.0;
  for (std::size_t c = 0; c < distance_m_.size(); ++c) {
    if (!components_->kept(c)) continue;
    const double d = distance_m_[c];
    if (d > best_d) {
      best_d = d;
      best = c;
    }
  }
  if (distance_m) *distance_m = best_d;
  return best;
}

}  // namespace foresight

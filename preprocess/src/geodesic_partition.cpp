#include "foresight/preprocess/geodesic_partition.hpp"

#include <cmath>
#include <limits>
#include <queue>

namespace foresight {
namespace {

using Item = std::pair<float, std::size_t>;
using MinQueue = std::priority_queue<Item, std::vector<Item>, std::greater<Item>>;

}  // namespace

GeodesicPartition::GeodesicPartition(const OccupancyGrid& grid, const std::vector<std::int32_t>& traversable)
    : grid_(&grid),
      traversable_(&traversable),
      nearest_(grid.cell_count(), -1),
      distance_m_(grid.cell_count(), std::numeric_limits<float>::infinity()),
      parent_(grid.cell_count(), -1) {}

struct GeodesicPartition::Item {
  float d;
  std::int32_t node;
  std::size_t cell;
  bool operator>(const Item& o) const {
    if (d != o.d) return d > o.d;
    if (node != o.node) return node > o.node;
    return cell > o.cell;
  }
};

template <typename Queue>
void GeodesicPartition::run(Queue& queue) {
  const OccupancyGrid& g = *grid_;
  const std::vector<std::int32_t>& mask = *traversable_;
  const float straight = static_cast<float>(g.resolution_m);
  const float diagonal = static_cast<float>(g.resolution_m * std::sqrt(2.0));
  const int w = g.width_cells, h = g.height_cells;
  auto open = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && mask[static_cast<std::size_t>(y) * w + x] >= 0;
  };
  while (!queue.empty()) {
    const Item item = queue.top();
    queue.pop();
    const std::size_t c = item.cell;
    if (item.d > distance_m_[c] || nearest_[c] != item.node) continue;
    const int x = static_cast<int>(c % w);
    const int y = static_cast<int>(c / w);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = x + dx, ny = y + dy;
        if (!open(nx, ny)) continue;
        if (dx != 0 && dy != 0 && (!open(x + dx, y) || !open(x, y + dy))) continue;
        const std::size_t m = static_cast<std::size_t>(ny) * w + nx;
        const float nd = item.d + (dx != 0 && dy != 0 ? diagonal : straight);
        // Ties go to the smaller node id, so the partition does not depend on float noise.
        if (nd < distance_m_[m] || (nd == distance_m_[m] && item.node < nearest_[m])) {
          distance_m_[m] = nd;
          nearest_[m] = item.node;
          parent_[m] = static_cast<std::int64_t>(c);
          queue.push({nd, item.node, m});
        }
      }
    }
  }
}

void GeodesicPartition::add_source(std::size_t cell, std::int32_t node) { add_sources({{cell, node}}); }

void GeodesicPartition::add_sources(const std::vector<std::pair<std::size_t, std::int32_t>>& cell_nodes) {
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (const auto& [cell, node] : cell_nodes) {
    if (distance_m_[cell] == 0.0f && nearest_[cell] >= 0 && nearest_[cell] < node) continue;  // shared cell: smaller id
    distance_m_[cell] = 0.0f;
    nearest_[cell] = node;
    parent_[cell] = static_cast<std::int64_t>(cell);
    queue.push({0.0f, node, cell});
  }
  run(queue);
}

std::vector<std::size_t> GeodesicPartition::path_to_source(std::size_t cell) const {
  std::vector<std::size_t> out{cell};
  if (nearest_[cell] < 0) return out;
  while (parent_[out.back()] != static_cast<std::int64_t>(out.back())) {
    out.push_back(static_cast<std::size_t>(parent_[out.back()]));
  }
  return out;
}

std::size_t GeodesicPartition::farthest_cell(double* distance_m) const {
  std::size_t best = 0;
  double best_d = -1.0;
  for (std::size_t c = 0; c < distance_m_.size(); ++c) {
    if (!traversable(c)) continue;
    const double d = distance_m_[c];
    if (d > best_d) {
      best_d = d;
      best = c;
    }
  }
  if (distance_m) *distance_m = best_d;
  return best;
}

std::vector<std::int32_t> GeodesicPartition::nearest_over_free_cells() const {
  const OccupancyGrid& g = *grid_;
  std::vector<std::int32_t> out = nearest_;
  std::vector<float> dist = distance_m_;
  MinQueue queue;
  const float straight = static_cast<float>(g.resolution_m);
  const float diagonal = static_cast<float>(g.resolution_m * std::sqrt(2.0));
  auto open = [&](int x, int y) { return g.is_free(x, y) && !traversable(g.index(x, y)); };
  // Seeds: partition cells next to a free cell outside the partition.
  for (std::size_t c = 0; c < out.size(); ++c) {
    if (!traversable(c) || out[c] < 0) continue;
    const int x = static_cast<int>(c % g.width_cells), y = static_cast<int>(c / g.width_cells);
    bool border = false;
    for (int dy = -1; dy <= 1 && !border; ++dy) {
      for (int dx = -1; dx <= 1 && !border; ++dx) border = (dx || dy) && open(x + dx, y + dy);
    }
    if (border) queue.push({dist[c], c});
  }
  while (!queue.empty()) {
    const auto [d, c] = queue.top();
    queue.pop();
    if (d > dist[c]) continue;
    const int x = static_cast<int>(c % g.width_cells);
    const int y = static_cast<int>(c / g.width_cells);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = x + dx, ny = y + dy;
        if (!open(nx, ny)) continue;
        if (dx != 0 && dy != 0 && (!g.is_free(x + dx, y) || !g.is_free(x, y + dy))) continue;
        const std::size_t m = g.index(nx, ny);
        const float nd = d + (dx != 0 && dy != 0 ? diagonal : straight);
        if (nd < dist[m]) {
          dist[m] = nd;
          out[m] = out[c];
          queue.push({nd, m});
        }
      }
    }
  }
  return out;
}

}  // namespace foresight

#include "edge_paths.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

#include "foresight/runtime/core/grid_line_of_sight.hpp"

namespace foresight::detail {
namespace {

Point2 centre(const OccupancyGrid& g, std::size_t c) {
  return {g.cell_center_x_m(static_cast<int>(c % g.width_cells)),
          g.cell_center_y_m(static_cast<int>(c / g.width_cells))};
}

}  // namespace

std::vector<BoundaryCrossing> boundary_crossings(const OccupancyGrid& grid, const GeodesicPartition& partition) {
  const auto& nearest = partition.nearest_node();
  const auto& dist = partition.distance_m();
  const float step = static_cast<float>(grid.resolution_m);
  std::unordered_map<std::uint64_t, BoundaryCrossing> best;
  for (int y = 0; y < grid.height_cells; ++y) {
    for (int x = 0; x < grid.width_cells; ++x) {
      const std::size_t c = grid.index(x, y);
      const std::int32_t a = nearest[c];
      if (a < 0 || !partition.traversable(c)) continue;
      for (const auto& [nx, ny] : {std::pair{x + 1, y}, std::pair{x, y + 1}}) {
        if (!grid.in_bounds(nx, ny)) continue;
        const std::size_t m = grid.index(nx, ny);
        const std::int32_t b = nearest[m];
        if (b < 0 || b == a || !partition.traversable(m)) continue;
        BoundaryCrossing cand;
        cand.a = std::min(a, b);
        cand.b = std::max(a, b);
        cand.cell_a = a < b ? c : m;
        cand.cell_b = a < b ? m : c;
        cand.length_m = dist[c] + step + dist[m];
        const std::uint64_t key =
            static_cast<std::uint64_t>(static_cast<std::uint32_t>(cand.a)) << 32 | static_cast<std::uint32_t>(cand.b);
        auto [it, inserted] = best.try_emplace(key, cand);
        // Equal lengths keep the crossing met first in scan order.
        if (!inserted && cand.length_m < it->second.length_m) it->second = cand;
      }
    }
  }
  std::vector<BoundaryCrossing> out;
  out.reserve(best.size());
  for (const auto& [key, crossing] : best) out.push_back(crossing);
  std::sort(out.begin(), out.end(),
            [](const BoundaryCrossing& l, const BoundaryCrossing& r) { return l.a != r.a ? l.a < r.a : l.b < r.b; });
  return out;
}

std::vector<std::size_t> crossing_cells(const GeodesicPartition& partition, const BoundaryCrossing& crossing) {
  std::vector<std::size_t> cells = partition.path_to_source(crossing.cell_a);
  std::reverse(cells.begin(), cells.end());
  const std::vector<std::size_t> rest = partition.path_to_source(crossing.cell_b);
  cells.insert(cells.end(), rest.begin(), rest.end());
  return cells;
}

std::vector<std::size_t> shortest_cell_path(const OccupancyGrid& grid, std::size_t start, std::size_t goal,
                                            const std::function<bool(std::size_t)>& open) {
  if (!open(start) || !open(goal)) return {};
  const double straight = grid.resolution_m, diagonal = grid.resolution_m * std::sqrt(2.0);
  const Point2 target = centre(grid, goal);
  auto heuristic = [&](std::size_t c) { return distance_m(centre(grid, c), target); };
  std::unordered_map<std::size_t, std::pair<double, std::size_t>> seen;  // cell -> (g, parent)
  using Item = std::pair<double, std::size_t>;                           // (g + h, cell)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  seen[start] = {0.0, start};
  queue.push({heuristic(start), start});
  auto is_open = [&](int x, int y) { return grid.in_bounds(x, y) && open(grid.index(x, y)); };
  while (!queue.empty()) {
    const auto [f, c] = queue.top();
    queue.pop();
    const double g = seen[c].first;
    if (f > g + heuristic(c) + 1e-9) continue;
    if (c == goal) break;
    const int x = static_cast<int>(c % grid.width_cells), y = static_cast<int>(c / grid.width_cells);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        if (!is_open(x + dx, y + dy)) continue;
        if (dx && dy && (!is_open(x + dx, y) || !is_open(x, y + dy))) continue;
        const std::size_t m = grid.index(x + dx, y + dy);
        const double ng = g + (dx && dy ? diagonal : straight);
        auto it = seen.find(m);
        if (it != seen.end() && it->second.first <= ng) continue;
        seen[m] = {ng, c};
        queue.push({ng + heuristic(m), m});
      }
    }
  }
  if (!seen.count(goal)) return {};
  std::vector<std::size_t> path{goal};
  while (path.back() != start) path.push_back(seen[path.back()].second);
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<Point2> pull_string(const OccupancyGrid& grid, const std::vector<std::int32_t>& labels, Point2 from,
                                const std::vector<std::size_t>& cells, Point2 to,
                                const std::function<bool(Point2, Point2)>& shortcut_ok) {
  std::vector<Point2> points{from};
  for (std::size_t i = 1; i + 1 < cells.size(); ++i) points.push_back(centre(grid, cells[i]));
  points.push_back(to);
  auto open = [&](int x, int y) { return grid.in_bounds(x, y) && labels[grid.index(x, y)] >= 0; };
  auto clear = [&](Point2 a, Point2 b) { return segment_through_cells(grid, a, b, open); };
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (!clear(points[i - 1], points[i])) return {};
  }
  std::vector<Point2> out{points.front()};
  std::size_t anchor = 0;
  while (anchor + 1 < points.size()) {
    std::size_t reach = anchor + 1;
    while (reach + 1 < points.size() && clear(points[anchor], points[reach + 1]) &&
           (!shortcut_ok || shortcut_ok(points[anchor], points[reach + 1]))) {
      ++reach;
    }
    out.push_back(points[reach]);
    anchor = reach;
  }
  return out;
}

bool polyline_on_cells(const OccupancyGrid& grid, const std::vector<std::int32_t>& labels,
                       const std::vector<Point2>& points) {
  if (points.empty()) return false;
  auto open = [&](int x, int y) { return grid.in_bounds(x, y) && labels[grid.index(x, y)] >= 0; };
  if (points.size() == 1) return open(grid.world_to_cell_x(points[0].x_m), grid.world_to_cell_y(points[0].y_m));
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (!segment_through_cells(grid, points[i - 1], points[i], open)) return false;
  }
  return true;
}

double cell_path_length_m(const OccupancyGrid& grid, const std::vector<std::size_t>& cells) {
  double total = 0.0;
  for (std::size_t i = 1; i < cells.size(); ++i) {
    const int dx = static_cast<int>(cells[i] % grid.width_cells) - static_cast<int>(cells[i - 1] % grid.width_cells);
    const int dy = static_cast<int>(cells[i] / grid.width_cells) - static_cast<int>(cells[i - 1] / grid.width_cells);
    total += grid.resolution_m * ((dx && dy) ? std::sqrt(2.0) : 1.0);
  }
  return total;
}

}  // namespace foresight::detail

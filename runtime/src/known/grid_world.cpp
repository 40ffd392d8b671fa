#include "foresight/runtime/known/grid_world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace foresight::known {

Point2 GridWorld::grid_frame_centre(int index) const {
  const GridCell c = cell(index);
  return {frame_.origin_x_m + (c.x + 0.5) * cell_m_, frame_.origin_y_m + (c.y + 0.5) * cell_m_};
}

Point2 GridWorld::centre(int index) const { return frame_.to_world(grid_frame_centre(index)); }

int GridWorld::cell_at(Point2 world) const {
  const Point2 p = frame_.to_grid_frame(world);
  const GridCell c{static_cast<int>(std::floor((p.x_m - frame_.origin_x_m) / cell_m_)),
                   static_cast<int>(std::floor((p.y_m - frame_.origin_y_m) / cell_m_))};
  return in_bounds(c) ? index(c) : -1;
}

double GridWorld::action_length_m(int action) const {
  if (action == kStay) return 0.0;
  return (kActionDx[static_cast<std::size_t>(action)] != 0 && kActionDy[static_cast<std::size_t>(action)] != 0)
             ? std::sqrt(2.0) * cell_m_
             : cell_m_;
}

GridWorld GridWorld::build(const OccupancyGrid& map, double radius_m, CellRule rule, const GridWorldOptions& options) {
  if (!(options.cell_m > 0.0)) throw std::invalid_argument("grid world: cell size must be > 0");
  if (!(options.collision_step_m > 0.0)) throw std::invalid_argument("grid world: collision step must be > 0");
  if (!(radius_m > 0.0)) throw std::invalid_argument("grid world: radius must be > 0");
  GridWorld g;
  g.cell_m_ = options.cell_m;
  g.radius_m_ = radius_m;
  g.frame_.resolution_m = map.resolution_m;
  g.frame_.origin_x_m = map.origin_x_m;
  g.frame_.origin_y_m = map.origin_y_m;
  g.frame_.origin_yaw_rad = map.origin_yaw_rad;
  // 1e-9: 4.8 m / 0.6 m is 8 cells even when the division rounds down.
  g.width_ = static_cast<int>(std::floor(map.width_m() / options.cell_m + 1e-9));
  g.height_ = static_cast<int>(std::floor(map.height_m() / options.cell_m + 1e-9));
  if (g.width_ < 1 || g.height_ < 1) throw std::invalid_argument("grid world: map smaller than one cell");
  const int n = g.cell_count();
  g.passable_.assign(static_cast<std::size_t>(n), 0);
  g.clearance_.assign(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    const Point2 c = g.centre(i);
    g.clearance_[static_cast<std::size_t>(i)] = clearance_m(map, c, 2.0);
    bool ok = disc_is_free(map, c, radius_m);
    if (!ok && rule == CellRule::kAnywhere) {
      // Sample the cell on a lattice of about the collision step's size.
      const int k = std::max(2, static_cast<int>(std::ceil(options.cell_m / (2.0 * options.collision_step_m))));
      for (int sy = 0; sy <= k && !ok; ++sy) {
        for (int sx = 0; sx <= k && !ok; ++sx) {
          // Along the map's own axes: the cell's sides.
          const Point2 m = g.grid_frame_centre(i);
          const Point2 p = g.frame_.to_world({m.x_m + options.cell_m * (static_cast<double>(sx) / k - 0.5),
                                              m.y_m + options.cell_m * (static_cast<double>(sy) / k - 0.5)});
          ok = disc_is_free(map, p, radius_m);
        }
      }
    }
    g.passable_[static_cast<std::size_t>(i)] = ok ? 1 : 0;
  }
  g.moves_.assign(static_cast<std::size_t>(n) * kActionCount, -1);
  for (int i = 0; i < n; ++i) {
    if (!g.passable(i)) continue;
    const GridCell from = g.cell(i);
    for (int a = 0; a < kActionCount; ++a) {
      const GridCell to{from.x + kActionDx[static_cast<std::size_t>(a)],
                        from.y + kActionDy[static_cast<std::size_t>(a)]};
      if (!g.in_bounds(to) || !g.passable(g.index(to))) continue;
      const int j = g.index(to);
      bool ok = true;
      if (a != kStay) {
        if (rule == CellRule::kCentre) {
          ok = segment_is_free(map, g.centre(i), g.centre(j), radius_m, options.collision_step_m);
        } else if (from.x != to.x && from.y != to.y) {
          // A person may pass a corner diagonally only where one of the two
          // side cells is passable too (no cutting through a wall's corner).
          ok = g.passable(g.index({to.x, from.y})) || g.passable(g.index({from.x, to.y}));
        }
      }
      if (ok) g.moves_[static_cast<std::size_t>(i) * kActionCount + static_cast<std::size_t>(a)] = j;
    }
  }
  g.nearest_.assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j < n; ++j) {
      if (!g.passable(j)) continue;
      const Point2 a = g.centre(i), b = g.centre(j);
      const double d = std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
      if (d < best - 1e-12) {
        best = d;
        g.nearest_[static_cast<std::size_t>(i)] = j;
      }
    }
  }
  return g;
}

}  // namespace foresight::known

#include "foresight/runtime/core/clearance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace foresight {
namespace {

// 1D squared distance transform of a sampled function (Felzenszwalb &
// Huttenlocher 2012); "no obstacle" is a large finite value, not infinity,
// so the parabola intersections stay finite.
constexpr double kFar = 1e20;

void distance_transform_1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                           std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  auto intersect = [&](int q, int p) {
    return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * q - 2.0 * p);
  };
  for (int q = 1; q < n; ++q) {
    double s = intersect(q, v[k]);
    while (s <= z[k]) {  // z[0] is -inf, so this stops at k = 0
      --k;
      s = intersect(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const int p = v[k];
    d[q] = double(q - p) * (q - p) + f[p];
  }
}

}  // namespace

ClearanceField::ClearanceField(const OccupancyGrid& grid, bool border_is_obstacle) : grid_(&grid) {
  // Pad by one cell on each side: outside the map counts as not free (or as
  // nothing at all).
  const int w = grid.width_cells + 2, h = grid.height_cells + 2;
  std::vector<double> dist(static_cast<std::size_t>(w) * h, kFar);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool inside = grid.in_bounds(x - 1, y - 1);
      const bool free = grid.is_free(x - 1, y - 1) || (!inside && !border_is_obstacle);
      if (!free) dist[static_cast<std::size_t>(y) * w + x] = 0.0;
    }
  }
  const int m = std::max(w, h);
  std::vector<double> f(m), d(m), z(m + 1);
  std::vector<int> v(m);
  // One pass of the separable transform over `lines` lines of `length` cells:
  // cell i of line l is dist[l * line_step + i * cell_step].
  auto transform_lines = [&](int lines, int length, std::size_t line_step, std::size_t cell_step) {
    f.resize(static_cast<std::size_t>(length));
    d.resize(static_cast<std::size_t>(length));
    for (int l = 0; l < lines; ++l) {
      const std::size_t first = static_cast<std::size_t>(l) * line_step;
      for (int i = 0; i < length; ++i) f[i] = dist[first + static_cast<std::size_t>(i) * cell_step];
      distance_transform_1d(f, d, v, z);
      for (int i = 0; i < length; ++i) dist[first + static_cast<std::size_t>(i) * cell_step] = d[i];
    }
  };
  transform_lines(w, h, 1, static_cast<std::size_t>(w));  // columns
  transform_lines(h, w, static_cast<std::size_t>(w), 1);  // rows
  clearance_m_.assign(grid.cell_count(), 0.0f);
  for (int y = 0; y < grid.height_cells; ++y) {
    for (int x = 0; x < grid.width_cells; ++x) {
      if (!grid.is_free(x, y)) continue;
      const double centre_to_centre = std::sqrt(dist[static_cast<std::size_t>(y + 1) * w + (x + 1)]);
      // The nearest non-free square's boundary is half a cell nearer along the axis.
      clearance_m_[grid.index(x, y)] = static_cast<float>((centre_to_centre - 0.5) * grid.resolution_m);
    }
  }
}

double ClearanceField::point_clearance_m(Point2 world, double cap_m) const {
  const OccupancyGrid& g = *grid_;
  const Point2 p = g.to_grid_frame(world);
  const int cx = g.world_to_cell_x(p.x_m);
  const int cy = g.world_to_cell_y(p.y_m);
  if (!g.is_free(cx, cy)) return 0.0;
  const int r = static_cast<int>(std::ceil(cap_m / g.resolution_m)) + 1;
  double best2 = cap_m * cap_m;
  for (int y = cy - r; y <= cy + r; ++y) {
    const double y0 = g.origin_y_m + y * g.resolution_m;
    const double dy = std::max({y0 - p.y_m, 0.0, p.y_m - (y0 + g.resolution_m)});
    if (dy * dy >= best2) continue;
    for (int x = cx - r; x <= cx + r; ++x) {
      if (g.is_free(x, y)) continue;
      const double x0 = g.origin_x_m + x * g.resolution_m;
      const double dx = std::max({x0 - p.x_m, 0.0, p.x_m - (x0 + g.resolution_m)});
      best2 = std::min(best2, dx * dx + dy * dy);
    }
  }
  return std::sqrt(best2);
}

double ClearanceField::segment_clearance_m(Point2 a, Point2 b, double cap_m) const {
  const double length = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.25 * grid_->resolution_m))));
  double best = cap_m;
  const OccupancyGrid& g = *grid_;
  // A point's exact clearance is at least its cell's value minus the centre
  // slack and half a diagonal: far from walls no exact search is needed.
  const double cell_slack_m = (kCentreSlackCells + 0.5 * std::sqrt(2.0)) * g.resolution_m;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const Point2 p{a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m)};
    const CellCoord c = g.cell_of(p);
    if (g.is_free(c.x, c.y) && cell_clearance_m(c.x, c.y) - cell_slack_m >= best) continue;
    best = std::min(best, point_clearance_m(p, best));
    if (best <= 0.0) break;
  }
  return best;
}

}  // namespace foresight

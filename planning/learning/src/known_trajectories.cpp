#include "foresight/planning/learning/known_trajectories.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

#include "foresight/runtime/core/math.hpp"
#include "foresight/runtime/known/grid_world.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight {

namespace {

class Walker {
 public:
  Walker(const KnownWorld& world, const KnownTrajectoryOptions& options, sim::Rng& rng)
      : map_(world.spec.map), radius_(world.spec.human_radius_m), options_(options), rng_(rng) {}

  // Appends random segments from points.back() toward `target`; ends on it
  // exactly when `exact`, otherwise within one segment of it.
  // Segments drawn from a widened interval so far.
  int widened() const { return widened_; }

  bool walk(std::vector<Point2>& points, Point2 target, bool exact) {
    while (true) {
      const Point2 p = points.back();
      const double d = distance_m(p, target);
      if (d <= options_.segment_m) {
        if (!exact) return true;
        if (d < 1e-9) return true;
        if (known::segment_is_free(map_, p, target, radius_, options_.collision_step_m)) {
          points.push_back(target);
          return true;
        }
      }
      if (static_cast<int>(points.size()) > options_.max_segments) return false;
      points.push_back(next_point(p, target));
    }
  }

 private:
  Point2 next_point(Point2 p, Point2 target) {
    const double heading = std::atan2(target.y_m - p.y_m, target.x_m - p.x_m);
    Point2 q;
    const auto free_at = [&](double delta_rad) {
      q = {p.x_m + options_.segment_m * std::cos(heading + delta_rad),
           p.y_m + options_.segment_m * std::sin(heading + delta_rad)};
      return known::segment_is_free(map_, p, q, radius_, options_.collision_step_m);
    };
    if (options_.orientation == SegmentOrientation::kSymmetric) {
      // Two draws per attempt (magnitude, side) and the same widening steps
      // as before the option existed, so old trajectories reproduce bit for bit.
      for (double max_dev = options_.max_deviation_deg; max_dev <= 180.0 + 1e-9; max_dev += 15.0) {
        for (int attempt = 0; attempt < 64; ++attempt) {
          const double dev = degrees_to_rad(rng_.uniform(0.0, max_dev));
          const double side = rng_.bernoulli(0.5) ? 1.0 : -1.0;
          if (free_at(side * dev)) {
            widened_ += max_dev > options_.max_deviation_deg ? 1 : 0;
            return q;
          }
        }
      }
    } else {
      // [0°, W], widened to [-15°, W + 15°], ... until it is the full circle.
      for (double widen_deg = 0.0;; widen_deg += 15.0) {
        const double lo_deg = -widen_deg, hi_deg = options_.max_deviation_deg + widen_deg;
        for (int attempt = 0; attempt < 64; ++attempt) {
          if (free_at(degrees_to_rad(rng_.uniform(lo_deg, hi_deg)))) {
            widened_ += widen_deg > 0.0 ? 1 : 0;
            return q;
          }
        }
        if (hi_deg - lo_deg >= 360.0 - 1e-9) break;
      }
    }
    throw std::invalid_argument("trajectory generator: the person is boxed in at (" + std::to_string(p.x_m) + ", " +
                                std::to_string(p.y_m) + ")");
  }

  const OccupancyGrid& map_;
  double radius_;
  const KnownTrajectoryOptions& options_;
  sim::Rng& rng_;
  int widened_ = 0;
};

KnownTrajectory make_trajectory(const KnownWorld& world, const KnownTrajectoryOptions& options, int from, int to,
                                const std::vector<Point2>& loop, sim::Rng rng) {
  KnownTrajectory t;
  t.from = from;
  t.to = to;
  t.detour = !loop.empty();
  t.speed_mps = rng.uniform(world.spec.human_speed_min_mps, world.spec.human_speed_max_mps);
  const Point2 start = world.spec.locations[static_cast<std::size_t>(from)].position;
  const Point2 goal = world.spec.locations[static_cast<std::size_t>(to)].position;
  t.points.push_back(start);
  Walker walker(world, options, rng);
  if (!loop.empty()) {
    std::size_t first = 0;
    for (std::size_t i = 1; i < loop.size(); ++i) {
      if (distance_m(loop[i], start) < distance_m(loop[first], start)) first = i;
    }
    const bool clockwise = rng.bernoulli(0.5);
    const std::size_t n = loop.size();
    for (std::size_t k = 0; k <= n; ++k) {
      const std::size_t i = clockwise ? (first + n * 2 - k) % n : (first + k) % n;
      if (!walker.walk(t.points, loop[i], false)) throw std::invalid_argument("trajectory generator: detour too long");
    }
    t.detour_length_m = t.length_m();
  }
  if (!walker.walk(t.points, goal, true)) {
    throw std::invalid_argument("trajectory generator: no trajectory to " +
                                world.spec.locations[static_cast<std::size_t>(to)].name + " within " +
                                std::to_string(options.max_segments) + " segments");
  }
  t.widened_segments = walker.widened();
  return t;
}

}  // namespace

const char* to_string(SegmentOrientation o) { return o == SegmentOrientation::kSymmetric ? "symmetric" : "literal"; }

double KnownTrajectory::length_m() const {
  double l = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) l += distance_m(points[i - 1], points[i]);
  return l;
}

std::vector<Point2> left_obstacle_loop(const OccupancyGrid& map, double margin_m) {
  const int w = map.width_cells, h = map.height_cells;
  std::vector<int> label(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), -1);
  double best_cx = std::numeric_limits<double>::infinity();
  int bx0 = 0, by0 = 0, bx1 = 0, by1 = 0;
  int next = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (map.is_free(x, y) || label[map.index(x, y)] >= 0) continue;
      // Flood one 8-connected non-free component.
      std::deque<std::pair<int, int>> queue{{x, y}};
      label[map.index(x, y)] = next;
      bool border = false;
      int x0 = x, x1 = x, y0 = y, y1 = y;
      double sum_x = 0.0;
      int count = 0;
      while (!queue.empty()) {
        const auto [cx, cy] = queue.front();
        queue.pop_front();
        border = border || cx == 0 || cy == 0 || cx == w - 1 || cy == h - 1;
        x0 = std::min(x0, cx), x1 = std::max(x1, cx), y0 = std::min(y0, cy), y1 = std::max(y1, cy);
        sum_x += cx;
        ++count;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = cx + dx, ny = cy + dy;
            if (!map.in_bounds(nx, ny) || map.is_free(nx, ny) || label[map.index(nx, ny)] >= 0) continue;
            label[map.index(nx, ny)] = next;
            queue.emplace_back(nx, ny);
          }
        }
      }
      ++next;
      if (border) continue;  // the walls
      const double cx = sum_x / count;
      if (cx < best_cx) {
        best_cx = cx;
        bx0 = x0, bx1 = x1, by0 = y0, by1 = y1;
      }
    }
  }
  if (!std::isfinite(best_cx)) return {};
  const double left = map.origin_x_m + bx0 * map.resolution_m - margin_m;
  const double right = map.origin_x_m + (bx1 + 1) * map.resolution_m + margin_m;
  const double bottom = map.origin_y_m + by0 * map.resolution_m - margin_m;
  const double top = map.origin_y_m + (by1 + 1) * map.resolution_m + margin_m;
  // The corners found in the grid's frame, placed in the world (turned on a rotated map).
  return {map.to_world({left, bottom}), map.to_world({right, bottom}), map.to_world({right, top}),
          map.to_world({left, top})};
}

KnownTrajectorySets generate_known_trajectories(const KnownWorld& world, const KnownTrajectoryOptions& options,
                                                std::uint64_t seed) {
  if (!(options.segment_m > 0.0) || !(options.max_deviation_deg >= 0.0) || options.max_deviation_deg > 180.0 ||
      !(options.collision_step_m > 0.0) || options.training_per_class < 1 || options.test_per_class < 1 ||
      !(options.detour_fraction >= 0.0 && options.detour_fraction < 1.0) || options.max_segments < 1) {
    throw std::invalid_argument("trajectory generator: bad options");
  }
  const sim::Rng root(seed);
  KnownTrajectorySets sets;
  for (std::size_t c = 0; c < world.classes.size(); ++c) {
    const KnownMotionClass& mc = world.classes[c];
    for (int k = 0; k < options.training_per_class; ++k) {
      sets.training.push_back(make_trajectory(world, options, mc.from, mc.to, {},
                                              root.split(0).split(c).split(static_cast<std::uint64_t>(k))));
    }
    for (int k = 0; k < options.test_per_class; ++k) {
      sets.test_basic.push_back(make_trajectory(world, options, mc.from, mc.to, {},
                                                root.split(1).split(c).split(static_cast<std::uint64_t>(k))));
    }
  }
  if (options.with_cycles) {
    sets.detour_loop = left_obstacle_loop(world.spec.map, options.detour_margin_m);
    if (sets.detour_loop.empty()) throw std::invalid_argument("trajectory generator: no obstacle to walk around");
    for (const Point2& p : sets.detour_loop) {
      if (!known::disc_is_free(world.spec.map, p, world.spec.human_radius_m)) {
        throw std::invalid_argument("trajectory generator: the person does not fit around the left obstacle");
      }
    }
    // basic / (basic + detours) = 1 - fraction.
    const int count = static_cast<int>(std::lround(static_cast<double>(sets.test_basic.size()) *
                                                   options.detour_fraction / (1.0 - options.detour_fraction)));
    for (int k = 0; k < count; ++k) {
      const KnownMotionClass& mc = world.classes[static_cast<std::size_t>(k) % world.classes.size()];
      sets.test_detour.push_back(make_trajectory(world, options, mc.from, mc.to, sets.detour_loop,
                                                 root.split(2).split(static_cast<std::uint64_t>(k))));
    }
  }
  return sets;
}

}  // namespace foresight

#include "foresight/planning/learning/follow_trajectories.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "foresight/runtime/core/disc_collision.hpp"
#include "foresight/runtime/core/math.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight {
namespace {

// The person's disc swept along a segment, checked every quarter cell.
bool segment_free(const OccupancyGrid& grid, Point2 a, Point2 b, double radius_m) {
  return segment_is_free(grid, a, b, radius_m, 0.25 * grid.resolution_m);
}

std::vector<Point2> jitter(const OccupancyGrid& grid, const std::vector<Point2>& points, double sigma_m,
                           double radius_m, sim::Rng& rng) {
  std::vector<Point2> out = points;
  for (std::size_t i = 1; i + 1 < out.size(); ++i) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      const double dx = std::clamp(sigma_m * standard_normal_box_muller(rng), -2.0 * sigma_m, 2.0 * sigma_m);
      const double dy = std::clamp(sigma_m * standard_normal_box_muller(rng), -2.0 * sigma_m, 2.0 * sigma_m);
      const Point2 candidate{points[i].x_m + dx, points[i].y_m + dy};
      if (segment_free(grid, out[i - 1], candidate, radius_m) && segment_free(grid, candidate, out[i + 1], radius_m)) {
        out[i] = candidate;
        break;
      }
    }
  }
  return out;
}

std::vector<Point2> sample_walk(const std::vector<Point2>& polyline, double speed_mps, double speed_jitter, double dt_s,
                                sim::Rng& rng) {
  std::vector<double> cumulative{0.0};
  for (std::size_t i = 1; i < polyline.size(); ++i)
    cumulative.push_back(cumulative.back() + distance_m(polyline[i - 1], polyline[i]));
  const double total = cumulative.back();
  std::vector<Point2> out{polyline.front()};
  double along = 0.0;
  std::size_t segment = 0;
  while (along < total) {
    along += std::max(0.2, 1.0 + speed_jitter * standard_normal_box_muller(rng)) * speed_mps * dt_s;
    if (along >= total) {
      out.push_back(polyline.back());
      break;
    }
    while (segment + 2 < cumulative.size() && cumulative[segment + 1] < along) ++segment;
    const double length = cumulative[segment + 1] - cumulative[segment];
    const double t = length > 0.0 ? (along - cumulative[segment]) / length : 0.0;
    const Point2 a = polyline[segment], b = polyline[segment + 1];
    out.push_back({a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m)});
  }
  if (out.size() < 2) out.push_back(polyline.back());
  return out;
}

}  // namespace

std::vector<follow::PersonTrajectory> generate_follow_trajectories(const CompiledMap& map,
                                                                   const FollowTrajectoryOptions& options) {
  if (options.per_route < 1) throw std::invalid_argument("trajectories: per_route must be >= 1");
  if (!(options.train_fraction >= 0.0 && options.train_fraction <= 1.0))
    throw std::invalid_argument("trajectories: train_fraction must be in [0, 1]");
  if (!(options.vertex_jitter_m >= 0.0) || !(options.speed_jitter >= 0.0))
    throw std::invalid_argument("trajectories: jitter must be >= 0");
  std::vector<std::int32_t> routes = options.routes;
  if (routes.empty()) {
    routes.resize(map.person.paths.size());
    std::iota(routes.begin(), routes.end(), 0);
  }
  const double dt_s = step_seconds(map.parameters);
  const HumanParameters& human = map.parameters.human;
  const int train_count = static_cast<int>(std::lround(options.train_fraction * options.per_route));
  std::vector<follow::PersonTrajectory> out;
  for (std::int32_t r : routes) {
    if (r < 0 || r >= static_cast<std::int32_t>(map.person.paths.size()))
      throw std::invalid_argument("trajectories: route " + std::to_string(r) + " is not a typical path of the map");
    const TypicalPath& path = map.person.paths[static_cast<std::size_t>(r)];
    if (path.points.size() < 2)
      throw std::invalid_argument("trajectories: route " + std::to_string(r) + " has no polyline");
    const sim::Rng route_rng = sim::Rng(options.seed).split(static_cast<std::uint64_t>(r));
    std::vector<int> order(static_cast<std::size_t>(options.per_route));
    std::iota(order.begin(), order.end(), 0);
    sim::Rng shuffle = route_rng.split(1u << 20);
    for (std::size_t i = order.size(); i > 1; --i)
      std::swap(order[i - 1],
                order[static_cast<std::size_t>(shuffle.uniform_int(0, static_cast<std::int64_t>(i) - 1))]);
    std::vector<int> rank(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) rank[static_cast<std::size_t>(order[i])] = static_cast<int>(i);
    for (int j = 0; j < options.per_route; ++j) {
      sim::Rng rng = route_rng.split(static_cast<std::uint64_t>(j));
      follow::PersonTrajectory t;
      char name[32];
      std::snprintf(name, sizeof name, "route%d-%02d", r + 1, j + 1);
      t.name = name;
      t.route = r;
      t.from_destination = path.from;
      t.to_destination = path.to;
      t.split = rank[static_cast<std::size_t>(j)] < train_count ? follow::TrajectorySplit::kTrain
                                                                : follow::TrajectorySplit::kTest;
      t.speed_mps = rng.uniform(human.speed_min_mps, human.speed_max_mps);
      const std::vector<Point2> polyline = jitter(map.grid, path.points, options.vertex_jitter_m, human.radius_m, rng);
      t.positions = sample_walk(polyline, t.speed_mps, options.speed_jitter, dt_s, rng);
      out.push_back(std::move(t));
    }
  }
  return out;
}

}  // namespace foresight

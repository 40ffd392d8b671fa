// Track ends at the edge of the recorded view (view_edge.hpp).
#include "foresight/planning/learning/view_edge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "foresight/runtime/core/math.hpp"

namespace foresight {
namespace {

void check(const ViewEdgeOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("view edge: " + what); };
  if (!(o.walking_mps >= 0.0 && std::isfinite(o.walking_mps))) fail("walking_mps must be >= 0");
  if (!(o.speed_window_s >= 0.0 && std::isfinite(o.speed_window_s))) fail("speed_window_s must be >= 0");
  if (!(o.margin_m >= 0.0 && std::isfinite(o.margin_m))) fail("margin_m must be >= 0");
  if (!(o.depth_m >= 0.0 && std::isfinite(o.depth_m))) fail("depth_m must be >= 0");
}

bool free_cell(const OccupancyGrid& g, Point2 world) {
  const CellCoord c = g.cell_of(world);
  return g.is_free(c.x, c.y);
}

}  // namespace

namespace {

Point2 direction(int k) {
  const double angle = 2.0 * kPi * static_cast<double>(k) / static_cast<double>(kExtentDirections);
  return Point2{std::cos(angle), std::sin(angle)};
}

}  // namespace

std::vector<double> recorded_extent(const std::vector<Point2>& points) {
  std::vector<double> out;
  if (points.empty()) return out;
  std::vector<double> along(points.size());
  const std::size_t keep =
      points.size() - 1 - static_cast<std::size_t>(std::floor(kExtentTrim * static_cast<double>(points.size() - 1)));
  for (int k = 0; k < kExtentDirections; ++k) {
    const Point2 d = direction(k);
    for (std::size_t i = 0; i < points.size(); ++i) along[i] = d.x_m * points[i].x_m + d.y_m * points[i].y_m;
    std::nth_element(along.begin(), along.begin() + static_cast<std::ptrdiff_t>(keep), along.end());
    out.push_back(along[keep]);
  }
  return out;
}

double RecordedArea::distance_to_exit_m(Point2 p, Point2 d) const {
  if (extent_.size() != static_cast<std::size_t>(kExtentDirections)) return 0.0;
  double exit = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kExtentDirections; ++k) {
    const Point2 n = direction(k);
    const double slack = extent_[static_cast<std::size_t>(k)] - (n.x_m * p.x_m + n.y_m * p.y_m);  // >= 0 inside
    if (slack < 0.0) return 0.0;
    const double along = n.x_m * d.x_m + n.y_m * d.y_m;
    if (along > 0.0) exit = std::min(exit, slack / along);
  }
  return std::isfinite(exit) ? exit : 0.0;
}

double RecordedArea::distance_to_boundary_m(Point2 p) const {
  if (extent_.size() != static_cast<std::size_t>(kExtentDirections)) return 0.0;
  // Every half-plane holds the area, so the nearest of their lines is the boundary's nearest edge.
  double nearest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kExtentDirections; ++k) {
    const Point2 n = direction(k);
    nearest = std::min(nearest, extent_[static_cast<std::size_t>(k)] - (n.x_m * p.x_m + n.y_m * p.y_m));
  }
  return std::max(0.0, nearest);
}

std::optional<Point2> walking_direction(const std::vector<WalkSample>& samples, TrackEnd which,
                                        const ViewEdgeOptions& options) {
  check(options);
  if (samples.size() < 2) return std::nullopt;
  // The end, and the sample speed_window_s into the track from it (at least one step).
  const bool end = which == TrackEnd::kEnd;
  const std::size_t n = samples.size(), last = end ? n - 1 : 0;
  std::size_t from = end ? last - 1 : 1;
  if (end) {
    while (from > 0 && samples[last].time_s - samples[from - 1].time_s <= options.speed_window_s) --from;
  } else {
    while (from + 1 < n && samples[from + 1].time_s - samples[last].time_s <= options.speed_window_s) ++from;
  }
  const double dt_s = std::abs(samples[last].time_s - samples[from].time_s);
  const Point2 at = samples[last].position, before = samples[from].position;
  const double moved_m = distance_m(before, at);
  if (!(dt_s > 0.0) || !(moved_m > 0.0) || moved_m < options.walking_mps * dt_s) return std::nullopt;
  return Point2{(at.x_m - before.x_m) / moved_m, (at.y_m - before.y_m) / moved_m};
}

bool at_view_edge(const CompiledMap& map, const RecordedArea& area, const std::vector<WalkSample>& samples,
                  TrackEnd which, const ViewEdgeOptions& options) {
  const std::optional<Point2> direction = walking_direction(samples, which, options);
  if (!direction) return false;
  const Point2 d = *direction;
  const Point2 at = which == TrackEnd::kEnd ? samples.back().position : samples.front().position;
  if (area.distance_to_boundary_m(at) > options.margin_m) return false;
  const double exit_m = area.distance_to_exit_m(at, d);
  if (exit_m > 2.0 * options.margin_m) return false;  // not heading out
  const double reach_m = exit_m + options.depth_m;
  const double step_m = 0.5 * map.grid.resolution_m;
  for (double s = step_m; s <= reach_m + 1e-9; s += step_m) {
    if (!free_cell(map.grid, Point2{at.x_m + s * d.x_m, at.y_m + s * d.y_m})) return false;
  }
  return true;
}

}  // namespace foresight

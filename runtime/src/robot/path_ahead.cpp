#include "foresight/runtime/robot/path_ahead.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "foresight/runtime/core/math.hpp"

namespace foresight::robot {

namespace {
// Closer than this to the path's end, the robot is there.
constexpr double kArrivedM = 0.01;
}  // namespace

std::size_t nearest_segment_from(const std::vector<Point2>& path, std::size_t from_segment, Point2 position) {
  if (path.size() < 2) return 0;
  const std::size_t last = path.size() - 2;
  std::size_t best = std::min(from_segment, last);
  double best_m = point_segment_distance_m(position, path[best], path[best + 1]);
  for (std::size_t i = best + 1; i <= last; ++i) {
    const double d_m = point_segment_distance_m(position, path[i], path[i + 1]);
    if (d_m < best_m) {
      best_m = d_m;
      best = i;
    }
  }
  return best;
}

std::vector<Point2> path_from(const std::vector<Point2>& path, std::size_t segment, Point2 position) {
  std::vector<Point2> out{position};
  if (path.size() < 2 || distance_m(position, path.back()) <= kArrivedM) return out;
  for (std::size_t i = std::min(segment, path.size() - 2) + 1; i < path.size(); ++i) out.push_back(path[i]);
  return out;
}

std::vector<Point2> cut_at_standoff(const std::vector<Point2>& path, Point2 person, double standoff_m) {
  if (path.empty() || !(standoff_m > 0.0)) return path;
  if (distance_m(path.front(), person) <= standoff_m) return {path.front()};
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Point2 a = path[i], b = path[i + 1];
    if (point_segment_distance_m(person, a, b) > standoff_m) continue;
    // First t in [0, 1] with |a + t (b - a) - person| = standoff_m; a is outside the circle.
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
    const double fx = a.x_m - person.x_m, fy = a.y_m - person.y_m;
    const double qa = dx * dx + dy * dy, qb = fx * dx + fy * dy;
    const double qc = fx * fx + fy * fy - standoff_m * standoff_m;
    const double t = qa > 0.0 ? std::clamp((-qb - std::sqrt(std::max(0.0, qb * qb - qa * qc))) / qa, 0.0, 1.0) : 0.0;
    std::vector<Point2> out(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(i) + 1);
    out.push_back({a.x_m + t * dx, a.y_m + t * dy});
    return out;
  }
  return path;
}

}  // namespace foresight::robot

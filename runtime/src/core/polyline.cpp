#include "foresight/runtime/core/polyline.hpp"

#include <algorithm>
#include <limits>

#include "foresight/runtime/core/math.hpp"

namespace foresight {

std::vector<double> cumulative_lengths(const std::vector<Point2>& points) {
  std::vector<double> out(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i) out[i] = out[i - 1] + distance_m(points[i - 1], points[i]);
  return out;
}

double polyline_length_m(const std::vector<Point2>& points) {
  double total = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) total += distance_m(points[i - 1], points[i]);
  return total;
}

Point2 point_at(const std::vector<Point2>& points, const std::vector<double>& cumulative_m, double s_m) {
  if (points.empty()) return {};
  if (s_m <= 0.0) return points.front();
  if (s_m >= cumulative_m.back()) return points.back();
  // cumulative_m[i - 1] <= s_m < cumulative_m[i]
  const auto i =
      static_cast<std::size_t>(std::upper_bound(cumulative_m.begin(), cumulative_m.end(), s_m) - cumulative_m.begin());
  const double segment_m = cumulative_m[i] - cumulative_m[i - 1];
  const double t = segment_m > 0.0 ? (s_m - cumulative_m[i - 1]) / segment_m : 0.0;
  const Point2 a = points[i - 1], b = points[i];
  return {a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m)};
}

double nearest_arc_length(const std::vector<Point2>& points, const std::vector<double>& cumulative_m, Point2 p) {
  double best_d2 = std::numeric_limits<double>::infinity();
  double best_s = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const SegmentProjection q = project_onto_segment(p, points[i], points[i + 1]);
    const double ex = q.point.x_m - p.x_m, ey = q.point.y_m - p.y_m;
    const double d2 = ex * ex + ey * ey;
    if (d2 < best_d2) {
      best_d2 = d2;
      best_s = cumulative_m[i] + q.t * (cumulative_m[i + 1] - cumulative_m[i]);
    }
  }
  return best_s;
}

}  // namespace foresight

#pragma once
// Metric polylines (edge paths, typical paths, trajectories): arc lengths and
// the point at a given arc length.
#include <vector>

#include "foresight/runtime/core/point2.hpp"

namespace foresight {

// cumulative[i] = length from points[0] to points[i]; cumulative[0] = 0.
std::vector<double> cumulative_lengths(const std::vector<Point2>& points);

double polyline_length_m(const std::vector<Point2>& points);

// The point at arc length s_m (clamped to the ends); `cumulative_m` from
// cumulative_lengths(points). {} for an empty polyline.
Point2 point_at(const std::vector<Point2>& points, const std::vector<double>& cumulative_m, double s_m);

// Arc length of the point of the polyline nearest to p (the first one on ties).
double nearest_arc_length(const std::vector<Point2>& points, const std::vector<double>& cumulative_m, Point2 p);

}  // namespace foresight

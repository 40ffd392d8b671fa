#pragma once
// Points within a radius of a query, by a uniform bucket grid (cell =
// radius), so that DBSCAN (destination_clusters.cpp), the map matcher's
// candidate search and the destination checks stay near-linear in the
// number of points.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "foresight/runtime/core/math.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight::detail {

// Indices of the points within `radius` of a query (the points are copied).
class RadiusIndex {
 public:
  RadiusIndex(const std::vector<Point2>& points, double radius) : points_(points), radius_(radius) {
    for (std::size_t i = 0; i < points.size(); ++i) buckets_[key(points[i])].push_back(i);
  }
  // Indices of the points within `radius` of p, ascending.
  std::vector<std::size_t> near(Point2 p) const {
    std::vector<std::size_t> out;
    const auto [bx, by] = cell(p);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = buckets_.find(pack(bx + dx, by + dy));
        if (it == buckets_.end()) continue;
        for (std::size_t j : it->second) {
          if (distance_m(p, points_[j]) <= radius_) out.push_back(j);
        }
      }
    }
    std::sort(out.begin(), out.end());
    return out;
  }
  std::vector<std::size_t> within(std::size_t i) const { return near(points_[i]); }
  // Calls f(j) for every point j within `radius` of point i (i itself
  // included), bucket by bucket, by squared distances: DBSCAN visits every
  // neighbourhood twice (to count it, and to join core points), and dense
  // places hold thousands of points within a metre, so nothing is stored
  // and no square root taken.
  template <typename F>
  void for_each_within(std::size_t i, F&& f) const {
    const Point2 p = points_[i];
    const double radius2 = radius_ * radius_;
    const auto [bx, by] = cell(p);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = buckets_.find(pack(bx + dx, by + dy));
        if (it == buckets_.end()) continue;
        for (std::size_t j : it->second) {
          const double ex = points_[j].x_m - p.x_m, ey = points_[j].y_m - p.y_m;
          if (ex * ex + ey * ey <= radius2) f(j);
        }
      }
    }
  }
  // How many points lie within `radius` of p.
  std::size_t count_near(Point2 p) const {
    std::size_t n = 0;
    const auto [bx, by] = cell(p);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = buckets_.find(pack(bx + dx, by + dy));
        if (it == buckets_.end()) continue;
        for (std::size_t j : it->second) n += distance_m(p, points_[j]) <= radius_ ? 1 : 0;
      }
    }
    return n;
  }

 private:
  std::pair<std::int64_t, std::int64_t> cell(Point2 p) const {
    return {static_cast<std::int64_t>(std::floor(p.x_m / radius_)),
            static_cast<std::int64_t>(std::floor(p.y_m / radius_))};
  }
  static std::int64_t pack(std::int64_t x, std::int64_t y) { return x * 4'000'003 + y; }
  std::int64_t key(Point2 p) const {
    const auto [x, y] = cell(p);
    return pack(x, y);
  }
  std::vector<Point2> points_;
  double radius_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> buckets_;
};

}  // namespace foresight::detail

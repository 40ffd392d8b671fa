#pragma once
// Shared by the following tests: trajectories walked along the loop map's
// typical paths (search_test_map.hpp) without the planning module.
#include <cmath>
#include <string>

#include "foresight/runtime/follow/person_trajectory.hpp"
#include "runtime/search/search_test_map.hpp"

namespace foresight::test {

// The person walks map.person.paths[path]'s polyline at `speed_mps`, one sample per step.
inline follow::PersonTrajectory walk_path(const CompiledMap& m, std::size_t path, double speed_mps = 1.0,
                                          follow::TrajectorySplit split = follow::TrajectorySplit::kTrain) {
  const TypicalPath& p = m.person.paths[path];
  follow::PersonTrajectory t;
  t.name = "path" + std::to_string(path) + (split == follow::TrajectorySplit::kTrain ? "-train" : "-test");
  t.route = static_cast<std::int32_t>(path);
  t.from_destination = p.from;
  t.to_destination = p.to;
  t.split = split;
  t.speed_mps = speed_mps;
  const double step_m = speed_mps * step_seconds(m.parameters);
  t.positions.push_back(p.points.front());
  double carry = 0.0;
  for (std::size_t i = 1; i < p.points.size(); ++i) {
    const Point2 a = p.points[i - 1], b = p.points[i];
    const double len = distance(a, b);
    double s = step_m - carry;
    while (s <= len) {
      t.positions.push_back({a.x_m + (b.x_m - a.x_m) * s / len, a.y_m + (b.y_m - a.y_m) * s / len});
      s += step_m;
    }
    carry = len - (s - step_m);
  }
  const Point2 end = p.points.back();
  if (distance(t.positions.back(), end) > 1e-9) t.positions.push_back(end);
  return t;
}

// Index of the first typical path from destination `from` to `to` whose nodes contain `node` (or any if node < 0).
inline std::size_t find_path(const CompiledMap& m, std::int32_t from, std::int32_t to, int node = -1) {
  for (std::size_t i = 0; i < m.person.paths.size(); ++i) {
    const TypicalPath& p = m.person.paths[i];
    if (p.from != from || p.to != to) continue;
    if (node < 0) return i;
    for (NodeId k : p.nodes)
      if (k.value == node) return i;
  }
  return m.person.paths.size();
}

}  // namespace foresight::test

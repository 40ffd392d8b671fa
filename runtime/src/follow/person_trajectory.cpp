#include "foresight/runtime/follow/person_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace foresight::follow {

const char* to_string(TrajectorySplit split) { return split == TrajectorySplit::kTrain ? "train" : "test"; }

Point2 PersonTrajectory::position_at(std::int64_t step) const {
  if (positions.empty()) return {};
  const std::int64_t k = std::clamp<std::int64_t>(step, 0, arrival_step());
  return positions[static_cast<std::size_t>(k)];
}

double PersonTrajectory::length_m() const {
  double total = 0.0;
  for (std::size_t i = 1; i < positions.size(); ++i) total += distance_m(positions[i - 1], positions[i]);
  return total;
}

void validate_trajectory(const PersonTrajectory& t, const CompiledMap& map, double tolerance_m) {
  const std::string who = "trajectory '" + t.name + "': ";
  if (t.positions.size() < 2) throw std::invalid_argument(who + "needs at least 2 samples");
  const auto destination_count = static_cast<std::int32_t>(map.destinations.size());
  if (t.from_destination < 0 || t.from_destination >= destination_count)
    throw std::invalid_argument(who + "start destination out of range");
  if (t.to_destination < 0 || t.to_destination >= destination_count)
    throw std::invalid_argument(who + "final destination out of range");
  if (t.route >= static_cast<std::int32_t>(map.person.paths.size()))
    throw std::invalid_argument(who + "route index out of range");
  for (std::size_t i = 0; i < t.positions.size(); ++i) {
    const Point2 p = t.positions[i];
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m) || !map.node_at(p.x_m, p.y_m).valid())
      throw std::invalid_argument(who + "sample " + std::to_string(i) + " (" + std::to_string(p.x_m) + ", " +
                                  std::to_string(p.y_m) + ") is outside the mapped free space");
  }
  const auto check_end = [&](Point2 p, std::int32_t destination, const char* which) {
    const Point2 d = map.nodes[map.destinations[static_cast<std::size_t>(destination)].node.index()].position;
    if (distance_m(p, d) > tolerance_m)
      throw std::invalid_argument(who + which + " sample is " + std::to_string(distance_m(p, d)) +
                                  " m from destination '" +
                                  map.destinations[static_cast<std::size_t>(destination)].name + "'");
  };
  check_end(t.positions.front(), t.from_destination, "first");
  check_end(t.positions.back(), t.to_destination, "last");
}

std::vector<Point2> resample_trajectory(const std::vector<Point2>& positions, double from_dt_s, double to_dt_s) {
  if (!(from_dt_s > 0.0) || !(to_dt_s > 0.0))
    throw std::invalid_argument("resample_trajectory: sample periods must be > 0");
  if (positions.size() < 2) return positions;
  const double duration_s = from_dt_s * static_cast<double>(positions.size() - 1);
  const auto steps = static_cast<std::size_t>(std::ceil(duration_s / to_dt_s - 1e-9));
  std::vector<Point2> out;
  out.reserve(steps + 1);
  for (std::size_t k = 0; k <= steps; ++k) {
    const double u = std::min(duration_s, static_cast<double>(k) * to_dt_s) / from_dt_s;
    const auto i = std::min(static_cast<std::size_t>(u), positions.size() - 2);
    const double f = u - static_cast<double>(i);
    out.push_back({positions[i].x_m + f * (positions[i + 1].x_m - positions[i].x_m),
                   positions[i].y_m + f * (positions[i + 1].y_m - positions[i].y_m)});
  }
  return out;
}

std::vector<PersonTrajectory> select_split(const std::vector<PersonTrajectory>& all, TrajectorySplit split) {
  std::vector<PersonTrajectory> out;
  for (const PersonTrajectory& t : all)
    if (t.split == split) out.push_back(t);
  return out;
}

}  // namespace foresight::follow

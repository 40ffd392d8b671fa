#include "foresight/runtime/follow/follow_meeting.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace foresight::follow {
namespace {

// One destination's particles, by arrival: the person reaches it after t_i
// and leaves after a wait w ~ U[wait_min, wait_max] (the person model), so a
// robot arriving at T meets particle i with probability P(w >= T - t_i).
struct Arrivals {
  std::vector<double> arrival_s;    // ascending
  std::vector<double> weight_to;    // weight_to[k] = sum of the weights of entries 0..k-1
  std::vector<double> weighted_to;  // the same of weight * arrival_s
  double wait_min_s = 0.0, wait_max_s = 0.0;
  double weight() const { return weight_to.back(); }
  // The weight of the particles met by a robot arriving after `time_s`: those
  // that arrive after time_s - wait_min in full, those between time_s -
  // wait_max and it by the share of waits long enough.
  double met_by(double time_s) const {
    auto index = [&](double t) {
      return static_cast<std::size_t>(std::lower_bound(arrival_s.begin(), arrival_s.end(), t) - arrival_s.begin());
    };
    const std::size_t full = index(time_s - wait_min_s);
    double met = weight() - weight_to[full];
    const double span_s = wait_max_s - wait_min_s;
    if (span_s > 0.0) {
      const std::size_t band = index(time_s - wait_max_s);
      met += ((wait_max_s - time_s) * (weight_to[full] - weight_to[band]) + (weighted_to[full] - weighted_to[band])) /
             span_s;
    }
    return met;
  }
};

}  // namespace

MeetingTour plan_meeting_tour(const FollowActionSpace& space, const GraphParticleFilter& filter, NodeId robot,
                              const std::vector<std::uint8_t>& searched) {
  const CompiledMap& map = filter.map();
  const std::size_t destination_count = map.destinations.size();
  const HumanParameters& human = map.person.human;
  const double robot_mps = map.parameters.robot.speed_mps;
  auto is_searched = [&](std::size_t d) { return d < searched.size() && searched[d] != 0; };

  std::vector<std::vector<std::pair<double, double>>> by_destination(destination_count);
  const std::vector<Particle>& particles = filter.particles();
  const std::vector<double>& weights = filter.weights();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Particle& p = particles[i];
    if (p.destination < 0 || static_cast<std::size_t>(p.destination) >= destination_count) continue;
    if (is_searched(static_cast<std::size_t>(p.destination)) || !(weights[i] > 0.0)) continue;
    const double pace_mps = p.speed_mps > 0.0 ? p.speed_mps : filter.speed_mps();
    by_destination[static_cast<std::size_t>(p.destination)].emplace_back(filter.remaining_walk_m(p) / pace_mps,
                                                                         weights[i]);
  }
  std::vector<Arrivals> arrivals(destination_count);
  std::vector<std::int32_t> candidates;
  for (std::size_t d = 0; d < destination_count; ++d) {
    auto& list = by_destination[d];
    if (list.empty()) continue;
    if (!std::isfinite(space.robot_distance_to_m(robot, map.destinations[d].node))) continue;
    std::sort(list.begin(), list.end());
    Arrivals& out = arrivals[d];
    out.wait_min_s = human.wait_min_s;
    out.wait_max_s = human.wait_max_s;
    out.arrival_s.resize(list.size());
    out.weight_to.assign(list.size() + 1, 0.0);
    out.weighted_to.assign(list.size() + 1, 0.0);
    for (std::size_t k = 0; k < list.size(); ++k) {
      out.arrival_s[k] = list[k].first;
      out.weight_to[k + 1] = out.weight_to[k] + list[k].second;
      out.weighted_to[k + 1] = out.weighted_to[k] + list[k].second * list[k].first;
    }
    candidates.push_back(static_cast<std::int32_t>(d));
  }
  MeetingTour best;
  if (candidates.empty()) return best;
  // The heaviest kMeetingTourMax destinations are ordered exhaustively (ties
  // to the lower index); the rest follow by weight.
  std::stable_sort(candidates.begin(), candidates.end(), [&](std::int32_t a, std::int32_t b) {
    return arrivals[static_cast<std::size_t>(a)].weight() > arrivals[static_cast<std::size_t>(b)].weight();
  });
  const std::size_t ordered = std::min<std::size_t>(candidates.size(), kMeetingTourMax);
  std::vector<std::int32_t> order(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(ordered));
  std::sort(order.begin(), order.end());

  auto node_of = [&](std::int32_t d) { return map.destinations[static_cast<std::size_t>(d)].node; };
  auto drive_s = [&](NodeId from, std::int32_t d) { return space.robot_distance_to_m(from, node_of(d)) / robot_mps; };
  bool first = true;
  do {
    double time_s = 0.0, met = 0.0, expected_s = 0.0;
    NodeId at = robot;
    for (const std::int32_t d : order) {
      time_s += drive_s(at, d);
      at = space.robot_proxy(node_of(d));
      const Arrivals& list = arrivals[static_cast<std::size_t>(d)];
      met += list.met_by(time_s);
      expected_s += list.weight() * time_s;
    }
    const bool better = first || met > best.meet_probability + 1e-9 ||
                        (met > best.meet_probability - 1e-9 && expected_s < best.expected_drive_s);
    if (better) {
      best.destinations = order;
      best.meet_probability = met;
      best.expected_drive_s = expected_s;
      first = false;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  best.destinations.insert(best.destinations.end(), candidates.begin() + static_cast<std::ptrdiff_t>(ordered),
                           candidates.end());
  return best;
}

}  // namespace foresight::follow

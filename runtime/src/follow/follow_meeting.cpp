#include "foresight/runtime/follow/follow_meeting.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "foresight/runtime/core/false_negative_model.hpp"

namespace foresight::follow {
namespace {

// Sorted times with the weight of the entries before each.
struct Timeline {
  std::vector<std::pair<double, double>> entries;  // (time, weight), sorted once filled
  std::vector<double> weight_to{0.0};              // weight_to[k]: entries 0..k-1
  std::vector<double> weighted_to{0.0};            // the same of weight * time
  void finish() {
    std::sort(entries.begin(), entries.end());
    for (const auto& [time_s, weight] : entries) {
      weight_to.push_back(weight_to.back() + weight);
      weighted_to.push_back(weighted_to.back() + weight * time_s);
    }
  }
  // Index of the first entry at or after `time_s`.
  std::size_t from(double time_s) const {
    return static_cast<std::size_t>(std::lower_bound(entries.begin(), entries.end(), std::make_pair(time_s, -1.0)) -
                                    entries.begin());
  }
};

// One destination's particles as the robot may meet them there, by the
// filter's own person model: one that will stay for good (its last leg, or
// finished) whenever the robot comes; one waiting there until it has waited
// its drawn wait; one still walking, arriving after t_i and then waiting
// w ~ U[wait_min, wait_max], with probability P(w >= T - t_i).
struct Arrivals {
  double staying = 0.0;
  Timeline leaving;   // waiting particles: the time they leave
  Timeline arriving;  // walking particles: the time they arrive
  double wait_min_s = 0.0, wait_max_s = 0.0;
  double weight() const { return staying + leaving.weight_to.back() + arriving.weight_to.back(); }
  // The weight of the particles met by a robot that arrives after `time_s`.
  double met_by(double time_s) const {
    double met = staying + leaving.weight_to.back() - leaving.weight_to[leaving.from(time_s)];
    // Walking: in full those that arrive after time_s - wait_min; those
    // between time_s - wait_max and that by the share of waits long enough.
    const std::size_t full = arriving.from(time_s - wait_min_s);
    met += arriving.weight_to.back() - arriving.weight_to[full];
    const double span_s = wait_max_s - wait_min_s;
    if (span_s > 0.0) {
      const std::size_t band = arriving.from(time_s - wait_max_s);
      met += ((wait_max_s - time_s) * (arriving.weight_to[full] - arriving.weight_to[band]) +
              (arriving.weighted_to[full] - arriving.weighted_to[band])) /
             span_s;
    }
    return met;
  }
};

// The best tour setting off after `start_s`, each particle's weight times
// factor[i] (all 1 when factor is empty).
MeetingTour best_tour(const FollowActionSpace& space, const GraphParticleFilter& filter, NodeId robot,
                      const std::vector<std::uint8_t>& searched, double start_s, const std::vector<double>& factor) {
  const CompiledMap& map = filter.map();
  const std::size_t destination_count = map.destinations.size();
  const HumanParameters& human = map.person.human;
  const double robot_mps = map.parameters.robot.speed_mps;
  auto is_searched = [&](std::size_t d) { return d < searched.size() && searched[d] != 0; };

  std::vector<Arrivals> arrivals(destination_count);
  for (Arrivals& a : arrivals) {
    a.wait_min_s = human.wait_min_s;
    a.wait_max_s = human.wait_max_s;
  }
  const std::vector<Particle>& particles = filter.particles();
  const std::vector<double>& weights = filter.weights();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Particle& p = particles[i];
    if (p.destination < 0 || static_cast<std::size_t>(p.destination) >= destination_count) continue;
    const double weight = factor.empty() ? weights[i] : weights[i] * factor[i];
    if (is_searched(static_cast<std::size_t>(p.destination)) || !(weight > 0.0)) continue;
    Arrivals& a = arrivals[static_cast<std::size_t>(p.destination)];
    const bool last_leg = human.visits > 0 && p.legs >= human.visits;
    if (p.finished || (last_leg && !p.waiting)) {
      a.staying += weight;
    } else if (p.waiting) {
      a.leaving.entries.emplace_back(p.wait_steps * filter.dt_s(), weight);
    } else {
      const double pace_mps = p.speed_mps > 0.0 ? p.speed_mps : filter.speed_mps();
      a.arriving.entries.emplace_back(filter.remaining_walk_m(p) / pace_mps, weight);
    }
  }
  std::vector<std::int32_t> candidates;
  for (std::size_t d = 0; d < destination_count; ++d) {
    Arrivals& a = arrivals[d];
    a.leaving.finish();
    a.arriving.finish();
    if (!(a.weight() > 0.0)) continue;
    if (!std::isfinite(space.robot_distance_to_m(robot, map.destinations[d].node))) continue;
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
    double time_s = start_s, met = 0.0, expected_s = 0.0;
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

}  // namespace

MeetingTour plan_meeting_tour(const FollowActionSpace& space, const GraphParticleFilter& filter, NodeId robot,
                              const std::vector<std::uint8_t>& searched) {
  return best_tour(space, filter, robot, searched, 0.0, {});
}

bool look_round_pays(const FollowActionSpace& space, const GraphParticleFilter& filter, NodeId robot,
                     const std::vector<std::uint8_t>& searched, double look_s, const MeetingTour& now) {
  const CompiledMap& map = filter.map();
  if (!robot.valid() || robot.index() >= map.visible_nodes.size()) return true;
  const std::vector<NodeId>& view = map.visible_nodes[robot.index()];  // sorted
  const Point2 at = map.nodes[robot.index()].position;
  const std::vector<Particle>& particles = filter.particles();
  const std::vector<double>& weights = filter.weights();
  std::vector<double> missed(particles.size(), 1.0);
  double seen_now = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const NodeId n = particles[i].node;
    if (!std::binary_search(view.begin(), view.end(), n)) continue;
    missed[i] = false_negative_probability(map.parameters, distance_m(map.nodes[n.index()].position, at));
    seen_now += weights[i] * (1.0 - missed[i]);
  }
  const double look = seen_now + best_tour(space, filter, robot, searched, look_s, missed).meet_probability;
  return look >= now.meet_probability - 1e-9;
}

}  // namespace foresight::follow

#pragma once
// Where to look for a person who is out of view and walking to one of a few
// destinations (the `meet` variant, docs/following.md): once the person is
// lost, following is a search, and a wrong commitment costs the drive from
// the wrong destination to the right one.
//
// The robot plans a tour over the destinations not yet searched since the
// loss and heads for its first one. Per particle i (destination d_i, weight
// w_i), by the filter's own person model: still walking, the person reaches
// d_i after t_i = remaining walk / the particle's pace and leaves after a wait
// w ~ U[wait_min_s, wait_max_s], so a robot arriving at T meets them with
// probability P(w >= T - t_i); waiting there, they leave when their drawn
// wait is over; on their last leg (human.visits) they stay for good. The
// robot reaches the k-th destination of a tour after T_k, its drive time
// (shortest robot paths at the robot's speed, destination to destination).
// A visit is assumed to tell whether the person is there (the tracker marks a
// destination stood on as searched).
// The tour chosen maximises
//   P(meet in time) = sum_i w_i P(met at d_i | the robot there at T(d_i)),
// ties (within 1e-9) broken by the shorter expected drive to the person's
// destination, sum_d p_d T(d) (the search-theory cost of an order); the
// heaviest `kMeetingTourMax` destinations are ordered exhaustively, the
// others go last by weight.
#include <cstdint>
#include <vector>

#include "foresight/runtime/core/ids.hpp"
#include "foresight/runtime/follow/follow_actions.hpp"
#include "foresight/runtime/follow/particle_filter.hpp"

namespace foresight::follow {

// The heaviest destinations a tour orders exhaustively (6! = 720 orders).
inline constexpr int kMeetingTourMax = 6;

struct MeetingTour {
  std::vector<std::int32_t> destinations;  // indices into map.destinations, in visiting order
  double meet_probability = 0.0;           // P(meet in time) of the tour
  double expected_drive_s = 0.0;           // sum_d p_d T(d) over the tour's destinations
};

// The best tour from `robot` over the destinations d with searched[d] false
// (searched may be empty: none searched) that hold particle weight; an empty
// tour when none does.
MeetingTour plan_meeting_tour(const FollowActionSpace& space, const GraphParticleFilter& filter, NodeId robot,
                              const std::vector<std::uint8_t>& searched);

// The look round where the person was lost, weighed against the tour (the
// `weigh` variant): looking round from `robot` for `look_s` meets the person
// with
//   P(look) = D + P(tour after look_s | not seen),
// D = sum_i w_i [n_i in O_robot] (1 - P_fn(|n_i - robot|)) the chance the
// 360° view sees them now, the tour's particles weighted by their chance of
// being missed; setting off now meets them with P(tour now), the meet
// probability of `now` (plan_meeting_tour's tour from `robot`, which the
// caller has planned already). True when the look round is worth at least as
// much (ties to the look round, the rule's step). A person who walked on
// behind a wall is not in O_robot: looking round for them only loses time.
bool look_round_pays(const FollowActionSpace& space, const GraphParticleFilter& filter, NodeId robot,
                     const std::vector<std::uint8_t>& searched, double look_s, const MeetingTour& now);

}  // namespace foresight::follow

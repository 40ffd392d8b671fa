#include "foresight/runtime/follow/follow_heuristic.hpp"

#include <cmath>

#include "foresight/runtime/follow/follow_meeting.hpp"

namespace foresight::follow {
namespace {

// One node toward `target` (its robot proxy) into `out`; false when there is no such move.
bool step_to(const FollowActionSpace& space, NodeId robot, NodeId target, FollowAction& out) {
  if (!target.valid()) return false;
  const FollowAction step = space.step_toward(robot, space.robot_proxy(target));
  if (step.kind != FollowActionKind::kMove) return false;
  out = step;
  return true;
}

// The robot is already nearer (robot's shortest path) the confidently
// predicted destination than `target` is: trailing `target` would take it away
// from where it will meet the person.
bool ahead_of(const FollowActionSpace& space, const FollowContext& context, double confidence, NodeId target) {
  const NodeId destination = context.prediction.destination_node;
  if (confidence <= 0.0 || !destination.valid() || !target.valid()) return false;
  if (context.prediction.destination_weight < confidence) return false;
  return space.robot_distance_to_m(context.robot_node, destination) <
         space.robot_distance_to_m(space.robot_proxy(target), destination);
}

// The robot's way from `target` (its robot proxy) to the predicted
// destination is more than `ratio` longer than the person's walk there: they
// are on a passage the robot cannot drive.
bool detoured(const FollowActionSpace& space, const FollowContext& context, double ratio, NodeId target) {
  const NodeId destination = context.prediction.destination_node;
  if (ratio <= 0.0 || !destination.valid() || !target.valid()) return false;
  const double walk_m = space.human_distance_to_m(target, destination);
  if (!std::isfinite(walk_m)) return false;
  return space.robot_distance_to_m(space.robot_proxy(target), destination) > (1.0 + ratio) * walk_m;
}

// With `meet`, lost: the meeting tour (empty when the variant plans none or
// no destination holds particle weight).
MeetingTour meeting_tour(const FollowActionSpace& space, const FollowContext& context, const FollowVariant& variant) {
  if (!variant.meet_tour || context.person_visible || context.filter == nullptr) return {};
  return plan_meeting_tour(space, *context.filter, context.robot_node, context.searched_destinations);
}

// The tour's first destination (invalid for an empty tour).
NodeId first_stop(const FollowContext& context, const MeetingTour& tour) {
  if (tour.destinations.empty()) return NodeId();
  return context.filter->map().destinations[static_cast<std::size_t>(tour.destinations.front())].node;
}

}  // namespace

FollowAction follow_heuristic_step(const FollowActionSpace& space, const FollowContext& context,
                                   const FollowVariant& variant) {
  FollowAction out;
  const bool trail = variant.heuristic == FollowHeuristic::kTrail;
  if (trail) {
    const double confidence = variant.intercept_confidence;
    const bool visible = context.person_visible && context.person_node.valid();
    if (visible && ahead_of(space, context, confidence, context.person_node)) return FollowAction::wait();
    if (!context.person_visible && !context.predicted_destination_searched &&
        ahead_of(space, context, confidence, context.last_seen_node)) {
      if (step_to(space, context.robot_node, context.prediction.destination_node, out)) return out;
      // Waiting on the destination: once the belief has stood still as long
      // as a search where the person was lost, go and look where it says
      // they are (a belief held up just out of view), then come back.
      if (context.still_unseen_steps >= variant.search_steps &&
          step_to(space, context.robot_node, context.prediction.node, out))
        return out;
      return FollowAction::observe();
    }
    // Trailing the person on a way the robot cannot take: meet them instead.
    const NodeId trailed = visible ? context.person_node : context.last_seen_node;
    const MeetingTour tour = meeting_tour(space, context, variant);
    const NodeId meeting = first_stop(context, tour);
    if (!context.predicted_destination_searched && detoured(space, context, variant.detour_ratio, trailed) &&
        step_to(space, context.robot_node, meeting.valid() ? meeting : context.prediction.destination_node, out))
      return out;
    if (visible) return step_to(space, context.robot_node, context.person_node, out) ? out : FollowAction::wait();
    if (!context.last_seen_visited && step_to(space, context.robot_node, context.last_seen_node, out)) return out;
    // The look round where the person was lost; with `weigh`, only while it
    // is worth as much as setting off on the tour now.
    if (!variant.pursue && context.unseen_steps < variant.search_steps &&
        !(variant.weigh_look && meeting.valid() &&
          !look_round_pays(space, *context.filter, context.robot_node, context.searched_destinations,
                           (variant.search_steps - context.unseen_steps) * context.filter->dt_s(), tour)))
      return FollowAction::observe();
    if (meeting.valid()) {
      // Lost and looked for: search the destinations in the tour's order
      // (standing on its first one: wait there for the person).
      if (step_to(space, context.robot_node, meeting, out)) return out;
      return FollowAction::observe();
    }
    if (variant.search_destinations && context.predicted_destination_searched) {
      // The belief points at a destination already searched: the filter is
      // wrong, so search the others, nearest to where the person was lost first.
      if (step_to(space, context.robot_node, context.next_unsearched_destination, out)) return out;
      return FollowAction::observe();
    }
  }
  if (step_to(space, context.robot_node, context.prediction.node, out)) return out;
  if (step_to(space, context.robot_node, context.prediction.destination_node, out)) return out;
  return FollowAction::observe();
}

}  // namespace foresight::follow

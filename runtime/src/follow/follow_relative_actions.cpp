#include "foresight/runtime/follow/follow_relative_actions.hpp"

#include "foresight/runtime/follow/follow_heuristic.hpp"

namespace foresight::follow {
namespace {

// A wait while the person is in view, else a look round.
FollowAction stay(const FollowContext& context) {
  return context.person_visible ? FollowAction::wait() : FollowAction::observe();
}

// One edge toward `target` (its robot proxy); on it (or with no route), stay.
FollowAction toward(const FollowActionSpace& space, const FollowContext& context, NodeId target) {
  if (!target.valid()) return stay(context);
  const FollowAction step = space.step_toward(context.robot_node, space.robot_proxy(target));
  return step.kind == FollowActionKind::kMove ? step : stay(context);
}

// The robot is nearer (its shortest path) the predicted destination than the
// person in view, or where they were lost: waiting lets them come to it.
bool ahead_of_person(const FollowActionSpace& space, const FollowContext& context) {
  const NodeId destination = context.prediction.destination_node;
  const NodeId person =
      context.person_visible && context.person_node.valid() ? context.person_node : context.last_seen_node;
  if (!destination.valid() || !person.valid()) return false;
  return space.robot_distance_to_m(context.robot_node, destination) <
         space.robot_distance_to_m(space.robot_proxy(person), destination);
}

// In view now and a step ago, and the person's walk to the robot's node is
// shorter than it was.
bool person_coming(const FollowActionSpace& space, const FollowContext& context) {
  if (!context.person_node.valid() || !context.previous_person_node.valid()) return false;
  return space.human_distance_to_m(context.person_node, context.robot_node) <
         space.human_distance_to_m(context.previous_person_node, context.robot_node);
}

}  // namespace

const char* to_string(RelativeAction action) {
  switch (action) {
    case RelativeAction::kRule:
      return "rule";
    case RelativeAction::kAhead:
      return "ahead";
    case RelativeAction::kHold:
      return "hold";
  }
  return "?";
}

FollowAction relative_action_step(const FollowActionSpace& space, const FollowContext& context,
                                  const FollowVariant& variant, RelativeAction action) {
  FollowAction out;
  // "trust": the values, learned over features of the predicted destination,
  // do not see the meeting tour the rule plans over every destination.
  if (variant.values_in_view_only && !context.person_visible) action = RelativeAction::kRule;
  switch (action) {
    case RelativeAction::kRule:
      return follow_heuristic_step(space, context, variant);
    case RelativeAction::kAhead:
      out = toward(space, context, context.prediction.destination_node);
      break;
    case RelativeAction::kHold:
      if (variant.hold_guard && !ahead_of_person(space, context)) return follow_heuristic_step(space, context, variant);
      // "coming": in view, wait only for a person who comes nearer; one who
      // walks away (round a corner, into a passage the robot cannot drive)
      // is trailed by the rule.
      if (variant.coming_hold && context.person_visible && !person_coming(space, context))
        return follow_heuristic_step(space, context, variant);
      // "sure": waiting for the person to come pays only where the robot
      // knows where they go, the rule's own test for meeting them there.
      if (variant.sure_hold && !(context.prediction.destination_weight >= variant.intercept_confidence))
        return follow_heuristic_step(space, context, variant);
      out = stay(context);
      break;
  }
  const bool reverses = out.kind == FollowActionKind::kMove && context.previous.kind == FollowActionKind::kMove &&
                        out.edge == context.previous.edge;
  return reverses ? follow_heuristic_step(space, context, variant) : out;
}

}  // namespace foresight::follow

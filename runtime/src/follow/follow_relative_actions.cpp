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
  switch (action) {
    case RelativeAction::kRule:
      return follow_heuristic_step(space, context, variant);
    case RelativeAction::kAhead:
      out = toward(space, context, context.prediction.destination_node);
      break;
    case RelativeAction::kHold:
      out = stay(context);
      break;
  }
  const bool reverses = out.kind == FollowActionKind::kMove && context.previous.kind == FollowActionKind::kMove &&
                        out.edge == context.previous.edge;
  return reverses ? follow_heuristic_step(space, context, variant) : out;
}

}  // namespace foresight::follow

#pragma once
// The relative actions of the learned follower with a relative state
// (variant "relative", follow_variant.hpp): what to do, said relative to the
// person and their predicted destination, so one value table serves every
// graph node. Each becomes one primitive action (follow_actions.hpp: a wait,
// an observation or one edge) in the step it is chosen:
//   kRule   the variant's heuristic step (follow_heuristic.hpp): trail,
//           search, sweep, intercept; the action the values must beat;
//   kAhead  one edge toward the predicted destination (its robot proxy);
//           on it, a wait with the person in view, else a look round;
//   kHold   stay: a wait with the person in view, else a look round.
// An action other than the rule never drives back along the edge the robot
// has just driven (there the rule's step is taken): values that differ
// little between two neighbouring nodes would otherwise send the robot to
// and fro between them.
#include <cstdint>

#include "foresight/runtime/follow/follow_actions.hpp"
#include "foresight/runtime/follow/follow_context.hpp"
#include "foresight/runtime/follow/follow_variant.hpp"

namespace foresight::follow {

enum class RelativeAction : std::uint8_t { kRule = 0, kAhead = 1, kHold = 2 };
constexpr int kRelativeActionCount = 3;
const char* to_string(RelativeAction action);

FollowAction relative_action_step(const FollowActionSpace& space, const FollowContext& context,
                                  const FollowVariant& variant, RelativeAction action);

}  // namespace foresight::follow

#pragma once
// The step the learned follower takes where it does not trust its Q-table
// (follow_variant.hpp: the guard, rarely tried states, the prior).
//
// kPrediction: one node toward the filter's predicted node (i steps ahead),
//   else toward the predicted destination (robot proxies), else a look round.
// kTrail: what a careful person would do.
//   * the person in view: one node toward them (their robot proxy), a wait
//     when there;
//   * lost: back to where they were last seen (as direct following does) and,
//     once there, a look round for `search_steps` steps since the loss
//     (with `pursue`: no look round, on toward the predicted node);
//   * with `detour_ratio` > 0: where the robot's way from the person (or
//     their last-seen node) to the predicted destination is that much longer
//     than the person's, one node toward the destination instead of trailing;
//   * still not seen: the kPrediction step, so the robot never waits on a
//     belief that no longer changes;
//   * with `intercept_confidence` > 0, while the predicted destination has
//     at least that weight: when the robot is already nearer it than the
//     person (in view) or their last-seen node (lost), it waits for them in
//     view, or drives to the destination and waits there, instead of
//     trailing them away from it;
//   * with `search_destinations`, once the robot has stood on the predicted
//     destination without meeting the person: the nearest unsearched
//     destination to the last-seen node (FollowContext), a look round when
//     none is left.
#include "foresight/runtime/follow/follow_actions.hpp"
#include "foresight/runtime/follow/follow_context.hpp"
#include "foresight/runtime/follow/follow_variant.hpp"

namespace foresight::follow {

FollowAction follow_heuristic_step(const FollowActionSpace& space, const FollowContext& context,
                                   const FollowVariant& variant);

}  // namespace foresight::follow

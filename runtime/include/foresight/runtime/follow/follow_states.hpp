#pragma once
// The learned follower's states (Eq. 30): s = robot node * N + predicted node,
// with the person's visibility as a third component when the variant asks for
// it (follow_variant.hpp): s + N * N while the person is in view. Actions
// depend on the robot node only (follow_actions.hpp), so the Q-table layout
// follows from the action space.
#include <vector>

#include "foresight/runtime/follow/follow_actions.hpp"
#include "foresight/runtime/follow/follow_context.hpp"

namespace foresight::follow {

class FollowStates {
 public:
  // `space` must outlive the states.
  FollowStates(const FollowActionSpace& space, bool seen_in_state);

  int count() const { return (seen_in_state_ ? 2 : 1) * per_view_; }
  bool seen_in_state() const { return seen_in_state_; }
  int state(NodeId robot, NodeId predicted, bool seen) const {
    return (seen_in_state_ && seen ? per_view_ : 0) + robot.value * space_->node_count() + predicted.value;
  }
  // The state of a decision context (the robot's own node when there is no prediction).
  int of(const FollowContext& context) const {
    return state(context.robot_node, context.prediction.node.valid() ? context.prediction.node : context.robot_node,
                 context.person_visible);
  }
  NodeId robot_of(int s) const { return NodeId((s % per_view_) / space_->node_count()); }
  NodeId predicted_of(int s) const { return NodeId((s % per_view_) % space_->node_count()); }
  bool seen_of(int s) const { return s >= per_view_; }
  int action_count(int s) const { return space_->action_count(robot_of(s)); }
  // One entry per state, for laying out a QTable.
  std::vector<int> action_counts() const;
  const FollowActionSpace& space() const { return *space_; }

 private:
  const FollowActionSpace* space_;
  bool seen_in_state_;
  int per_view_;
};

}  // namespace foresight::follow

#include "foresight/runtime/follow/follow_policy.hpp"

#include <stdexcept>

namespace foresight {

const char* to_string(FollowMethod method) {
  switch (method) {
    case FollowMethod::kLearned: return "learned";
    case FollowMethod::kDirect: return "direct";
    case FollowMethod::kThreeStepsAhead: return "three-steps-ahead";
    case FollowMethod::kFinalDestination: return "final-destination";
  }
  return "?";
}

FollowMethod parse_follow_method(const std::string& name) {
  for (FollowMethod m : all_follow_methods())
    if (name == to_string(m)) return m;
  throw std::invalid_argument("unknown following method '" + name +
                              "' (expected learned, direct, three-steps-ahead or final-destination)");
}

std::vector<FollowMethod> all_follow_methods() {
  return {FollowMethod::kLearned, FollowMethod::kDirect, FollowMethod::kThreeStepsAhead,
          FollowMethod::kFinalDestination};
}

LearnedFollowPolicy::LearnedFollowPolicy(const FollowActionSpace& space, const QTable& table)
    : space_(&space), table_(&table) {
  if (table.state_count() != space.state_count())
    throw std::invalid_argument("learned following policy: the Q-table has " + std::to_string(table.state_count()) +
                                " states, the map's action space " + std::to_string(space.state_count()) +
                                " (was it trained on another map?)");
  for (int k = 0; k < space.node_count(); ++k) {
    const NodeId robot(k);
    if (table.action_count(space.state(robot, robot)) != space.action_count(robot))
      throw std::invalid_argument("learned following policy: the Q-table's actions at node " + std::to_string(k) +
                                  " do not match the map (was it trained on another map?)");
  }
}

FollowAction LearnedFollowPolicy::decide(const FollowContext& context) const {
  const NodeId predicted = context.prediction.node.valid() ? context.prediction.node : context.robot_node;
  const int state = space_->state(context.robot_node, predicted);
  return space_->action(context.robot_node, table_->greedy_action(state));
}

FollowAction DirectFollowingPolicy::decide(const FollowContext& context) const {
  const NodeId target = context.person_visible ? context.person_node : context.last_seen_node;
  if (!target.valid()) return FollowAction::wait();
  return space_->step_toward(context.robot_node, target);
}

PredictionHeuristicPolicy::PredictionHeuristicPolicy(const FollowActionSpace& space, FollowMethod method)
    : space_(&space), method_(method) {
  if (method != FollowMethod::kThreeStepsAhead && method != FollowMethod::kFinalDestination)
    throw std::invalid_argument("prediction heuristic: method must be three-steps-ahead or final-destination");
}

FollowAction PredictionHeuristicPolicy::decide(const FollowContext& context) const {
  const NodeId target = method_ == FollowMethod::kThreeStepsAhead ? context.prediction.node
                                                                  : context.prediction.destination_node;
  if (!target.valid()) return FollowAction::wait();
  return space_->step_toward(context.robot_node, space_->robot_proxy(target));
}

std::unique_ptr<FollowPolicy> make_follow_policy(FollowMethod method, const FollowActionSpace& space,
                                                 const QTable* table) {
  switch (method) {
    case FollowMethod::kLearned:
      if (table == nullptr) throw std::invalid_argument("the learned policy needs a Q-table");
      return std::make_unique<LearnedFollowPolicy>(space, *table);
    case FollowMethod::kDirect: return std::make_unique<DirectFollowingPolicy>(space);
    case FollowMethod::kThreeStepsAhead:
    case FollowMethod::kFinalDestination: return std::make_unique<PredictionHeuristicPolicy>(space, method);
  }
  throw std::invalid_argument("unknown following method");
}

}  // namespace foresight

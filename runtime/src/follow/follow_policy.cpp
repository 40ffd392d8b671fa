#include "foresight/runtime/follow/follow_policy.hpp"

#include "foresight/runtime/follow/follow_heuristic.hpp"

#include <stdexcept>

namespace foresight::follow {

const char* to_string(FollowMethod method) {
  switch (method) {
    case FollowMethod::kLearned:
      return "learned";
    case FollowMethod::kDirect:
      return "direct";
    case FollowMethod::kThreeStepsAhead:
      return "three-steps-ahead";
    case FollowMethod::kFinalDestination:
      return "final-destination";
    case FollowMethod::kOracle:
      return "oracle";
  }
  return "?";
}

FollowMethod parse_follow_method(const std::string& name) {
  for (FollowMethod m : all_follow_methods())
    if (name == to_string(m)) return m;
  throw std::invalid_argument("unknown following method '" + name +
                              "' (expected learned, direct, three-steps-ahead, final-destination or oracle)");
}

std::vector<FollowMethod> all_follow_methods() {
  return {FollowMethod::kLearned, FollowMethod::kDirect, FollowMethod::kThreeStepsAhead,
          FollowMethod::kFinalDestination, FollowMethod::kOracle};
}

LearnedFollowPolicy::LearnedFollowPolicy(const FollowActionSpace& space, const QTable& table,
                                         const FollowVariant& variant, const QTable* visits)
    : space_(&space),
      table_(&table),
      variant_(variant),
      states_(space, variant.seen_in_state),
      features_(variant.feature_scale()),
      visits_(visits) {
  if (variant.relative_state) {
    if (table.state_count() != features_.count())
      throw std::invalid_argument("learned following policy: the Q-table has " + std::to_string(table.state_count()) +
                                  " rows, the relative state " + std::to_string(features_.count()) +
                                  " features (was it trained as another variant?)");
    for (int f = 0; f < table.state_count(); ++f)
      if (table.action_count(f) != kRelativeActionCount)
        throw std::invalid_argument("learned following policy: a relative-state table needs " +
                                    std::to_string(kRelativeActionCount) + " actions per feature");
  } else {
    if (table.state_count() != states_.count())
      throw std::invalid_argument("learned following policy: the Q-table has " + std::to_string(table.state_count()) +
                                  " states, the map's state space " + std::to_string(states_.count()) +
                                  " (was it trained on another map or as another variant?)");
    for (int k = 0; k < space.node_count(); ++k) {
      const NodeId robot(k);
      const int s = states_.state(robot, robot, false);
      if (table.action_count(s) != space.action_count(robot))
        throw std::invalid_argument("learned following policy: the Q-table's actions at node " + std::to_string(k) +
                                    " do not match the map (was it trained on another map?)");
    }
  }
  if (variant.min_visits > 0) {
    if (visits == nullptr)
      throw std::invalid_argument("learned following policy: variant '" + variant.name +
                                  "' falls back in rarely tried states and needs the training visit counts");
    if (visits->offsets() != table.offsets())
      throw std::invalid_argument("learned following policy: the visit counts do not match the Q-table's layout");
  }
}

LearnedFollowPolicy::LearnedFollowPolicy(const FollowActionSpace& space, const FollowVariant& variant)
    : space_(&space), table_(nullptr), variant_(variant), states_(space, variant.seen_in_state), visits_(nullptr) {
  if (!variant.heuristic_only)
    throw std::invalid_argument("learned following policy: variant '" + variant.name + "' needs a Q-table");
}

FollowAction LearnedFollowPolicy::heuristic_step(const FollowContext& context) const {
  return follow_heuristic_step(*space_, context, variant_);
}

FollowAction LearnedFollowPolicy::decide(const FollowContext& context) const {
  if (variant_.heuristic_only) return heuristic_step(context);  // table_ may be null
  return decide_with(context, *table_, visits_);
}

FollowChoice LearnedFollowPolicy::choose(const FollowContext& context) const {
  const FollowAction action = decide(context);
  if (variant_.heuristic_only) return {action, false};
  const FollowAction rule = heuristic_step(context);
  const bool same =
      action.kind == rule.kind && (action.kind != FollowActionKind::kMove || action.target == rule.target);
  return {action, !same};
}

RelativeAction LearnedFollowPolicy::relative_choice(const std::vector<int>& features, const QTable& weights,
                                                    const QTable* visits) const {
  double value[kRelativeActionCount] = {};
  for (const int f : features)
    for (int a = 0; a < kRelativeActionCount; ++a) value[a] += weights.value(f, a);
  auto tried = [&](int a) {
    if (visits == nullptr || variant_.min_visits <= 0) return true;
    for (const int f : features)
      if (visits->value(f, a) < variant_.min_visits) return false;
    return true;
  };
  int best = static_cast<int>(RelativeAction::kRule);
  for (int a = 1; a < kRelativeActionCount; ++a)
    if (value[a] > value[best] && value[a] > value[0] + variant_.override_margin && tried(a)) best = a;
  return static_cast<RelativeAction>(best);
}

FollowAction LearnedFollowPolicy::decide_with(const FollowContext& context, const QTable& table,
                                              const QTable* visits) const {
  if (variant_.heuristic_only) return heuristic_step(context);
  // Standing still while the belief no longer moves (the person lost, or
  // standing at their destination in view): waiting longer cannot help, and
  // the dissertation's policy waits here forever.
  if (variant_.still_guard_steps > 0 && context.still_steps >= variant_.still_guard_steps)
    return heuristic_step(context);
  if (variant_.relative_state) {
    std::vector<int> active;
    active.reserve(FollowFeatures::kActiveFeatures);
    features_.active(relative_follow_state(*space_, context), active);
    return relative_action_step(*space_, context, variant_, relative_choice(active, table, visits));
  }
  const int state = states_.of(context);
  const int greedy = table.greedy_action(state);
  if (variant_.min_visits > 0 && visits != nullptr && visits->value(state, greedy) < variant_.min_visits)
    return heuristic_step(context);
  if (variant_.heuristic_prior) {
    const FollowAction fallback = heuristic_step(context);
    const int index = space_->index_of(context.robot_node, fallback);
    if (index >= 0 && table.value(state, greedy) - table.value(state, index) <= variant_.override_margin)
      return fallback;
  }
  return space_->action(context.robot_node, greedy);
}

FollowAction DirectFollowingPolicy::decide(const FollowContext& context) const {
  const NodeId target = context.person_visible ? context.person_node : context.last_seen_node;
  if (!target.valid()) return FollowAction::wait();
  return space_->step_toward(context.robot_node, target);
}

OracleFollowPolicy::OracleFollowPolicy(const FollowActionSpace& space, NodeId destination)
    : space_(&space), destination_(destination) {
  if (!destination.valid() || destination.value >= space.node_count())
    throw std::invalid_argument("oracle following policy: needs the person's true destination node");
}

FollowAction OracleFollowPolicy::decide(const FollowContext& context) const {
  return space_->step_toward(context.robot_node, space_->robot_proxy(destination_));
}

PredictionHeuristicPolicy::PredictionHeuristicPolicy(const FollowActionSpace& space, FollowMethod method)
    : space_(&space), method_(method) {
  if (method != FollowMethod::kThreeStepsAhead && method != FollowMethod::kFinalDestination)
    throw std::invalid_argument("prediction heuristic: method must be three-steps-ahead or final-destination");
}

FollowAction PredictionHeuristicPolicy::decide(const FollowContext& context) const {
  const NodeId target =
      method_ == FollowMethod::kThreeStepsAhead ? context.prediction.node : context.prediction.destination_node;
  if (!target.valid()) return FollowAction::wait();
  return space_->step_toward(context.robot_node, space_->robot_proxy(target));
}

std::vector<int> follow_table_rows(const FollowActionSpace& space, const FollowVariant& variant) {
  if (variant.relative_state)
    return std::vector<int>(static_cast<std::size_t>(FollowFeatures().count()), kRelativeActionCount);
  return FollowStates(space, variant.seen_in_state).action_counts();
}

std::unique_ptr<FollowPolicy> make_follow_policy(FollowMethod method, const FollowActionSpace& space,
                                                 const QTable* table, const FollowVariant& variant,
                                                 const QTable* visits, NodeId true_destination) {
  switch (method) {
    case FollowMethod::kLearned:
      if (table == nullptr) throw std::invalid_argument("the learned policy needs a Q-table");
      return std::make_unique<LearnedFollowPolicy>(space, *table, variant, visits);
    case FollowMethod::kDirect:
      return std::make_unique<DirectFollowingPolicy>(space);
    case FollowMethod::kThreeStepsAhead:
    case FollowMethod::kFinalDestination:
      return std::make_unique<PredictionHeuristicPolicy>(space, method);
    case FollowMethod::kOracle:
      return std::make_unique<OracleFollowPolicy>(space, true_destination);
  }
  throw std::invalid_argument("unknown following method");
}

std::string visits_table_name(const std::string& start) { return start + "#visits"; }

const QTable* find_visits_table(const QTableFile& file, const std::string& start) {
  return file.find(visits_table_name(start));
}

}  // namespace foresight::follow
